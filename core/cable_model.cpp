#include "core/cable_model.hpp"

#include <stdexcept>

namespace cdpr::core {

std::string to_string(CableModel model) {
  switch (model) {
    case CableModel::kBest3: return "best3";
    case CableModel::kAll: return "all";
  }
  throw std::logic_error("unknown cable model");
}

CableModel parse_cable_model(const std::string& text) {
  if (text == "best3") return CableModel::kBest3;
  if (text == "all") return CableModel::kAll;
  throw std::invalid_argument("--cables \"" + text + "\" is not one of best3, all");
}

}  // namespace cdpr::core
