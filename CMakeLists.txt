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
set(GRIDNBV_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Public real data (read by tests; overridden at run time by $GRIDNBV_DATA)")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(embree 3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(spdlog REQUIRED)
find_package(assimp REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(PNG REQUIRED)
find_package(OpenMP REQUIRED)
find_package(GIF REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)

# Warning and sanitizer flags go on our targets only, never globally.
add_library(gridnbv_flags INTERFACE)
target_compile_options(gridnbv_flags INTERFACE -Wall -Wextra -Wpedantic)
if(GRIDNBV_SANITIZE)
  target_compile_options(gridnbv_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                 -fno-sanitize-recover=undefined)
  target_link_options(gridnbv_flags INTERFACE -fsanitize=address,undefined)
endif()

file(GLOB_RECURSE GRIDNBV_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/*.cpp)
add_library(gridnbv ${GRIDNBV_SOURCES})
target_include_directories(gridnbv PUBLIC ${CMAKE_SOURCE_DIR}/include PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(gridnbv
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE gridnbv_flags embree assimp::assimp tinyxml2::tinyxml2 PNG::PNG PkgConfig::STB OpenMP::OpenMP_CXX GIF::GIF)

add_executable(gridnbv_cli)
file(GLOB GRIDNBV_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/apps/gridnbv/*.cpp)
target_sources(gridnbv_cli PRIVATE ${GRIDNBV_CLI_SOURCES})
set_target_properties(gridnbv_cli PROPERTIES OUTPUT_NAME gridnbv)
target_link_libraries(gridnbv_cli PRIVATE gridnbv gridnbv_flags CLI11::CLI11 spdlog::spdlog)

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
endif()

if(GRIDNBV_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  file(GLOB GRIDNBV_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/bench/bench_*.cpp)
  foreach(src ${GRIDNBV_BENCH_SOURCES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE gridnbv gridnbv_flags benchmark::benchmark)
  endforeach()
  # Peers for side-by-side figures, linked only where they are compared.
  find_package(octomap REQUIRED)
  target_include_directories(bench_grid SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(bench_grid PRIVATE ${OCTOMAP_LIBRARIES})
endif()
