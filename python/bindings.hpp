#pragma once
// The parts of the Python module `cdpr` (python/module.cpp), each bound in its own file.

#include <pybind11/pybind11.h>

namespace cdpr::python {

void bind_robot(pybind11::module_& m);     ///< cdpr.Robot, cdpr.Pulley, cdpr.Cable
void bind_evaluate(pybind11::module_& m);  ///< cdpr.evaluate
void bind_plan(pybind11::module_& m);      ///< cdpr.run_plan

}  // namespace cdpr::python
