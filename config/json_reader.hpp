#pragma once
// Reading user JSON into option structs with every problem reported at once, each with its
// file and JSON pointer: "/references/x/steps/0/t: must be a number, got \"3\"". Unknown keys
// are errors (with a did-you-mean), since a typo silently ignored is a wrong experiment.

#include <nlohmann/json.hpp>

#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace ladrc::config {

using Json = nlohmann::json;

// A file's bytes; throws InputError naming the file when it is missing, unreadable or a
// directory.
std::string read_text_file(const std::string& path);
// Parses a file; throws InputError naming the file (and the byte for a syntax error).
Json read_json_file(const std::string& path);
// Parses text read from `source` (a file name for messages), with the same errors.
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

// Closest of `candidates` to `word` by edit distance, if close enough to be a likely typo.
std::optional<std::string> did_you_mean(const std::string& word, const std::vector<std::string>& candidates);
std::string describe(const Json& value);  // for "got ..." in messages

// Records `got` as an unknown `what` at `pointer`, with a did-you-mean from `allowed` or,
// when nothing is close, the list of what is allowed.
void add_unknown_name(JsonIssues& issues, const std::string& pointer, const std::string& what, const std::string& got,
                      const std::vector<std::string>& allowed);

// A view on one JSON object that records which keys were read.
class ObjectReader {
 public:
  ObjectReader(const Json& object, std::string pointer, JsonIssues& issues);

  bool valid() const { return valid_; }
  bool has(const char* key) const;
  std::string pointer(const std::string& key) const { return pointer_ + "/" + key; }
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
  std::optional<ObjectReader> object(const char* key);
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

// A number at `pointer` (for array elements): finite check included.
std::optional<double> read_number(const Json& value, const std::string& pointer, JsonIssues& issues);

}  // namespace ladrc::config
