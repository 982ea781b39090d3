#include "sensitivity/distribution.hpp"

#include <boost/math/distributions/lognormal.hpp>
#include <boost/math/distributions/normal.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sensitivity/detail/checks.hpp"

namespace cdpr::sensitivity {

using detail::format;

std::string to_string(DistributionType type) {
  switch (type) {
    case DistributionType::kUniform: return "uniform";
    case DistributionType::kNormal: return "normal";
    case DistributionType::kTruncatedNormal: return "truncated_normal";
    case DistributionType::kLogNormal: return "lognormal";
  }
  throw std::logic_error("unknown distribution type");
}

DistributionType parse_distribution_type(const std::string& text) {
  for (DistributionType t : {DistributionType::kUniform, DistributionType::kNormal, DistributionType::kTruncatedNormal,
                             DistributionType::kLogNormal}) {
    if (text == to_string(t)) return t;
  }
  throw std::invalid_argument("distribution \"" + text + "\" is not one of uniform, normal, truncated_normal, lognormal");
}

Distribution Distribution::uniform(double low, double high) { return {DistributionType::kUniform, low, high, 0.0, 1.0}; }

Distribution Distribution::normal(double mean, double sd) { return {DistributionType::kNormal, 0.0, 1.0, mean, sd}; }

Distribution Distribution::truncated_normal(double mean, double sd, double low, double high) {
  return {DistributionType::kTruncatedNormal, low, high, mean, sd};
}

Distribution Distribution::lognormal(double mu, double sigma) { return {DistributionType::kLogNormal, 0.0, 1.0, mu, sigma}; }

namespace {

// The probability the parent normal gives [low, high], and the cdf at low.
struct Truncation {
  double p_low, mass;
};

Truncation truncation(const Distribution& d) {
  const boost::math::normal parent(d.mean, d.sd);
  const double p_low = boost::math::cdf(parent, d.low), p_high = boost::math::cdf(parent, d.high);
  return {p_low, p_high - p_low};
}

// Below this probability of the truncation interval the quantiles lose their precision.
constexpr double kMinTruncatedMass = 1e-9;

}  // namespace

void validate(const Distribution& d) {
  const auto finite = [](const char* name, double x) {
    if (!std::isfinite(x)) throw std::invalid_argument(std::string("distribution: ") + name + " = " + format(x) + " is not finite");
  };
  switch (d.type) {
    case DistributionType::kUniform:
      finite("low", d.low);
      finite("high", d.high);
      if (!(d.low < d.high)) {
        throw std::invalid_argument("uniform distribution: low = " + format(d.low) + " must be below high = " + format(d.high));
      }
      return;
    case DistributionType::kTruncatedNormal:
      finite("low", d.low);
      finite("high", d.high);
      if (!(d.low < d.high)) {
        throw std::invalid_argument("truncated_normal distribution: low = " + format(d.low) + " must be below high = " +
                                    format(d.high));
      }
      [[fallthrough]];
    case DistributionType::kNormal:
    case DistributionType::kLogNormal:
      finite(d.type == DistributionType::kLogNormal ? "mu" : "mean", d.mean);
      finite(d.type == DistributionType::kLogNormal ? "sigma" : "sd", d.sd);
      if (!(d.sd > 0.0)) {
        throw std::invalid_argument(to_string(d.type) + " distribution: " +
                                    (d.type == DistributionType::kLogNormal ? "sigma" : "sd") + " = " + format(d.sd) +
                                    " must be > 0");
      }
      if (d.type == DistributionType::kTruncatedNormal && truncation(d).mass < kMinTruncatedMass) {
        throw std::invalid_argument("truncated_normal distribution: [" + format(d.low) + ", " + format(d.high) +
                                    "] has probability below 1e-9 under N(" + format(d.mean) + ", " + format(d.sd) + ")");
      }
      return;
  }
}

double Distribution::quantile(double u) const {
  if (!(u >= 0.0 && u <= 1.0)) throw std::invalid_argument("distribution quantile: u = " + format(u) + " must be in [0, 1]");
  // Unbounded distributions: u = 0 (the first Sobol' point) and u = 1 (a Morris level) move
  // in by 2^-33 rather than to infinity.
  const double v = std::clamp(u, std::ldexp(1.0, -33), 1.0 - std::ldexp(1.0, -33));
  switch (type) {
    case DistributionType::kUniform: return low + (high - low) * u;
    case DistributionType::kNormal: return boost::math::quantile(boost::math::normal(mean, sd), v);
    case DistributionType::kTruncatedNormal: {
      const Truncation t = truncation(*this);
      return std::clamp(boost::math::quantile(boost::math::normal(mean, sd), t.p_low + u * t.mass), low, high);
    }
    case DistributionType::kLogNormal: return boost::math::quantile(boost::math::lognormal(mean, sd), v);
  }
  throw std::logic_error("unknown distribution type");
}

double Distribution::distribution_mean() const {
  switch (type) {
    case DistributionType::kUniform: return 0.5 * (low + high);
    case DistributionType::kNormal: return mean;
    case DistributionType::kTruncatedNormal: {
      const boost::math::normal unit;
      const double a = (low - mean) / sd, b = (high - mean) / sd;
      return mean + sd * (boost::math::pdf(unit, a) - boost::math::pdf(unit, b)) / truncation(*this).mass;
    }
    case DistributionType::kLogNormal: return boost::math::mean(boost::math::lognormal(mean, sd));
  }
  throw std::logic_error("unknown distribution type");
}

double Distribution::distribution_sd() const {
  switch (type) {
    case DistributionType::kUniform: return (high - low) / std::sqrt(12.0);
    case DistributionType::kNormal: return sd;
    case DistributionType::kTruncatedNormal: {
      const boost::math::normal unit;
      const double a = (low - mean) / sd, b = (high - mean) / sd, z = truncation(*this).mass;
      const double pa = boost::math::pdf(unit, a), pb = boost::math::pdf(unit, b);
      const double r = (pa - pb) / z;
      return sd * std::sqrt(1.0 + (a * pa - b * pb) / z - r * r);
    }
    case DistributionType::kLogNormal: return boost::math::standard_deviation(boost::math::lognormal(mean, sd));
  }
  throw std::logic_error("unknown distribution type");
}

std::string Distribution::describe() const {
  switch (type) {
    case DistributionType::kUniform: return "U[" + format(low) + ", " + format(high) + "]";
    case DistributionType::kNormal: return "N(" + format(mean) + ", " + format(sd) + ")";
    case DistributionType::kTruncatedNormal:
      return "N(" + format(mean) + ", " + format(sd) + ") on [" + format(low) + ", " + format(high) + "]";
    case DistributionType::kLogNormal: return "logN(" + format(mean) + ", " + format(sd) + ")";
  }
  throw std::logic_error("unknown distribution type");
}

}  // namespace cdpr::sensitivity
