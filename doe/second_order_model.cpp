#include "doe/second_order_model.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <vector>

#include "doe/distributions.hpp"

namespace cdpr::doe {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int term_count(int k) { return 1 + 2 * k + k * (k - 1) / 2; }

// The model's row of a run: 1, x_i, x_i^2, x_i x_j (i < j).
Eigen::RowVectorXd model_row(const Eigen::VectorXd& x) {
  const int k = static_cast<int>(x.size());
  Eigen::RowVectorXd row(term_count(k));
  int c = 0;
  row[c++] = 1.0;
  for (int i = 0; i < k; ++i) row[c++] = x[i];
  for (int i = 0; i < k; ++i) row[c++] = x[i] * x[i];
  for (int i = 0; i < k; ++i) {
    for (int j = i + 1; j < k; ++j) row[c++] = x[i] * x[j];
  }
  return row;
}

std::vector<std::string> term_labels(const std::vector<std::string>& f) {
  std::vector<std::string> out{"(Intercept)"};
  for (const std::string& name : f) out.push_back(name);
  for (const std::string& name : f) out.push_back(name + "^2");
  for (std::size_t i = 0; i < f.size(); ++i) {
    for (std::size_t j = i + 1; j < f.size(); ++j) out.push_back(f[i] + ":" + f[j]);
  }
  return out;
}

AnovaRow row(const std::string& source, double ss, int df) {
  return {source, ss, df, df > 0 ? ss / df : kNaN, kNaN, kNaN};
}

// F and p of `of` against `error`.
void f_test(AnovaRow* of, const AnovaRow& error) {
  if (of->degrees_of_freedom <= 0 || error.degrees_of_freedom <= 0 || !(error.mean_square > 0.0)) return;
  of->f_value = of->mean_square / error.mean_square;
  of->p_value = f_survival(of->f_value, of->degrees_of_freedom, error.degrees_of_freedom);
}

// Pure error: the spread of the runs within each group of identical coded runs.
AnovaRow pure_error_of(const Eigen::MatrixXd& coded, const Eigen::VectorXd& y) {
  std::map<std::vector<double>, std::vector<double>> groups;
  for (Eigen::Index r = 0; r < coded.rows(); ++r) {
    std::vector<double> run(static_cast<std::size_t>(coded.cols()));
    for (Eigen::Index c = 0; c < coded.cols(); ++c) run[static_cast<std::size_t>(c)] = coded(r, c);
    groups[run].push_back(y[r]);
  }
  double ss = 0.0;
  int df = 0;
  for (const auto& [run, values] : groups) {
    double mean = 0.0;
    for (const double v : values) mean += v / static_cast<double>(values.size());
    for (const double v : values) ss += (v - mean) * (v - mean);
    df += static_cast<int>(values.size()) - 1;
  }
  return row("pure error", ss, df);
}

void require_enough_runs(const Eigen::MatrixXd& coded) {
  const int k = static_cast<int>(coded.cols());
  if (coded.rows() < term_count(k)) {
    throw std::invalid_argument("a second-order model of " + std::to_string(k) + " factors has " +
                                std::to_string(term_count(k)) + " terms: " + std::to_string(coded.rows()) +
                                " runs cannot estimate it");
  }
}

// The model's matrix of the runs (one model_row each).
Eigen::MatrixXd model_matrix(const Eigen::MatrixXd& coded) {
  Eigen::MatrixXd X(coded.rows(), term_count(static_cast<int>(coded.cols())));
  for (Eigen::Index r = 0; r < coded.rows(); ++r) X.row(r) = model_row(coded.row(r).transpose());
  return X;
}

// The QR of X, refused when the runs cannot estimate every term.
Eigen::ColPivHouseholderQR<Eigen::MatrixXd> full_rank_qr(const Eigen::MatrixXd& X) {
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  if (qr.rank() == X.cols()) return qr;
  throw std::invalid_argument(
      "the runs cannot estimate every term of the second-order model (rank " + std::to_string(qr.rank()) + " of " +
      std::to_string(X.cols()) + "): every factor needs three levels or more, and a design whose runs all lie on one "
      "sphere around the centre (a rotatable or inscribed central composite of 2 or 4 factors, a Box-Behnken design) "
      "needs centre points");
}

void require_fit_input(const Eigen::MatrixXd& coded, const Eigen::VectorXd& y, const std::vector<std::string>& factors) {
  const int k = static_cast<int>(coded.cols());
  if (static_cast<int>(factors.size()) != k || k < 1) {
    throw std::invalid_argument("fit_second_order: " + std::to_string(factors.size()) + " names for " + std::to_string(k) +
                                " factors");
  }
  if (y.size() != coded.rows()) throw std::invalid_argument("fit_second_order: one response per run");
  require_enough_runs(coded);
  if (!y.allFinite() || !coded.allFinite()) throw std::invalid_argument("fit_second_order: a response or level is not finite");
}

void set_anova(const Eigen::MatrixXd& coded, const Eigen::VectorXd& y, SecondOrderFit* fit) {
  const int n = static_cast<int>(y.size()), p = term_count(fit->k());
  const double sse = fit->residuals.squaredNorm(), sst = (y.array() - y.mean()).square().sum();
  fit->residual = row("residual", sse, n - p);
  fit->total = row("total", sst, n - 1);
  fit->regression = row("regression", sst - sse, p - 1);
  fit->pure_error = pure_error_of(coded, y);
  fit->lack_of_fit = row("lack of fit", std::max(0.0, sse - fit->pure_error.sum_of_squares),
                         n - p - fit->pure_error.degrees_of_freedom);
  f_test(&fit->regression, fit->residual);
  f_test(&fit->lack_of_fit, fit->pure_error);
  fit->r_squared = sst > 0.0 ? 1.0 - sse / sst : kNaN;
  fit->adjusted_r_squared = n - p > 0 && sst > 0.0 ? 1.0 - (sse / (n - p)) / (sst / (n - 1)) : kNaN;
  fit->sigma = n - p > 0 ? std::sqrt(sse / (n - p)) : kNaN;
}

}  // namespace

