// cdpr.evaluate: a batch of desired poses through the study engine (the records of
// studies/evaluation), the GIL released while the TBB threads work, returned as NumPy arrays.
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>

#include "core/equilibrium/equilibrium_model.hpp"
#include "engine/engine_options.hpp"
#include "python/bindings.hpp"
#include "studies/evaluation/every_cable_record.hpp"
#include "studies/evaluation/evaluate_points.hpp"
#include "studies/evaluation/rigid_record.hpp"

namespace py = pybind11;
using Points = py::array_t<double, py::array::c_style | py::array::forcecast>;

namespace cdpr::python {

namespace {

// Rows of an (N, 3) array, every coordinate finite, before any work; `what` names it.
std::vector<core::Vec3> desired_poses(const Points& points, const char* what = "points",
                                      const char* meaning = "desired poses in m") {
  if (points.ndim() != 2 || points.shape(1) != 3) {
    std::string shape;
    for (py::ssize_t d = 0; d < points.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(points.shape(d));
    throw std::invalid_argument(fmt::format("{} must be an (N, 3) array of {}, not of shape ({})", what, meaning, shape));
  }
  std::vector<core::Vec3> out;
  const auto a = points.unchecked<2>();
  for (py::ssize_t i = 0; i < points.shape(0); ++i) {
    const core::Vec3 p(a(i, 0), a(i, 1), a(i, 2));
    if (!p.allFinite()) {
      throw std::invalid_argument(fmt::format("{}[{}] = ({}, {}, {}) is not finite", what, i, p.x(), p.y(), p.z()));
    }
    out.push_back(p);
  }
  return out;
}

template <typename T>
py::array_t<T> matrix(std::size_t rows, std::size_t cols) {
  return py::array_t<T>({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(cols)});
}

// The fields every record has, as arrays of N rows.
py::dict point_arrays(const std::vector<studies::PointRecord>& records) {
  const std::size_t n = records.size();
  auto p = matrix<double>(n, 3);
  py::array_t<double> error(static_cast<py::ssize_t>(n)), residual(static_cast<py::ssize_t>(n));
  py::array_t<bool> feasible(static_cast<py::ssize_t>(n));
  py::array_t<int> iterations(static_cast<py::ssize_t>(n));
  py::array_t<std::int32_t> codes(static_cast<py::ssize_t>(n));
  auto pa = p.mutable_unchecked<2>();
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = static_cast<py::ssize_t>(i);
    for (py::ssize_t k = 0; k < 3; ++k) pa(r, k) = records[i].p[k];
    error.mutable_at(r) = records[i].error;
    residual.mutable_at(r) = records[i].residual;
    feasible.mutable_at(r) = records[i].feasible();
    iterations.mutable_at(r) = records[i].iterations;
    codes.mutable_at(r) = static_cast<std::int32_t>(records[i].status);
  }
  py::dict out;
  out["p"] = p;
  out["error"] = error;
  out["feasible"] = feasible;
  // The names indexed by the codes: one NumPy gather, not N Python strings.
  py::list names;
  for (const std::string& name : studies::kPointStatusNames.names()) names.append(name);
  out["status"] = py::module_::import("numpy").attr("array")(names)[codes];
  out["residual"] = residual;
  out["iterations"] = iterations;
  return out;
}

py::dict best3_arrays(const std::vector<studies::PointRecord>& records) {
  py::dict out = point_arrays(records);
  auto tensions = matrix<double>(records.size(), 3);
  auto set = matrix<int>(records.size(), 3);
  auto t = tensions.mutable_unchecked<2>();
  auto s = set.mutable_unchecked<2>();
  for (std::size_t i = 0; i < records.size(); ++i) {
    for (py::ssize_t k = 0; k < 3; ++k) {
      t(static_cast<py::ssize_t>(i), k) = records[i].tensions[k];
      s(static_cast<py::ssize_t>(i), k) = records[i].set[static_cast<std::size_t>(k)] + 1;  // 1-based, 0: none
    }
  }
  out["tensions"] = tensions;
  out["set"] = set;
  return out;
}

py::dict every_cable_arrays(const std::vector<studies::EveryCableRecord>& records, int cables) {
  std::vector<studies::PointRecord> points;
  for (const auto& r : records) points.push_back(r.point);
  py::dict out = point_arrays(points);
  auto tensions = matrix<double>(records.size(), static_cast<std::size_t>(cables));
  auto slack = matrix<bool>(records.size(), static_cast<std::size_t>(cables));
  auto t = tensions.mutable_unchecked<2>();
  auto s = slack.mutable_unchecked<2>();
  for (std::size_t i = 0; i < records.size(); ++i) {
    for (int k = 0; k < cables; ++k) {
      t(static_cast<py::ssize_t>(i), k) = records[i].tensions[static_cast<std::size_t>(k)];
      s(static_cast<py::ssize_t>(i), k) = records[i].point.feasible() && records[i].tensions[static_cast<std::size_t>(k)] <= 0.0;
    }
  }
  out["tensions"] = tensions;
  out["slack"] = slack;
  return out;
}

// A rigid platform's records: those of every cable, and R (N, 3, 3), rpy (N, 3) and
// orientation_error (N,).
py::dict rigid_arrays(const std::vector<studies::RigidRecord>& records, int cables) {
  std::vector<studies::EveryCableRecord> all;
  for (const auto& r : records) all.push_back(r.cables);
  py::dict out = every_cable_arrays(all, cables);
  const auto n = static_cast<py::ssize_t>(records.size());
  py::array_t<double> R({n, py::ssize_t{3}, py::ssize_t{3}});
  auto rpy = matrix<double>(records.size(), 3);
  py::array_t<double> orientation_error(n);
  auto Ra = R.mutable_unchecked<3>();
  auto ra = rpy.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const studies::RigidRecord& r = records[static_cast<std::size_t>(i)];
    const core::Mat3 rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.R.data());
    for (py::ssize_t j = 0; j < 9; ++j) Ra(i, j / 3, j % 3) = rotation(j / 3, j % 3);
    const core::Vec3 angles = core::rpy_from_rotation(rotation);
    for (py::ssize_t k = 0; k < 3; ++k) ra(i, k) = angles[k];
    orientation_error.mutable_at(i) = r.cables.point.orientation_error;
  }
  out["R"] = R;
  out["rpy"] = rpy;
  out["orientation_error"] = orientation_error;
  return out;
}

