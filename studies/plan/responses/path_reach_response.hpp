#pragma once
// kind = "path_reach": how far along a straight path the platform goes before the first
// infeasible pose, m.

#include <array>
#include <nlohmann/json_fwd.hpp>

#include "core/robot/robot.hpp"
#include "studies/plan/responses/response_kind.hpp"

namespace cdpr::studies {

struct PathSettings;

struct PathReachResponse {
  static constexpr const char* kKind = "path_reach";
  static constexpr const char* kUnit = "m";
  static constexpr std::array<const char*, 3> kKeys = {"from", "to", "spacing"};

  core::Vec3 from = core::Vec3::Zero(), to = core::Vec3::Zero();
  double spacing = 0.01;  ///< m, at most between the path's poses

  static PathReachResponse parse(const Section& s);
  void validate(const ResponseCheck& check) const;
  void measure(const ResponseRun& run, ResponseValues* out) const;
  nlohmann::json to_json() const;

 private:
  PathSettings path() const;
};

}  // namespace cdpr::studies
