# A program of one's own built against an installed gridnbv (docs/install.md):
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=<prefix>
cmake_minimum_required(VERSION 3.25)
project(gridnbv_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(gridnbv 0.1 REQUIRED)
add_executable(explore_lab main.cpp)
target_link_libraries(explore_lab PRIVATE gridnbv::gridnbv)
