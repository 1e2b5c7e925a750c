#pragma once
// The record that makes a tuning run resumable bit for bit. The optimisers are
// deterministic given their seed and the costs they receive, so a run is fully described by
// the costs of its batches, in order. A resumed run replays them — the optimiser asks for
// the same points, gets the same costs without flying, and so reaches the same state —
// then carries on live. No optimiser internals are serialised, and a checkpoint written at
// any batch boundary (periodic, on SIGINT, or the last one before a kill -9) resumes.

#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "config/input_error.hpp"
#include "config/json_reader.hpp"

namespace ladrc::tuning {

struct BatchRecord {
  std::uint64_t points_hash = 0;  // FNV-1a of the points' bits: detects a diverging replay
  std::vector<double> costs;
};

// Thrown when a replayed optimiser asks for other points than the log recorded: the job,
// its scenario files or the binary changed since the checkpoint.
class ReplayMismatch : public config::InputError {
 public:
  using config::InputError::InputError;
};

std::uint64_t hash_points(const Eigen::MatrixXd& points);

// Costs as their IEEE bit patterns, so the round trip through JSON is exact. Reading throws
// std::invalid_argument for anything but unsigned integers decoding to finite costs.
config::Json batches_to_json(const std::vector<BatchRecord>& batches);
std::vector<BatchRecord> batches_from_json(const config::Json& json);

// One stage's log as a run uses it: the batches it holds are replayed in order, then every
// live batch is appended to it.
class BatchReplay {
 public:
  // `log` outlives this; `stage` names the stage in a mismatch.
  BatchReplay(std::vector<BatchRecord>& log, std::string stage);
  // While logged batches are left: copies the next one's costs into `costs` and returns
  // true, or throws ReplayMismatch when `points` are not the points it was logged for.
  // Afterwards: returns false and leaves `costs` alone.
  bool replay(const Eigen::MatrixXd& points, std::span<double> costs);
  // Appends a live batch to the log.
  void record(const Eigen::MatrixXd& points, std::span<const double> costs);

 private:
  std::vector<BatchRecord>& log_;
  std::string stage_;
  std::size_t logged_;        // batches the log held at the start
  std::size_t position_ = 0;  // batches asked for so far, replayed or live
};

}  // namespace ladrc::tuning
