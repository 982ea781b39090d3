#pragma once
// The scripts `cdpr view` inlines in its page, embedded at build time (studies/CMakeLists.txt):
// three.js and its orbit controls from Debian's libjs-three, and the page's own script.

#include <string>

namespace cdpr::studies {

std::string three_js();
std::string orbit_controls_js();
/// studies/output/robot_view.js.
std::string robot_view_js();
/// The first script of the page: every error and console.error, kept for the self-test.
const char* view_error_capture_js();

}  // namespace cdpr::studies
