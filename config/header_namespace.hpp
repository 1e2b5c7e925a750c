#pragma once
// The job's `header_namespace` becomes `namespace NAME { ... }` in the generated gains.hpp,
// which another build compiles in whatever mode it uses. So the name must be an identifier
// that every C++17 compiler mode accepts there: not a keyword or alternative token (`and`,
// `not`, `compl`, ...), not reserved for the implementation (a double underscore anywhere, or
// a leading underscore, reserved in the global namespace), and not a name the standard library or the platform
// defines as a macro (`NULL`, `EOF`, `errno`, `assert`, `stdin`; `linux` and `unix` under
// -std=gnu++17), nor `main` or `std`.

#include <optional>
#include <string>

namespace ladrc::config {

// Why `name` cannot be the generated header's namespace, or nullopt when it can.
std::optional<std::string> header_namespace_problem(const std::string& name);

}  // namespace ladrc::config
