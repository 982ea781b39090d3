// cdpr.calibrate: `cdpr calibrate fit` from Python, its summary.json as a dict (the same keys
// and numbers); the output folder written when `out` is given.
#include <pybind11/stl.h>

#include "core/model/model_serialisation.hpp"
#include "python/bindings.hpp"
#include "studies/calibration/calibration_output.hpp"
#include "studies/output/gnuplot.hpp"

namespace py = pybind11;

namespace cdpr::python {

namespace {

py::dict calibrate(const core::Robot& robot, const std::string& measurements, const std::vector<std::string>& identify,
                   const std::optional<core::EvaluationOptions>& options, const std::string& loss, double sigma, double sigma_rotation, bool positions_only,
                   const std::optional<std::string>& out) {
  core::validate(robot);
  const core::EvaluationOptions o = options.value_or(core::EvaluationOptions{});
  const studies::CalibrationParameters parameters(studies::split_identify_list(identify), robot, o);
  const studies::FitOptions fit{studies::parse_loss(loss)};
  const std::vector<studies::Measurement> m = studies::read_measurements(measurements, robot, o, {sigma, sigma_rotation, positions_only});
  const studies::CalibrationSource source{robot.name, measurements, nlohmann::json::parse(core::options_to_json(o))};
  std::string summary;
  {
    py::gil_scoped_release release;
    const studies::CalibrationResult r = studies::calibrate(robot, o, m, parameters, fit);
    if (out) {
      studies::write_calibration(*out, r, source);
      studies::wait_for_figures();
    }
    summary = studies::calibration_json(r, source).dump();
  }
  return py::module_::import("json").attr("loads")(summary);
}

}  // namespace

void bind_calibration(py::module_& m) {
  m.def("calibrate", &calibrate, py::arg("robot"), py::arg("measurements"), py::arg("identify"), py::kw_only(),
        py::arg("options") = py::none(), py::arg("loss") = "none", py::arg("sigma") = 1e-4,
        py::arg("sigma_rotation") = 1e-4, py::arg("positions_only") = false, py::arg("out") = py::none(),
        R"(Fits robot parameters to measured poses as `cdpr calibrate fit` does; returns its summary as a dict:
  result["parameters"] (name, unit, nominal, estimate, sigma, identifiable), result["correlation"],
  result["residual_rms_before"], result["residual_rms_after"] (m per coordinate), result["oriented_measurements"]
  (rows with a measured orientation) and result["rotation_rms_before"], result["rotation_rms_after"] (rad per
  component, 0 without such rows), result["outliers"],
  result["identifiability"] (singular values, condition number, rank, the combinations not identifiable).
robot: a cdpr.Robot, the nominal model; measurements: a CSV path (x_des,y_des,z_des or L0_1..L0_m, and the
measured x,y,z, optionally sigma; rigid platforms: optionally roll,pitch,yaw and sigma_rot); identify: registry names, "[*]" for every cable
(["pulleys[*].x", "cables[*].length_offset"] or one comma-separated string in the list).
options: a cdpr.Options (Options.set("model.cables", "all") for every cable). loss: none, huber:D or
cauchy:D (D in standard deviations). sigma: m, for rows without a sigma column; sigma_rotation: rad, for rows with an orientation and
without a sigma_rot column; positions_only: ignore the orientation columns. out: a folder for
calibrated_robot.json, summary.json, residuals.csv and report.md (default: write nothing).
Raises ValueError naming the row, the column or the parameter for bad input.)");
}

}  // namespace cdpr::python
