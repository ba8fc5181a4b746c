cmake_minimum_required(VERSION 3.25)
# C is declared because Debian's PCL config pulls in VTK, whose MPI target needs it (DESIGN.md).
project(gridnbv VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GRIDNBV_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRIDNBV_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GRIDNBV_BUILD_BENCH "Build the Google Benchmark binaries" ON)
option(GRIDNBV_ROS "Build gridnbv_node and rosbag input when Debian's ROS 1 is installed" ON)
option(GRIDNBV_VIEWER "Bundle the browser replay viewer (docs/viewer.md; needs npm at build time)" ON)
option(GRIDNBV_FUZZ "Build the libFuzzer harnesses of fuzz/ (clang; make fuzz)" OFF)
set(GRIDNBV_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Public real data (read by tests; overridden at run time by $GRIDNBV_DATA)")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(assimp REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenMP REQUIRED)
find_package(nanoflann REQUIRED)
find_package(Ceres REQUIRED)
find_package(GIF REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(octomap REQUIRED)  # the volumetric baseline planner (issue 8)
pkg_check_modules(STB REQUIRED stb)  # plain -I and -lstb: no imported target to export
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# Warning and sanitizer flags go on our targets only, never globally.
add_library(gridnbv_flags INTERFACE)
set_target_properties(gridnbv_flags PROPERTIES EXPORT_NAME flags)
target_compile_options(gridnbv_flags INTERFACE -Wall -Wextra -Wpedantic)
if(GRIDNBV_SANITIZE)
  target_compile_options(gridnbv_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                 -fno-sanitize-recover=undefined)
  target_link_options(gridnbv_flags INTERFACE -fsanitize=address,undefined)
endif()

if(GRIDNBV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "GRIDNBV_FUZZ needs clang (make fuzz sets CXX=clang++)")
  endif()
  target_compile_options(gridnbv_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                 -fno-omit-frame-pointer)
  target_link_options(gridnbv_flags INTERFACE -fsanitize=address,undefined)
endif()

# The layers, bottom to top (docs/architecture.md). A layer names the layers it includes.
include(cmake/GridnbvLayers.cmake)
gridnbv_layer(core PUBLIC Eigen3::Eigen)
# gridnbv/version.hpp (GRIDNBV_VERSION, from project()) beside core's headers.
configure_file(cmake/version.hpp.in ${CMAKE_BINARY_DIR}/generated/include/gridnbv/version.hpp @ONLY)
target_include_directories(gridnbv_core PUBLIC $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated/include>)
gridnbv_layer(io DEPS core PRIVATE PNG::PNG GIF::GIF yaml-cpp)
gridnbv_layer(segmentation DEPS core)
gridnbv_layer(world DEPS core io
              PRIVATE embree assimp::assimp tinyxml2::tinyxml2 yaml-cpp ${STB_LIBRARIES})
target_include_directories(gridnbv_world SYSTEM PRIVATE ${STB_INCLUDE_DIRS})
gridnbv_layer(sensor DEPS core world)
gridnbv_layer(registration DEPS core PRIVATE nanoflann::nanoflann Ceres::ceres)
gridnbv_layer(grid DEPS core io)
gridnbv_layer(mapping DEPS core grid io PRIVATE octomap octomath)
target_include_directories(gridnbv_mapping SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
gridnbv_layer(planning DEPS core grid mapping PRIVATE OpenMP::OpenMP_CXX)
gridnbv_layer(exploration DEPS core grid mapping planning registration segmentation)
gridnbv_layer(eval DEPS core grid world PRIVATE embree OpenMP::OpenMP_CXX)
gridnbv_layer(sim DEPS core exploration sensor world)
gridnbv_layer(render DEPS core eval grid io planning segmentation world PRIVATE ${STB_LIBRARIES})
target_include_directories(gridnbv_render SYSTEM PRIVATE ${STB_INCLUDE_DIRS})
target_link_libraries(gridnbv_render PRIVATE nlohmann_json::nlohmann_json)
include(cmake/GridnbvViewer.cmake)  # DIR/viewer's script: three.js bundled by esbuild (npm)
gridnbv_layer(config DEPS core eval exploration io segmentation sensor sim world PRIVATE yaml-cpp)
gridnbv_layer(mission DEPS config core eval exploration grid io render segmentation sim world
              PUBLIC nlohmann_json::nlohmann_json)
gridnbv_layer(benchmark DEPS config core eval io planning sim world
              PUBLIC nlohmann_json::nlohmann_json PRIVATE yaml-cpp)

# The whole library, for the CLI, the tests and the benchmarks.
add_library(gridnbv INTERFACE)
list(TRANSFORM GRIDNBV_LAYERS PREPEND gridnbv_ OUTPUT_VARIABLE GRIDNBV_LAYER_TARGETS)
target_link_libraries(gridnbv INTERFACE ${GRIDNBV_LAYER_TARGETS})

add_executable(gridnbv_cli)
file(GLOB GRIDNBV_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/gridnbv/*.cpp)
target_sources(gridnbv_cli PRIVATE ${GRIDNBV_CLI_SOURCES})
set_target_properties(gridnbv_cli PROPERTIES OUTPUT_NAME gridnbv)
target_link_libraries(gridnbv_cli PRIVATE gridnbv gridnbv_flags CLI11::CLI11)

# cmake --install: headers, the layers' static libraries, the CLI, gridnbvConfig.cmake exporting
# gridnbv::gridnbv (docs/install.md), and gridnbv.pc for pkg-config.
install(TARGETS gridnbv gridnbv_flags ${GRIDNBV_LAYER_TARGETS} EXPORT gridnbvTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS gridnbv_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/gridnbv ${CMAKE_BINARY_DIR}/generated/include/gridnbv
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT gridnbvTargets NAMESPACE gridnbv:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gridnbv)
configure_package_config_file(cmake/gridnbvConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/generated/gridnbvConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gridnbv)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/generated/gridnbvConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/generated/gridnbvConfig.cmake
              ${CMAKE_BINARY_DIR}/generated/gridnbvConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gridnbv)
# Static libraries list the layers top-down, then what they link.
set(GRIDNBV_PC_LAYERS "")
foreach(l IN LISTS GRIDNBV_LAYERS)
  string(PREPEND GRIDNBV_PC_LAYERS "-lgridnbv_${l} ")
endforeach()
configure_file(cmake/gridnbv.pc.in ${CMAKE_BINARY_DIR}/generated/gridnbv.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/generated/gridnbv.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(GRIDNBV_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  file(GLOB_RECURSE GRIDNBV_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tests/*.cpp)
  add_executable(gridnbv_tests ${GRIDNBV_TEST_SOURCES})
  target_include_directories(gridnbv_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(gridnbv_tests PRIVATE
    GRIDNBV_DATA_DIR="${GRIDNBV_DATA_DIR}"
    GRIDNBV_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    GRIDNBV_CLI_PATH="$<TARGET_FILE:gridnbv_cli>")
  target_link_libraries(gridnbv_tests PRIVATE gridnbv gridnbv_flags GTest::gtest GTest::gtest_main)
  add_dependencies(gridnbv_tests gridnbv_cli)
  gtest_discover_tests(gridnbv_tests DISCOVERY_TIMEOUT 60)

  # The layers hold: an upward include fails to build, and docs/architecture.md shows the build's
  # layer table.
  add_library(gridnbv_upward_probe OBJECT EXCLUDE_FROM_ALL cmake/upward_include_probe.cpp)
  target_link_libraries(gridnbv_upward_probe PRIVATE gridnbv_grid)
  add_test(NAME Layers.AnUpwardIncludeFailsToBuild
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target gridnbv_upward_probe)
  set_tests_properties(Layers.AnUpwardIncludeFailsToBuild PROPERTIES
    PASS_REGULAR_EXPRESSION "gridnbv/exploration/explorer.hpp: No such file or directory")
  get_property(GRIDNBV_LAYER_TABLE GLOBAL PROPERTY GRIDNBV_LAYER_TABLE)
  add_test(NAME Layers.TheArchitectureDocShowsTheBuildsLayers
           COMMAND ${CMAKE_COMMAND} -DDOC=${CMAKE_SOURCE_DIR}/docs/architecture.md
                   "-DTABLE=${GRIDNBV_LAYER_TABLE}" -P ${CMAKE_SOURCE_DIR}/cmake/check_layer_docs.cmake)

  # What cmake --install puts in a prefix builds and runs examples/consumer (docs/install.md).
  if(GRIDNBV_SANITIZE)
    set(GRIDNBV_PC_CHECK OFF)  # pkg-config's flags carry no sanitizer
  else()
    set(GRIDNBV_PC_CHECK ON)
  endif()
  add_test(NAME Install.AnExampleBuildsAgainstTheInstalledPackage
           COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DSRC=${CMAKE_SOURCE_DIR}
                   -DCXX=${CMAKE_CXX_COMPILER} -DPKGCONFIG=${GRIDNBV_PC_CHECK}
                   -P ${CMAKE_SOURCE_DIR}/cmake/check_install.cmake)
  set_tests_properties(Install.AnExampleBuildsAgainstTheInstalledPackage PROPERTIES TIMEOUT 600)

  # The replay viewer in headless Chromium (docs/viewer.md; make deps installs chromium).
  find_program(GRIDNBV_CHROMIUM NAMES chromium chromium-browser)
  if(GRIDNBV_VIEWER AND GRIDNBV_CHROMIUM)
    add_test(NAME Viewer.TheLabReplaysInHeadlessChromium
             COMMAND bash ${CMAKE_SOURCE_DIR}/tests/viewer/run_browser_test.sh
                     $<TARGET_FILE:gridnbv_cli> ${GRIDNBV_VIEWER_BUILD}/node_modules
                     ${CMAKE_BINARY_DIR}/viewer-test ${GRIDNBV_CHROMIUM})
    set_tests_properties(Viewer.TheLabReplaysInHeadlessChromium PROPERTIES TIMEOUT 900)
  else()
    add_test(NAME Viewer.TheLabReplaysInHeadlessChromium
             COMMAND ${CMAKE_COMMAND} -E echo
                     "skipped: no Chromium (make deps installs it) or GRIDNBV_VIEWER=OFF")
    set_tests_properties(Viewer.TheLabReplaysInHeadlessChromium PROPERTIES SKIP_REGULAR_EXPRESSION
                         "skipped:")
  endif()

  # Every C++ file as .clang-format has it (make deps installs clang-format).
  file(GLOB_RECURSE GRIDNBV_FORMATTED CONFIGURE_DEPENDS
       ${CMAKE_SOURCE_DIR}/src/*.cpp ${CMAKE_SOURCE_DIR}/src/*.hpp
       ${CMAKE_SOURCE_DIR}/include/*.hpp ${CMAKE_SOURCE_DIR}/apps/*.cpp
       ${CMAKE_SOURCE_DIR}/apps/*.hpp ${CMAKE_SOURCE_DIR}/tests/*.cpp
       ${CMAKE_SOURCE_DIR}/tests/*.hpp ${CMAKE_SOURCE_DIR}/bench/*.cpp
       ${CMAKE_SOURCE_DIR}/bench/*.hpp ${CMAKE_SOURCE_DIR}/cmake/*.cpp
       ${CMAKE_SOURCE_DIR}/fuzz/*.cpp ${CMAKE_SOURCE_DIR}/fuzz/*.hpp
       ${CMAKE_SOURCE_DIR}/examples/*.cpp ${CMAKE_SOURCE_DIR}/ros/*.cpp
       ${CMAKE_SOURCE_DIR}/ros/*.hpp)
  find_program(GRIDNBV_CLANG_FORMAT NAMES clang-format clang-format-14)
  if(GRIDNBV_CLANG_FORMAT)
    add_test(NAME Format.EveryFileIsClangFormatted
             COMMAND ${GRIDNBV_CLANG_FORMAT} --dry-run --Werror ${GRIDNBV_FORMATTED})
  else()
    add_test(NAME Format.EveryFileIsClangFormatted
             COMMAND ${CMAKE_COMMAND} -E echo "clang-format not found: make deps installs it")
    set_tests_properties(Format.EveryFileIsClangFormatted PROPERTIES WILL_FAIL TRUE)
  endif()
endif()

# ROS 1 (ros/, docs/ros.md): the node, and `grid --bag` in the CLI.
set(GRIDNBV_HAVE_ROS OFF)
if(GRIDNBV_ROS AND NOT GRIDNBV_FUZZ)
  add_subdirectory(ros)
endif()
if(GRIDNBV_HAVE_ROS)
  target_link_libraries(gridnbv_cli PRIVATE gridnbv_ros)
  target_compile_definitions(gridnbv_cli PRIVATE GRIDNBV_HAVE_ROS=1)
endif()

if(GRIDNBV_FUZZ)
  # One harness per parser (docs/limits.md), linked with the layer that holds it.
  foreach(pair ply:io pcd:io text_cloud:io poses:io world_yaml:world ros_map:world plan_image:world sdf:world
               mesh:world config:config suite:benchmark)
    string(REPLACE ":" ";" pair ${pair})
    list(GET pair 0 name)
    list(GET pair 1 layer)
    add_executable(fuzz_${name} ${CMAKE_SOURCE_DIR}/fuzz/fuzz_${name}.cpp)
    target_link_libraries(fuzz_${name} PRIVATE gridnbv_${layer} gridnbv_flags)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

if(GRIDNBV_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB GRIDNBV_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/bench_*.cpp)
  foreach(src ${GRIDNBV_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE gridnbv gridnbv_flags benchmark::benchmark)
    target_compile_definitions(${name} PRIVATE GRIDNBV_DATA_DIR="${GRIDNBV_DATA_DIR}")
  endforeach()
  # Not benchmarks: the ICP's convergence basin as a table, and the localiser on a fixed drive
  # (docs/registration.md).
  add_executable(icp_basin ${CMAKE_SOURCE_DIR}/bench/icp_basin.cpp)
  target_link_libraries(icp_basin PRIVATE gridnbv gridnbv_flags)
  add_executable(localizer_drive ${CMAKE_SOURCE_DIR}/bench/localizer_drive.cpp)
  target_link_libraries(localizer_drive PRIVATE gridnbv gridnbv_flags)
  # Peers for side-by-side figures, linked only where they are compared.
  target_include_directories(bench_grid SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(bench_grid PRIVATE ${OCTOMAP_LIBRARIES})
  find_package(PCL QUIET COMPONENTS common registration)
  if(PCL_FOUND)
    target_include_directories(bench_icp SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
    target_compile_definitions(bench_icp PRIVATE GRIDNBV_BENCH_PCL ${PCL_DEFINITIONS})
    target_link_libraries(bench_icp PRIVATE ${PCL_LIBRARIES})
  else()
    message(STATUS "PCL not found: bench_icp runs without BM_IcpPcl (make deps installs libpcl-dev)")
  endif()
  find_package(Open3D QUIET)
  if(Open3D_FOUND)
    target_compile_definitions(bench_icp PRIVATE GRIDNBV_BENCH_OPEN3D)
    target_link_libraries(bench_icp PRIVATE Open3D::Open3D)
  else()
    message(STATUS "Open3D not found: bench_icp runs without BM_IcpOpen3d (make deps installs libopen3d-dev)")
  endif()
endif()
