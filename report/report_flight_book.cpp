#include "report/report_flight_book.hpp"

#include <stdexcept>

namespace ladrc::report {

FlightBook FlightBook::fly(const config::GainsFile& tuned, const config::GainsFile& initial,
                           const ScenarioSource& scenarios) {
  FlightBook book;
  for (const FlightKey& key : report_flights()) {
    book.add(key, fly_report_flight(flight_spec(key, tuned, initial), scenarios));
  }
  return book;
}

void FlightBook::add(const FlightKey& key, Flight flight) {
  keys_.push_back(key);
  flights_.push_back(std::move(flight));
}

const Flight& FlightBook::get(const FlightKey& key) const {
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    if (keys_[i] == key) return flights_[i];
  }
  throw std::logic_error("report: no flight " + flight_id(key));
}

}  // namespace ladrc::report
