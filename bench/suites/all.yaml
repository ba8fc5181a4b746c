# Every building in ../shared/data the worlds loader reads (docs/benchmark.md); about 2 hours with
# 5 seeds and --jobs 2 here. bench/suites/default.yaml is the 30-minute subset.
gridnbv_suite: 1
name: all
planners: [strand, frontier, volumetric]
seeds: 5
timeout_s: 1800
# The planners compared without localisation error (the results in docs/benchmark.md): poses from
# the simulator. Drop this line to compare them on registration, the explorer's default.
config: {explorer: {pose_source: ground_truth}}
worlds:
  - {name: lab, world: "builtin:lab"}
  - {name: clinic, world: "builtin:clinic"}
  - {name: hospital, world: "data:floorplans/stage-hospital/hospital_section.png", meters_per_pixel: 0.0455}
  - {name: small_house, world: "data:models3d/aws-small-house/worlds/small_house.world"}
  - {name: turtlebot3_house, world: "data:models3d/turtlebot3-house/worlds/turtlebot3_house.world"}
  # MIT building 31 (a SLAM map, 920 m of path for strand): the longest run.
  - {name: building_31, world: "data:floorplans/mit-racecar/building_31.yaml"}
  # Stage labs: their .world sizes are anisotropic; the mean scale is used (SOURCES.md).
  - {name: autolab, world: "data:floorplans/stage-labs/autolab.png", meters_per_pixel: 0.027}
  - {name: uoa_robotics_lab, world: "data:floorplans/stage-labs/uoa_robotics_lab.png", meters_per_pixel: 0.0118}
