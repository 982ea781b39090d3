// A 2^(4-1) plan with D = ABC on a synthetic response: effects, aliases, resolution,
// Lenth's margins of error and a randomised run order.
#include <cmath>
#include <cstdio>

#include <Eigen/Core>

#include "doe/effects.hpp"
#include "doe/fractional_plan.hpp"
#include "doe/lenth.hpp"
#include "doe/run_order.hpp"

int main() {
  using namespace cdpr::doe;

  const FractionalPlan plan(two_level_factors({"A", "B", "C", "D"}), {"D=ABC"});
  const RunOrder order = RunOrder::randomised(plan.run_count(), /*seed=*/42);

  // Synthetic response y = 20 + 3 A - 2 B + 1.5 A B + 0.5 D, plus a small fixed
  // disturbance, "measured" in run order.
  const Eigen::MatrixXd x = plan.plan().coded();
  Eigen::VectorXd disturbance(8);
  disturbance << 0.05, -0.10, 0.02, 0.08, -0.04, 0.01, -0.06, 0.03;
  const Eigen::VectorXd y_standard = (20.0 + 3.0 * x.col(0).array() - 2.0 * x.col(1).array() +
                                      1.5 * x.col(0).array() * x.col(1).array() +
                                      0.5 * x.col(3).array())
                                         .matrix() +
                                     disturbance;
  const Eigen::VectorXd y_run_order = order.to_run_order(y_standard);

  const EffectTable effects = yates_effects(plan, order.to_standard_order(y_run_order));
  const LenthResult lenth = lenth_analysis(effects.values());

  std::printf("plan: 2^(4-1), %zu runs, generator D=ABC\n", plan.run_count());
  std::printf("defining relation: %s\n", plan.defining_relation_label().c_str());
  std::printf("resolution: %s\n", plan.resolution_label().c_str());
  std::printf("run order (standard indices):");
  for (const std::size_t i : order.standard_indices()) std::printf(" %zu", i);
  std::printf("\n\n%s\n", kEffectDefinition);
  std::printf("grand mean %.4f\n", effects.grand_mean);
  std::printf("%-6s %9s  %s\n", "effect", "estimate", "alias chain");
  for (std::size_t j = 0; j < effects.effects.size(); ++j) {
    const EffectEstimate& e = effects.effects[j];
    std::printf("%-6s %9.4f  %s%s\n", e.label.c_str(), e.value,
                plan.alias_chain_label(plan.alias_chains()[j]).c_str(),
                std::abs(e.value) > lenth.sme ? "  (active, > SME)"
                : std::abs(e.value) > lenth.me ? "  (> ME)"
                                               : "");
  }
  std::printf("\nLenth: PSE %.4f, ME %.4f (t = %.3f), SME %.4f (t = %.3f), d = %.2f\n",
              lenth.pse, lenth.me, lenth.t_me, lenth.sme, lenth.t_sme,
              lenth.degrees_of_freedom);
  return 0;
}
