#include "app/trace_csv.hpp"

#include "app/number_format.hpp"

namespace ladrc::app {

std::string format_trace_csv(const objectives::TraceRecorder& trace) {
  const auto& columns = trace.columns();
  const auto& values = trace.values();
  std::string out;
  out.reserve(values.size() * 20 + 1024);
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

}  // namespace ladrc::app
