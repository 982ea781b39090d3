#include "studies/output/gnuplot.hpp"

#include <fmt/format.h>
#include <fmt/os.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

extern char** environ;  // posix_spawnp passes the process's environment to gnuplot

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

// gnuplot NAME.gp in DIR, its output discarded. posix_spawn rather than std::system: system()
// ignores SIGINT in the whole process while its child runs, and the figure thread runs beside
// the study, whose Ctrl-C must still stop it.
void render(const std::string& dir, const std::string& name) {
  const auto start = std::chrono::steady_clock::now();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  const std::string script = name + ".gp";
  char* argv[] = {const_cast<char*>("gnuplot"), const_cast<char*>(script.c_str()), nullptr};
  pid_t child = 0;
  if (posix_spawnp(&child, "gnuplot", &actions, nullptr, argv, environ) == 0) {
    int status = 0;
    while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
    }
  }  // a figure that fails leaves its script for the user to run
  posix_spawn_file_actions_destroy(&actions);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double spent = rendering_seconds.load();
  while (!rendering_seconds.compare_exchange_weak(spent, spent + seconds)) {
  }
}

// One thread renders the queued figures in order (gnuplot is single-threaded, and one at a time
// leaves the cores to the study); it ends when the queue is empty and the next figure starts
// another. A process forked while it ran (Python's multiprocessing) starts afresh.
class FigureQueue {
 public:
  ~FigureQueue() {
    wait();
    const std::lock_guard<std::mutex> lock(mutex_);
    join_finished();
  }

  void submit(std::string dir, std::string name) {
    const std::lock_guard<std::mutex> lock(mutex_);
    forget_parent();
    jobs_.emplace_back(std::move(dir), std::move(name));
    if (running_) return;
    join_finished();
    running_ = true;
    owner_ = getpid();
    worker_ = std::make_unique<std::thread>([this] { work(); });
  }

  void wait() {
    std::unique_lock<std::mutex> lock(mutex_);
    forget_parent();
    idle_.wait(lock, [this] { return !running_; });
  }

 private:
  void work() {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!jobs_.empty()) {
      const auto [dir, name] = jobs_.front();
      jobs_.pop_front();
      lock.unlock();
      render(dir, name);
      lock.lock();
    }
    running_ = false;
    idle_.notify_all();
  }

  // The worker has returned (running_ is false under the lock): join it.
  void join_finished() {
    if (worker_ && worker_->joinable()) worker_->join();
    worker_.reset();
  }

  // In a child forked from the process that ran the worker, that thread does not exist: drop it
  // (its handle is leaked, never joined) with the parent's queue.
  void forget_parent() {
    if (!worker_ || owner_ == getpid()) return;
    (void)worker_.release();
    jobs_.clear();
    running_ = false;
  }

  std::mutex mutex_;
  std::condition_variable idle_;
  std::deque<std::pair<std::string, std::string>> jobs_;
  bool running_ = false;
  pid_t owner_ = 0;
  std::unique_ptr<std::thread> worker_;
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
