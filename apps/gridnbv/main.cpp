// gridnbv: autonomous 3D exploration of buildings (Strand & Dillmann). One file per subcommand.
#include <iostream>

#include "common.hpp"
#include "gridnbv/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"gridnbv: grid-based next-best-view exploration with a rotating 3D laser scanner"};
  app.set_version_flag("--version", std::string("gridnbv ") + GRIDNBV_VERSION);
  app.require_subcommand(1);
  gridnbv::cli::register_explore(app);
  gridnbv::cli::register_evaluate(app);
  gridnbv::cli::register_register(app);
  gridnbv::cli::register_benchmark(app);
  gridnbv::cli::register_world(app);
  gridnbv::cli::register_scan(app);
  gridnbv::cli::register_config(app);
  gridnbv::cli::register_grid(app);
  gridnbv::cli::register_plan(app);
  gridnbv::cli::register_segment(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::bad_alloc&) {
    std::cerr << "gridnbv: error: out of memory (an input larger than this machine can hold? "
                 "docs/limits.md)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "gridnbv: error: " << e.what() << "\n";
    return 1;
  }
  return gridnbv::cli::exit_status();
}
