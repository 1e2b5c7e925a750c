#pragma once
// The yaw loop's total disturbance as Fig. 9(c) draws it beside the ESO's estimate z3: the
// true one, from a trace, and what an exact observer with the loop's poles would report of
// it. Pure functions on series, one sample per control period (tests/report_total_disturbance_test.cpp).

#include <vector>

namespace ladrc::report {

// The "true" total disturbance of the yaw loop, in the ESO's model ddpsi = f + b0 u:
// f_true(k) = (dpsi(k+1) - dpsi(k)) / Ts - b0 u(k), from the true states of the trace (the
// mean yaw acceleration over period k, exact for the held input) and the command u(k) the
// loop issued (Uc4). One value per period; the last period has none (NaN).
std::vector<double> true_total_disturbance(const std::vector<double>& rate, const std::vector<double>& command,
                                           double b0, double ts);

// What an exact ESO with all poles at w0 reports of a total disturbance f: f through
// w0^3/(s + w0)^3 (the observer's transfer from f to z_{n+1}), discretised with the ZOH
// pole exp(-w0 Ts) and one period late (z(k) has seen the period ending at k). NaNs in f
// hold the last value.
std::vector<double> observer_view(const std::vector<double>& f, double w0, double ts);

}  // namespace ladrc::report
