// The `cdpr` executable: a thin shell over cdpr::cli::run_cli.
#include <iostream>
#include <string>
#include <vector>

#include "studies/cli/run_cli.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return cdpr::cli::run_cli(args, std::cout, std::cerr);
}
