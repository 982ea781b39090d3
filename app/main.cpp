// The `cdpr` executable: a thin shell over cdpr::app::run_cli.
#include <iostream>
#include <string>
#include <vector>

#include "app/run_cli.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return cdpr::app::run_cli(args, std::cout, std::cerr);
}
