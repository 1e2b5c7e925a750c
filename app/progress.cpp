#include "app/progress.hpp"

#include <cmath>
#include <cstring>

#include "app/input_error.hpp"

namespace ladrc::app {

Progress::Progress(bool terminal, const std::string& jsonl_path) : terminal_(terminal) {
  if (!jsonl_path.empty()) {
    jsonl_ = std::fopen(jsonl_path.c_str(), "w");
    if (!jsonl_) throw InputError("--log-jsonl " + jsonl_path + ": cannot write (" + std::strerror(errno) + ")");
  }
}

Progress::~Progress() {
  if (jsonl_) std::fclose(jsonl_);
}

void Progress::write_line(const Json& j) {
  if (!jsonl_) return;
  const std::string line = j.dump() + "\n";
  std::fwrite(line.data(), 1, line.size(), jsonl_);
  std::fflush(jsonl_);
}

void Progress::begin_stage(const std::string& name, int index, int count, std::size_t expected_evaluations) {
  stage_ = name;
  index_ = index;
  count_ = count;
  expected_ = expected_evaluations;
  stage_start_ = std::chrono::steady_clock::now();
  last_draw_ = {};
  live_started_ = false;
  write_line({{"event", "stage_start"}, {"stage", name}, {"index", index}, {"stages", count}});
}

void Progress::batch(std::size_t evaluations, double best_cost, bool replayed) {
  const auto now = std::chrono::steady_clock::now();
  if (!replayed && !live_started_) {
    live_started_ = true;
    live_evaluations_start_ = evaluations;
    stage_start_ = now;
  }
  const double seconds = std::chrono::duration<double>(now - stage_start_).count();
  const double rate = live_started_ && seconds > 0.0 ? static_cast<double>(evaluations - live_evaluations_start_) / seconds : 0.0;
  write_line({{"event", "batch"}, {"stage", stage_}, {"evaluations", evaluations}, {"best", best_cost},
              {"evaluations_per_second", rate}, {"replayed", replayed}});
  if (!terminal_) return;
  if (now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  char eta[32] = "?";
  if (expected_ > evaluations && rate > 0.0) std::snprintf(eta, sizeof eta, "%.0f s", static_cast<double>(expected_ - evaluations) / rate);
  else if (expected_ > 0 && evaluations >= expected_) std::snprintf(eta, sizeof eta, "finishing");
  std::fprintf(stderr, "\r\033[K[%d/%d %s] evaluations %zu%s%zu  best %.6g  %.0f/s  ETA %s%s", index_ + 1, count_,
               stage_.c_str(), evaluations, expected_ ? "/~" : "", expected_, best_cost, rate, eta,
               replayed ? "  (replaying checkpoint)" : "");
  std::fflush(stderr);
}

void Progress::end_stage(const Json& summary) {
  if (terminal_) std::fprintf(stderr, "\r\033[K");
  Json line = summary;
  line["event"] = "stage_end";
  write_line(line);
}

void Progress::message(const std::string& text) {
  if (terminal_) std::fprintf(stderr, "\r\033[K%s\n", text.c_str());
  write_line({{"event", "message"}, {"text", text}});
}

}  // namespace ladrc::app
