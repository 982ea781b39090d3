#include "core/three_cable/set_result.hpp"

namespace cdpr::core {

bool SetResult::pushing() const {
  switch (status) {
    case SetStatus::kConverged:
    case SetStatus::kOverTension:
    case SetStatus::kSlack: return !(tensions.minCoeff() > 0.0);
    case SetStatus::kNotConverged:
    case SetStatus::kInaccessible:
    case SetStatus::kUnstable: return false;  // a three-cable set is never classified unstable
  }
  return false;
}

}  // namespace cdpr::core
