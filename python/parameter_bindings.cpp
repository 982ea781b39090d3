// The parameter registry from Python (core/model/parameters.hpp): cdpr.parameters() lists it,
// Robot.set(name, value) and Options.set(name, value) go through it exactly as a command-line
// flag or a plan factor of the same name does, and cdpr.model_json shows the canonical model.
#include <fmt/format.h>
#include <pybind11/stl.h>

#include <variant>

#include "core/model/model_serialisation.hpp"
#include "core/model/parameters.hpp"
#include "python/bindings.hpp"

namespace py = pybind11;

namespace cdpr::python {

void set_parameter(const std::string& name, const ParameterValue& value, core::Robot* robot,
                   core::EvaluationOptions* options) {
  const core::Parameter parameter(name, robot->cable_count());
  if (const bool* on = std::get_if<bool>(&value)) {
    parameter.apply(std::string(*on ? "on" : "off"), robot, options);
  } else if (const double* number = std::get_if<double>(&value)) {
    parameter.apply(*number, robot, options);
  } else {
    parameter.apply(std::get<std::string>(value), robot, options);
  }
}

namespace {

void set_robot_parameter(core::Robot& robot, const std::string& name, const ParameterValue& value) {
  core::EvaluationOptions unused;
  if (core::Parameter(name, robot.cable_count()).entry().option()) {
    throw std::invalid_argument(fmt::format("{} is a model option, not a robot parameter: set it on a cdpr.Options", name));
  }
  set_parameter(name, value, &robot, &unused);
}

void set_option(core::EvaluationOptions& options, const std::string& name, const ParameterValue& value) {
  core::Robot unused = core::preset_robot("cdpr4");
  if (!core::Parameter(name, unused.cable_count()).entry().option()) {
    throw std::invalid_argument(fmt::format("{} is a robot parameter, not a model option: set it on the cdpr.Robot", name));
  }
  set_parameter(name, value, &unused, &options);
}

py::list registry_list() {
  py::list out;
  for (const core::ParameterEntry& e : core::parameter_registry()) {
    py::dict d;
    d["name"] = e.pattern;
    d["unit"] = e.unit;
    d["labels"] = e.labels;
    d["flag"] = e.flag;
    d["help"] = e.help;
    d["option"] = e.option();
    out.append(d);
  }
  return out;
}

}  // namespace

void bind_parameters(py::module_& m) {
  py::class_<core::EvaluationOptions>(m, "Options",
                                      "The model options (the command line's --strict, --cables, ...), set by name.")
      .def(py::init<>())
      .def("set", &set_option, py::arg("name"), py::arg("value"),
           "Sets a model option of the registry (cdpr.parameters()), e.g. set(\"model.strict\", True) or "
           "set(\"model.cables\", \"all\"), as the flag or plan parameter of that name does.")
      .def("to_json", &core::options_to_json, "Every option, as JSON text.")
      .def("__repr__", [](const core::EvaluationOptions& o) { return "Options(" + core::options_to_json(o) + ")"; });
  m.def("parameters", &registry_list,
        "Every parameter of the registry: name (pattern, [i] a 1-based cable), unit, labels, flag, help, and option "
        "(True for the model options of cdpr.Options, False for the robot's).");
  m.def("model_json", &core::canonical_model, py::arg("robot"), py::arg("options") = core::EvaluationOptions(),
        "The robot and options as the canonical JSON text of summary.json's \"model\" block and the checkpoint keys.");
}

void bind_robot_setter(py::class_<core::Robot>& robot) {
  robot.def("set", &set_robot_parameter, py::arg("name"), py::arg("value"),
            "Sets a robot parameter of the registry (cdpr.parameters()) in place, e.g. set(\"pulley.joint\", \"none\") "
            "(which zeroes h and r_p) or set(\"cable.young_modulus[2]\", 90e9), as the flag or plan parameter of that "
            "name does. Raises ValueError for an unknown name, naming the nearest.");
}

}  // namespace cdpr::python
