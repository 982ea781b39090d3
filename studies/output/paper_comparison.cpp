#include "studies/output/paper_comparison.hpp"

#include <fmt/format.h>

#include <cmath>

namespace cdpr::studies {

nlohmann::json beside_paper(double ours, double paper, const std::string& source) {
  nlohmann::json out = {{"ours", ours}, {"paper", paper}, {"source", source}};
  if (paper != 0.0) {
    out["relative_difference"] = (ours - paper) / paper;
  } else {
    out["absolute_difference"] = ours - paper;
  }
  return out;
}

nlohmann::json paper_check(const std::string& name, bool holds, const std::string& detail) {
  return {{"check", name}, {"holds", holds}, {"detail", detail}};
}

std::string format_beside_paper(double ours, double paper, const std::string& unit) {
  if (paper == 0.0) return fmt::format("{:.4g}{} (paper 0{}, diff {:+.3g})", ours, unit, unit, ours);
  return fmt::format("{:.4g}{} (paper {:g}{}, {:+.1f} %)", ours, unit, paper, unit,
                     100.0 * (ours - paper) / paper);
}

}  // namespace cdpr::studies
