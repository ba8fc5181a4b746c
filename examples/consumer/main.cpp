// Explores the built-in lab for a few views with the simulated robot, through the library alone:
// the Explorer drives any Robot; a real robot's driver would stand where SimulatedRobot does.
#include <gridnbv/core/error.hpp>
#include <gridnbv/exploration/explorer.hpp>
#include <gridnbv/sensor/rosi.hpp>
#include <gridnbv/sim/simulated_robot.hpp>
#include <gridnbv/version.hpp>
#include <gridnbv/world/load.hpp>
#include <gridnbv/world/ray_caster.hpp>
#include <iostream>

int main(int argc, char** argv) {
  try {
    const gridnbv::World world = gridnbv::load_world(argc > 1 ? argv[1] : "builtin:lab");
    if (!world.start) throw gridnbv::Error(world.name, "no start pose");
    const gridnbv::RayCaster caster(world.mesh);
    const gridnbv::RosiScanner scanner;
    gridnbv::SimulatedRobot robot(world, caster, scanner, *world.start);
    gridnbv::ExplorationSettings settings;
    settings.explorer.max_steps = 3;
    gridnbv::Explorer explorer(robot, settings);
    const gridnbv::ExplorationResult r = explorer.run();
    std::cout << "gridnbv " << GRIDNBV_VERSION << ": " << r.scans << " depth images, "
              << r.path_length_m << " m driven, " << r.collisions << " collisions\n";
    return r.scans > 0 && r.collisions == 0 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "explore_lab: " << e.what() << "\n";
    return 1;
  }
}
