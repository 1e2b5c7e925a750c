#include "report/report_history.hpp"

#include <cmath>
#include <sstream>

#include "config/input_error.hpp"
#include "config/input_file.hpp"

namespace ladrc::report {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

double number(const std::string& s, const std::string& where, const char* what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size() || !std::isfinite(v))
    throw config::InputError(where + ": " + what + " must be a finite number, got \"" + s + "\"");
  return v;
}

}  // namespace

std::vector<HistoryRow> parse_history_csv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line))
    throw config::InputError(source + ": empty, expected a history.csv from ladrc-tune tune");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  const std::string expected = "stage,iteration,evaluations,best,mean,wall_seconds";
  if (line != expected)
    throw config::InputError(source + ":1: header must be \"" + expected + "\", got \"" + line + "\"");
  std::vector<HistoryRow> rows;
  int number_of_line = 1;
  while (std::getline(in, line)) {
    ++number_of_line;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> f = split(line);
    const std::string where = source + ":" + std::to_string(number_of_line);
    if (f.size() != 6) throw config::InputError(where + ": expected 6 fields, got " + std::to_string(f.size()));
    if (f[0].empty()) throw config::InputError(where + ": stage name is empty");
    HistoryRow r;
    r.stage = f[0];
    r.iteration = static_cast<long long>(number(f[1], where, "iteration"));
    r.evaluations = static_cast<long long>(number(f[2], where, "evaluations"));
    r.best = number(f[3], where, "best");
    r.mean = number(f[4], where, "mean");
    rows.push_back(r);
  }
  return rows;
}

std::vector<HistoryRow> load_history_csv(const std::string& path) {
  std::string text;
  try {
    text = config::read_input_file(path);  // a regular file of at most 16 MiB, not a FIFO
  } catch (const config::InputError& e) {
    throw config::InputError(std::string("--history ") + e.what());
  }
  return parse_history_csv(text, "--history " + path);
}

}  // namespace ladrc::report
