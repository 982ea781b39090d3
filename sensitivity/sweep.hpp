#pragma once

#include <cstddef>
#include <functional>
#include <vector>

#include <Eigen/Core>

namespace cdpr::sensitivity {

/// Runs body(i) once for every i in [0, count), in any order and on any thread.
/// A sweep's body writes only its own result slot, so every implementation gives bitwise
/// identical results. Exceptions thrown by body propagate to the caller.
using ParallelFor =
    std::function<void(std::size_t count, const std::function<void(std::size_t)>& body)>;

/// ParallelFor over tbb::parallel_for; honours tbb::global_control's thread limit.
ParallelFor tbb_parallel_for();

/// ParallelFor that runs body(0), body(1), ... on the calling thread.
ParallelFor serial_for();

/// Which cells (x, y) of a two-parameter sweep are admissible, e.g. h >= r_p.
/// An empty predicate admits every cell.
using CellPredicate = std::function<bool(double x, double y)>;

/// The values taken by one swept parameter: finite and strictly increasing.
class Grid1D {
 public:
  /// A grid of explicit values.
  /// @throws std::invalid_argument if `values` is empty, holds a non-finite value or is
  ///         not strictly increasing.
  explicit Grid1D(std::vector<double> values);

  /// n evenly spaced values from lo to hi, both included (the last is exactly hi).
  /// @throws std::invalid_argument unless n >= 2, lo and hi are finite and lo < hi.
  static Grid1D linspace(double lo, double hi, std::size_t n);

  const std::vector<double>& values() const { return values_; }
  std::size_t size() const { return values_.size(); }
  double operator[](std::size_t i) const { return values_[i]; }
  double front() const { return values_.front(); }
  double back() const { return values_.back(); }

 private:
  std::vector<double> values_;
};

/// A one-parameter sweep: values(i) = f(x[i]), NaN where the response failed.
struct Sweep1D {
  std::vector<double> x;
  Eigen::VectorXd values;
  std::size_t failed = 0;  ///< points whose response was not finite
};

/// A two-parameter sweep: values(i, j) = g(x[i], y[j]) (rows follow x, columns follow y).
/// Cells outside the admissible set are not evaluated and hold NaN; so do cells whose
/// response was not finite (a failed point).
struct Map2D {
  std::vector<double> x;
  std::vector<double> y;
  Eigen::MatrixXd values;
  std::size_t not_evaluated = 0;  ///< cells outside the admissible set
  std::size_t failed = 0;         ///< admissible cells whose response was not finite
};

/// Evaluates `response` at every grid value. A response reports a failed point by
/// returning a non-finite value (stored as NaN and counted in `failed`); it must be safe
/// to call concurrently from several threads.
/// @throws std::invalid_argument if `response` or `parallel_for` is empty.
Sweep1D sweep_1d(const Grid1D& x, const std::function<double(double)>& response,
                 const ParallelFor& parallel_for = tbb_parallel_for());

/// Evaluates `response` at every admissible cell of the grid x by y (see sweep_1d for
/// failed points and thread safety). The predicate is called on the calling thread.
/// Example: the triangle h >= r_p over r_p in [35, 98] and h in [100, 150] mm:
/// @code
///   const Map2D map = sweep_2d(Grid1D::linspace(35, 98, 64), Grid1D::linspace(100, 150, 51),
///                              global_index, [](double r_p, double h) { return h >= r_p; });
/// @endcode
/// @throws std::invalid_argument if `response` or `parallel_for` is empty.
Map2D sweep_2d(const Grid1D& x, const Grid1D& y,
               const std::function<double(double, double)>& response,
               const CellPredicate& admissible = {},
               const ParallelFor& parallel_for = tbb_parallel_for());

}  // namespace cdpr::sensitivity
