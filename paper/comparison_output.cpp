#include "paper/comparison_output.hpp"

namespace cdpr::paper {

nlohmann::json beside_paper(const Comparison& c) {
  nlohmann::json out = {{"ours", c.ours}, {"paper", c.paper}, {"source", c.source}};
  out[c.relative() ? "relative_difference" : "absolute_difference"] = c.difference();
  return out;
}

}  // namespace cdpr::paper
