#include "app/point_text.hpp"

#include <fmt/format.h>

namespace cdpr::app {

std::string format_point(const core::Vec3& p) { return fmt::format("({:.6f}, {:.6f}, {:.6f})", p.x(), p.y(), p.z()); }

}  // namespace cdpr::app
