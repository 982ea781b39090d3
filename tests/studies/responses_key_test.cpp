// The responses' stage-cache key covers every setting: a change of any serialised field of
// any response kind, of a response's name or kind, of the RW_max search or of RW_C changes
// it, so that --resume never reuses values measured with other settings.
#include <catch2/catch.hpp>

#include <functional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/support/field_count.hpp"
#include "studies/plan/plan_responses.hpp"

using namespace cdpr;
using studies::Plan;
using studies::PlanResponse;

namespace {

template <typename Kind>
struct Perturbation {
  const char* field;  ///< the field of Kind it changes
  std::function<void(Kind*)> change;
};

// A response of each kind with every field set, and a change of each field. A kind added to
// ResponseSettings without its cases here does not compile.
template <typename Kind>
std::pair<Kind, std::vector<Perturbation<Kind>>> key_cases() {
  static_assert(sizeof(Kind) == 0, "key_cases: give the new response kind's fields and a change of each");
  return {};
}

const core::AxisBox kKeyBox{core::Vec3(-1.0, -1.0, 0.5), core::Vec3(1.0, 1.0, 3.0)};

template <>
std::pair<studies::GlobalIndexResponse, std::vector<Perturbation<studies::GlobalIndexResponse>>> key_cases() {
  using R = studies::GlobalIndexResponse;
  return {R{kKeyBox, {studies::IndexRule::kGrid, 1000, 4, 256}},
          {{"box", [](R* r) { r->box.reset(); }},
           {"box", [](R* r) { r->box->min.y() = -0.9; }},
           {"box", [](R* r) { r->box->max.z() = std::nextafter(3.0, 4.0); }},
           {"index", [](R* r) { r->index.rule = studies::IndexRule::kSurrogate; }},
           {"index", [](R* r) { r->index.points = 1001; }},
           {"index", [](R* r) { r->index.cells = 6; }},
           {"index", [](R* r) { r->index.samples = 257; }},
           {"of", [](R* r) { r->of = studies::ErrorMeasure::kOrientation; }}}};
}

template <>
std::pair<studies::RwMaxVolumeResponse, std::vector<Perturbation<studies::RwMaxVolumeResponse>>> key_cases() {
  return {{}, {}};
}

template <>
std::pair<studies::MeasuredResponse, std::vector<Perturbation<studies::MeasuredResponse>>> key_cases() {
  return {{}, {}};  // no field: its values come from a file
}

template <>
std::pair<studies::MaxErrorResponse, std::vector<Perturbation<studies::MaxErrorResponse>>> key_cases() {
  using R = studies::MaxErrorResponse;
  return {R{kKeyBox, 27},
          {{"box", [](R* r) { r->box.min.x() = -0.5; }},
           {"box", [](R* r) { r->box.max.y() = 0.5; }},
           {"points", [](R* r) { r->points = 28; }},
           {"of", [](R* r) { r->of = studies::ErrorMeasure::kOrientation; }}}};
}

template <>
std::pair<studies::RVResponse, std::vector<Perturbation<studies::RVResponse>>> key_cases() {
  using R = studies::RVResponse;
  return {R{0.05, 0.1},
          {{"limit", [](R* r) { r->limit = 0.04; }},
           {"cell", [](R* r) { r->cell = 0.2; }},
           {"of", [](R* r) { r->of = studies::ErrorMeasure::kOrientation; }},
           {"rule", [](R* r) { r->rule = studies::VolumeRule::kCount; }}}};
}

const std::vector<core::Vec3> kKeyPoses = {core::Vec3(0.0, 0.0, 1.0), core::Vec3(0.5, 0.5, 2.0)};

template <>
std::pair<studies::ErrorsAtResponse, std::vector<Perturbation<studies::ErrorsAtResponse>>> key_cases() {
  using R = studies::ErrorsAtResponse;
  return {R{kKeyPoses},
          {{"poses", [](R* r) { r->poses[1].z() = 2.5; }},
           {"poses", [](R* r) { r->poses.pop_back(); }},
           {"poses", [](R* r) { std::swap(r->poses[0], r->poses[1]); }},
           {"of", [](R* r) { r->of = studies::ErrorMeasure::kOrientation; }}}};
}

template <>
std::pair<studies::MeanErrorAtResponse, std::vector<Perturbation<studies::MeanErrorAtResponse>>> key_cases() {
  using R = studies::MeanErrorAtResponse;
  return {R{kKeyPoses},
          {{"poses", [](R* r) { r->poses[0].x() = 1e-12; }},
           {"poses", [](R* r) { r->poses.push_back(core::Vec3(0.0, 0.0, 2.0)); }},
           {"of", [](R* r) { r->of = studies::ErrorMeasure::kOrientation; }}}};
}

template <>
std::pair<studies::PathReachResponse, std::vector<Perturbation<studies::PathReachResponse>>> key_cases() {
  using R = studies::PathReachResponse;
  return {R{core::Vec3(-1.0, 0.0, 1.0), core::Vec3(1.0, 0.0, 3.0), 0.01},
          {{"from", [](R* r) { r->from.y() = 0.1; }},
           {"to", [](R* r) { r->to.x() = 0.9; }},
           {"spacing", [](R* r) { r->spacing = 0.02; }}}};
}

template <>
std::pair<studies::ExpressionResponse, std::vector<Perturbation<studies::ExpressionResponse>>> key_cases() {
  using R = studies::ExpressionResponse;
  return {R{"1000 * index"}, {{"expression", [](R* r) { r->expression = "1000 * index "; }}}};
}

studies::TruthModel key_truth() {
  studies::TruthModel t;
  t.parameters = {"cable.young_modulus"};
  t.distributions = {sensitivity::Distribution::uniform(67.2e9, 137.2e9)};
  t.samples = 8;
  t.seed = 3;
  return t;
}

template <>
std::pair<studies::CompensatedErrorAtResponse, std::vector<Perturbation<studies::CompensatedErrorAtResponse>>> key_cases() {
  using R = studies::CompensatedErrorAtResponse;
  return {R{kKeyPoses, studies::ErrorMeasure::kPosition, key_truth()},
          {{"poses", [](R* r) { r->poses[0].y() = 0.25; }},
           {"of", [](R* r) { r->of = studies::ErrorMeasure::kOrientation; }},
           {"truth", [](R* r) { r->truth.samples = 9; }},
           {"truth", [](R* r) { r->truth.seed = 4; }},
           {"truth", [](R* r) { r->truth.distributions[0].high = 130e9; }},
           {"truth", [](R* r) { r->truth.parameters[0] = "cable.young_modulus[1]"; }}}};
}

template <>
std::pair<studies::CompensatedGlobalIndexResponse, std::vector<Perturbation<studies::CompensatedGlobalIndexResponse>>>
key_cases() {
  using R = studies::CompensatedGlobalIndexResponse;
  return {R{kKeyBox, 1000, studies::ErrorMeasure::kPosition, key_truth()},
          {{"box", [](R* r) { r->box.reset(); }},
           {"box", [](R* r) { r->box->min.x() = -0.8; }},
           {"points", [](R* r) { r->points = 1001; }},
           {"of", [](R* r) { r->of = studies::ErrorMeasure::kOrientation; }},
           {"truth", [](R* r) { r->truth.distributions[0].type = sensitivity::DistributionType::kNormal; }}}};
}

Plan plan_of(const PlanResponse& response) {
  Plan plan;
  plan.responses = {response};
  return plan;
}

std::string key_of(const Plan& plan) { return studies::responses_key(plan, std::nullopt); }

// Every change of a field of Kind changes the key, and the changes cover every field.
template <typename Kind>
void require_every_field_in_the_key() {
  const auto [settings, perturbations] = key_cases<Kind>();
  const Plan plan = plan_of({"r", settings});
  REQUIRE(key_of(plan) == key_of(plan_of({"r", settings})));
  std::set<std::string> fields;
  for (const Perturbation<Kind>& p : perturbations) {
    Plan changed = plan;
    p.change(&std::get<Kind>(changed.responses.front().settings));
    INFO(Kind::kKind << "." << p.field);
    CHECK(key_of(changed) != key_of(plan));
    fields.insert(p.field);
  }
  INFO(Kind::kKind);
  CHECK(fields.size() == core::field_count<Kind>());
}

template <std::size_t... I>
void require_every_kind_in_the_key(std::index_sequence<I...>) {
  (require_every_field_in_the_key<std::variant_alternative_t<I, studies::ResponseSettings>>(), ...);
}

}  // namespace

