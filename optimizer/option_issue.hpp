#pragma once
// One broken rule in an options struct. Every `validate()` in optimizer/ returns all of them
// at once (not just the first), so a user fixing a job file sees every mistake in one run.

#include <sstream>
#include <string>
#include <vector>

namespace ladrc::optimizer {

struct OptionIssue {
  std::string field;  // dotted path, e.g. "pso.swarm_size"
  std::string value;  // the offending value as text
  std::string rule;   // the constraint it broke, e.g. "must be >= 2"
};

using OptionIssues = std::vector<OptionIssue>;

// "pso.swarm_size = 1: must be >= 2"
inline std::string to_string(const OptionIssue& issue) { return issue.field + " = " + issue.value + ": " + issue.rule; }

// All issues joined by "; ", for exception messages.
inline std::string join(const OptionIssues& issues) {
  std::string out;
  for (const auto& issue : issues) {
    if (!out.empty()) out += "; ";
    out += to_string(issue);
  }
  return out;
}

// Formats a value for OptionIssue::value at full precision, so that "0.1" and the double
// closest to it are not reported as the same thing when the rule is an exact bound.
template <typename T>
std::string issue_value(const T& value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

// Appends every issue of `more` to `into` with `prefix.` prepended to each field.
inline void append_prefixed(OptionIssues& into, const OptionIssues& more, const std::string& prefix) {
  for (auto issue : more) {
    issue.field = prefix + "." + issue.field;
    into.push_back(std::move(issue));
  }
}

}  // namespace ladrc::optimizer
