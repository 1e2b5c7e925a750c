#include "output/progress.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "config/input_error.hpp"
#include "output/output_path.hpp"

namespace ladrc::output {

Progress::Progress(bool terminal, const std::string& jsonl_path) : terminal_(terminal), jsonl_path_(jsonl_path) {
  if (!jsonl_path.empty()) jsonl_ = open_output_stream(jsonl_path, "--log-jsonl");
}

Progress::~Progress() {
  if (jsonl_ && jsonl_ != stdout) std::fclose(jsonl_);
}

void Progress::write_line(const config::Json& j) {
  if (!jsonl_) return;
  const std::string line = j.dump() + "\n";
  if (std::fwrite(line.data(), 1, line.size(), jsonl_) == line.size() && std::fflush(jsonl_) == 0) return;
  // The log is a view of the run, not its result: a full disk ends the log, never the run,
  // whose outputs may still fit (or fail on their own, with exit 1).
  std::fprintf(stderr, "ladrc-tune: warning: --log-jsonl %s: write failed (%s); the log stops here\n",
               jsonl_path_.c_str(), std::strerror(errno));
  if (jsonl_ != stdout) std::fclose(jsonl_);
  jsonl_ = nullptr;
}

void Progress::begin_stage(const std::string& name, int index, int count, std::size_t expected_evaluations) {
  stage_ = name;
  index_ = index;
  count_ = count;
  expected_ = expected_evaluations;
  stage_start_ = std::chrono::steady_clock::now();
  last_draw_ = {};
  live_started_ = false;
  iteration_ = iterations_total_ = 0;
  write_line({{"event", "stage_start"}, {"stage", name}, {"index", index}, {"stages", count}});
}

void Progress::batch(std::size_t evaluations, double best_cost, bool replayed) {
  // Done so far: the larger of the iteration and evaluation fractions, as the optimisers'
  // own schedules count it (a stage often ends on its iteration limit, not its budget).
  double done = 0.0;
  if (iterations_total_ > 0) done = static_cast<double>(iteration_) / static_cast<double>(iterations_total_);
  if (expected_ > 0) done = std::max(done, static_cast<double>(evaluations) / static_cast<double>(expected_));
  const auto now = std::chrono::steady_clock::now();
  if (!replayed && !live_started_) {
    live_started_ = true;
    live_evaluations_start_ = evaluations;
    live_done_start_ = done;
    stage_start_ = now;
  }
  const double seconds = std::chrono::duration<double>(now - stage_start_).count();
  const double rate =
      live_started_ && seconds > 0.0 ? static_cast<double>(evaluations - live_evaluations_start_) / seconds : 0.0;
  write_line({{"event", "batch"},
              {"stage", stage_},
              {"iteration", iteration_},
              {"evaluations", evaluations},
              {"best", best_cost},
              {"evaluations_per_second", rate},
              {"replayed", replayed}});
  if (!terminal_) return;
  if (now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  char eta[32] = "?";
  if (done >= 1.0)
    std::snprintf(eta, sizeof eta, "finishing");
  else if (done > live_done_start_ && live_started_ && seconds > 0.0)
    std::snprintf(eta, sizeof eta, "%.0f s", seconds * (1.0 - done) / (done - live_done_start_));
  char iteration[48] = "";
  if (iterations_total_ > 0)
    std::snprintf(iteration, sizeof iteration, "iteration %zu/%zu  ", iteration_, iterations_total_);
  else
    std::snprintf(iteration, sizeof iteration, "iteration %zu  ", iteration_);
  std::fprintf(stderr, "\r\033[K[%d/%d %s] %sevaluations %zu%s%zu  best %.6g  %.0f/s  ETA %s%s", index_ + 1, count_,
               stage_.c_str(), iteration, evaluations, expected_ ? "/~" : "", expected_, best_cost, rate, eta,
               replayed ? "  (replaying checkpoint)" : "");
  std::fflush(stderr);
}

void Progress::iteration(std::size_t completed, std::size_t total) {
  iteration_ = completed;
  iterations_total_ = total;
}

namespace {

// " (validated V, job-initial gains W)" from two keys of `j`, or "" when they are null.
std::string validated_text(const config::Json& j, const char* validated, const char* job_initial) {
  if (!j.contains(validated) || !j[validated].is_number()) return "";
  char text[96];
  std::snprintf(text, sizeof text, ", validated %.6g (job-initial gains %.6g)", j[validated].get<double>(),
                j.value(job_initial, 0.0));
  return text;
}

}  // namespace

void Progress::end_stage(const config::Json& summary) {
  if (terminal_) {
    std::fprintf(stderr, "\r\033[K[%d/%d %s] cost %.6g -> %.6g on the training draws%s\n", index_ + 1, count_,
                 stage_.c_str(), summary.value("cost_before", 0.0), summary.value("cost_after", 0.0),
                 validated_text(summary, "validated_after", "validated_job_initial").c_str());
  }
  config::Json line = summary;
  line["event"] = "stage_end";
  write_line(line);
}

void Progress::end_run(const config::Json& summary) {
  if (terminal_) {
    std::string text = "final gains, cost on the training draws:";
    for (const config::Json& s : summary.value("stages", config::Json::array())) {
      char cell[64];
      std::snprintf(cell, sizeof cell, " %.6g", s.value("train_cost", 0.0));
      text += (text.back() == ':' ? " " : "; ") + s.value("stage", std::string()) + cell +
              validated_text(s, "validated", "validated_job_initial");
    }
    std::fprintf(stderr, "\r\033[K%s\n", text.c_str());
  }
  config::Json line = summary;
  line["event"] = "run_end";
  write_line(line);
}

void Progress::message(const std::string& text) {
  if (terminal_) std::fprintf(stderr, "\r\033[K%s\n", text.c_str());
  write_line({{"event", "message"}, {"text", text}});
}

}  // namespace ladrc::output
