#pragma once
// Tuned gains that ended on the wall of their search box. A gain the optimiser pushed to
// the edge of its box is a gain it wanted beyond it: the box, not the flight, chose it, and
// the user must know before trusting it (docs/jobs.md, "Box walls").
//
// A gain is at a wall when its position in the search scale of its box (linear, or
// logarithmic for log-scaled gains: optimizer/bounds_scaling.hpp) is within `tolerance` of
// 0 or 1. Only stages that kept their tuned optimum are checked: a stage that kept its
// entry gains reports gains the optimiser did not choose.

#include <string>
#include <vector>

#include "config/job.hpp"
#include "objectives/stage_objective.hpp"
#include "tuning/tuner.hpp"

namespace ladrc::tuning {

struct GainAtWall {
  std::string stage;
  control::Loop loop;
  objectives::GainField field;
  double value = 0.0;
  double lower = 0.0, upper = 0.0;  // the box
  double position = 0.0;            // in the search scale, 0 = lower, 1 = upper
  bool upper_wall = false;          // which wall it sits on
};

inline constexpr double kWallTolerance = 0.01;

// Every tuned gain of the outcome's improved stages within `tolerance` of its box edge, in
// stage, loop and gain order.
std::vector<GainAtWall> gains_at_walls(const config::Job& job, const TuneOutcome& outcome,
                                       double tolerance = kWallTolerance);

// "x/vx wc = 29.94 at 99.9 % of [0.3, 30] (upper wall)": one line for stderr and docs.
std::string describe(const GainAtWall& g);

}  // namespace ladrc::tuning
