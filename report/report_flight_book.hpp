#pragma once
// The report's flights, flown once (about 30, well under a second) and found by FlightKey.

#include <vector>

#include "report/report_experiment_table.hpp"
#include "report/report_flight.hpp"

namespace ladrc::report {

class FlightBook {
 public:
  // Flies report_flights(), the tuned gains and the initial ones as each key says. Throws
  // InputError (naming the scenario or the gains) on bad input.
  static FlightBook fly(const config::GainsFile& tuned, const config::GainsFile& initial,
                        const ScenarioSource& scenarios);

  void add(const FlightKey& key, Flight flight);
  // std::logic_error naming the flight's id when the book has no such flight: a figure
  // reads a flight the experiment table does not fly.
  const Flight& get(const FlightKey& key) const;
  // In the order they were added (the report's flight table, the trace files).
  const std::vector<Flight>& all() const { return flights_; }
  std::vector<Flight> release() && { return std::move(flights_); }

 private:
  std::vector<FlightKey> keys_;  // keys_[i] flew flights_[i]
  std::vector<Flight> flights_;
};

}  // namespace ladrc::report
