#include "config/header_namespace.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string_view>

#include "config/json_reader.hpp"

namespace ladrc::config {
namespace {

// C++20's keywords (a superset of C++17's) and the alternative tokens ([lex.key], [lex.digraph]).
constexpr std::array<std::string_view, 97> kKeywords = {
    "alignas",     "alignof",   "and",        "and_eq",    "asm",      "auto",         "bitand",
    "bitor",       "bool",      "break",      "case",      "catch",    "char",         "char8_t",
    "char16_t",    "char32_t",  "class",      "compl",     "concept",  "const",        "consteval",
    "constexpr",   "constinit", "const_cast", "continue",  "co_await", "co_return",    "co_yield",
    "decltype",    "default",   "delete",     "do",        "double",   "dynamic_cast", "else",
    "enum",        "explicit",  "export",     "extern",    "false",    "float",        "for",
    "friend",      "goto",      "if",         "inline",    "int",      "long",         "mutable",
    "namespace",   "new",       "noexcept",   "not",       "not_eq",   "nullptr",      "operator",
    "or",          "or_eq",     "private",    "protected", "public",   "register",     "reinterpret_cast",
    "requires",    "return",    "short",      "signed",    "sizeof",   "static",       "static_assert",
    "static_cast", "struct",    "switch",     "template",  "this",     "thread_local", "throw",
    "true",        "try",       "typedef",    "typeid",    "typename", "union",        "unsigned",
    "using",       "virtual",   "void",       "volatile",  "wchar_t",  "while",        "xor",
    "xor_eq",      "final",     "override",   "import",    "module",   "_Pragma"};

// Macros of the C and C++ standard libraries and of GCC/Clang on Linux that a file including
// gains.hpp after <cstdio>, <cerrno>, <cassert>, <csignal>, <clocale>, <cstdlib> would see in
// place of the name, and names that are not macros but cannot name a namespace of the
// program (`main`, `std`, `posix`).
constexpr std::array<std::string_view, 40> kTakenNames = {
    "NULL",     "EOF",      "errno",        "assert",       "stdin",     "stdout",     "stderr",         "linux",
    "unix",     "i386",     "BUFSIZ",       "FILENAME_MAX", "FOPEN_MAX", "L_tmpnam",   "SEEK_SET",       "SEEK_CUR",
    "SEEK_END", "TMP_MAX",  "EXIT_SUCCESS", "EXIT_FAILURE", "RAND_MAX",  "MB_CUR_MAX", "CLOCKS_PER_SEC", "SIGINT",
    "SIGTERM",  "SIGABRT",  "SIGSEGV",      "SIGFPE",       "SIGILL",    "SIG_DFL",    "SIG_IGN",        "SIG_ERR",
    "LC_ALL",   "offsetof", "setjmp",       "va_arg",       "main",      "std",        "posix",          "errno_t"};

bool in(std::string_view name, const auto& table) { return std::find(table.begin(), table.end(), name) != table.end(); }

}  // namespace

std::optional<std::string> header_namespace_problem(const std::string& name) {
  if (!valid_identifier(name))
    return "must be a C++ identifier (letters, digits, _; not starting with a digit; at most 64), got \"" + name + "\"";
  if (in(name, kKeywords)) return "\"" + name + "\" is a C++ keyword or alternative token; choose another name";
  // [lex.name]: a double underscore anywhere, or an underscore and a capital first, is
  // reserved everywhere; any leading underscore in the global namespace, where this one is.
  if (name.find("__") != std::string::npos || name[0] == '_')
    return "\"" + name +
           "\" is reserved for the compiler (a leading underscore or a double underscore); choose another name";
  // The libraries' macros are too many to list (ERANGE, LC_CTYPE, SIGHUP, ...), and all of
  // them are written in capitals: so is no namespace worth the risk.
  if (std::none_of(name.begin(), name.end(), [](char c) { return std::islower(static_cast<unsigned char>(c)); }))
    return "\"" + name +
           "\" is written like a macro (no lower-case letter), and the C and C++ libraries define many such "
           "macros (ERANGE, LC_CTYPE, SIGHUP, ...) that would replace the namespace; choose a name with a "
           "lower-case letter";
  if (in(name, kTakenNames))
    return "\"" + name +
           "\" is a macro or a reserved name of the standard library or the compiler, which would replace the "
           "namespace in a build that includes gains.hpp; choose another name";
  return std::nullopt;
}

}  // namespace ladrc::config
