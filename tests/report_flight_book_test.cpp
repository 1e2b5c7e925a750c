// The report's flight book: it flies every flight of the experiment table and finds each by
// its key; a key the table does not fly is refused by name, not answered with another flight.

#include "report/report_flight_book.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "config/gains_file.hpp"

namespace {

using namespace ladrc::report;

TEST(ReportFlightBook, FliesEveryFlightOfTheTableAndFindsEachByItsKey) {
  const FlightBook book =
      FlightBook::fly(ladrc::config::hand_picked_gains(), ladrc::config::hand_picked_gains(), ScenarioSource(""));
  const std::vector<FlightKey> keys = report_flights();
  ASSERT_EQ(book.all().size(), keys.size());
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const Flight& f = book.get(keys[i]);
    EXPECT_EQ(&f, &book.all()[i]) << flight_id(keys[i]);
    EXPECT_EQ(f.spec.id, flight_id(keys[i]));
    EXPECT_GT(f.rows, 0) << f.spec.id;
  }
  // The healthy twin flies the same noise without the fault: the same flight until the
  // fault at 20 s, another after it.
  const Flight& faulty = book.get({Experiment::kRotorFault, Variant::kLadrcTdc});
  const Flight& healthy = book.get({Experiment::kRotorFault, Variant::kLadrcTdc, Twin::kHealthy});
  const std::vector<double> t = faulty.column("t"), a = faulty.column("x"), b = healthy.column("x");
  double before = 0.0, after = 0.0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < 19.99) before = std::max(before, std::fabs(a[i] - b[i]));
    if (t[i] > 21.0) after = std::max(after, std::fabs(a[i] - b[i]));
  }
  EXPECT_EQ(before, 0.0);
  EXPECT_GT(after, 0.0);
}

TEST(ReportFlightBook, RefusesAKeyItDidNotFlyNamingIt) {
  FlightBook book;
  Flight f;
  f.spec.id = "hover_noise/pid";
  book.add({Experiment::kHoverNoise, Variant::kPid}, f);
  EXPECT_EQ(book.get({Experiment::kHoverNoise, Variant::kPid}).spec.id, "hover_noise/pid");
  try {
    book.get({Experiment::kHoverNoise, Variant::kPid, Twin::kHealthy});
    FAIL() << "no healthy twin was flown";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("hover_noise/pid/healthy"), std::string::npos) << e.what();
  }
}

}  // namespace
