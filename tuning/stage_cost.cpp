#include "tuning/stage_cost.hpp"

#include "tuning/stage_setup.hpp"

namespace ladrc::tuning {

double stage_cost(const objectives::StageObjective& objective, const objectives::LadrcGainSet& gains) {
  return objective.cost(gains);
}

double stage_cost(const config::Job& job, const config::StageSpec& stage, const objectives::LadrcGainSet& gains,
                  int threads) {
  // The gains of the loops the stage does not tune are `gains`' own: cost() flies the whole set.
  return stage_cost(*make_stage_objective(job, stage, gains, threads), gains);
}

}  // namespace ladrc::tuning
