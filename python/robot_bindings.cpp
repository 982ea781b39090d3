// cdpr.Robot, cdpr.Pulley, cdpr.Cable: core::Robot and its parts, edited in place from Python
// (robot.pulley.joint = "dr" changes the robot), positions as (m, 3) NumPy arrays.
#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/robot/caspr_import.hpp"
#include "core/robot/robot.hpp"
#include "core/robot/robot_file.hpp"
#include "python/bindings.hpp"

namespace py = pybind11;

namespace cdpr::python {

namespace {

py::array_t<double> positions_array(const std::vector<core::Vec3>& positions) {
  py::array_t<double> out({static_cast<py::ssize_t>(positions.size()), py::ssize_t{3}});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < positions.size(); ++i) {
    for (py::ssize_t k = 0; k < 3; ++k) a(static_cast<py::ssize_t>(i), k) = positions[i][k];
  }
  return out;
}

std::vector<core::Vec3> positions_from(const py::array_t<double, py::array::c_style | py::array::forcecast>& array,
                                       const char* what) {
  if (array.ndim() != 2 || array.shape(1) != 3) {
    throw std::invalid_argument(fmt::format("{} must be an (m, 3) array of positions in m", what));
  }
  std::vector<core::Vec3> out;
  const auto a = array.unchecked<2>();
  for (py::ssize_t i = 0; i < array.shape(0); ++i) out.emplace_back(a(i, 0), a(i, 1), a(i, 2));
  return out;
}

// robot.pulley and robot.cable are views of the robot: their setters go through the
// parameter registry (robot.pulley.joint = "none" zeroes h and r_p, as --joint none does).
struct PulleyView {
  core::Robot* robot;
};
struct CableView {
  core::Robot* robot;
};

void set_on(core::Robot* robot, const std::string& name, const ParameterValue& value) {
  core::EvaluationOptions unused;
  set_parameter(name, value, robot, &unused);
}

void bind_pulley(py::module_& m) {
  py::class_<PulleyView>(m, "Pulley", "The pulley design shared by every cable (MODEL.md §3), a view of its robot.")
      .def_property(
          "joint", [](const PulleyView& p) { return core::to_string(p.robot->pulley.joint); },
          [](PulleyView& p, const std::string& joint) { set_on(p.robot, "pulley.joint", joint); },
          "\"none\" (the standard model: h = r_p = 0), \"sr\" (swivel) or \"dr\" (universal joint)")
      .def_property(
          "lever_arm", [](const PulleyView& p) { return p.robot->pulley.lever_arm; },
          [](PulleyView& p, double h) { set_on(p.robot, "pulley.lever_arm", h); }, "h, m")
      .def_property(
          "radius", [](const PulleyView& p) { return p.robot->pulley.radius; },
          [](PulleyView& p, double r) { set_on(p.robot, "pulley.radius", r); }, "r_p, m")
      .def("__repr__", [](const PulleyView& v) {
        const core::PulleyDesign& p = v.robot->pulley;
        return fmt::format("Pulley(joint='{}', lever_arm={}, radius={})", core::to_string(p.joint), p.lever_arm, p.radius);
      });
}

void bind_cable(py::module_& m) {
  py::class_<CableView>(m, "Cable", "The cables' material and limits (MODEL.md §1), a view of its robot.")
      .def_property(
          "young_modulus", [](const CableView& c) { return c.robot->cable.young_modulus; },
          [](CableView& c, double e) { set_on(c.robot, "cable.young_modulus", e); },
          "E of every cable, Pa (setting it replaces the per-cable values)")
      .def_property(
          "diameter", [](const CableView& c) { return c.robot->cable.diameter; },
          [](CableView& c, double d) { set_on(c.robot, "cable.diameter", d); }, "d_c, m")
      .def_property(
          "max_tension", [](const CableView& c) { return c.robot->cable.max_tension; },
          [](CableView& c, double t) { set_on(c.robot, "cable.max_tension", t); }, "T_a, N")
      .def_property(
          "linear_mass", [](const CableView& c) { return c.robot->cable.linear_mass; },
          [](CableView& c, double m) { set_on(c.robot, "cable.linear_mass", m); },
          "mass per metre of unstretched cable, kg/m (read by cable_model=\"catenary\")")
      .def_property(
          "law_e2", [](const CableView& c) { return c.robot->cable.law_e2; },
          [](CableView& c, double e) { set_on(c.robot, "cable.law_e2", e); },
          "the cable law's quadratic modulus E2, Pa: t = S (E e + E2 e^2 + E3 e^3) (MODEL.md §10; 0: linear)")
      .def_property(
          "law_e3", [](const CableView& c) { return c.robot->cable.law_e3; },
          [](CableView& c, double e) { set_on(c.robot, "cable.law_e3", e); }, "the cable law's cubic modulus E3, Pa")
      .def_property_readonly("area", [](const CableView& c) { return c.robot->cable.area(); },
                             "cross-section S = pi d_c^2 / 4, m^2")
      .def("__repr__", [](const CableView& v) {
        const core::CableSpec& c = v.robot->cable;
        return fmt::format("Cable(young_modulus={}, diameter={}, max_tension={}, linear_mass={})", c.young_modulus, c.diameter,
                           c.max_tension, c.linear_mass);
      });
}

core::Vec3 axis_from(const std::vector<double>& v, const char* name) {
  if (v.size() != 3) throw std::invalid_argument(fmt::format("{} takes three numbers, got {}", name, v.size()));
  const core::Vec3 a(v[0], v[1], v[2]);
  if (!(a.norm() > 0.0)) throw std::invalid_argument(fmt::format("{} must not be zero", name));
  return a.normalized();
}

core::Robot from_caspr(const std::string& bodies, const std::string& cables, const std::string& cable_set,
                       const std::string& joint, double h, double rp, const std::vector<double>& axis,
                       const std::optional<std::vector<double>>& lower_axis, double dead_length, double E, double diameter) {
  core::CasprImportOptions o;
  o.cable_set = cable_set;
  o.pulley.joint = core::parse_joint(joint);
  o.pulley.lever_arm = core::has_dimensions(o.pulley.joint) ? h : 0.0;
  o.pulley.radius = core::has_dimensions(o.pulley.joint) ? rp : 0.0;
  o.axis = axis_from(axis, "axis");
  if (lower_axis) o.lower_axis = axis_from(*lower_axis, "lower_axis");
  o.dead_length = dead_length;
  o.young_modulus = E;
  o.diameter = diameter;
  return core::import_caspr_files(bodies, cables, o);
}

// Where a robot comes from: a preset, a robot file or its text, CASPR's model files.
void bind_robot_sources(py::class_<core::Robot>* robot) {
  robot->def_static("preset", &core::preset_robot, py::arg("name"), "The paper's robot \"cdpr3\" or \"cdpr4\" (MODEL.md §1).")
      .def_static("from_file", &core::load_robot_file, py::arg("path"), "A robot file (JSON, docs: core/robot/robot_file.hpp).")
      .def_static(
          "from_json", [](const std::string& text) { return core::parse_robot_json(text, "<json>"); }, py::arg("text"),
          "A robot from the text of a robot file.")
      .def_static("from_caspr", &from_caspr, py::arg("bodies"), py::arg("cables"), py::kw_only(), py::arg("cable_set") = "",
                  py::arg("joint") = "sr", py::arg("h") = 0.100, py::arg("rp") = 0.0665,
                  py::arg("axis") = std::vector<double>{0.0, 0.0, 1.0}, py::arg("lower_axis") = py::none(),
                  py::arg("dead_length") = 1.0, py::arg("E") = 110e9, py::arg("diameter") = 0.006,
                  "A single-body spatial model of CASPR's library, as `cdpr import caspr` (docs/robots.md).");
}

}  // namespace

