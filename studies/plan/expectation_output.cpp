#include "studies/plan/expectation_output.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "studies/output/json_output.hpp"

namespace cdpr::studies {

namespace {

std::size_t holding(const std::vector<ExpectationOutcome>& outcomes) {
  return static_cast<std::size_t>(std::count_if(outcomes.begin(), outcomes.end(), [](const auto& o) { return o.holds; }));
}

// A table cell: no line breaks, no column separators.
std::string cell(std::string text) {
  std::replace(text.begin(), text.end(), '|', '/');
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

}  // namespace

nlohmann::json expectations_json(const std::vector<ExpectationOutcome>& outcomes) {
  nlohmann::json out = nlohmann::json::array();
  for (const ExpectationOutcome& o : outcomes) {
    out.push_back({{"check", o.check}, {"holds", o.holds}, {"value", number_or_null(o.value)}, {"tolerance", o.tolerance},
                   {"detail", o.detail}, {"where", o.where}});
  }
  return out;
}

std::string expectations_markdown(const std::vector<ExpectationOutcome>& outcomes) {
  if (outcomes.empty()) return "";
  std::string md = fmt::format("## Expectations\n\n{} of {} hold.\n\n| | check | value | tolerance | detail |\n|---|---|---|---|---|\n",
                               holding(outcomes), outcomes.size());
  for (const ExpectationOutcome& o : outcomes) {
    md += fmt::format("| {} | {} | {:.6g} | {:.6g} | {} |\n", o.holds ? "✔" : "✘", cell(o.check), o.value, o.tolerance,
                      cell(o.detail));
  }
  return md + "\n";
}

void print_expectations(std::ostream& out, const std::vector<ExpectationOutcome>& outcomes) {
  if (outcomes.empty()) return;
  for (const ExpectationOutcome& o : outcomes) fmt::print(out, "{} {}: {}\n", o.holds ? "✔" : "✘", o.check, o.detail);
  fmt::print(out, "{} of {} expectations hold\n", holding(outcomes), outcomes.size());
}

void write_junit(const std::string& path, const std::string& suite, const std::vector<ExpectationOutcome>& outcomes) {
  tinyxml2::XMLDocument doc;
  doc.InsertEndChild(doc.NewDeclaration());
  tinyxml2::XMLElement* suites = doc.NewElement("testsuites");
  doc.InsertEndChild(suites);
  tinyxml2::XMLElement* s = suites->InsertNewChildElement("testsuite");
  s->SetAttribute("name", suite.c_str());
  s->SetAttribute("tests", static_cast<int64_t>(outcomes.size()));
  s->SetAttribute("failures", static_cast<int64_t>(outcomes.size() - holding(outcomes)));
  s->SetAttribute("errors", 0);
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const ExpectationOutcome& o = outcomes[i];
    tinyxml2::XMLElement* c = s->InsertNewChildElement("testcase");
    c->SetAttribute("classname", ("cdpr.plan." + suite).c_str());
    c->SetAttribute("name", fmt::format("expect[{}]: {}", i + 1, o.check).c_str());  // unique, as the plan file numbers them
    if (!o.where.empty()) c->SetAttribute("file", o.where.c_str());
    if (o.holds) continue;
    tinyxml2::XMLElement* failure = c->InsertNewChildElement("failure");
    failure->SetAttribute("message", o.detail.c_str());
    failure->SetText(o.detail.c_str());
  }
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);  // as --out does
  if (doc.SaveFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error(fmt::format("cannot write the JUnit file \"{}\"", path));
  }
}

}  // namespace cdpr::studies
