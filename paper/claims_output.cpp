#include "paper/claims_output.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

namespace cdpr::paper {

nlohmann::json checks_json(const std::vector<TestedClaim>& claims) {
  nlohmann::json out = nlohmann::json::array();
  for (const TestedClaim& c : claims) {
    out.push_back({{"check", c.outcome.name}, {"holds", c.outcome.holds}, {"detail", c.outcome.detail}});
  }
  return out;
}

nlohmann::json claims_json(const std::vector<TestedClaim>& claims) {
  nlohmann::json out = checks_json(claims);
  for (std::size_t i = 0; i < claims.size(); ++i) {
    out[i]["source"] = claims[i].claim->source;
    out[i]["asserted"] = claims[i].asserted();
    if (!claims[i].asserted()) out[i]["differs"] = claims[i].claim->differs;
  }
  return out;
}

void log_claims(std::ostream& log, const std::vector<TestedClaim>& claims) {
  for (const TestedClaim& c : claims) {
    fmt::print(log, "[{}] {}: {}\n", c.outcome.holds ? "holds" : "DOES NOT HOLD", c.outcome.name, c.outcome.detail);
  }
}

}  // namespace cdpr::paper
