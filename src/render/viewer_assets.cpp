// The viewer's index.html and gridnbv-viewer.js (viewer/, bundled by esbuild at build time),
// built into the library so that a mission writes them wherever gridnbv is installed.
#include "gridnbv/render/mission_viewer.hpp"

#ifdef GRIDNBV_VIEWER_JS
asm(".section .rodata\n"
    ".global gridnbv_viewer_html_begin\n"
    ".global gridnbv_viewer_html_end\n"
    ".global gridnbv_viewer_js_begin\n"
    ".global gridnbv_viewer_js_end\n"
    "gridnbv_viewer_html_begin:\n"
    ".incbin \"" GRIDNBV_VIEWER_HTML
    "\"\n"
    "gridnbv_viewer_html_end:\n"
    "gridnbv_viewer_js_begin:\n"
    ".incbin \"" GRIDNBV_VIEWER_JS
    "\"\n"
    "gridnbv_viewer_js_end:\n"
    ".byte 0\n"
    ".previous\n");
extern "C" const char gridnbv_viewer_html_begin[], gridnbv_viewer_html_end[];
extern "C" const char gridnbv_viewer_js_begin[], gridnbv_viewer_js_end[];
#endif

namespace gridnbv {

#ifdef GRIDNBV_VIEWER_JS
std::span<const char> viewer_index_html() {
  return {gridnbv_viewer_html_begin, gridnbv_viewer_html_end};
}
std::span<const char> viewer_script() { return {gridnbv_viewer_js_begin, gridnbv_viewer_js_end}; }
#else
std::span<const char> viewer_index_html() { return {}; }
std::span<const char> viewer_script() { return {}; }
#endif

}  // namespace gridnbv
