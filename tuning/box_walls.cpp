#include "tuning/box_walls.hpp"

#include <cstdio>

#include "tuning/stage_setup.hpp"

namespace ladrc::tuning {

std::vector<GainAtWall> gains_at_walls(const config::Job& job, const TuneOutcome& outcome, double tolerance) {
  std::vector<GainAtWall> walls;
  for (const StageOutcome& stage : outcome.stages) {
    if (!stage.improved) continue;
    const config::StageSpec* spec = nullptr;
    for (const config::StageSpec& s : job.stages) {
      if (s.name == stage.name) spec = &s;
    }
    if (spec == nullptr) continue;
    // The box's dimensions are the stage's loops, each b0, w0, wc (stage_box).
    const optimizer::BoxScaling box = stage_box(*spec);
    Eigen::VectorXd point(static_cast<Eigen::Index>(box.dim()));
    Eigen::Index i = 0;
    for (control::Loop l : spec->loops) {
      for (int f = 0; f < 3; ++f)
        point[i++] = objectives::field_of(stage.after[control::loop_index(l)], static_cast<objectives::GainField>(f));
    }
    const Eigen::VectorXd unit = box.to_unit(point);
    for (i = 0; i < point.size(); ++i) {
      if (unit[i] > tolerance && unit[i] < 1.0 - tolerance) continue;
      const auto d = static_cast<std::size_t>(i);
      walls.push_back({stage.name, spec->loops[d / 3], static_cast<objectives::GainField>(d % 3), point[i],
                       box.lower()[d], box.upper()[d], unit[i], unit[i] >= 0.5});
    }
  }
  return walls;
}

std::string describe(const GainAtWall& g) {
  char text[256];
  std::snprintf(text, sizeof text, "stage %s: %s %s = %.4g at %.1f %% of its box [%.4g, %.4g] (%s wall)",
                g.stage.c_str(), control::loop_name(g.loop), objectives::gain_field_name(g.field), g.value,
                100.0 * g.position, g.lower, g.upper, g.upper_wall ? "upper" : "lower");
  return text;
}

}  // namespace ladrc::tuning
