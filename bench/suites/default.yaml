# The planner benchmark of issue 8 (docs/benchmark.md):
#   build/bin/gridnbv benchmark --suite bench/suites/default.yaml --jobs 2 --out out/bench
# Worlds named data:... live in ../shared/data ($GRIDNBV_DATA); absent ones are skipped with a
# message. Sized to run with 5 seeds in under 30 minutes on 2 cores; bench/suites/all.yaml adds
# the large plans.
gridnbv_suite: 1
name: default
planners: [strand, frontier, volumetric]
seeds: 5
timeout_s: 900
# The planners compared without localisation error (the results in docs/benchmark.md): poses from
# the simulator. Drop this line to compare them on registration, the explorer's default.
config: {explorer: {pose_source: ground_truth}}
worlds:
  - {name: lab, world: "builtin:lab"}
  - {name: clinic, world: "builtin:clinic"}
  # A real architectural plan: hospital floor 4, west wing (scale from its scale bar, SOURCES.md).
  - {name: hospital, world: "data:floorplans/stage-hospital/hospital_section.png", meters_per_pixel: 0.0455}
  # Real 3D models (Gazebo SDF worlds).
  - {name: small_house, world: "data:models3d/aws-small-house/worlds/small_house.world"}
  - {name: turtlebot3_house, world: "data:models3d/turtlebot3-house/worlds/turtlebot3_house.world"}
