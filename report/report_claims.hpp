#pragma once
// The claims table of `ladrc-tune report` (issue 7): each of the paper's section-4 claims
// beside what our flights measured, with a verdict that follows from a stated rule, and the
// small time-series measurements the rows are built from. Pure functions on sampled series
// (one sample per control period), so each figure can be checked against a trace by hand.

#include <string>
#include <vector>

namespace ladrc::report {

// When a signal that was disturbed at t0 is back for good: the first time after t0 from
// which |e| stays at or below `threshold` to the end of the record.
struct RecoveryFigure {
  double peak = 0.0;       // max |e| from t0 on
  double peak_time = 0.0;  // when, absolute [s]
  bool recovered = false;  // false when the record ends above the threshold
  // last sample above the threshold + one period - t0 [s]; 0 if never above after t0
  double time = 0.0;
};

// `t` and `e` have the same length; samples before t0 are ignored. Throws
// std::invalid_argument when the lengths differ or no sample lies at or after t0.
RecoveryFigure recovery_after(const std::vector<double>& t, const std::vector<double>& e, double t0, double threshold);

// max |v| over samples with t0 <= t < t1 (0 when none).
double max_abs_in_window(const std::vector<double>& t, const std::vector<double>& v, double t0, double t1);

// max |a - b| over the common length (the flights may differ in length if one diverged).
double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b);

// RMS of v over samples with t >= t0.
double rms_from(const std::vector<double>& t, const std::vector<double>& v, double t0);

// Cross-coupling into one axis: max |ref - y| over the samples at which `ref` has held the
// same value for at least `quiet` seconds, i.e. while this axis is asked to stay still, so
// any error there is what the other axes' manoeuvres (and noise) pushed into it.
double quiet_error(const std::vector<double>& t, const std::vector<double>& ref, const std::vector<double>& y,
                   double quiet);

// Elementwise Euclidean norm of the difference of two 3-vectors series (x, y, z each).
std::vector<double> distance_series(const std::vector<double>& ax, const std::vector<double>& ay,
                                    const std::vector<double>& az, const std::vector<double>& bx,
                                    const std::vector<double>& by, const std::vector<double>& bz);

enum class Verdict { kReproduced, kPartly, kNotReproduced, kNotTested };
const char* verdict_name(Verdict v);

// One row: the paper's statement and number, our measurement per controller, the verdict
// and the reason. `rule` says how the verdict follows from the numbers.
// Every field has a default, so that a designated initializer names only what it sets.
struct ClaimRow {
  std::string figure{};     // "Fig. 7"
  std::string claim{};      // what the paper says
  std::string paper{};      // its number, as printed
  std::string ladrc_tdc{};  // ours: LADRC + fault processor (the paper's controller)
  std::string ladrc{};      // ours: LADRC alone
  std::string pid{};        // ours: the PID baseline
  Verdict verdict = Verdict::kNotTested;
  std::string rule{};  // how the verdict was decided
  std::string note{};  // where we differ, by how much and why we think so
};

// Verdict for a "ours at most `limit`" claim (a bound the paper states): reproduced when
// ours <= limit; partly when within `slack` above it; otherwise not reproduced.
Verdict at_most(double ours, double limit, double slack);
// Verdict for a number the paper reports (an overshoot): reproduced when |ours - paper| <=
// `tolerance`; partly when ours is below the paper's (the qualitative claim "small
// overshoot" holds, the number does not); not reproduced when above by more.
Verdict matches_or_below(double ours, double paper, double tolerance);

// Verdict for a claim of two conditions ("faster and calmer"): reproduced when both hold,
// partly when one does, not reproduced when neither does.
Verdict both_or_one(bool first, bool second);

std::string claims_markdown(const std::vector<ClaimRow>& rows);
std::string claims_csv(const std::vector<ClaimRow>& rows);

// A number for a table cell: `digits` significant digits, "-" when not finite.
std::string cell(double v, int digits = 3);

}  // namespace ladrc::report
