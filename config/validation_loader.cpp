#include "config/validation_loader.hpp"

#include <map>
#include <string>

namespace ladrc::config {
namespace {

constexpr long long kMaxValidationSeeds = 1000;

void count_up(std::size_t count, const std::set<std::uint64_t>& training, ValidationSpec& v) {
  for (std::uint64_t seed = kValidationSeedBase; v.noise_seeds.size() < count; ++seed) {
    if (!training.contains(seed)) v.noise_seeds.push_back(seed);
  }
}

}  // namespace

std::set<std::uint64_t> training_noise_seeds(const std::vector<StageSpec>& stages) {
  std::set<std::uint64_t> seeds;
  for (const StageSpec& stage : stages) {
    for (const StageScenarioSpec& flight : stage.scenarios) {
      if (flight.scenario.noise.enabled()) seeds.insert(flight.scenario.noise.seed);
    }
  }
  return seeds;
}

void parse_validation(ObjectReader& r, Job& job) {
  ValidationSpec& v = job.validation;
  v = {};
  const std::set<std::uint64_t> training = training_noise_seeds(job.stages);
  auto count = static_cast<std::size_t>(kDefaultValidationSeeds);
  bool listed = false;
  r.read_object("validation", [&](ObjectReader& o) {
    const Json* seeds = o.any("noise_seeds");
    if (!seeds) return;
    const std::string at = o.pointer("noise_seeds");
    if (!seeds->is_array()) {
      count = static_cast<std::size_t>(o.integer("noise_seeds", kDefaultValidationSeeds, 0, kMaxValidationSeeds));
      return;
    }
    listed = true;
    if (seeds->size() > static_cast<std::size_t>(kMaxValidationSeeds))
      o.issues().add(at, "must list at most " + std::to_string(kMaxValidationSeeds) + " seeds, got " +
                             std::to_string(seeds->size()));
    std::map<std::uint64_t, std::size_t> first_at;
    for (std::size_t i = 0; i < seeds->size(); ++i) {
      const Json& s = (*seeds)[i];
      const std::string here = child_pointer(at, i);
      if (!(s.is_number_unsigned() || (s.is_number_integer() && s.get<long long>() >= 0))) {
        o.issues().add(here, "must be a non-negative integer noise seed, got " + describe(s));
        continue;
      }
      const auto seed = s.get<std::uint64_t>();
      if (training.contains(seed)) {
        o.issues().add(here, "seed " + std::to_string(seed) +
                                 " is a training seed (a noisy flight of a stage uses it); validation seeds must be "
                                 "unseen by the optimiser");
      } else if (const auto [it, fresh] = first_at.emplace(seed, i); !fresh) {
        o.issues().add(here, "seed " + std::to_string(seed) + " repeats " + child_pointer(at, it->second));
      } else {
        v.noise_seeds.push_back(seed);
      }
    }
  });
  if (!listed) count_up(count, training, v);
  if (v.noise_seeds.empty())
    v.off_reason = listed ? "validation.noise_seeds is [] in the job" : "validation.noise_seeds is 0 in the job";
}

}  // namespace ladrc::config
