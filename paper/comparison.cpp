#include "paper/comparison.hpp"

namespace cdpr::paper {

nlohmann::json beside_paper(double ours, double paper, const std::string& source) {
  nlohmann::json out = {{"ours", ours}, {"paper", paper}, {"source", source}};
  if (paper != 0.0) {
    out["relative_difference"] = (ours - paper) / paper;
  } else {
    out["absolute_difference"] = ours - paper;
  }
  return out;
}

}  // namespace cdpr::paper
