// cdpr.run_plan: a plan file run as `cdpr run` runs it (the same studies, the same bits),
// its summary.json returned as a dict; the outputs written when `out` is given.
#include <pybind11/stl.h>

#include <filesystem>
#include <iostream>
#include <sstream>

#include "python/bindings.hpp"
#include "studies/output/gnuplot.hpp"
#include "studies/output/json_output.hpp"
#include "studies/plan/plan_file.hpp"
#include "studies/plan/plan_output.hpp"
#include "studies/plan/plan_overrides.hpp"
#include "studies/plan/plan_run.hpp"

namespace py = pybind11;

namespace cdpr::python {

namespace {

py::dict run_plan(const std::string& path, const std::optional<std::string>& out, int threads, std::size_t samples,
                  std::size_t points, const std::string& index_rule, double rw_spacing, const std::string& rw_search,
                  bool verbose) {
  studies::Plan plan = studies::load_plan_file(path);
  studies::apply_overrides({points, index_rule, samples, rw_spacing, rw_search, "samples"}, &plan);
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
      studies::wait_for_figures();
      std::filesystem::remove_all(*out + "/.checkpoint");
    }
    summary = studies::with_build(studies::plan_summary_json(result)).dump();
  }
  return py::module_::import("json").attr("loads")(summary);
}

}  // namespace

void bind_plan(py::module_& m) {
  m.def("run_plan", &run_plan, py::arg("path"), py::kw_only(), py::arg("out") = py::none(), py::arg("threads") = 0,
        py::arg("samples") = 0, py::arg("points") = 0, py::arg("index_rule") = "", py::arg("rw_spacing") = 0.0,
        py::arg("rw_search") = "", py::arg("verbose") = false,
        R"(Runs a plan file (TOML, see plans/*.toml) as `cdpr run PATH` does and returns its summary.json as a dict:
  result["effects"]["index"]["J:r_p"], result["runs"], result["sobol"], ... (the same keys and numbers);
  a plan with [[expect]] tables also has result["expectations"] (each "check", "holds", "value",
  "tolerance", "detail", "where") and result["expectations_hold"], as `cdpr run` prints them.
out: a folder for runs.csv, summary.json, report.md and the figures (default: write nothing).
threads: 0 for all cores. The overrides of `cdpr run`, each keeping the plan's setting at its default:
samples (--samples): a sampling design's N; points (--points): the N of every global index and
max_error grid; index_rule (--index-rule): every global index's rule, "grid", "surrogate" or "fast";
rw_spacing (--rw-spacing): the grid of every RW_max search, m; rw_search (--rw-search): how every
RW_max search finds its nodes, "columns" or "exhaustive". verbose: print a line per run.
Raises ValueError for a malformed plan or override, naming the file, the key and the limit.)");
}

}  // namespace cdpr::python
