#pragma once
// A plan's expectations as the user reads them: lines on the terminal (✔ or ✘, the value
// and the tolerance), summary.json, report.md, and a JUnit XML file that CI test reporters
// read (GitLab, Jenkins, GitHub test-report actions): each expectation a test case.

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "studies/plan/plan_expectation.hpp"

namespace cdpr::studies {

/// [{"check", "holds", "value", "tolerance", "detail", "where"}, ...].
nlohmann::json expectations_json(const std::vector<ExpectationOutcome>& outcomes);

/// "## Expectations" with a table of every outcome; "" without any.
std::string expectations_markdown(const std::vector<ExpectationOutcome>& outcomes);

/// One line per outcome, "✔ CHECK: DETAIL" or "✘ CHECK: DETAIL", then "N of M expectations hold".
void print_expectations(std::ostream& out, const std::vector<ExpectationOutcome>& outcomes);

/// A JUnit XML file of one test suite named `suite`, a test case per outcome (a failure
/// with its detail where it does not hold). @throws std::runtime_error when it cannot be written.
void write_junit(const std::string& path, const std::string& suite, const std::vector<ExpectationOutcome>& outcomes);

}  // namespace cdpr::studies
