#include "studies/output/gnuplot.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <cstdlib>

namespace cdpr::studies {

bool gnuplot_available() {
  static const bool available = std::system("command -v gnuplot > /dev/null 2>&1") == 0;
  return available;
}

std::string gnuplot_quote(const std::string& text) {
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

bool write_figure(const std::string& dir, const std::string& name, const std::string& script) {
  {
    auto out = fmt::output_file(dir + "/" + name + ".gp");
    out.print("# {}: rendered by `gnuplot {}.gp` in this folder\n", name, name);
    out.print("set terminal pngcairo size 1000,800 noenhanced font \"sans,11\"\n");
    out.print("set output \"{}.png\"\n", name);
    out.print("{}", script);
  }
  if (!gnuplot_available()) return false;
  const std::string command =
      fmt::format("cd {} && gnuplot {} > /dev/null 2>&1", gnuplot_quote(dir), gnuplot_quote(name + ".gp"));
  return std::system(command.c_str()) == 0;
}

}  // namespace cdpr::studies
