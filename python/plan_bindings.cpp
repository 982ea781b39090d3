// cdpr.run_plan: a plan file run as `cdpr run` runs it (the same studies, the same bits),
// its summary.json returned as a dict; the outputs written when `out` is given.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <filesystem>
#include <iostream>
#include <sstream>

#include "python/bindings.hpp"
#include "studies/plan/plan_file.hpp"
#include "studies/plan/plan_output.hpp"
#include "studies/plan/plan_run.hpp"

namespace py = pybind11;

namespace cdpr::python {

namespace {

py::dict run_plan(const std::string& path, const std::optional<std::string>& out, int threads, std::size_t samples,
                  std::size_t points, bool verbose) {
  studies::Plan plan = studies::load_plan_file(path);
  if (samples > 0) {
    if (!plan.design.sampling()) {
      throw std::invalid_argument(fmt::format("samples applies to sobol, morris and lhs designs; {} is {}", path,
                                              studies::to_string(plan.design.type)));
    }
    plan.design.samples = samples;
  }
  if (points > 0) {
    for (studies::PlanResponse& r : plan.responses) r.index.points = points;
  }
  std::ostringstream quiet;
  studies::ContextSettings s;
  s.robot = studies::plan_robot(plan);
  s.options = studies::plan_options(plan);
  s.threads = threads;
  s.log = verbose ? static_cast<std::ostream*>(&std::cout) : &quiet;
  if (out) s.out_dir = *out;
  const studies::StudyContext ctx = studies::make_context(s);
  studies::validate_plan(ctx, plan);  // before any run: ValueError naming the factor or response
  std::string summary;
  {
    py::gil_scoped_release release;
    const studies::PlanResult result = studies::run_plan(ctx, plan);
    if (out) {
      studies::write_plan(ctx, result);
      std::filesystem::remove_all(*out + "/.checkpoint");
    }
    summary = studies::plan_summary_json(result).dump();
  }
  return py::module_::import("json").attr("loads")(summary);
}

}  // namespace

void bind_plan(py::module_& m) {
  m.def("run_plan", &run_plan, py::arg("path"), py::kw_only(), py::arg("out") = py::none(), py::arg("threads") = 0,
        py::arg("samples") = 0, py::arg("points") = 0, py::arg("verbose") = false,
        R"(Runs a plan file (TOML, see plans/*.toml) as `cdpr run PATH` does and returns its summary.json as a dict:
  result["effects"]["index"]["J:r_p"], result["runs"], result["sobol"], ... (the same keys and numbers).
out: a folder for runs.csv, summary.json, report.md and the figures (default: write nothing).
threads: 0 for all cores. samples, points: override a sampling design's N and every index's N
(0: the plan's). verbose: print a line per run.
Raises ValueError for a malformed plan, naming the file, the key and the limit.)");
}

}  // namespace cdpr::python
