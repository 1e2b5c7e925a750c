#include "simulation/trace_recorder.hpp"

namespace ladrc::simulation {

TraceRecorder::TraceRecorder(int steps, bool with_observer_estimates) : with_estimates_(with_observer_estimates) {
  columns_.emplace_back("t");
  for (const char* s : plant::kStateNames) columns_.emplace_back(s);
  for (int i = 1; i <= 4; ++i) columns_.push_back("w" + std::to_string(i));
  for (int i = 1; i <= 4; ++i) columns_.push_back("alpha" + std::to_string(i));
  for (const char* c : kChannelNames) columns_.push_back(std::string(c) + "_ref");
  for (const char* c : {"vx_ref", "vy_ref", "vz_ref", "ux_ref", "uy_ref"}) columns_.emplace_back(c);
  for (const char* s : plant::kStateNames) columns_.push_back(std::string(s) + "_meas");
  for (int i = 1; i <= 4; ++i) columns_.push_back("U" + std::to_string(i));
  if (with_estimates_) {
    for (control::Loop l : control::kAllLoops) columns_.push_back(std::string("f_") + control::loop_name(l));
  }
  for (int i = 1; i <= 4; ++i) columns_.push_back("Uc" + std::to_string(i));
  values_.reserve(static_cast<std::size_t>(steps) * columns_.size());
}

}  // namespace ladrc::simulation
