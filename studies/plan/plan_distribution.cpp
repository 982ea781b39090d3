#include "studies/plan/plan_distribution.hpp"

#include <stdexcept>

#include "studies/plan/plan_section.hpp"

namespace cdpr::studies {

sensitivity::Distribution read_distribution(const Section& s, const std::string& key) {
  const toml::node& node = s.require(key);
  const toml::table* t = node.as_table();
  if (!t) fail(s.source(), node, s.key(key), "must be a table such as { type = \"uniform\", low = 0, high = 1 }");
  const Section d(s.source(), *t, s.key(key));
  sensitivity::DistributionType type{};
  try {
    type = sensitivity::parse_distribution_type(d.text("type"));
  } catch (const std::invalid_argument& e) {
    fail(s.source(), d.require("type"), d.key("type"), e.what());
  }
  sensitivity::Distribution out;
  switch (type) {
    case sensitivity::DistributionType::kUniform:
      reject_unknown(s.source(), *t, d.name(), {"type", "low", "high"});
      out = sensitivity::Distribution::uniform(d.number("low"), d.number("high"));
      break;
    case sensitivity::DistributionType::kNormal:
      reject_unknown(s.source(), *t, d.name(), {"type", "mean", "sd"});
      out = sensitivity::Distribution::normal(d.number("mean"), d.number("sd"));
      break;
    case sensitivity::DistributionType::kTruncatedNormal:
      reject_unknown(s.source(), *t, d.name(), {"type", "mean", "sd", "low", "high"});
      out = sensitivity::Distribution::truncated_normal(d.number("mean"), d.number("sd"), d.number("low"), d.number("high"));
      break;
    case sensitivity::DistributionType::kLogNormal:
      reject_unknown(s.source(), *t, d.name(), {"type", "mu", "sigma"});
      out = sensitivity::Distribution::lognormal(d.number("mu"), d.number("sigma"));
      break;
  }
  try {
    sensitivity::validate(out);
  } catch (const std::invalid_argument& e) {
    fail(s.source(), node, s.key(key), e.what());
  }
  return out;
}

}  // namespace cdpr::studies
