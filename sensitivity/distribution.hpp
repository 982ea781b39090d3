#pragma once
// Input distributions of a sensitivity study: each maps a uniform u in (0, 1) to a value by
// its quantile function (Boost.Math), so that any unit-cube design (Monte Carlo, Latin
// hypercube, Sobol') becomes a sample of the inputs.

#include <string>

namespace cdpr::sensitivity {

enum class DistributionType { kUniform, kNormal, kTruncatedNormal, kLogNormal };

/// "uniform", "normal", "truncated_normal", "lognormal".
std::string to_string(DistributionType type);
/// @throws std::invalid_argument for another name, naming the choices.
DistributionType parse_distribution_type(const std::string& text);

struct Distribution {
  DistributionType type = DistributionType::kUniform;
  double low = 0.0, high = 1.0;   ///< uniform: bounds; truncated normal: truncation bounds
  double mean = 0.0, sd = 1.0;    ///< normal, truncated normal: of the parent normal;
                                  ///< lognormal: of log(x) (mu, sigma)

  static Distribution uniform(double low, double high);
  static Distribution normal(double mean, double sd);
  static Distribution truncated_normal(double mean, double sd, double low, double high);
  static Distribution lognormal(double mu, double sigma);

  /// The value of quantile u in [0, 1] (the bounds for the bounded ones; the unbounded ones
  /// take u within 2^-33 of 0 and 1).
  double quantile(double u) const;
  /// Mean and standard deviation of the distribution itself (after truncation).
  double distribution_mean() const;
  double distribution_sd() const;
  /// "U[67.2e9, 137.2e9]"-style description.
  std::string describe() const;
};

/// @throws std::invalid_argument naming the parameter and its limit: low >= high, sd <= 0,
///         a non-finite value, a truncation interval of negligible probability.
void validate(const Distribution& d);

}  // namespace cdpr::sensitivity
