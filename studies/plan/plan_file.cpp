#include "studies/plan/plan_file.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

#include "core/model/parameters.hpp"
#include "core/support/text_suggestion.hpp"
#include "studies/plan/expectation_file.hpp"
#include "studies/plan/plan_distribution.hpp"
#include "studies/plan/plan_section.hpp"

namespace cdpr::studies {

namespace {

// One [model] value through the registry: a boolean for the on/off switches, a label, or a number.
// @throws std::invalid_argument with the registry's message (the caller adds the location).
void apply_model_value(const std::string& key, const toml::node& n, Plan* plan) {
  const core::Parameter parameter("model." + key, 0);
  core::Robot unused;
  if (n.is_number()) {
    parameter.apply(*n.value<double>(), &unused, &plan->options);
  } else if (n.is_string() || n.is_boolean()) {
    const std::string label = n.is_boolean() ? (*n.value<bool>() ? "on" : "off") : *n.value<std::string>();
    parameter.apply(label, &unused, &plan->options);
  } else {
    throw std::invalid_argument("must be a string, a number, or true or false");
  }
}

// [model]: each key is a model.* option of the parameter registry ("strict" is model.strict).
void read_model(const Section& s, Plan* plan) {
  const std::string prefix = "model.";
  std::vector<std::string> keys;
  for (const core::ParameterEntry& e : core::parameter_registry()) {
    if (e.pattern.rfind(prefix, 0) == 0) keys.push_back(e.pattern.substr(prefix.size()));
  }
  reject_unknown(s.source(), s.table(), "model", keys);
  for (const std::string& key : keys) {
    const toml::node* n = s.find(key);
    if (!n) continue;
    try {
      apply_model_value(key, *n, plan);
    } catch (const std::invalid_argument& e) {
      fail(s.source(), *n, s.key(key), e.what());
    }
  }
}

void read_rw_max(const Section& s, Plan* plan) {
  reject_unknown(s.source(), s.table(), "rw_max", {"spacing", "shape", "search"});
  plan->rw_spacing = s.number_or("spacing", plan->rw_spacing);
  if (!(plan->rw_spacing > 0.0)) fail(s.source(), s.require("spacing"), s.key("spacing"), "must be > 0 (m)");
  if (const auto shape = s.optional_text("shape")) {
    try {
      plan->rw_shape = core::parse_box_shape(*shape);
    } catch (const std::invalid_argument& e) {
      fail(s.source(), s.require("shape"), s.key("shape"), e.what());
    }
  }
  if (const auto search = s.optional_text("search")) {
    try {
      plan->rw_search = parse_rw_search(*search);
    } catch (const std::invalid_argument& e) {
      fail(s.source(), s.require("search"), s.key("search"), e.what());
    }
  }
}

// A response surface's alpha (ccd) and goal.
void read_surface_keys(const Section& s, PlanDesign* d) {
  if (const toml::node* alpha = s.find("alpha")) {
    if (d->type != DesignType::kCentralComposite) fail(s.source(), *alpha, s.key("alpha"), "applies to type = \"ccd\" only");
    if (alpha->is_string()) {
      d->composite = s.text("alpha");
      if (d->composite != "face" && d->composite != "rotatable" && d->composite != "inscribed") {
        fail(s.source(), *alpha, s.key("alpha"), fmt::format("\"{}\" is not face, rotatable, inscribed or a number", d->composite));
      }
    } else {
      d->composite = "rotatable";  // circumscribed, at the alpha given
      d->alpha = s.as_number(*alpha, s.key("alpha"));
      if (!(d->alpha >= 1.0)) fail(s.source(), *alpha, s.key("alpha"), fmt::format("{} must be >= 1", d->alpha));
    }
  }
  if (const toml::node* goal = s.find("goal")) {
    if (!d->surface()) fail(s.source(), *goal, s.key("goal"), "applies to response-surface designs only (ccd, box_behnken, three_level, grid)");
    const std::string text = s.text("goal");
    if (text != "min" && text != "max") fail(s.source(), *goal, s.key("goal"), fmt::format("\"{}\" is not min or max", text));
    d->maximise = text == "max";
  }
}

void read_design(const Section& s, PlanDesign* d) {
  reject_unknown(s.source(), s.table(), "design",
                 {"type", "generators", "resolution", "replicates", "center_points", "seed", "samples", "levels", "bootstrap",
                  "alpha", "goal"});
  const std::string type = s.text("type");
  const std::optional<DesignType> known = kDesignTypes.find(type);
  if (!known) fail(s.source(), s.require("type"), s.key("type"), core::not_one_of(type, "design", kDesignTypes.names()));
  d->type = *known;
  if (const toml::node* g = s.find("generators")) {
    const toml::array* a = g->as_array();
    if (!a) fail(s.source(), *g, s.key("generators"), "must be an array of strings such as [\"D=ABC\"]");
    for (const toml::node& item : *a) {
      if (!item.is_string()) fail(s.source(), item, s.key("generators"), "must be an array of strings such as [\"D=ABC\"]");
      d->generators.push_back(std::string(*item.value<std::string>()));
    }
  }
  if (s.find("resolution")) d->resolution = static_cast<int>(s.integer_or("resolution", 3, 3));
  if (d->type == DesignType::kFractional && d->generators.empty() == !d->resolution) {
    fail(s.source(), s.table(), "design", "a fractional design needs either generators or resolution (not both)");
  }
  if (d->type != DesignType::kFractional && (!d->generators.empty() || d->resolution)) {
    fail(s.source(), s.table(), "design", "generators and resolution apply to type = \"fractional\" only");
  }
  d->replicates = static_cast<int>(s.integer_or("replicates", 1, 1));
  d->center_points = static_cast<int>(s.integer_or("center_points", 0, 0));
  d->seed = static_cast<std::uint64_t>(s.integer_or("seed", 1, 0));
  if (d->sampling()) {
    d->samples = static_cast<std::size_t>(s.integer_or("samples", 0, 2));
    if (d->samples == 0) fail(s.source(), s.table(), "design.samples", "missing (required for type = \"" + type + "\")");
    if (d->samples > kMaxPlanSamples) {
      fail(s.source(), s.require("samples"), "design.samples", fmt::format("{} is more than {}", d->samples, kMaxPlanSamples));
    }
    d->levels = static_cast<int>(s.integer_or("levels", d->levels, 2));
    if (d->levels % 2 != 0) fail(s.source(), s.require("levels"), "design.levels", "must be even (Morris grid)");
    d->bootstrap = static_cast<std::size_t>(s.integer_or("bootstrap", static_cast<std::int64_t>(d->bootstrap), 10));
    if (d->replicates != 1 || d->center_points != 0) {
      fail(s.source(), s.table(), "design", "replicates and center_points apply to factorial designs only");
    }
  } else {
    for (const char* key : {"samples", "bootstrap"}) {
      if (s.find(key)) fail(s.source(), s.require(key), s.key(key), "applies to type = \"sobol\", \"morris\" or \"lhs\" only");
    }
    if (s.find("levels") && d->type != DesignType::kGrid) {
      fail(s.source(), s.require("levels"), s.key("levels"), "applies to type = \"grid\", \"morris\" only");
    }
    if (d->type == DesignType::kGrid) d->levels = static_cast<int>(s.integer_or("levels", 5, 2));
  }
  read_surface_keys(s, d);
}

PlanFactor read_factor(const Section& s) {
  reject_unknown(s.source(), s.table(), s.name(), {"name", "parameter", "levels", "distribution"});
  PlanFactor f;
  f.name = s.text("name");
  if (s.find("parameter")) f.parameter = s.text("parameter");
  if (s.find("distribution")) {
    if (s.find("levels")) fail(s.source(), s.require("levels"), s.key("levels"), "give levels or a distribution, not both");
    f.distribution = read_distribution(s, "distribution");
    return f;
  }
  const toml::node& levels = s.require("levels");
  const toml::array* a = levels.as_array();
  if (!a || a->size() < 2) fail(s.source(), levels, s.key("levels"), "must be an array of at least 2 levels");
  for (const toml::node& level : *a) {
    if (level.is_string()) f.labels.push_back(std::string(*level.value<std::string>()));
    else f.levels.push_back(s.as_number(level, s.key("levels")));
  }
  if (!f.labels.empty() && !f.levels.empty()) fail(s.source(), levels, s.key("levels"), "must be all numbers or all labels");
  return f;
}

// The array of tables `key` ([[factor]], [[response]]), at least one.
template <typename Read>
auto read_array(const std::string& source, const toml::table& doc, const std::string& key, Read read) {
  const toml::node* node = doc.get(key);
  if (!node) fail(source, doc, "[[" + key + "]]", "missing: give at least one");
  const toml::array* a = node->as_array();
  if (!a || !a->is_array_of_tables()) fail(source, *node, key, fmt::format("must be tables: write [[{}]]", key));
  std::vector<decltype(read(std::declval<Section>()))> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    out.push_back(read(Section(source, *a->get(i)->as_table(), fmt::format("{}[{}]", key, i + 1))));
  }
  return out;
}

// Every response is measured in a lab: its factors need not be robot parameters.
bool measured_only(const Plan& plan) {
  for (const PlanResponse& r : plan.responses) {
    if (!std::holds_alternative<MeasuredResponse>(r.settings)) return false;
  }
  return true;
}

// Factorial designs take levels, sampling designs distributions; free factors feed expressions only.
void check_factor_kinds(const Section& top, const Plan& plan) {
  const toml::array& factors = *top.table().get("factor")->as_array();
  for (std::size_t i = 0; i < plan.factors.size(); ++i) {
    const PlanFactor& f = plan.factors[i];
    const std::string key = fmt::format("factor[{}]", i + 1);
    if (plan.design.sampling() && !f.distribution) {
      fail(top.source(), *factors.get(i), key, fmt::format("a {} design needs a distribution for factor \"{}\"",
                                                           to_string(plan.design.type), f.name));
    }
    if (!plan.design.sampling() && f.distribution) {
      fail(top.source(), *factors.get(i), key, "a distribution needs type = \"sobol\", \"morris\" or \"lhs\"; give levels");
    }
    if (f.free() && !plan.design.sampling() && !measured_only(plan)) {
      fail(top.source(), *factors.get(i), key,
           "parameter: missing (required; a factor without one is a variable of sampling designs or of plans whose "
           "responses are all kind = \"measured\")");
    }
  }
}

// The [[expect]] tables, if any.
std::vector<PlanExpectation> read_expectations(const std::string& source, const toml::table& doc) {
  std::vector<PlanExpectation> out;
  const toml::node* node = doc.get("expect");
  if (!node) return out;
  const toml::array* a = node->as_array();
  if (!a || !a->is_array_of_tables()) fail(source, *node, "expect", "must be tables: write [[expect]]");
  for (std::size_t i = 0; i < a->size(); ++i) {
    out.push_back(parse_expectation(Section(source, *a->get(i)->as_table(), fmt::format("expect[{}]", i + 1))));
  }
  return out;
}

std::string robot_spec(const std::string& source, const std::string& robot) {
  for (const std::string& name : core::preset_names()) {
    if (robot == name) return robot;
  }
  const std::filesystem::path path(robot);
  if (path.is_absolute()) return robot;
  return (std::filesystem::path(source).parent_path() / path).string();  // relative to the plan
}

}  // namespace

