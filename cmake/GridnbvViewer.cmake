# The replay viewer (docs/viewer.md): viewer/src/main.js and three.js, pinned in
# viewer/package-lock.json, bundled by esbuild into one classic script (a page opened from the
# file system cannot load ES modules), then built into gridnbv_render (viewer_assets.cpp).
set(_assets ${CMAKE_SOURCE_DIR}/src/render/viewer_assets.cpp)
if(NOT GRIDNBV_VIEWER)
  message(STATUS "gridnbv: the replay viewer is off (GRIDNBV_VIEWER=OFF): missions write no viewer/")
  return()
endif()
find_program(GRIDNBV_NPM npm)
find_program(GRIDNBV_NODE NAMES node nodejs)
if(NOT GRIDNBV_NPM OR NOT GRIDNBV_NODE)
  message(FATAL_ERROR "gridnbv: the replay viewer needs Node.js and npm at build time: run "
                      "`make deps`, or configure with -DGRIDNBV_VIEWER=OFF (no viewer/ then)")
endif()
set(GRIDNBV_VIEWER_BUILD ${CMAKE_BINARY_DIR}/viewer)
file(MAKE_DIRECTORY ${GRIDNBV_VIEWER_BUILD})
set(_stamp ${GRIDNBV_VIEWER_BUILD}/node_modules/.package-lock.json)
add_custom_command(
  OUTPUT ${_stamp}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${GRIDNBV_VIEWER_BUILD}
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_SOURCE_DIR}/viewer/package.json
          ${CMAKE_SOURCE_DIR}/viewer/package-lock.json ${GRIDNBV_VIEWER_BUILD}
  COMMAND ${GRIDNBV_NPM} ci --no-audit --no-fund --loglevel=error
  WORKING_DIRECTORY ${GRIDNBV_VIEWER_BUILD}
  DEPENDS ${CMAKE_SOURCE_DIR}/viewer/package.json ${CMAKE_SOURCE_DIR}/viewer/package-lock.json
  COMMENT "npm ci: three.js and esbuild for the viewer, puppeteer-core for its test")
file(GLOB _viewer_src CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/viewer/src/*.js)
set(_bundle ${GRIDNBV_VIEWER_BUILD}/gridnbv-viewer.js)
add_custom_command(
  OUTPUT ${_bundle}
  COMMAND ${CMAKE_COMMAND} -E env NODE_PATH=${GRIDNBV_VIEWER_BUILD}/node_modules
          ${GRIDNBV_VIEWER_BUILD}/node_modules/.bin/esbuild ${CMAKE_SOURCE_DIR}/viewer/src/main.js
          --bundle --minify --format=iife --target=es2020 --log-level=warning
          --outfile=${_bundle}
  DEPENDS ${_stamp} ${_viewer_src}
  COMMENT "esbuild: the viewer's script")
add_custom_target(gridnbv_viewer_script DEPENDS ${_bundle})
add_dependencies(gridnbv_render gridnbv_viewer_script)
target_compile_definitions(gridnbv_render PRIVATE
                           GRIDNBV_VIEWER_JS="${_bundle}"
                           GRIDNBV_VIEWER_HTML="${CMAKE_SOURCE_DIR}/viewer/index.html")
set_source_files_properties(${_assets} PROPERTIES OBJECT_DEPENDS
                            "${_bundle};${CMAKE_SOURCE_DIR}/viewer/index.html")