void require_second_order_design(const Eigen::MatrixXd& coded) {
  require_enough_runs(coded);
  full_rank_qr(model_matrix(coded));
}

Eigen::VectorXd SecondOrderFit::linear() const { return coefficients.segment(1, k()); }

Eigen::MatrixXd SecondOrderFit::quadratic() const {
  const int n = k();
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, n);
  int c = 1 + 2 * n;
  for (int i = 0; i < n; ++i) B(i, i) = coefficients[1 + n + i];
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) B(i, j) = B(j, i) = coefficients[c++] / 2.0;
  }
  return B;
}

double SecondOrderFit::predict(const Eigen::VectorXd& x) const { return model_row(x).dot(coefficients); }

SecondOrderFit fit_second_order(const Eigen::MatrixXd& coded, const Eigen::VectorXd& y, const std::vector<std::string>& factors) {
  require_fit_input(coded, y, factors);
  const Eigen::MatrixXd X = model_matrix(coded);
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr = full_rank_qr(X);
  SecondOrderFit fit;
  fit.factors = factors;
  fit.terms = term_labels(factors);
  fit.coefficients = qr.solve(y);
  fit.fitted = X * fit.coefficients;
  fit.residuals = y - fit.fitted;
  set_anova(coded, y, &fit);
  const Eigen::MatrixXd covariance = (X.transpose() * X).inverse() * (fit.sigma * fit.sigma);
  fit.standard_errors = covariance.diagonal().cwiseSqrt();
  return fit;
}

std::string to_string(StationaryKind kind) {
  switch (kind) {
    case StationaryKind::kMinimum: return "minimum";
    case StationaryKind::kMaximum: return "maximum";
    case StationaryKind::kSaddle: return "saddle point";
    case StationaryKind::kRidge: return "ridge";
  }
  return "";
}

CanonicalAnalysis canonical_analysis(const SecondOrderFit& fit, double ridge) {
  const Eigen::MatrixXd B = fit.quadratic();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(B);
  CanonicalAnalysis c;
  c.eigenvalues = eigen.eigenvalues();
  c.eigenvectors = eigen.eigenvectors();
  const double scale = c.eigenvalues.cwiseAbs().maxCoeff();
  const double zero = ridge * scale;
  const bool flat = (c.eigenvalues.array().abs() <= zero).any() || scale == 0.0;
  if (flat) c.kind = StationaryKind::kRidge;
  else if ((c.eigenvalues.array() > 0.0).all()) c.kind = StationaryKind::kMinimum;
  else if ((c.eigenvalues.array() < 0.0).all()) c.kind = StationaryKind::kMaximum;
  else c.kind = StationaryKind::kSaddle;
  if (flat) {
    c.stationary_point = Eigen::VectorXd::Constant(fit.k(), kNaN);
    c.stationary_value = kNaN;
    return c;
  }
  c.stationary_point = -0.5 * B.fullPivLu().solve(fit.linear());  // B may be indefinite (a saddle): no LDLT
  c.stationary_value = fit.predict(c.stationary_point);
  return c;
}

