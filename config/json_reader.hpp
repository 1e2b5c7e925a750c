#pragma once
// Reading user JSON into option structs with every problem reported at once, each with its
// file and JSON pointer: "/references/x/steps/0/t: must be a number, got \"3\"". Unknown keys
// are errors (with a did-you-mean), since a typo silently ignored is a wrong experiment.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "control/enum_names.hpp"

namespace ladrc::config {

using Json = nlohmann::json;

// Deepest nesting of arrays and objects accepted in any input; the shipped files nest 6 deep.
inline constexpr std::size_t kMaxJsonDepth = 64;

// A file's bytes; throws InputError naming the file when it is missing, unreadable, not a
// regular file or too large (config/input_file.hpp).
std::string read_text_file(const std::string& path);
// Parses a file; throws InputError naming the file (and the byte for a syntax error).
Json read_json_file(const std::string& path);
// Parses text read from `source` (a file name for messages), with the same errors, and
// refuses what the JSON grammar allows but no input here means: nesting deeper than
// kMaxJsonDepth and a key repeated in one object, each named by its pointer.
Json parse_json_text(const std::string& text, const std::string& source);

class JsonIssues {
 public:
  explicit JsonIssues(std::string file) : file_(std::move(file)) {}
  void add(const std::string& pointer, const std::string& message);
  bool empty() const { return messages_.empty(); }
  const std::vector<std::string>& messages() const { return messages_; }
  const std::string& file() const { return file_; }
  // Throws InputError listing every problem.
  void throw_if_any() const;

 private:
  std::string file_;
  std::vector<std::string> messages_;
};

// `pointer` (a JSON pointer, "" for the document) extended by one object key or array
// index, built by nlohmann::json::json_pointer so that a key is escaped as RFC 6901 says:
// key "we/ird~key" under "" is "/we~1ird~0key", which a reader can resolve back to it.
std::string child_pointer(const std::string& pointer, const std::string& key);
std::string child_pointer(const std::string& pointer, std::size_t index);

// Records each "path: message" that a validate() of simulation/ or objectives/ returned, at
// `pointer` + "/" + path: the path is already in pointer form, relative to the object
// validated ("weights/x", "references/z/steps"), so it is appended, not escaped again.
void add_validation_issues(JsonIssues& issues, const std::string& pointer, const std::vector<std::string>& errors);

// Closest of `candidates` to `word` by edit distance, if close enough to be a likely typo.
std::optional<std::string> did_you_mean(const std::string& word, const std::vector<std::string>& candidates);
std::string describe(const Json& value);  // for "got ..." in messages

// Records `got` as an unknown `what` at `pointer`, with a did-you-mean from `allowed` or,
// when nothing is close, the list of what is allowed.
void add_unknown_name(JsonIssues& issues, const std::string& pointer, const std::string& what, const std::string& got,
                      const std::vector<std::string>& allowed);
// The same with the names of an enum's table (control/enum_names.hpp), in table order.
template <typename E, std::size_t N>
void add_unknown_name(JsonIssues& issues, const std::string& pointer, const std::string& what, const std::string& got,
                      const control::EnumNames<E, N>& table) {
  std::vector<std::string> allowed;
  for (const control::EnumName<E>& entry : table) allowed.emplace_back(entry.name);
  add_unknown_name(issues, pointer, what, got, allowed);
}

// A C++ identifier of at most 64 characters (letters, digits, _; not starting with a
// digit): stage names and the gains header's namespace become C++ names.
bool valid_identifier(const std::string& s);

// A view on one JSON object that records which keys were read.
class ObjectReader {
 public:
  ObjectReader(const Json& object, std::string pointer, JsonIssues& issues);

  bool valid() const { return valid_; }
  bool has(const char* key) const;
  std::string pointer(const std::string& key) const { return child_pointer(pointer_, key); }
  const std::string& pointer() const { return pointer_; }
  JsonIssues& issues() const { return issues_; }

  // Each accessor marks the key as known and returns the default when it is absent or
  // wrong (after recording the problem).
  double number(const char* key, double fallback);
  double positive(const char* key, double fallback);      // > 0, finite
  double non_negative(const char* key, double fallback);  // >= 0, finite
  long long integer(const char* key, long long fallback, long long min, long long max);
  std::string string(const char* key, const std::string& fallback);
  bool boolean(const char* key, bool fallback);
  // A name of `table` (control/enum_names.hpp) naming a `what`; an unknown name is reported
  // with the table's names as the accepted ones.
  template <typename E, std::size_t N>
  E enumerated(const char* key, const char* what, const control::EnumNames<E, N>& table, E fallback);
  std::optional<ObjectReader> object(const char* key);
  // When `key` holds an object: read(ObjectReader& child), then the child's unknown keys.
  template <typename Read>
  void read_object(const char* key, Read&& read) {
    if (auto child = object(key)) {
      read(*child);
      child->finish();
    }
  }
  const Json* array(const char* key);
  const Json* any(const char* key);  // present value of any type, or null
  void mark_known(const char* key) { known_.emplace_back(key); }

  // Records every key that no accessor asked for.
  void finish();

 private:
  const Json* object_;
  std::string pointer_;
  JsonIssues& issues_;
  bool valid_;
  std::vector<std::string> known_;
};

template <typename E, std::size_t N>
E ObjectReader::enumerated(const char* key, const char* what, const control::EnumNames<E, N>& table, E fallback) {
  const std::string name = string(key, control::name_of(table, fallback));
  if (const auto value = control::from_name(table, name)) return *value;
  add_unknown_name(issues_, pointer(key), what, name, table);
  return fallback;
}

// A number at `pointer` (for array elements): finite check included.
std::optional<double> read_number(const Json& value, const std::string& pointer, JsonIssues& issues);

}  // namespace ladrc::config
