#include "sensitivity/sweep.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include <tbb/parallel_for.h>

#include "sensitivity/detail/checks.hpp"

#if defined(__SANITIZE_THREAD__)
#define CDPR_SWEEP_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define CDPR_SWEEP_TSAN 1
#endif
#endif
#ifdef CDPR_SWEEP_TSAN
#include <sanitizer/tsan_interface.h>
#endif

namespace cdpr::sensitivity {
namespace {

// TBB hands its tasks over inside libtbb.so, which Debian builds without ThreadSanitizer: the
// loop's own ordering (the caller before every body, every body before the caller goes on) is
// told to TSan here, as engine/thread_hand_over.hpp does for the engine (which sensitivity/
// may not include). Bodies stay unordered among themselves, so a race between two is reported.
// The start is a static address: a body must acquire before it reads anything of the caller's,
// even the loop's captures (TBB's wrapper holds the loop's lambda by reference, on its stack).
char loop_start = 0;
#ifdef CDPR_SWEEP_TSAN
void happens_before(char* at) { __tsan_release(at); }
void happens_after(char* at) { __tsan_acquire(at); }
#else
void happens_before(char*) {}
void happens_after(char*) {}
#endif

// Calls Mark(at) when it goes out of scope, an exception's way out included: a body that
// throws ends the loop, and TBB rethrows in the caller, past the calls written after the body.
template <void (*Mark)(char*)>
class OnExit {
 public:
  explicit OnExit(char* at) : at_(at) {}
  ~OnExit() { Mark(at_); }
  OnExit(const OnExit&) = delete;
  OnExit& operator=(const OnExit&) = delete;

 private:
  char* at_;
};

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

void check_callables(const char* function, bool has_response, const ParallelFor& parallel_for) {
  if (!has_response) {
    throw std::invalid_argument(std::string(function) + ": the response function is empty");
  }
  if (!parallel_for) {
    throw std::invalid_argument(std::string(function) + ": the parallel evaluator is empty");
  }
}

}  // namespace

ParallelFor tbb_parallel_for() {
  return [](std::size_t count, const std::function<void(std::size_t)>& body) {
    char end = 0;
    const OnExit<happens_after> joined(&end);  // also when TBB rethrows a body's exception here
    const auto each = [&](std::size_t i) {
      happens_after(&loop_start);
      const OnExit<happens_before> ended(&end);  // also when body(i) throws
      body(i);
    };
    happens_before(&loop_start);  // after `each` is built: TBB's wrapper reads it in the workers
    tbb::parallel_for(std::size_t{0}, count, each);
  };
}

ParallelFor serial_for() {
  return [](std::size_t count, const std::function<void(std::size_t)>& body) {
    for (std::size_t i = 0; i < count; ++i) body(i);
  };
}

Grid1D::Grid1D(std::vector<double> values) : values_(std::move(values)) {
  detail::check_strictly_increasing("Grid1D: grid", values_);
}

Grid1D Grid1D::linspace(double lo, double hi, std::size_t n) {
  if (n < 2) {
    throw std::invalid_argument("linspace: n = " + std::to_string(n) + " must be at least 2");
  }
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
    throw std::invalid_argument("linspace: lo = " + detail::format(lo) +
                                " must be below hi = " + detail::format(hi) +
                                " and both must be finite");
  }
  std::vector<double> values(n);
  const auto last = static_cast<double>(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    values[i] = lo + (hi - lo) * static_cast<double>(i) / last;
  }
  values[n - 1] = hi;
  return Grid1D(std::move(values));
}

Sweep1D sweep_1d(const Grid1D& x, const std::function<double(double)>& response,
                 const ParallelFor& parallel_for) {
  check_callables("sweep_1d", static_cast<bool>(response), parallel_for);
  Sweep1D sweep;
  sweep.x = x.values();
  sweep.values = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(x.size()), kNan);
  double* out = sweep.values.data();
  parallel_for(x.size(), [&](std::size_t i) {
    const double v = response(x[i]);
    out[i] = std::isfinite(v) ? v : kNan;
  });
  for (Eigen::Index i = 0; i < sweep.values.size(); ++i) {
    if (std::isnan(sweep.values(i))) ++sweep.failed;
  }
  return sweep;
}

Map2D sweep_2d(const Grid1D& x, const Grid1D& y,
               const std::function<double(double, double)>& response,
               const CellPredicate& admissible, const ParallelFor& parallel_for) {
  check_callables("sweep_2d", static_cast<bool>(response), parallel_for);
  Map2D map;
  map.x = x.values();
  map.y = y.values();
  const auto rows = static_cast<Eigen::Index>(x.size());
  const auto cols = static_cast<Eigen::Index>(y.size());
  map.values = Eigen::MatrixXd::Constant(rows, cols, kNan);

  // Admissible cells, listed on the calling thread so the predicate need not be thread safe.
  std::vector<Eigen::Index> cells;  // column-major indices into values
  cells.reserve(x.size() * y.size());
  for (std::size_t j = 0; j < y.size(); ++j) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!admissible || admissible(map.x[i], map.y[j])) {
        cells.push_back(static_cast<Eigen::Index>(i) + rows * static_cast<Eigen::Index>(j));
      }
    }
  }
  map.not_evaluated = x.size() * y.size() - cells.size();

  double* out = map.values.data();
  parallel_for(cells.size(), [&](std::size_t k) {
    const Eigen::Index cell = cells[k];
    const double v = response(map.x[static_cast<std::size_t>(cell % rows)],
                              map.y[static_cast<std::size_t>(cell / rows)]);
    out[cell] = std::isfinite(v) ? v : kNan;
  });
  for (const Eigen::Index cell : cells) {
    if (std::isnan(out[cell])) ++map.failed;
  }
  return map;
}

}  // namespace cdpr::sensitivity
