#include "studies/output/gnuplot.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <atomic>
#include <chrono>

#include <cstdlib>
#include <sstream>

namespace cdpr::studies {

namespace {

// About 9 px a character of sans 11: a longer line overflows the 1000 px canvas, and gnuplot
// centres it anyway, clipping both ends (Fig. 17's title began "DPR4_SR").
constexpr std::size_t kTitleColumns = 95;

// The quoted text of a title wrapped at spaces, each line at most kTitleColumns (a longer
// word stays whole); "\\n" is a line break inside a gnuplot double-quoted string.
std::string wrap_title(const std::string& text) {
  std::string wrapped, line, word;
  std::istringstream words(text);
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > kTitleColumns) {
      wrapped += line + "\\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  return wrapped + line;
}

// Where the double-quoted string opened before `from` closes, past its escapes; npos if not.
std::size_t closing_quote(const std::string& line, std::size_t from) {
  for (std::size_t i = from; i < line.size(); i += line[i] == '\\' ? 2 : 1) {
    if (line[i] == '"') return i;
  }
  return std::string::npos;
}

// Every `set title "..."` and `set multiplot ... title "..."` of a script, wrapped.
std::string wrap_titles(const std::string& script) {
  std::istringstream lines(script);
  std::string out, line;
  while (std::getline(lines, line)) {
    const bool titled = line.rfind("set title ", 0) == 0 || line.rfind("set multiplot ", 0) == 0;
    const std::size_t open = titled ? line.find("title \"") : std::string::npos;
    const std::size_t begin = open + 7, end = open == std::string::npos ? open : closing_quote(line, begin);
    if (end != std::string::npos) line = line.substr(0, begin) + wrap_title(line.substr(begin, end - begin)) + line.substr(end);
    out += line + "\n";
  }
  return out;
}

}  // namespace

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

namespace {
std::atomic<double> rendering_seconds{0.0};  // every figure's gnuplot run, summed (figure_seconds)
}  // namespace

double figure_seconds() { return rendering_seconds.load(); }

bool write_figure(const std::string& dir, const std::string& name, const std::string& script) {
  {
    auto out = fmt::output_file(dir + "/" + name + ".gp");
    out.print("# {}: rendered by `gnuplot {}.gp` in this folder\n", name, name);
    out.print("set terminal pngcairo size 1000,800 noenhanced font \"sans,11\"\n");
    out.print("set output \"{}.png\"\n", name);
    // Keys below the axes, never over the data (a script may still move its own).
    out.print("set key outside bottom center horizontal height 1.5\n");
    out.print("{}", wrap_titles(script));
  }
  if (!gnuplot_available()) return false;
  const std::string command =
      fmt::format("cd {} && gnuplot {} > /dev/null 2>&1", gnuplot_quote(dir), gnuplot_quote(name + ".gp"));
  const auto start = std::chrono::steady_clock::now();
  const bool rendered = std::system(command.c_str()) == 0;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double spent = rendering_seconds.load();
  while (!rendering_seconds.compare_exchange_weak(spent, spent + seconds)) {
  }
  return rendered;
}

}  // namespace cdpr::studies
