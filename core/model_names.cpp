#include "core/model_names.hpp"

#include "core/cable_model.hpp"
#include "core/degm_problem.hpp"
#include "core/degm_solver.hpp"

namespace cdpr::core {

EvaluationOptions evaluation_options(const ModelNames& names) {
  EvaluationOptions options;
  options.model.strict = names.strict;
  options.model.tension_check = parse_tension_check(names.tension_at);
  options.model.exact_dr = names.exact_dr;
  options.model.elastic = !names.rigid;
  options.model.cables = parse_cable_model(names.cables);
  options.solver.kind = parse_solver(names.solver);
  return options;
}

}  // namespace cdpr::core
