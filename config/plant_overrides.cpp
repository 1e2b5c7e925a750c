#include "config/plant_overrides.hpp"

#include "config/plant_keys.hpp"

namespace ladrc::config {

std::vector<PlantOverride> find_plant_overrides(const Job& job) {
  std::vector<PlantOverride> out;
  for (std::size_t i = 0; i < job.stages.size(); ++i) {
    const std::vector<StageScenarioSpec>& flights = job.stages[i].scenarios;
    for (std::size_t f = 0; f < flights.size(); ++f) {
      const StageScenarioSpec& flight = flights[f];
      if (f > 0 && flights[f - 1].entry == flight.entry) continue;  // variants share the entry's plant
      std::vector<std::string> keys = differing_plant_keys(job.plant, flight.plant);
      if (keys.empty()) continue;
      PlantOverride o;
      o.at = child_pointer(child_pointer(child_pointer("/stages", i), "scenarios"), flight.entry);
      o.scenario = flight.scenario.name;
      o.changes = describe_plant_changes(job.plant, flight.plant, keys);
      o.keys = std::move(keys);
      out.push_back(std::move(o));
    }
  }
  return out;
}

}  // namespace ladrc::config
