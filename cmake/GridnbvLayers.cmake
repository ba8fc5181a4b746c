# One static library per layer (a folder of src/ with its headers in include/gridnbv/<layer>/),
# linking only the layers below it. A layer compiles against a view of the headers that holds
# itself and the layers it names, nothing else: an include that looks up a layer fails to build
# ("No such file or directory"). docs/architecture.md shows the same table.
#
#   gridnbv_layer(<name> DEPS <layers below> [PUBLIC <libs>] [PRIVATE <libs>])

set(GRIDNBV_LAYERS "")

function(gridnbv_layer name)
  cmake_parse_arguments(L "" "" "DEPS;PUBLIC;PRIVATE" ${ARGN})
  foreach(dep IN LISTS L_DEPS)
    if(NOT TARGET gridnbv_${dep})
      message(FATAL_ERROR "layer ${name}: '${dep}' is not a layer below it")
    endif()
  endforeach()
  # The header view: include/gridnbv/<layer> and src/<layer> (internal headers) of the layer and
  # of the layers it may use.
  set(view ${CMAKE_BINARY_DIR}/layers/${name})
  file(REMOVE_RECURSE ${view})
  file(MAKE_DIRECTORY ${view}/include/gridnbv ${view}/internal)
  foreach(l IN LISTS name L_DEPS)
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/include/gridnbv/${l} ${view}/include/gridnbv/${l} SYMBOLIC)
    if(IS_DIRECTORY ${CMAKE_SOURCE_DIR}/src/${l})
      file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/${l} ${view}/internal/${l} SYMBOLIC)
    endif()
  endforeach()
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  add_library(gridnbv_${name} STATIC ${sources})
  target_include_directories(gridnbv_${name} PUBLIC $<BUILD_INTERFACE:${view}/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                             PRIVATE ${view}/internal)
  set_target_properties(gridnbv_${name} PROPERTIES EXPORT_NAME ${name})  # gridnbv::<layer>
  list(TRANSFORM L_DEPS PREPEND gridnbv_ OUTPUT_VARIABLE dep_targets)
  target_link_libraries(gridnbv_${name} PUBLIC ${dep_targets} ${L_PUBLIC}
                                        PRIVATE gridnbv_flags ${L_PRIVATE})
  list(JOIN L_DEPS " " deps)
  set_property(GLOBAL APPEND PROPERTY GRIDNBV_LAYER_TABLE "${name}: ${deps}")
  set(GRIDNBV_LAYERS ${GRIDNBV_LAYERS} ${name} PARENT_SCOPE)
endfunction()