py::dict evaluate(const core::Robot& robot, const Points& points, const std::optional<Points>& orientations,
                  const core::EvaluationOptions& options, int threads, bool cold_starts) {
  const core::EquilibriumModel model(robot, options);  // the kind, and the combination refused before any work
  const std::vector<core::Vec3> poses = desired_poses(points);
  engine::EngineOptions engine;
  engine.threads = threads;
  engine.warm_starts = !cold_starts;
  engine::validate(engine);
  if (orientations && model.kind() != core::EquilibriumKind::kRigidPlatform) {
    throw std::invalid_argument("orientations apply to a rigid platform; robot \"" + robot.name + "\" is a point mass");
  }
  if (model.kind() == core::EquilibriumKind::kRigidPlatform) {
    const std::vector<core::Vec3> rpy = orientations ? desired_poses(*orientations, "orientations", "(roll, pitch, yaw) in rad")
                                                  : std::vector<core::Vec3>{};
    std::vector<studies::RigidRecord> records;
    {
      py::gil_scoped_release release;
      records = studies::evaluate_rigid(robot, poses, rpy, options, engine);
    }
    return rigid_arrays(records, robot.cable_count());
  }
  if (model.kind() == core::EquilibriumKind::kEveryCable) {
    std::vector<studies::EveryCableRecord> records;
    {
      py::gil_scoped_release release;
      records = studies::evaluate_every_cable_points(robot, poses, options, engine);
    }
    return every_cable_arrays(records, robot.cable_count());
  }
  std::vector<studies::PointRecord> records;
  {
    py::gil_scoped_release release;
    records = studies::evaluate_points(robot, poses, options, engine);
  }
  return best3_arrays(records);
}