Plan parse_plan(const std::string& text, const std::string& source) {
  toml::table doc;
  try {
    doc = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(fmt::format("{}:{}:{}: malformed TOML: {}", source, e.source().begin.line,
                                            e.source().begin.column, e.description()));
  }
  reject_unknown(source, doc, "", {"name", "robot", "model", "rw_max", "fixed", "design", "factor", "response", "expect"});
  const Section top(source, doc, "");
  Plan plan;
  plan.source = source;
  plan.name = top.text("name");
  if (top.find("robot")) plan.robot = robot_spec(source, top.text("robot"));
  for (const auto& [name, read] : std::vector<std::pair<std::string, void (*)(const Section&, Plan*)>>{
           {"model", read_model}, {"rw_max", read_rw_max}}) {
    if (const toml::node* n = doc.get(name)) {
      if (!n->is_table()) fail(source, *n, name, "must be a table: write [" + name + "]");
      read(Section(source, *n->as_table(), name), &plan);
    }
  }
  if (const toml::node* n = doc.get("fixed")) {
    if (!n->is_table()) fail(source, *n, "fixed", "must be a table: write [fixed] with \"parameter\" = value lines");
    for (const auto& [key, value] : *n->as_table()) {
      FixedParameter f{std::string(key.str()), std::nullopt, {}};
      if (value.is_string()) f.label = std::string(*value.value<std::string>());
      else f.value = top.as_number(value, "fixed." + f.parameter);
      plan.fixed.push_back(f);
    }
  }
  const toml::node& design = top.require("design");
  if (!design.is_table()) fail(source, design, "design", "must be a table: write [design]");
  read_design(Section(source, *design.as_table(), "design"), &plan.design);
  plan.factors = read_array(source, doc, "factor", read_factor);
  plan.responses = read_array(source, doc, "response", parse_response);
  check_factor_kinds(top, plan);
  plan.expectations = read_expectations(source, doc);
  if (plan.robot.empty() && plan.needs_robot()) {
    fail(source, doc, "robot", "missing: a factor with a parameter or a response other than an expression needs a robot");
  }
  return plan;
}

Plan load_plan_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(fmt::format("cannot read plan file \"{}\"", path));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_plan(text.str(), path);
}

}  // namespace cdpr::studies
