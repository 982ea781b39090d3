#pragma once
// Named tolerances of the test suite (one place, no magic numbers in the tests).

namespace cdpr::test {

constexpr double kReferencePose = 1e-5;        // m, MODEL.md §7 solved p
constexpr double kReferenceError = 0.01e-3;    // m, MODEL.md §7 error (0.01 mm)
constexpr double kReferenceTension = 0.5;      // N, MODEL.md §7 tensions
constexpr double kReferenceLength = 1e-6;      // m, MODEL.md §7 lengths (printed to 1e-6)
constexpr double kDegmResidual = 1e-9;         // m, solved pose satisfies DEGM_E
constexpr double kSolverAgreement = 2e-5;      // m, Newton vs the paper's scheme
constexpr double kIndependentAgreement = 1e-6; // m, against the independent reference model
constexpr double kRoundOff = 1e-12;            // m, exact identities up to rounding
constexpr double kFiniteDifferenceStep = 1e-6; // m, central differences
constexpr double kFiniteDifferenceMatch = 1e-7;  // derivatives vs central differences

}  // namespace cdpr::test