TEST_CASE("Responses key: a change of any field of any response kind changes it", "[studies][plan][key]") {
  require_every_kind_in_the_key(std::make_index_sequence<std::variant_size_v<studies::ResponseSettings>>());
}

TEST_CASE("Responses key: a response's name and kind, their order, RW_max and RW_C change it", "[studies][plan][key]") {
  Plan plan = plan_of({"e", studies::ErrorsAtResponse{kKeyPoses}});
  plan.responses.push_back({"v", studies::RwMaxVolumeResponse{}});
  const std::string key = key_of(plan);
  Plan renamed = plan;
  renamed.responses[1].name = "w";
  CHECK(key_of(renamed) != key);
  Plan other_kind = plan;
  other_kind.responses[0].settings = studies::MeanErrorAtResponse{kKeyPoses};  // the same poses
  CHECK(key_of(other_kind) != key);
  Plan reordered = plan;
  std::swap(reordered.responses[0], reordered.responses[1]);
  CHECK(key_of(reordered) != key);
  Plan spacing = plan;
  spacing.rw_spacing = 0.1;
  CHECK(key_of(spacing) != key);
  Plan shape = plan;
  shape.rw_shape = core::BoxShape::kCentred;
  CHECK(key_of(shape) != key);
  Plan search = plan;
  search.rw_search = studies::RwSearch::kExhaustive;
  CHECK(key_of(search) != key);
  CHECK(studies::responses_key(plan, kKeyBox) != key);
  core::AxisBox other = kKeyBox;
  other.max.x() = 0.75;
  CHECK(studies::responses_key(plan, other) != studies::responses_key(plan, kKeyBox));
}
