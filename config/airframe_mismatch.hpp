#pragma once
// What `simulate` and `report` say on stderr when a scenario flies gains on another airframe
// than the one they were tuned for (gains.json "airframe"): a discrete controller's gains hold
// at the sample time they were tuned at only, and on the airframe they were tuned on.

#include <string>
#include <vector>

#include "plant/quadrotor_params.hpp"

namespace ladrc::config {

// One "ladrc-tune: warning: ..." line (no newline) per kind of difference between `tuned_for`
// and `flown`: the sample time, then every other plant key with both values; empty when they
// agree. `scenario` and `gains` name the two in the message.
std::vector<std::string> airframe_mismatch_warnings(const plant::QuadrotorParams& tuned_for,
                                                    const plant::QuadrotorParams& flown, const std::string& scenario,
                                                    const std::string& gains);

}  // namespace ladrc::config
