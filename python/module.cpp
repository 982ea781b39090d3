// The extension `_cdpr` of the package `cdpr` (python/cdpr/__init__.py.in checks the interpreter,
// then re-exports it): robots, batches of desired poses through the study engine, plan files.
// std::invalid_argument becomes ValueError with the same message (pybind11).
#include "python/bindings.hpp"

PYBIND11_MODULE(_cdpr, m) {
  m.doc() =
      "cdpr: pose errors of cable-driven parallel robots with pulleys and elastic cables.\n\n"
      "Robot: a robot (preset, file or JSON) with its pulleys and cables, editable in place.\n"
      "evaluate(robot, points, ...): the solved pose, error, status and tensions of every row of an\n"
      "(N, 3) array, through the same engine as the command line (TBB threads, the GIL released).\n"
      "run_plan(path, ...): a plan file, as `cdpr run`, its summary as a dict.\n"
      "calibrate(robot, measurements, identify, ...): `cdpr calibrate fit`, its summary as a dict.\n"
      "The model is pinned down in MODEL.md; every number is the one `cdpr point --json` prints.";
  cdpr::python::bind_parameters(m);
  cdpr::python::bind_robot(m);
  cdpr::python::bind_evaluate(m);
  cdpr::python::bind_plan(m);
  cdpr::python::bind_calibration(m);
}
