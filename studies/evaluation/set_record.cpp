#include "studies/evaluation/set_record.hpp"

namespace cdpr::studies {

SetRecord make_set_record(const core::SetResult& result) {
  SetRecord r;
  r.p = result.p;
  r.tensions = result.tensions;
  r.checked_tensions = result.checked_tensions;
  r.error = result.error;
  r.residual = result.residual;
  for (int k = 0; k < 3; ++k) r.set[k] = result.set[k];
  r.status = static_cast<std::int32_t>(result.status);
  r.iterations = result.iterations;
  return r;
}

core::SetResult to_set_result(const SetRecord& record) {
  core::SetResult r;
  for (int k = 0; k < 3; ++k) r.set[k] = record.set[k];
  r.status = static_cast<core::SetStatus>(record.status);
  r.iterations = record.iterations;
  r.residual = record.residual;
  r.p = record.p;
  r.error = record.error;
  r.tensions = record.tensions;
  r.checked_tensions = record.checked_tensions;
  return r;
}

bool solved(const core::SetResult& result) {
  switch (result.status) {
    case core::SetStatus::kConverged:
    case core::SetStatus::kSlack:
    case core::SetStatus::kOverTension:
    case core::SetStatus::kUnstable: return true;
    case core::SetStatus::kNotConverged:
    case core::SetStatus::kInaccessible:
    case core::SetStatus::kNoTensions: return false;
  }
  throw std::logic_error("unknown set status");
}

}  // namespace cdpr::studies
