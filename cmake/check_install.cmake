# ctest Install.*: installs the build into a fresh prefix, then builds examples/consumer against it
# twice, with find_package(gridnbv) and with pkg-config, and runs both (docs/install.md).
#   cmake -DBUILD=<build dir> -DSRC=<source dir> -DCXX=<compiler> -DPKGCONFIG=ON|OFF -P ...
set(root ${BUILD}/install-check)
file(REMOVE_RECURSE ${root})
set(prefix ${root}/prefix)

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run("cmake --install" ${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
foreach(f bin/gridnbv include/gridnbv/version.hpp include/gridnbv/exploration/explorer.hpp
          lib/cmake/gridnbv/gridnbvConfig.cmake lib/pkgconfig/gridnbv.pc lib/libgridnbv_core.a)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "cmake --install did not install ${f}")
  endif()
endforeach()
run("the installed gridnbv --version" ${prefix}/bin/gridnbv --version)
message(STATUS "installed: ${last_output}")

run("configuring the consumer" ${CMAKE_COMMAND} -S ${SRC}/examples/consumer -B ${root}/consumer
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX})
run("building the consumer" ${CMAKE_COMMAND} --build ${root}/consumer)
run("running the consumer" ${root}/consumer/explore_lab)
message(STATUS "find_package(gridnbv): ${last_output}")

if(PKGCONFIG)
  set(ENV{PKG_CONFIG_PATH} ${prefix}/lib/pkgconfig)
  run("pkg-config" pkg-config --cflags --libs gridnbv)
  string(STRIP "${last_output}" flags)
  separate_arguments(flags UNIX_COMMAND "${flags}")
  run("building the consumer with pkg-config" ${CXX} -std=c++20 -O1
      ${SRC}/examples/consumer/main.cpp ${flags} -o ${root}/explore_lab_pc)
  run("running the pkg-config build" ${root}/explore_lab_pc)
  message(STATUS "pkg-config: ${last_output}")
endif()
