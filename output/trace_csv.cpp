#include "output/trace_csv.hpp"

#include "output/number_format.hpp"

namespace ladrc::output {

std::string format_trace_csv(const std::vector<std::pair<std::string, double>>& plant_parameters,
                             const std::vector<std::string>& columns, const std::vector<double>& values) {
  std::string out;
  out.reserve(values.size() * 20 + 1024);
  // What an independent integrator needs beyond the columns (docs/scenarios.md): readers
  // skip lines that start with '#'.
  out += "# ladrc-tune trace: the true plant as flown (scenario variation applied)\n";
  for (const auto& [name, value] : plant_parameters) {
    out += "# " + name + " = ";
    append_number(out, value);
    out += '\n';
  }
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (c) out += ',';
    out += columns[c];
  }
  out += '\n';
  for (std::size_t i = 0; i < values.size(); ++i) {
    append_number(out, values[i]);
    out += (i + 1) % columns.size() == 0 ? '\n' : ',';
  }
  return out;
}

}  // namespace ladrc::output
