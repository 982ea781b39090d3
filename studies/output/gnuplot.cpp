#include "studies/output/gnuplot.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>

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

void render(const std::string& dir, const std::string& name) {
  const std::string command =
      fmt::format("cd {} && gnuplot {} > /dev/null 2>&1", gnuplot_quote(dir), gnuplot_quote(name + ".gp"));
  const auto start = std::chrono::steady_clock::now();
  (void)std::system(command.c_str());  // a figure that fails leaves its script for the user to run
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double spent = rendering_seconds.load();
  while (!rendering_seconds.compare_exchange_weak(spent, spent + seconds)) {
  }
}

// One thread renders the queued figures in order; gnuplot is single-threaded, and one at a time
// leaves the cores to the study.
class FigureQueue {
 public:
  ~FigureQueue() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    if (worker_.joinable()) worker_.join();
  }

  void submit(std::string dir, std::string name) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      jobs_.emplace_back(std::move(dir), std::move(name));
      if (!worker_.joinable()) worker_ = std::thread([this] { work(); });
    }
    wake_.notify_all();
  }

  void wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    idle_.wait(lock, [this] { return jobs_.empty() && !busy_; });
  }

 private:
  void work() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      wake_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
      if (jobs_.empty()) return;  // stopping, nothing left
      const auto [dir, name] = jobs_.front();
      jobs_.pop_front();
      busy_ = true;
      lock.unlock();
      render(dir, name);
      lock.lock();
      busy_ = false;
      if (jobs_.empty()) idle_.notify_all();
    }
  }

  std::mutex mutex_;
  std::condition_variable wake_, idle_;
  std::deque<std::pair<std::string, std::string>> jobs_;
  bool busy_ = false, stop_ = false;
  std::thread worker_;
};

FigureQueue& figure_queue() {
  static FigureQueue queue;
  return queue;
}

}  // namespace

double figure_seconds() { return rendering_seconds.load(); }

void wait_for_figures() { figure_queue().wait(); }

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
  figure_queue().submit(dir, name);
  return true;
}

}  // namespace cdpr::studies
