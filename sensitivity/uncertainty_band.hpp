#pragma once

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "sensitivity/sweep.hpp"

namespace cdpr::sensitivity {

/// Spread of a response over a sweep of an uncertain parameter (e.g. Young's modulus E).
struct UncertaintyBand {
  double nominal = 0.0;         ///< response at the nominal parameter
  double min = 0.0;             ///< smallest finite response of the sweep
  double max = 0.0;             ///< largest finite response of the sweep
  double minus = 0.0;           ///< nominal - min
  double plus = 0.0;            ///< max - nominal
  double relative_width = 0.0;  ///< (max - min) / nominal
  double argmin = 0.0;          ///< parameter value of the minimum
  double argmax = 0.0;          ///< parameter value of the maximum
  bool nominal_interpolated = false;  ///< nominal lies between two sweep values
  std::size_t count = 0;              ///< finite responses the band is computed over
  std::size_t excluded = 0;           ///< non-finite responses left out of min and max
  bool has_exclusions = false;        ///< excluded > 0
};

/// The band of `responses` over the sweep `parameters` (strictly increasing). The nominal
/// response is the response at `nominal_parameter` when it is one of the parameters, else
/// the linear interpolation between its two neighbours; it is NaN (and so are minus, plus
/// and relative_width) when that response or a neighbour is not finite. Non-finite
/// responses are counted in `excluded`; min and max are over the others, and are NaN
/// (with count 0) when no response is finite. relative_width is signed by the nominal.
/// @throws std::invalid_argument if the parameters are empty, not finite or not strictly
///         increasing, the sizes differ, or nominal_parameter lies outside
///         [parameters.front(), parameters.back()].
UncertaintyBand uncertainty_band(const std::vector<double>& parameters,
                                 const Eigen::VectorXd& responses, double nominal_parameter);

/// The band of a one-parameter sweep (see the overload on plain data).
UncertaintyBand uncertainty_band(const Sweep1D& sweep, double nominal_parameter);

}  // namespace cdpr::sensitivity
