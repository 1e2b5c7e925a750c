// The name tables of control/enum_names.hpp and every table built on it: each value has one
// name, each name parses back to its value, and an unknown name is refused.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "control/enum_names.hpp"
#include "control/ladrc_gains.hpp"
#include "control/loops.hpp"
#include "objectives/cost.hpp"
#include "objectives/ensemble.hpp"
#include "objectives/stage_objective.hpp"
#include "simulation/rollout_metrics.hpp"

namespace ladrc {
namespace {

enum class Colour { kRed, kGreen, kBlue };
constexpr control::EnumNames<Colour, 3> kColours{
    {{Colour::kRed, "red"}, {Colour::kGreen, "green"}, {Colour::kBlue, "blue"}}};

TEST(EnumNames, MapsEachValueToItsNameAndBackAtCompileTime) {
  static_assert(std::string_view(control::name_of(kColours, Colour::kGreen)) == "green");
  static_assert(control::from_name(kColours, "blue") == Colour::kBlue);
  static_assert(!control::from_name(kColours, "Blue").has_value(), "names are case-sensitive");
  static_assert(control::lists_in_enumerator_order(kColours));
  constexpr control::EnumNames<Colour, 2> kShuffled{{{Colour::kGreen, "green"}, {Colour::kRed, "red"}}};
  static_assert(!control::lists_in_enumerator_order(kShuffled));
  EXPECT_STREQ(control::name_of(kShuffled, Colour::kBlue), "") << "a value the table lacks has no name";
}

// Every entry's name parses back to its value and no two entries share a name.
template <typename E, std::size_t N>
void expect_round_trip(const control::EnumNames<E, N>& table) {
  std::set<std::string> names;
  for (const auto& [value, name] : table) {
    EXPECT_TRUE(names.insert(name).second) << "duplicate name " << name;
    EXPECT_EQ(control::from_name(table, name), value) << name;
    EXPECT_STREQ(control::name_of(table, value), name);
  }
  EXPECT_FALSE(control::from_name(table, "no such name").has_value());
}

TEST(EnumNames, EveryTableOfTheProjectRoundTripsItsNames) {
  expect_round_trip(control::kLoopNames);
  expect_round_trip(control::kEsoDiscretisationNames);
  expect_round_trip(objectives::kCriterionNames);
  expect_round_trip(objectives::kAggregateNames);
  expect_round_trip(objectives::kGainFieldNames);
  expect_round_trip(simulation::kDivergenceReasonNames);
}

TEST(EnumNames, KeepsTheShippedSpellingsThatFilesAreKeyedBy) {
  // gains.json, job files and metrics files use these names: renaming one breaks every file.
  EXPECT_STREQ(control::loop_name(control::Loop::kTheta), "theta");
  EXPECT_EQ(control::loop_from_name("vz"), control::Loop::kVz);
  EXPECT_STREQ(control::name_of(control::kEsoDiscretisationNames, control::EsoDiscretisation::kZeroOrderHold), "zoh");
  EXPECT_STREQ(objectives::criterion_name(objectives::Criterion::kItse), "itse");
  EXPECT_STREQ(objectives::aggregate_name(objectives::Aggregate::kCvar), "cvar");
  EXPECT_STREQ(objectives::gain_field_name(objectives::GainField::kWc), "wc");
  EXPECT_STREQ(simulation::divergence_reason_name(simulation::DivergenceReason::kNonFinite), "non_finite_state");
}

}  // namespace
}  // namespace ladrc
