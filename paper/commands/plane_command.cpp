// `cdpr study plane`: the error and the chosen set over a horizontal plane (Fig. 9, 12).
#include "paper/commands/commands.hpp"
#include "paper/paper_values.hpp"
#include "paper/section3_studies.hpp"

namespace cdpr::paper {

namespace {

using studies::StudyContext;
using studies::StudyOption;

class PlaneStudy : public studies::Study {
 public:
  std::string name() const override { return "plane"; }
  std::string description() const override { return "error and chosen set over a horizontal plane (Fig. 9, 12)"; }
  std::vector<StudyOption> options() override {
    return {StudyOption::plain("--z", "plane height, m", &z_),
            StudyOption::within("--n", "plane grid nodes per side", &n_, 2)};
  }
  void validate(const StudyContext& ctx) const override { studies::plane_grid(ctx, settings()); }
  int run(const StudyContext& ctx) override {
    run_plane(ctx, settings());
    return 0;
  }

 private:
  studies::PlaneSettings settings() const { return {z_, n_}; }

  double z_ = table().plane_z;  ///< Fig. 12's plane
  int n_ = studies::PlaneSettings{}.n;
};

}  // namespace

std::unique_ptr<studies::Study> make_plane_study() { return std::make_unique<PlaneStudy>(); }

}  // namespace cdpr::paper
