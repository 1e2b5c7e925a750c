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
    const optimizer::BoxScaling box = stage_box(*spec);
    Eigen::VectorXd point(static_cast<Eigen::Index>(box.dim()));
    std::vector<GainAtWall> candidates;
    for (control::Loop l : spec->loops) {
      const control::LadrcGains<double>& g = stage.after[control::loop_index(l)];
      const double values[3] = {g.b0, g.w0, g.wc};
      for (int f = 0; f < 3; ++f) {
        const auto i = static_cast<Eigen::Index>(candidates.size());
        point[i] = values[f];
        candidates.push_back({stage.name, l, static_cast<objectives::GainField>(f), values[f],
                              box.lower()[static_cast<std::size_t>(i)], box.upper()[static_cast<std::size_t>(i)]});
      }
    }
    const Eigen::VectorXd unit = box.to_unit(point);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      GainAtWall& c = candidates[i];
      c.position = unit[static_cast<Eigen::Index>(i)];
      c.upper_wall = c.position >= 0.5;
      if (c.position <= tolerance || c.position >= 1.0 - tolerance) walls.push_back(c);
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
