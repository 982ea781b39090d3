#include "app/analyze_command.hpp"

#include <fmt/format.h>
#include <fmt/ostream.h>

#include <filesystem>
#include <memory>
#include <string>

#include "studies/output/html_report.hpp"
#include "studies/plan/expectation_output.hpp"
#include "studies/plan/measured_plan.hpp"
#include "studies/plan/plan_file.hpp"
#include "studies/plan/plan_output.hpp"

namespace cdpr::app {

namespace {

struct AnalyzeFlags {
  std::string plan, responses, out, junit;
};

int analyze(AnalyzeFlags& flags, std::ostream& out) {
  const studies::Plan plan = studies::load_plan_file(flags.plan);
  if (flags.out.empty()) flags.out = "out/" + plan.name;
  studies::ContextSettings s;
  s.robot = studies::plan_robot(plan);
  s.options = studies::plan_options(plan);
  s.out_dir = flags.out;
  s.log = &out;
  const studies::StudyContext ctx = studies::make_context(s);
  const studies::PlanResult result = studies::analyse_measured(ctx, plan, flags.responses);
  studies::write_plan(ctx, result);
  if (!flags.junit.empty()) studies::write_junit(flags.junit, plan.name, result.expectations);
  studies::print_expectations(out, result.expectations);
  studies::write_report_html(flags.out);
  fmt::print(out, "wrote {}\n", flags.out);
  return studies::all_hold(result.expectations) ? 0 : 3;  // 3: an expectation fails, as `cdpr run`
}

}  // namespace

std::function<int(std::ostream& out)> add_analyze_command(CLI::App& app) {
  auto flags = std::make_shared<AnalyzeFlags>();
  CLI::App* cmd = app.add_subcommand(
      "analyze", "a designed experiment whose responses were measured: effects, ANOVA, response surfaces and "
                 "expectations of a plan file on the values of a CSV file");
  cmd->add_option("plan", flags->plan, "the plan file (TOML); its responses of kind = \"measured\" are the CSV's columns")->required();
  cmd->add_option("--responses", flags->responses,
                  "CSV file: a standard_order column (1 to N, each run once), a column per response, and optionally "
                  "the run sheet's other columns (`cdpr run PLAN --design-only` writes it)")
      ->required();
  cmd->add_option("--out", flags->out, "output folder (default out/<plan name>)");
  cmd->add_option("--junit", flags->junit, "also write the plan's expectations as a JUnit XML file");
  return [flags, cmd](std::ostream& out) { return *cmd ? analyze(*flags, out) : -1; };
}

}  // namespace cdpr::app
