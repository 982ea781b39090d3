#pragma once
// The parts of the Python module `cdpr` (python/module.cpp), each bound in its own file.

#include <pybind11/pybind11.h>

#include <string>
#include <variant>

#include "core/three_cable/point_evaluation.hpp"

namespace cdpr::python {

/// A parameter's value from Python: True/False for the on/off switches, a number, or a label.
using ParameterValue = std::variant<double, bool, std::string>;  // in the order pybind11 tries them

/// Sets registry parameter `name` (core/model/parameters.hpp). @throws std::invalid_argument.
void set_parameter(const std::string& name, const ParameterValue& value, core::Robot* robot,
                   core::EvaluationOptions* options);

void bind_robot(pybind11::module_& m);     ///< cdpr.Robot, cdpr.Pulley, cdpr.Cable
void bind_evaluate(pybind11::module_& m);  ///< cdpr.evaluate
void bind_plan(pybind11::module_& m);      ///< cdpr.run_plan
void bind_calibration(pybind11::module_& m);  ///< cdpr.calibrate
void bind_parameters(pybind11::module_& m);  ///< cdpr.Options, cdpr.parameters, cdpr.model_json
/// Robot.set(name, value).
void bind_robot_setter(pybind11::class_<core::Robot>& robot);

}  // namespace cdpr::python