void bind_robot(py::module_& m) {
  bind_pulley(m);
  bind_cable(m);
  py::class_<core::Robot> robot(m, "Robot",
                          "A suspended CDPR with a point-mass platform: pulleys A_i, winches C_i, mass, cable, "
                          "pulley design. Edit it in place; evaluate() validates it first.");
  bind_robot_sources(&robot);
  robot.def("to_json", &core::robot_to_json, "The robot as a robot file (JSON text).")
      .def("validate", static_cast<void (*)(const core::Robot&)>(&core::validate),
           "Raises ValueError naming the first value outside its limits.")
      .def("copy", [](const core::Robot& r) { return core::Robot(r); }, "An independent copy.")
      .def_readwrite("name", &core::Robot::name)
      .def_property(
          "pulleys", [](const core::Robot& r) { return positions_array(r.pulleys); },
          [](core::Robot& r, const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
            r.pulleys = positions_from(a, "pulleys");
          },
          "A_i, an (m, 3) array, m (a copy: assign a whole array to change it)")
      .def_property(
          "winches", [](const core::Robot& r) { return positions_array(r.winches); },
          [](core::Robot& r, const py::array_t<double, py::array::c_style | py::array::forcecast>& a) {
            r.winches = positions_from(a, "winches");
          },
          "C_i, an (m, 3) array, m (a copy: assign a whole array to change it)")
      .def_property(
          "platform_mass", [](const core::Robot& r) { return r.platform_mass; },
          [](core::Robot& r, double m) { set_on(&r, "platform_mass", m); }, "M, kg")
      .def_property(
          "gravity", [](const core::Robot& r) { return r.gravity; }, [](core::Robot& r, double g) { set_on(&r, "gravity", g); },
          "g, m/s^2")
      .def_property_readonly(
          "cable", [](core::Robot& r) { return CableView{&r}; }, py::keep_alive<0, 1>(),
          "the cables' material (Cable), a view: edit it in place")
      .def_readonly("cable_young_modulus", &core::Robot::cable_young_modulus,
                    "each cable's own E, Pa (empty: cable.young_modulus for all); set one with "
                    "robot.set(\"cable.young_modulus[i]\", E)")
      .def_property_readonly(
          "pulley", [](core::Robot& r) { return PulleyView{&r}; }, py::keep_alive<0, 1>(),
          "the pulley design (Pulley), a view: edit it in place")
      .def_property_readonly("cable_count", &core::Robot::cable_count)
      .def_property_readonly(
          "axes", [](const core::Robot& r) {
            std::vector<core::Vec3> axes;
            for (int i = 0; i < r.cable_count(); ++i) axes.push_back(r.axis(i));
            return positions_array(axes);
          },
          "a_i, each pulley's swivel axis, an (m, 3) array (MODEL.md §11)")
      .def("__repr__", [](const core::Robot& r) {
        return fmt::format("Robot('{}': {} cables, {} pulleys h = {} m, r_p = {} m, M = {} kg)", r.name, r.cable_count(),
                           core::to_string(r.pulley.joint), r.pulley.lever_arm, r.pulley.radius, r.platform_mass);
      });
  bind_robot_setter(robot);
}

}  // namespace cdpr::python
