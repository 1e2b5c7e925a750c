#include "config/airframe_mismatch.hpp"

#include <algorithm>

#include "config/plant_keys.hpp"

namespace ladrc::config {

std::vector<std::string> airframe_mismatch_warnings(const plant::QuadrotorParams& tuned_for,
                                                    const plant::QuadrotorParams& flown, const std::string& scenario,
                                                    const std::string& gains) {
  std::vector<std::string> out;
  std::vector<std::string> keys = differing_plant_keys(tuned_for, flown);
  const auto ts = std::find(keys.begin(), keys.end(), "sample_time");
  if (ts != keys.end()) {
    out.push_back("ladrc-tune: warning: gains tuned at Ts = " + shortest(tuned_for.sample_time) + " s (" + gains +
                  "), scenario " + scenario + " flies " + shortest(flown.sample_time) +
                  " s (its plant.sample_time): discrete gains hold at the rate they were tuned at only");
    keys.erase(ts);
  }
  if (!keys.empty())
    out.push_back("ladrc-tune: warning: scenario " + scenario +
                  " sets its own plant keys over the airframe the gains (" + gains +
                  ") were tuned for: " + describe_plant_changes(tuned_for, flown, keys));
  return out;
}

}  // namespace ladrc::config
