#include "tuning/evaluation_log.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

namespace ladrc::tuning {

std::uint64_t hash_points(const Eigen::MatrixXd& points) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  auto mix = [&](std::uint64_t word) {
    for (int i = 0; i < 8; ++i) {
      h ^= (word >> (8 * i)) & 0xff;
      h *= 0x100000001b3ULL;
    }
  };
  mix(static_cast<std::uint64_t>(points.rows()));
  mix(static_cast<std::uint64_t>(points.cols()));
  for (Eigen::Index i = 0; i < points.size(); ++i) mix(std::bit_cast<std::uint64_t>(points.data()[i]));
  return h;
}

config::Json batches_to_json(const std::vector<BatchRecord>& batches) {
  config::Json list = config::Json::array();
  for (const BatchRecord& b : batches) {
    config::Json costs = config::Json::array();
    for (double c : b.costs) costs.push_back(std::bit_cast<std::uint64_t>(c));
    list.push_back({{"points_hash", b.points_hash}, {"cost_bits", costs}});
  }
  return list;
}

std::vector<BatchRecord> batches_from_json(const config::Json& json) {
  // get<std::uint64_t>() would convert a float (1e-300) or a negative number silently; a
  // logged cost is never anything but a finite double's bits.
  const auto bits = [](const config::Json& v, const char* what) {
    if (!v.is_number_unsigned()) throw std::invalid_argument(std::string(what) + " must be an unsigned integer");
    return v.get<std::uint64_t>();
  };
  if (!json.is_array()) throw std::invalid_argument("a stage's log must be an array");
  std::vector<BatchRecord> batches;
  for (const config::Json& b : json) {
    if (!b.is_object() || !b.contains("points_hash") || !b.contains("cost_bits") || !b["cost_bits"].is_array())
      throw std::invalid_argument("a batch must have points_hash and cost_bits");
    BatchRecord r;
    r.points_hash = bits(b["points_hash"], "points_hash");
    for (const config::Json& c : b["cost_bits"]) {
      const double cost = std::bit_cast<double>(bits(c, "cost_bits"));
      if (!std::isfinite(cost)) throw std::invalid_argument("a logged cost is not finite");
      r.costs.push_back(cost);
    }
    batches.push_back(std::move(r));
  }
  return batches;
}

BatchReplay::BatchReplay(std::vector<BatchRecord>& log, std::string stage)
    : log_(log), stage_(std::move(stage)), logged_(log.size()) {}

bool BatchReplay::replay(const Eigen::MatrixXd& points, std::span<double> costs) {
  if (position_ >= logged_) return false;
  const BatchRecord& record = log_[position_];
  if (record.points_hash != hash_points(points) || record.costs.size() != costs.size()) {
    throw ReplayMismatch("checkpoint does not match this run at stage " + stage_ + ", batch " +
                         std::to_string(position_) +
                         ": the job, a scenario file or the tool changed since it was written");
  }
  std::copy(record.costs.begin(), record.costs.end(), costs.begin());
  ++position_;
  return true;
}

void BatchReplay::record(const Eigen::MatrixXd& points, std::span<const double> costs) {
  log_.push_back({hash_points(points), std::vector<double>(costs.begin(), costs.end())});
  ++position_;
}

}  // namespace ladrc::tuning
