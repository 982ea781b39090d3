#include "studies/calibration/calibration_output.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <cmath>
#include <filesystem>

#include "core/robot/robot_file.hpp"
#include "studies/output/gnuplot.hpp"
#include "studies/output/json_output.hpp"

namespace cdpr::studies {

namespace {

nlohmann::json matrix_json(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json identifiability_json(const Identifiability& id) {
  nlohmann::json combinations = nlohmann::json::array();
  for (const ParameterCombination& c : id.combinations) {
    nlohmann::json terms = nlohmann::json::array();
    for (const auto& [name, coefficient] : c.terms) terms.push_back({{"name", name}, {"coefficient", coefficient}});
    combinations.push_back({{"relative_singular_value", c.relative_singular_value}, {"terms", terms}, {"text", c.text}});
  }
  return {{"singular_values", id.singular_values}, {"condition_number", number_or_null(id.condition_number)},
          {"rank", id.rank}, {"not_identifiable", combinations}};
}

nlohmann::json parameters_json(const CalibrationResult& r) {
  nlohmann::json out = nlohmann::json::array();
  for (const FittedParameter& p : r.parameters) {
    out.push_back({{"name", p.parameter.name}, {"unit", p.parameter.unit}, {"nominal", p.parameter.nominal},
                   {"estimate", p.estimate}, {"sigma", p.sigma}, {"identifiable", p.identifiable}});
  }
  return out;
}

// The rotation's columns when a row measured the orientation (empty cells in the others).
void write_residuals_csv(const std::string& path, const CalibrationResult& r) {
  auto out = fmt::output_file(path);
  const bool oriented = r.oriented > 0;
  out.print("row,x,y,z,sigma,before_dx,before_dy,before_dz,after_dx,after_dy,after_dz{},normalised,outlier\n",
            oriented ? ",sigma_rot,before_rx,before_ry,before_rz,after_rx,after_ry,after_rz" : "");
  for (const MeasurementResidual& m : r.residuals) {
    const core::Vec3& p = m.measurement.measured;
    out.print("{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", m.row, p.x(), p.y(), p.z(),
              m.measurement.sigma, m.before.x(), m.before.y(), m.before.z(), m.after.x(), m.after.y(), m.after.z());
    if (oriented && m.measurement.has_orientation) {
      const core::Vec3 &b = m.rotation_before, &a = m.rotation_after;
      out.print(",{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", m.measurement.sigma_rotation, b.x(), b.y(), b.z(), a.x(),
                a.y(), a.z());
    } else if (oriented) {
      out.print(",,,,,,,");
    }
    out.print(",{:.17g},{}\n", m.normalised, m.outlier ? 1 : 0);
  }
}

void write_residual_figure(const std::string& dir, const CalibrationResult& r) {
  {
    auto out = fmt::output_file(dir + "/residuals.dat");
    out.print("# row before_mm after_mm\n");
    for (const MeasurementResidual& m : r.residuals) out.print("{} {:.6g} {:.6g}\n", m.row, 1e3 * m.before.norm(), 1e3 * m.after.norm());
  }
  write_figure(dir, "residuals", R"gp(set title "Predicted minus measured pose, per measurement"
set xlabel "measurement (row)"
set ylabel "|predicted - measured| (mm)"
set logscale y
set grid
plot "residuals.dat" using 1:2 with points pt 7 title "nominal robot", \
     "" using 1:3 with points pt 5 title "calibrated robot"
)gp");
}

std::string value_text(double v, const std::string& unit) {
  return unit == "m" ? fmt::format("{:.4f} mm", 1e3 * v) : fmt::format("{:.6g} {}", v, unit);
}

std::string report_markdown(const CalibrationResult& r, const CalibrationSource& s) {
  std::string md = fmt::format("# Calibration of {} from {}\n\n{} measurements fitted ({} excluded), loss {}, {} iterations. Residual RMS per coordinate: **{:.4f} mm** with the nominal robot, "
                               "**{:.4f} mm** calibrated.",
                               s.robot, s.measurements, r.residuals.size(), r.excluded.size(), to_string(r.loss), r.iterations, 1e3 * r.rms_before, 1e3 * r.rms_after);
  if (r.oriented > 0) {
    md += fmt::format(" The orientation, measured in {} rows: **{:.4f} mrad** per component of its error's rotation vector with the nominal "
                      "robot, **{:.4f} mrad** calibrated.", r.oriented, 1e3 * r.rms_rotation_before, 1e3 * r.rms_rotation_after);
  }
  md += "\n\n| parameter | nominal | estimate | sigma | identifiable |\n|---|---|---|---|---|\n";
  for (const FittedParameter& p : r.parameters) {
    md += fmt::format("| {} | {} | {} | {} | {} |\n", p.parameter.name, value_text(p.parameter.nominal, p.parameter.unit),
                      value_text(p.estimate, p.parameter.unit), value_text(p.sigma, p.parameter.unit), p.identifiable ? "yes" : "**no**");
  }
  const Identifiability& id = r.identifiability;
  md += fmt::format("\n## Identifiability\n\nRank {} of {}; condition number of the column-scaled Jacobian {:.3g}.\n\n", id.rank,
                    r.parameters.size(), id.condition_number);
  for (const ParameterCombination& c : id.combinations) md += "- not identifiable: " + c.text + "\n";
  md += "\n## Measurements\n\n";
  for (const auto& [row, status] : r.excluded) md += fmt::format("- row {}: excluded, the nominal model's equilibrium is {}\n", row, core::to_string(status));
  for (const MeasurementResidual& m : r.residuals) {
    const double threshold = m.measurement.has_orientation ? r.outlier_threshold_oriented : r.outlier_threshold;
    if (m.outlier) md += fmt::format("- row {}: outlier, residual {:.2f} sigma (threshold {:.2f})\n", m.row, m.normalised, threshold);
  }
  return md + "\n![residuals](residuals.png)\n";
}

}  // namespace

nlohmann::json calibration_json(const CalibrationResult& r, const CalibrationSource& s) {
  nlohmann::json outliers = nlohmann::json::array(), excluded = nlohmann::json::array();
  for (const MeasurementResidual& m : r.residuals) {
    if (m.outlier) outliers.push_back({{"row", m.row}, {"normalised_residual", m.normalised}});
  }
  for (const auto& [row, status] : r.excluded) excluded.push_back({{"row", row}, {"status", core::to_string(status)}});
  return {{"robot", s.robot}, {"measurements", s.measurements}, {"model", s.model}, {"loss", to_string(r.loss)},
          {"parameters", parameters_json(r)}, {"correlation", matrix_json(r.correlation)},
          {"covariance", matrix_json(r.covariance)}, {"residual_rms_before", r.rms_before},
          {"residual_rms_after", r.rms_after}, {"oriented_measurements", r.oriented},
          {"rotation_rms_before", r.rms_rotation_before}, {"rotation_rms_after", r.rms_rotation_after},
          {"measurements_used", r.residuals.size()}, {"excluded", excluded}, {"outliers", outliers},
          {"outlier_threshold", r.outlier_threshold}, {"outlier_threshold_oriented", r.outlier_threshold_oriented},
          {"identifiability", identifiability_json(r.identifiability)},
          {"solver", {{"iterations", r.iterations}, {"termination", r.termination}}}};
}

void write_calibration(const std::string& dir, const CalibrationResult& result, const CalibrationSource& source) {
  std::filesystem::create_directories(dir);
  {
    auto out = fmt::output_file(dir + "/calibrated_robot.json");
    out.print("{}\n", core::robot_to_json(result.calibrated));
  }
  write_summary_json(dir, calibration_json(result, source));
  write_residuals_csv(dir + "/residuals.csv", result);
  write_residual_figure(dir, result);
  auto out = fmt::output_file(dir + "/report.md");
  out.print("{}", report_markdown(result, source));
}

}  // namespace cdpr::studies
