#include "config/flown_sample_time.hpp"

#include <sstream>

namespace ladrc::config {
namespace {

std::string entry_pointer(std::size_t stage, std::size_t entry) {
  return child_pointer(child_pointer(child_pointer("/stages", stage), "scenarios"), entry);
}

}  // namespace

void settle_flown_sample_time(Job& job, JsonIssues& issues) {
  const StageScenarioSpec* first = nullptr;
  std::string first_at;
  for (std::size_t i = 0; i < job.stages.size(); ++i) {
    for (const StageScenarioSpec& flight : job.stages[i].scenarios) {
      if (!first) {
        first = &flight;
        first_at = entry_pointer(i, flight.entry);
        continue;
      }
      if (flight.plant.sample_time == first->plant.sample_time) continue;
      std::ostringstream m;
      m.precision(17);
      m << "flies at sample time " << flight.plant.sample_time << " s (" << flight.name << "), but " << first_at
        << " flies at " << first->plant.sample_time << " s (" << first->name
        << "): a job's gains are tuned for one sample time, so every flight must share plant.sample_time";
      issues.add(entry_pointer(i, flight.entry), m.str());
      return;
    }
  }
  if (first) job.plant.sample_time = first->plant.sample_time;
}

}  // namespace ladrc::config
