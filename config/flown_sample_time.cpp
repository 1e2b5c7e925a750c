#include "config/flown_sample_time.hpp"

#include "config/plant_keys.hpp"

namespace ladrc::config {

void check_flown_sample_time(const Job& job, JsonIssues& issues) {
  for (std::size_t i = 0; i < job.stages.size(); ++i) {
    const std::vector<StageScenarioSpec>& flights = job.stages[i].scenarios;
    for (std::size_t f = 0; f < flights.size(); ++f) {
      const StageScenarioSpec& flight = flights[f];
      // Variants of one entry share its plant: one message per entry.
      if (f > 0 && flights[f - 1].entry == flight.entry) continue;
      if (flight.plant.sample_time == job.plant.sample_time) continue;
      issues.add(child_pointer(child_pointer(child_pointer("/stages", i), "scenarios"), flight.entry),
                 "scenario " + flight.scenario.name + " sets plant.sample_time " + shortest(flight.plant.sample_time) +
                     " s, but the job's airframe flies " + shortest(job.plant.sample_time) +
                     " s: a job's gains are tuned for one sample time, its airframe's; remove the scenario's "
                     "sample_time or set the job's plant.sample_time");
    }
  }
}

}  // namespace ladrc::config