// The keywords of evaluate() are the registry's model options; those given (not None)
// override `options`.
core::EvaluationOptions keyword_options(const std::optional<core::EvaluationOptions>& options,
                                        const std::vector<std::pair<const char*, std::optional<ParameterValue>>>& keywords) {
  core::EvaluationOptions out = options.value_or(core::EvaluationOptions{});
  core::Robot unused = core::preset_robot("cdpr4");
  for (const auto& [name, value] : keywords) {
    if (value) set_parameter(name, *value, &unused, &out);
  }
  return out;
}

}  // namespace

void bind_evaluate(py::module_& m) {
  using Keyword = std::optional<ParameterValue>;
  m.def(
      "evaluate",
      [](const core::Robot& robot, const Points& points, const std::optional<Points>& orientations,
         const std::optional<core::EvaluationOptions>& options, const Keyword& cables, int threads,
         const Keyword& exact_dr, const Keyword& rigid, const Keyword& strict, const Keyword& tension_at,
         const Keyword& solver, const Keyword& cable_model, const Keyword& controller, bool cold_starts) {
        return evaluate(robot, points, orientations,
                        keyword_options(options, {{"model.cables", cables},
                                                  {"model.exact_dr", exact_dr},
                                                  {"model.rigid", rigid},
                                                  {"model.strict", strict},
                                                  {"model.tension_check", tension_at},
                                                  {"model.solver", solver},
                                                  {"model.cable", cable_model},
                                                  {"model.controller", controller}}),
                        threads, cold_starts);
      },
      py::arg("robot"), py::arg("points"), py::arg("orientations") = py::none(), py::kw_only(),
      py::arg("options") = py::none(), py::arg("cables") = py::none(),
      py::arg("threads") = 0, py::arg("exact_dr") = py::none(), py::arg("rigid") = py::none(),
      py::arg("strict") = py::none(), py::arg("tension_at") = py::none(), py::arg("solver") = py::none(),
      py::arg("cable_model") = py::none(), py::arg("controller") = py::none(), py::arg("cold_starts") = false,
      R"(Solves every desired pose (row of an (N, 3) array, m) as `cdpr point` does. A row within 0.25 m of
the row before starts from its solution (warm starts, docs/performance.md): the same status, the pose
within 1e-9 m of `cdpr point`'s; cold_starts=True solves every row from its own p_des, with `cdpr
point`'s bits.

Returns a dict of arrays with N rows:
  p (N, 3) solved pose, m; error (N,) |p - p_des|, m; feasible (N,) bool;
  status (N,) str: converged, not_converged, inaccessible, over_tension, slack, outside_frame;
  residual (N,): DEGM_E residual, m (cables="all": force residual, N); iterations (N,);
  cables="best3": tensions (N, 3) N, of the chosen set, and set (N, 3) its cables, 1-based (0: none);
  cables="all": tensions (N, m) N, every cable, 0 when slack, and slack (N, m) bool.
A rigid platform (robot.anchors given) holds on every cable: tensions (N, m) and slack (N, m) as
cables="all", and R (N, 3, 3), rpy (N, 3) roll/pitch/yaw (rad, R = Rz(yaw) Ry(pitch) Rx(roll)) and
orientation_error (N,) rad; orientations: the desired (roll, pitch, yaw) of each point, an (N, 3)
array in rad (default: the options' orientation, level).
A pose outside the frame is a row with status outside_frame, not an error.
options: a cdpr.Options (default: the command line's defaults); the keywords, when given, override it
as the command line's flags do: cables best3|all, exact_dr, rigid, strict (True/False),
tension_at solved|desired, solver newton|paper, cable_model straight|catenary (the catenary reads
robot.cable.linear_mass; its tensions are each cable's largest, at its sheave, and its residual the
force balance's, N). threads: 0 for all cores.
Raises ValueError for an invalid robot, a malformed or non-finite array, an unknown option.)");
}

}  // namespace cdpr::python
