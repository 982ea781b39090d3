// The `cdpr` executable: a thin shell over cdpr::app::run_cli.
#include <glog/logging.h>

#include <iostream>
#include <string>
#include <vector>

#include "app/run_cli.hpp"

int main(int argc, char** argv) {
  // Ceres' solvers log their numerical warnings (a BFGS update that fails, then is reset)
  // through glog; the commands report each solve's status themselves.
  google::InitGoogleLogging(argv[0]);
  FLAGS_logtostderr = true;
  FLAGS_minloglevel = google::GLOG_ERROR;
  const std::vector<std::string> args(argv + 1, argv + argc);
  return cdpr::app::run_cli(args, std::cout, std::cerr);
}
