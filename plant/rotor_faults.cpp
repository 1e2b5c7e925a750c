#include "plant/rotor_faults.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ladrc::plant {

void RotorFaultSchedule::add(const RotorFault& fault) {
  if (count_ >= kCapacity) {
    throw std::invalid_argument("faults: at most " + std::to_string(kCapacity) + " rotor fault events are supported");
  }
  faults_[count_++] = fault;
  std::stable_sort(faults_.begin(), faults_.begin() + count_,
                   [](const RotorFault& a, const RotorFault& b) { return a.start < b.start; });
}

std::vector<std::string> RotorFaultSchedule::validate() const {
  std::vector<std::string> errors;
  for (int i = 0; i < count_; ++i) {
    const RotorFault& f = faults_[i];
    std::ostringstream m;
    if (f.rotor < 1 || f.rotor > 4)
      m << "faults/" << i << "/rotor: must be 1, 2, 3 or 4, got " << f.rotor;
    else if (!std::isfinite(f.alpha) || f.alpha < 0.0 || f.alpha > 1.0)
      m << "faults/" << i << "/alpha: must be in [0, 1], got " << f.alpha;
    else if (!std::isfinite(f.start) || f.start < 0.0)
      m << "faults/" << i << "/start: must be a finite time >= 0, got " << f.start;
    if (!m.str().empty()) errors.push_back(m.str());
  }
  return errors;
}

}  // namespace ladrc::plant
