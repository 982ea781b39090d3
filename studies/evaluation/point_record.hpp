#pragma once
// One evaluated pose of a study, fixed-size so that it can be checkpointed as raw bytes.

#include <array>
#include <cstdint>
#include <string>
#include <type_traits>

#include "core/every_cable/every_cable_equilibrium.hpp"
#include "core/equilibrium/equilibrium_model.hpp"
#include "core/three_cable/point_evaluation.hpp"
#include "core/rigid/rigid_equilibrium.hpp"

namespace cdpr::studies {

/// Status of a study point: the chosen set's (converged) or, when no set is feasible, the
/// most telling reason among the candidates; kOutsideFrame for grid nodes not evaluated.
enum class PointStatus : std::int32_t {
  kConverged = 0,
  kNotConverged = 1,
  kInaccessible = 2,
  kOverTension = 3,
  kSlack = 4,
  kOutsideFrame = 5,
  kUnstable = 6,
  kNoTensions = 7,
};
inline constexpr auto kPointStatusNames =
    core::enum_names(std::pair{PointStatus::kConverged, "converged"}, std::pair{PointStatus::kNotConverged, "not_converged"},
                     std::pair{PointStatus::kInaccessible, "inaccessible"}, std::pair{PointStatus::kOverTension, "over_tension"},
                     std::pair{PointStatus::kSlack, "slack"}, std::pair{PointStatus::kOutsideFrame, "outside_frame"},
                     std::pair{PointStatus::kUnstable, "unstable"},
                     std::pair{PointStatus::kNoTensions, "no_tensions"});
static_assert(kPointStatusNames.complete(), "name every PointStatus in kPointStatusNames");
constexpr int kPointStatusCount = static_cast<int>(kPointStatusNames.entries.size());

/// "converged", "not_converged", "inaccessible", "over_tension", "slack", "outside_frame".
inline std::string to_string(PointStatus status) { return kPointStatusNames.name(status); }

/// The study status of a solved set (every set status is a point status).
PointStatus point_status(core::SetStatus status);

struct PointRecord {
  core::Vec3 p_des = core::Vec3::Zero();
  core::Vec3 p = core::Vec3::Zero();         ///< solved pose of the reported set, m
  core::Vec3 tensions = core::Vec3::Zero();  ///< N, set order (all cables: zero, see `cdpr point --cables all`)
  double error = 0.0;                        ///< ||p - p_des||, m
  double residual = 0.0;                     ///< final DEGM_E residual, m (all cables: the force residual, N)
  double orientation_error = 0.0;            ///< rigid platforms: angle of R_des^T R, rad (0 for a point mass)
  std::array<std::int32_t, 3> set{{-1, -1, -1}};  ///< 0-based cables, -1 when none
  PointStatus status = PointStatus::kOutsideFrame;
  std::int32_t iterations = 0;
  std::int32_t candidates = 0;  ///< candidate sets tried (all cables: the cable count)
  std::int32_t feasible_candidates = 0;  ///< (all cables: the taut cables)
  std::int32_t flags = 0;  ///< kPushingFlag, kEveryCableFlag, kRigidFlag; also keeps the record free of padding bytes

  bool feasible() const { return status == PointStatus::kConverged; }
  /// The reported set has a tension <= 0 (core::SetResult::pushing).
  bool pushing() const { return (flags & kPushingFlag) != 0; }
  bool every_cable() const { return (flags & kEveryCableFlag) != 0; }
  bool rigid() const { return (flags & kRigidFlag) != 0; }
  static constexpr std::int32_t kPushingFlag = 1;
  static constexpr std::int32_t kEveryCableFlag = 2;  ///< the all-cable equilibrium, no set chosen
  static constexpr std::int32_t kRigidFlag = 4;      ///< a rigid platform's equilibrium (every cable)
};
// Checkpoints store records as bytes: a fixed-size Eigen vector is a plain array of doubles
// (its copy constructor only copies them), and the record has no pointers.
static_assert(std::is_standard_layout_v<PointRecord>);
static_assert(sizeof(core::Vec3) == 3 * sizeof(double));
static_assert(sizeof(PointRecord) == 3 * sizeof(core::Vec3) + 3 * sizeof(double) + 8 * sizeof(std::int32_t),
              "PointRecord must have no padding: checkpoints and tests compare its bytes");

/// The record of an evaluated point: the chosen set when feasible, else the candidate
/// carrying the most telling failure (over tension, slack, not converged, inaccessible).
PointRecord make_record(const core::PointResult& point);

/// The record of the all-cable equilibrium at a point (set {-1, -1, -1}, kEveryCableFlag).
PointRecord make_record(const core::EveryCableResult& result);

/// The record of a rigid platform's equilibrium (set {-1, -1, -1}, kEveryCableFlag | kRigidFlag;
/// residual: the larger of the force and moment residuals).
PointRecord make_record(const core::RigidResult& result);

/// The record of any model's equilibrium (core/equilibrium/equilibrium_model.hpp): as the three overloads
/// above make it from the kind's own result.
PointRecord make_record(const core::Equilibrium& equilibrium);

/// A grid node outside the frame: not evaluated.
PointRecord outside_frame_record(const core::Vec3& p_des);

/// "A234" (1-based cable numbers), "all" for the all-cable equilibrium, or "" for no set.
std::string set_label(const PointRecord& record);

}  // namespace cdpr::studies
