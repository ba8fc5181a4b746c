# The ROS 1 side of gridnbv (docs/ros.md): gridnbv_ros (conversions, RosRobot, the mission's
# topics, rosbag clouds), gridnbv_node, the simulator node and the integration check. Built when
# Debian's ROS 1 packages are installed (make deps); nothing in the library's layers uses ROS.

pkg_check_modules(GRIDNBV_ROS_PC QUIET IMPORTED_TARGET roscpp tf2_ros actionlib)
find_library(GRIDNBV_ROSBAG_STORAGE rosbag_storage)
find_library(GRIDNBV_ROSLZ4 roslz4)
find_library(GRIDNBV_TOPIC_TOOLS topic_tools)
set(GRIDNBV_ROS_HEADERS sensor_msgs/PointCloud2.h nav_msgs/OccupancyGrid.h nav_msgs/Path.h
    visualization_msgs/MarkerArray.h move_base_msgs/MoveBaseAction.h std_srvs/Trigger.h
    tf2_msgs/TFMessage.h)
set(GRIDNBV_ROS_MISSING "")
foreach(h IN LISTS GRIDNBV_ROS_HEADERS)
  find_path(found_${h} ${h})
  if(NOT found_${h})
    list(APPEND GRIDNBV_ROS_MISSING ${h})
  endif()
endforeach()
if(NOT GRIDNBV_ROS_PC_FOUND OR NOT GRIDNBV_ROSBAG_STORAGE OR NOT GRIDNBV_ROSLZ4
   OR GRIDNBV_ROS_MISSING)
  message(STATUS "gridnbv: ROS 1 not found (${GRIDNBV_ROS_MISSING}): no gridnbv_node; make deps "
                 "installs it")
  set(GRIDNBV_HAVE_ROS OFF PARENT_SCOPE)
  return()
endif()
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_FOUND)
  message(STATUS "gridnbv: ROS 1 found but no python3 to adapt its headers: no gridnbv_node")
  set(GRIDNBV_HAVE_ROS OFF PARENT_SCOPE)
  return()
endif()
message(STATUS "gridnbv: ROS 1 found: building gridnbv_node")

# The message headers as C++20 compiles them (ros/cxx20_headers.py says why), ahead of
# /usr/include.
set(GRIDNBV_ROS_CXX20 ${CMAKE_CURRENT_BINARY_DIR}/cxx20_include)
execute_process(
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cxx20_headers.py ${GRIDNBV_ROS_CXX20}
          /usr/include std_msgs geometry_msgs sensor_msgs nav_msgs visualization_msgs
          actionlib_msgs move_base_msgs std_srvs tf2_msgs rosgraph_msgs ros/serialization.h
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ros/cxx20_headers.py failed (${rc})")
endif()
set(GRIDNBV_HAVE_ROS ON PARENT_SCOPE)

file(GLOB GRIDNBV_ROS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gridnbv_ros STATIC ${GRIDNBV_ROS_SOURCES})
target_include_directories(gridnbv_ros BEFORE PUBLIC ${GRIDNBV_ROS_CXX20})
target_include_directories(gridnbv_ros PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Debian packages pluginlib and class_loader (which rosbag/bag.h includes) and their ROS 2
# utilities one folder deeper.
target_include_directories(gridnbv_ros SYSTEM PUBLIC /usr/include/pluginlib /usr/include/class_loader
                           /usr/include/rcpputils /usr/include/rcutils /usr/include/ament_index_cpp)
target_link_libraries(gridnbv_ros PUBLIC gridnbv PkgConfig::GRIDNBV_ROS_PC
                      ${GRIDNBV_ROSBAG_STORAGE} ${GRIDNBV_ROSLZ4} PRIVATE gridnbv_flags)

add_executable(gridnbv_node ${CMAKE_CURRENT_SOURCE_DIR}/apps/gridnbv_node.cpp)
target_link_libraries(gridnbv_node PRIVATE gridnbv_ros gridnbv_flags)
add_executable(gridnbv_sim_node ${CMAKE_CURRENT_SOURCE_DIR}/apps/gridnbv_sim_node.cpp)
target_link_libraries(gridnbv_sim_node PRIVATE gridnbv_ros gridnbv_flags)
add_executable(gridnbv_ros_check ${CMAKE_CURRENT_SOURCE_DIR}/test/ros_mission_check.cpp)
target_link_libraries(gridnbv_ros_check PRIVATE gridnbv_ros gridnbv_flags ${GRIDNBV_TOPIC_TOOLS})
target_compile_definitions(gridnbv_ros_check PRIVATE
  GRIDNBV_NODE_PATH="$<TARGET_FILE:gridnbv_node>"
  GRIDNBV_SIM_NODE_PATH="$<TARGET_FILE:gridnbv_sim_node>"
  GRIDNBV_CLI_PATH="$<TARGET_FILE:gridnbv_cli>")
# cmake --install: the nodes in bin/, and a package `gridnbv` in share/gridnbv (package.xml, the
# launch file, links to the nodes) that roslaunch finds with ROS_PACKAGE_PATH=PREFIX/share.
install(TARGETS gridnbv_node gridnbv_sim_node RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/package.xml.in ${CMAKE_CURRENT_BINARY_DIR}/package.xml @ONLY)
set(GRIDNBV_ROS_SHARE ${CMAKE_INSTALL_DATADIR}/gridnbv)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/package.xml DESTINATION ${GRIDNBV_ROS_SHARE})
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/launch/ DESTINATION ${GRIDNBV_ROS_SHARE}/launch)
install(CODE "
  file(MAKE_DIRECTORY \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${GRIDNBV_ROS_SHARE}/nodes)
  foreach(n gridnbv_node gridnbv_sim_node)
    file(CREATE_LINK \${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/\${n}
         \$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${GRIDNBV_ROS_SHARE}/nodes/\${n} SYMBOLIC)
  endforeach()")

if(GRIDNBV_BUILD_TESTS)
  add_executable(gridnbv_ros_tests ${CMAKE_CURRENT_SOURCE_DIR}/test/ros_unit_test.cpp)
  target_link_libraries(gridnbv_ros_tests PRIVATE gridnbv_ros gridnbv_flags GTest::gtest
                        GTest::gtest_main)
  gtest_discover_tests(gridnbv_ros_tests DISCOVERY_TIMEOUT 60)
endif()
