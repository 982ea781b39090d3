#include "studies/evaluation/point_record.hpp"

#include <algorithm>
#include <limits>

#include "core/three_cable/cable_sets.hpp"

namespace cdpr::studies {

PointStatus point_status(core::SetStatus status) {
  switch (status) {
    case core::SetStatus::kConverged: return PointStatus::kConverged;
    case core::SetStatus::kNotConverged: return PointStatus::kNotConverged;
    case core::SetStatus::kInaccessible: return PointStatus::kInaccessible;
    case core::SetStatus::kOverTension: return PointStatus::kOverTension;
    case core::SetStatus::kSlack: return PointStatus::kSlack;
    case core::SetStatus::kUnstable: return PointStatus::kUnstable;
    case core::SetStatus::kNoTensions: return PointStatus::kNoTensions;
  }
  return PointStatus::kNotConverged;  // not reached: the switch is exhaustive
}

namespace {

// A three-cable point's record: its candidates and the one it reports (-1: none).
PointRecord three_cable_record(const core::Vec3& p_des, const std::vector<core::SetResult>& candidates, int reported) {
  PointRecord record;
  record.p_des = p_des;
  record.candidates = static_cast<std::int32_t>(candidates.size());
  for (const core::SetResult& c : candidates) record.feasible_candidates += c.feasible();
  if (reported < 0) {
    record.status = PointStatus::kInaccessible;  // no candidate set at all
    record.p = p_des;
    return record;
  }
  const core::SetResult& c = candidates[static_cast<std::size_t>(reported)];
  record.status = point_status(c.status);
  record.p = c.p;
  record.tensions = c.tensions;
  record.error = c.error;
  record.residual = c.residual;
  record.iterations = c.iterations;
  if (c.pushing()) record.flags |= PointRecord::kPushingFlag;
  for (int k = 0; k < 3; ++k) record.set[k] = c.set[k];
  return record;
}

}  // namespace

PointRecord make_record(const core::PointResult& point) {
  return three_cable_record(point.p_des, point.candidates, core::reported_candidate(point));
}

namespace {

// What an equilibrium of every cable (point mass or rigid platform) puts in a record.
template <typename Result>
PointRecord every_cable_record(const Result& result, double residual, std::int32_t flags) {
  PointRecord record;
  record.p_des = result.p_des;
  record.p = result.p;
  record.error = result.error;
  record.residual = residual;
  record.iterations = result.iterations;
  record.status = point_status(result.status);
  record.candidates = static_cast<std::int32_t>(result.tensions.size());
  record.feasible_candidates = static_cast<std::int32_t>(result.tensions.size() - result.slack.size());
  record.flags = flags;
  return record;
}

}  // namespace

PointRecord make_record(const core::EveryCableResult& result) {
  return every_cable_record(result, result.force_residual, PointRecord::kEveryCableFlag);
}

std::string set_label(const PointRecord& record) {
  if (record.every_cable()) return "all";
  if (record.set[0] < 0) return "";
  return core::set_label({record.set[0], record.set[1], record.set[2]});
}

PointRecord make_record(const core::RigidResult& result) {
  PointRecord record = every_cable_record(result, std::max(result.force_residual, result.moment_residual),
                                          PointRecord::kEveryCableFlag | PointRecord::kRigidFlag);
  record.orientation_error = result.orientation_error;
  return record;
}

PointRecord make_record(const core::Equilibrium& e) {
  switch (e.kind) {
    case core::EquilibriumKind::kThreeCables:
      return three_cable_record(e.p_des, e.candidates, core::reported_candidate(e));
    case core::EquilibriumKind::kEveryCable:
      return every_cable_record(e, e.residual, PointRecord::kEveryCableFlag);
    case core::EquilibriumKind::kRigidPlatform: {
      PointRecord record = every_cable_record(e, std::max(e.residual, e.moment_residual),
                                              PointRecord::kEveryCableFlag | PointRecord::kRigidFlag);
      record.orientation_error = e.orientation_error;
      return record;
    }
  }
  return outside_frame_record(e.p_des);  // not reached: the switch is exhaustive
}

PointRecord outside_frame_record(const core::Vec3& p_des) {
  PointRecord record;
  record.p_des = p_des;
  record.p = core::Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  record.error = std::numeric_limits<double>::quiet_NaN();
  record.status = PointStatus::kOutsideFrame;
  return record;
}

}  // namespace cdpr::studies
