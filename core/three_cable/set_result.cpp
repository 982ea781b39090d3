#include "core/three_cable/set_result.hpp"

namespace cdpr::core {

bool SetResult::pushing() const {
  switch (status) {
    case SetStatus::kConverged:
    case SetStatus::kOverTension:
    case SetStatus::kSlack: return !(tensions.minCoeff() > 0.0);
    case SetStatus::kNotConverged:
    case SetStatus::kInaccessible:
    case SetStatus::kUnstable:     // a three-cable set is never classified unstable
    case SetStatus::kNoTensions: return false;
  }
  return false;
}

}  // namespace cdpr::core