BoxOptimum box_optimum(const SecondOrderFit& fit, bool maximise, const Eigen::VectorXd& lo, const Eigen::VectorXd& hi) {
  const int k = fit.k();
  if (lo.size() != k || hi.size() != k || (lo.array() > hi.array()).any()) {
    throw std::invalid_argument("box_optimum: the box needs lo <= hi for every factor");
  }
  const Eigen::MatrixXd B = fit.quadratic();
  const Eigen::VectorXd b = fit.linear();
  BoxOptimum best;
  best.value = maximise ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  int faces = 1;
  for (int i = 0; i < k; ++i) faces *= 3;
  for (int face = 0; face < faces; ++face) {  // each coordinate free, at lo or at hi
    Eigen::VectorXd x(k);
    std::vector<int> free;
    for (int i = 0, rest = face; i < k; ++i, rest /= 3) {
      if (rest % 3 == 0) free.push_back(i);
      x[i] = rest % 3 == 1 ? lo[i] : hi[i];
    }
    if (!free.empty()) {
      const int m = static_cast<int>(free.size());
      Eigen::MatrixXd A(m, m);
      Eigen::VectorXd rhs(m);
      for (int r = 0; r < m; ++r) {
        rhs[r] = -b[free[r]];
        for (int i = 0; i < k; ++i) {
          if (std::find(free.begin(), free.end(), i) == free.end()) rhs[r] -= 2.0 * B(free[r], i) * x[i];
        }
        for (int c = 0; c < m; ++c) A(r, c) = 2.0 * B(free[r], free[c]);
      }
      const Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
      if (!lu.isInvertible()) continue;
      const Eigen::VectorXd xf = lu.solve(rhs);
      bool inside = true;
      for (int r = 0; r < m; ++r) {
        inside = inside && xf[r] >= lo[free[r]] - 1e-12 && xf[r] <= hi[free[r]] + 1e-12;
        x[free[r]] = std::clamp(xf[r], lo[free[r]], hi[free[r]]);
      }
      if (!inside) continue;
    }
    const double v = fit.predict(x);
    if (maximise ? v > best.value : v < best.value) best = {x, v, static_cast<int>(free.size()) == k};
  }
  return best;
}

LineOfOptima line_of_optima(const SecondOrderFit& fit, bool maximise, double lo1, double hi1, double lo2, double hi2, int n) {
  if (fit.k() != 2 || n < 2) throw std::invalid_argument("line_of_optima: a fit of two factors and n >= 2");
  if (!(lo1 < hi1) || !(lo2 <= hi2) || !std::isfinite(hi1 - lo1) || !std::isfinite(hi2 - lo2)) {
    throw std::invalid_argument("line_of_optima: the ranges need lo1 < hi1 and lo2 <= hi2, finite");
  }
  LineOfOptima line;
  for (int i = 0; i < n; ++i) {
    const double x1 = lo1 + (hi1 - lo1) * i / (n - 1);
    const SecondOrderFit& f = fit;
    const auto y = [&](double x2) { return f.predict(Eigen::Vector2d(x1, x2)); };
    std::vector<double> candidates{lo2, hi2};
    const double b22 = fit.coefficients[4], slope = fit.coefficients[2] + fit.coefficients[5] * x1;
    if (b22 != 0.0) candidates.push_back(std::clamp(-slope / (2.0 * b22), lo2, hi2));
    double best = candidates.front();
    for (const double x2 : candidates) {
      if (maximise ? y(x2) > y(best) : y(x2) < y(best)) best = x2;
    }
    line.x1.push_back(x1);
    line.x2.push_back(best);
    line.value.push_back(y(best));
  }
  const Eigen::Map<const Eigen::VectorXd> u(line.x1.data(), n), v(line.x2.data(), n);
  const double mu = u.mean(), mv = v.mean();
  line.slope = (u.array() - mu).matrix().dot((v.array() - mv).matrix()) / (u.array() - mu).square().sum();
  line.intercept = mv - line.slope * mu;
  return line;
}

}  // namespace cdpr::doe
