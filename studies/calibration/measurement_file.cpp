#include "studies/calibration/measurement_file.hpp"

#include <fmt/format.h>
#include <fmt/os.h>
#include <fmt/ranges.h>

#include <cmath>
#include <stdexcept>

#include "core/frame.hpp"
#include "studies/compensation/command_execution.hpp"
#include "studies/numeric_csv.hpp"

namespace cdpr::studies {

namespace {

// The L0_i columns: none, or exactly L0_1..L0_m.
std::vector<std::size_t> length_columns(const NumericTable& t, int cables) {
  std::vector<std::size_t> columns;
  for (int i = 1; i <= cables; ++i) {
    const int c = t.find(fmt::format("L0_{}", i));
    if (c >= 0) columns.push_back(static_cast<std::size_t>(c));
  }
  if (t.find(fmt::format("L0_{}", cables + 1)) >= 0) {
    throw std::invalid_argument(fmt::format("{}: column L0_{}, but the robot has {} cables", t.source, cables + 1, cables));
  }
  if (!columns.empty() && columns.size() != static_cast<std::size_t>(cables)) {
    for (int i = 1; i <= cables; ++i) t.require(fmt::format("L0_{}", i));  // names the first missing one
  }
  return columns;
}

core::Vec3 vec_at(const std::vector<double>& row, std::size_t x, std::size_t y, std::size_t z) {
  return {row[x], row[y], row[z]};
}

void require_inside(const core::Frame& frame, const core::Vec3& p, const std::string& where) {
  try {
    frame.require(p);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(fmt::format("{}: {}", where, e.what()));
  }
}

}  // namespace

std::vector<Measurement> read_measurements(const std::string& path, const core::Robot& nominal,
                                           const core::EvaluationOptions& options, double default_sigma) {
  if (!(default_sigma > 0.0) || !std::isfinite(default_sigma)) {
    throw std::invalid_argument(fmt::format("--sigma = {} m must be finite and > 0", default_sigma));
  }
  const NumericTable t = read_numeric_csv(path);
  const std::vector<std::size_t> lengths = length_columns(t, nominal.cable_count());
  const bool desired = t.find("x_des") >= 0 || lengths.empty();
  std::size_t xd = 0, yd = 0, zd = 0;
  if (desired) {
    if (lengths.empty() && t.find("x_des") < 0) {
      throw std::invalid_argument(fmt::format("{}: needs x_des,y_des,z_des (the desired poses) or L0_1..L0_{} (the commanded "
                                              "lengths); columns: {}", t.source, nominal.cable_count(), fmt::join(t.columns, ",")));
    }
    xd = t.require("x_des"), yd = t.require("y_des"), zd = t.require("z_des");
  }
  const std::size_t x = t.require("x"), y = t.require("y"), z = t.require("z");
  const int sigma = t.find("sigma");
  const int roll = t.find("roll"), pitch = t.find("pitch"), yaw = t.find("yaw");
  const core::Frame frame(nominal);
  std::vector<Measurement> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const std::vector<double>& row = t.rows[r];
    const std::string where = fmt::format("{}:{}", t.source, t.lines[r]);
    Measurement m;
    m.row = r + 1;
    m.measured = vec_at(row, x, y, z);
    m.has_desired = desired;
    m.p_des = desired ? vec_at(row, xd, yd, zd) : m.measured;
    if (desired) require_inside(frame, m.p_des, where + " (x_des,y_des,z_des)");
    require_inside(frame, m.measured, where + " (measured x,y,z)");
    if (lengths.empty()) {
      m.commanded = standard_lengths(nominal, m.p_des, options);
    } else {
      for (std::size_t c : lengths) m.commanded.push_back(row[c]);
    }
    for (std::size_t i = 0; i < m.commanded.size(); ++i) {
      if (!(m.commanded[i] > 0.0)) throw std::invalid_argument(fmt::format("{}: L0_{} = {} m must be > 0", where, i + 1, m.commanded[i]));
    }
    if (roll >= 0 && pitch >= 0 && yaw >= 0) m.rpy = vec_at(row, static_cast<std::size_t>(roll), static_cast<std::size_t>(pitch), static_cast<std::size_t>(yaw));
    m.sigma = sigma >= 0 ? row[static_cast<std::size_t>(sigma)] : default_sigma;
    if (!(m.sigma > 0.0)) throw std::invalid_argument(fmt::format("{}: sigma = {} m must be > 0", where, m.sigma));
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<core::Vec3> read_desired_poses(const std::string& path) {
  const NumericTable t = read_numeric_csv(path);
  const std::size_t x = t.require("x_des"), y = t.require("y_des"), z = t.require("z_des");
  std::vector<core::Vec3> poses;
  for (const std::vector<double>& row : t.rows) poses.emplace_back(row[x], row[y], row[z]);
  return poses;
}

void write_measurements_csv(const std::string& path, const std::vector<Measurement>& measurements, int cables, bool rigid) {
  auto out = fmt::output_file(path);
  out.print("x_des,y_des,z_des");
  for (int i = 1; i <= cables; ++i) out.print(",L0_{}", i);
  out.print(",x,y,z{},sigma\n", rigid ? ",roll,pitch,yaw" : "");
  for (const Measurement& r : measurements) {
    out.print("{:.17g},{:.17g},{:.17g}", r.p_des.x(), r.p_des.y(), r.p_des.z());
    for (double L : r.commanded) out.print(",{:.17g}", L);
    out.print(",{:.17g},{:.17g},{:.17g}", r.measured.x(), r.measured.y(), r.measured.z());
    if (rigid) out.print(",{:.17g},{:.17g},{:.17g}", r.rpy.x(), r.rpy.y(), r.rpy.z());
    out.print(",{:.17g}\n", r.sigma);
  }
}

}  // namespace cdpr::studies
