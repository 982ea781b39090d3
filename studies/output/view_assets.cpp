#include "studies/output/view_assets.hpp"

namespace cdpr::studies {

const char* view_error_capture_js() {
  // Before any other script: what the self-test reports as the page's errors.
  return R"js(window.cdprErrors = [];
window.addEventListener('error', function (e) { window.cdprErrors.push(String(e.message)); });
(function () {
  var original = console.error;
  console.error = function () {
    window.cdprErrors.push(Array.prototype.join.call(arguments, ' '));
    original.apply(console, arguments);
  };
})();)js";
}

}  // namespace cdpr::studies
