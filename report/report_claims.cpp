#include "report/report_claims.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ladrc::report {

RecoveryFigure recovery_after(const std::vector<double>& t, const std::vector<double>& e, double t0, double threshold) {
  if (t.size() != e.size()) throw std::invalid_argument("recovery_after: time and signal differ in length");
  const auto first = std::lower_bound(t.begin(), t.end(), t0 - 1e-9);
  if (first == t.end()) throw std::invalid_argument("recovery_after: no sample at or after t0");
  // The period is read off the record so that "plus one period" matches the trace.
  const double ts = t.size() > 1 ? t[1] - t[0] : 0.0;
  RecoveryFigure r;
  std::ptrdiff_t last_above = -1;
  for (auto i = first - t.begin(); i < static_cast<std::ptrdiff_t>(t.size()); ++i) {
    const double a = std::fabs(e[i]);
    if (a > r.peak || !std::isfinite(a)) {
      r.peak = a;
      r.peak_time = t[i];
    }
    if (!(a <= threshold)) last_above = i;
  }
  if (last_above < 0) {
    r.recovered = true;
    r.time = 0.0;
  } else if (last_above == static_cast<std::ptrdiff_t>(t.size()) - 1) {
    r.recovered = false;
    r.time = std::nan("");
  } else {
    r.recovered = true;
    r.time = t[last_above] + ts - t0;
  }
  return r;
}

double max_abs_in_window(const std::vector<double>& t, const std::vector<double>& v, double t0, double t1) {
  double m = 0.0;
  for (std::size_t i = 0; i < t.size() && i < v.size(); ++i) {
    if (t[i] >= t0 - 1e-9 && t[i] < t1 - 1e-9) m = std::max(m, std::fabs(v[i]));
  }
  return m;
}

double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) m = std::max(m, std::fabs(a[i] - b[i]));
  return m;
}

double rms_from(const std::vector<double>& t, const std::vector<double>& v, double t0) {
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.size() && i < v.size(); ++i) {
    if (t[i] < t0 - 1e-9) continue;
    sum += v[i] * v[i];
    ++n;
  }
  return n ? std::sqrt(sum / static_cast<double>(n)) : std::nan("");
}

double quiet_error(const std::vector<double>& t, const std::vector<double>& ref, const std::vector<double>& y,
                   double quiet) {
  double m = 0.0;
  double held_since = t.empty() ? 0.0 : t.front();
  for (std::size_t i = 0; i < t.size() && i < ref.size() && i < y.size(); ++i) {
    if (i > 0 && ref[i] != ref[i - 1]) held_since = t[i];
    if (t[i] - held_since >= quiet - 1e-9) m = std::max(m, std::fabs(ref[i] - y[i]));
  }
  return m;
}

std::vector<double> distance_series(const std::vector<double>& ax, const std::vector<double>& ay,
                                    const std::vector<double>& az, const std::vector<double>& bx,
                                    const std::vector<double>& by, const std::vector<double>& bz) {
  const std::size_t n = std::min({ax.size(), ay.size(), az.size(), bx.size(), by.size(), bz.size()});
  std::vector<double> d(n);
  for (std::size_t i = 0; i < n; ++i) {
    d[i] = std::sqrt((ax[i] - bx[i]) * (ax[i] - bx[i]) + (ay[i] - by[i]) * (ay[i] - by[i]) +
                     (az[i] - bz[i]) * (az[i] - bz[i]));
  }
  return d;
}

const char* verdict_name(Verdict v) {
  constexpr const char* kNames[] = {"reproduced", "partly", "not reproduced", "not tested"};  // by Verdict
  return kNames[static_cast<std::size_t>(v)];
}

Verdict at_most(double ours, double limit, double slack) {
  if (!std::isfinite(ours)) return Verdict::kNotReproduced;
  if (ours <= limit) return Verdict::kReproduced;
  if (ours <= limit + slack) return Verdict::kPartly;
  return Verdict::kNotReproduced;
}

Verdict matches_or_below(double ours, double paper, double tolerance) {
  if (!std::isfinite(ours)) return Verdict::kNotReproduced;
  if (std::fabs(ours - paper) <= tolerance) return Verdict::kReproduced;
  if (ours < paper) return Verdict::kPartly;
  return Verdict::kNotReproduced;
}

Verdict both_or_one(bool first, bool second) {
  return first && second ? Verdict::kReproduced : (first || second ? Verdict::kPartly : Verdict::kNotReproduced);
}

namespace {

// Markdown table cells cannot hold a bare '|'.
std::string escape_cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

}  // namespace

std::string claims_markdown(const std::vector<ClaimRow>& rows) {
  std::ostringstream out;
  out << "| # | figure | the paper says | paper | ours: LADRC + TDC | ours: LADRC | ours: PID | verdict | rule | where "
         "we differ, and why |\n"
      << "| ---: | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
  int n = 0;
  for (const ClaimRow& r : rows) {
    out << "| " << ++n << " | " << escape_cell(r.figure) << " | " << escape_cell(r.claim) << " | "
        << escape_cell(r.paper) << " | " << escape_cell(r.ladrc_tdc) << " | " << escape_cell(r.ladrc) << " | "
        << escape_cell(r.pid) << " | **" << verdict_name(r.verdict) << "** | " << escape_cell(r.rule) << " | "
        << escape_cell(r.note) << " |\n";
  }
  return out.str();
}

std::string claims_csv(const std::vector<ClaimRow>& rows) {
  std::string out = "figure,claim,paper,ladrc_tdc,ladrc,pid,verdict,rule,note\n";
  for (const ClaimRow& r : rows) {
    out += csv_field(r.figure) + "," + csv_field(r.claim) + "," + csv_field(r.paper) + "," + csv_field(r.ladrc_tdc) +
           "," + csv_field(r.ladrc) + "," + csv_field(r.pid) + "," + verdict_name(r.verdict) + "," + csv_field(r.rule) +
           "," + csv_field(r.note) + "\n";
  }
  return out;
}

std::string cell(double v, int digits) {
  if (!std::isfinite(v)) return "-";
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace ladrc::report
