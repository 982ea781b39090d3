#include "studies/plan/responses/global_index_response.hpp"

#include <nlohmann/json.hpp>

#include "core/support/field_count.hpp"
#include "studies/index/global_index.hpp"
#include "studies/plan/plan_section.hpp"
#include "studies/plan/responses/box_region.hpp"
#include "studies/plan/responses/error_of.hpp"
#include "studies/plan/responses/response_context.hpp"
#include "studies/plan/responses/settings_json.hpp"

namespace cdpr::studies {

namespace {

// rule = "grid" | "surrogate" | "fast", cells = K, samples = points per cell.
void read_index_rule(const Section& s, IndexSettings* index) {
  if (const auto rule = s.optional_text("rule")) {
    try {
      index->rule = parse_index_rule(*rule);
    } catch (const std::invalid_argument& e) {
      fail(s.source(), s.require("rule"), s.key("rule"), e.what());
    }
  }
  index->cells = static_cast<int>(s.integer_or("cells", index->cells, 2));
  index->samples = static_cast<int>(s.integer_or("samples", index->samples, 1));
  try {
    validate(*index);
  } catch (const std::invalid_argument& e) {
    fail(s.source(), s.table(), s.name(), e.what());
  }
}

}  // namespace

GlobalIndexResponse GlobalIndexResponse::parse(const Section& s) {
  GlobalIndexResponse r;
  r.box = read_region(s);
  r.index.points = static_cast<std::size_t>(s.integer_or("points", static_cast<std::int64_t>(r.index.points), 8));
  read_index_rule(s, &r.index);
  r.of = read_error_measure(s);
  return r;
}

void GlobalIndexResponse::validate(const ResponseCheck& check) const {
  require_measurable(of, check);
  if (box) require_inside_frame(*box, check);
  require_index_fits(index, check);
}

void GlobalIndexResponse::measure(const ResponseRun& run, ResponseValues* out) const {
  const GlobalIndex g = global_index(run.ctx, box ? *box : *run.domain.rw_c, index, run.stage);
  out->values.push_back(of == ErrorMeasure::kOrientation ? g.orientation_index : g.index);
  out->errors.push_back(of == ErrorMeasure::kOrientation ? g.orientation_index_error : g.error);
  out->index_solves += g.solves;
}

static_assert(core::field_count<GlobalIndexResponse>() == 3, "GlobalIndexResponse::to_json: write every field");
nlohmann::json GlobalIndexResponse::to_json() const {
  return {{"box", box ? json_of(*box) : nlohmann::json()}, {"index", json_of(index)}, {"of", to_string(of)}};
}

void GlobalIndexResponse::apply(const ResponseOverrides& overrides) {
  if (overrides.points > 0) index.points = overrides.points;
  if (overrides.index_rule) index.rule = *overrides.index_rule;
}

}  // namespace cdpr::studies
