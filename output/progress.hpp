#pragma once
// Progress of a tuning run: a status line on stderr when it is a terminal (stage,
// iteration, evaluations, best cost, evaluations per second, ETA; at each stage's end and at
// the run's end the training and validated costs), and/or one JSON object per line in a
// --log-jsonl file for machines ("-": stdout), opened as output_path.hpp allows.

#include <chrono>
#include <cstdio>
#include <string>

#include "config/json_reader.hpp"

namespace ladrc::output {

class Progress {
 public:
  Progress(bool terminal, const std::string& jsonl_path);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // `expected_evaluations`: what the stage's limits allow, for the ETA (0: unknown).
  void begin_stage(const std::string& name, int index, int count, std::size_t expected_evaluations);
  void batch(std::size_t evaluations, double best_cost, bool replayed);
  // Iterations the optimiser has completed, of `total` (0: no iteration limit).
  void iteration(std::size_t completed, std::size_t total);
  // `summary`: stage, cost_before, cost_after (training draws), validated_after and
  // validated_job_initial (null: validation off), evaluations, stop_reason, improved. On a
  // terminal, a line with the training and validated costs stays on screen.
  void end_stage(const config::Json& summary);
  // The run's last line: `summary` holds "stages", each with stage, train_cost and, when
  // validation is on, validated and validated_job_initial.
  void end_run(const config::Json& summary);
  void message(const std::string& text);

 private:
  void write_line(const config::Json& j);
  bool terminal_;
  std::FILE* jsonl_ = nullptr;  // stdout for "-"
  std::string jsonl_path_;
  std::string stage_;
  int index_ = 0, count_ = 0;
  std::size_t expected_ = 0;
  std::size_t iteration_ = 0, iterations_total_ = 0;
  std::chrono::steady_clock::time_point stage_start_, last_draw_;
  std::size_t live_evaluations_start_ = 0;
  double live_done_start_ = 0.0;  // fraction done when the live (not replayed) part began
  bool live_started_ = false;
};

}  // namespace ladrc::output
