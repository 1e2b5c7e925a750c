#include "config/json_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>
#include <sstream>

#include "config/input_error.hpp"
#include "config/input_file.hpp"

namespace ladrc::config {

namespace {

// Walks the text as the parser does, keeping the JSON pointer of the value being read. Run
// before the document is built, it stops at what the parser accepts but we refuse: nesting
// deeper than kMaxJsonDepth (the document, copied or printed, would recurse that deep) and a
// key repeated in one object (the parser keeps the last silently). Run on text that failed to
// parse, it says where: "/stages/0/optimizer/budget" for a 1e400 there, where a syntax error
// alone tells the user a byte offset in a file they edit by lines and keys.
class ErrorLocator : public nlohmann::json_sax<Json> {
 public:
  enum class Refusal { kNone, kTooDeep, kDuplicateKey };
  Refusal refusal() const { return refusal_; }

  // The value being read; with `last_value`, the value just finished when the parser is
  // between values (a number followed by garbage, "0x2" or "02", is that value's error).
  std::string pointer(bool last_value = false) const {
    std::string p;
    for (const Frame& f : frames_) {
      const bool last = &f == &frames_.back();
      if (f.array)
        p = child_pointer(p, last && last_value && f.index > 0 ? f.index - 1 : f.index);
      else if (f.has_key && !(last && f.done && !last_value))
        p = child_pointer(p, f.key);
    }
    return p;
  }

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override {
    if (too_deep()) return false;
    frames_.push_back({});
    return true;
  }
  bool key(string_t& k) override {
    if (!frames_.back().keys.insert(k).second) refusal_ = Refusal::kDuplicateKey;
    frames_.back().key = k;
    frames_.back().has_key = true;
    frames_.back().done = false;
    return refusal_ == Refusal::kNone;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override {
    if (too_deep()) return false;
    Frame array;
    array.array = true;
    frames_.push_back(array);
    return true;
  }
  bool end_array() override { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

 private:
  struct Frame {
    bool array = false;
    std::size_t index = 0;
    bool has_key = false;
    bool done = false;  // the value of `key` is complete: an error now is between members
    std::string key;
    std::set<std::string> keys;  // of the object so far
  };
  bool too_deep() {
    if (frames_.size() < kMaxJsonDepth) return false;
    refusal_ = Refusal::kTooDeep;
    return true;
  }
  // A finished value moves its array to the next index; an object keeps the key until the
  // next one, so an error right after a value still points at it.
  bool value() {
    if (frames_.empty()) return true;
    if (frames_.back().array)
      ++frames_.back().index;
    else
      frames_.back().done = true;
    return true;
  }
  bool close() {
    frames_.pop_back();
    return value();
  }
  std::vector<Frame> frames_;
  Refusal refusal_ = Refusal::kNone;
};

// `byte`: nlohmann's 1-based position of the offending byte, 0 when it gives none.
std::string where(const std::string& content, std::size_t byte) {
  ErrorLocator locator;
  (void)Json::sax_parse(content, &locator, Json::input_format_t::json, /*strict=*/true);
  // A byte right after a digit continues the number the parser had just read.
  const bool in_number = byte >= 2 && byte - 2 < content.size() &&
                         (std::isdigit(static_cast<unsigned char>(content[byte - 2])) || content[byte - 2] == '.');
  const std::string pointer = locator.pointer(in_number);
  const std::string at = "at " + (pointer.empty() ? std::string("/") : pointer);
  if (byte == 0) return at;
  const std::size_t end = std::min(byte - 1, content.size());
  const auto first = content.begin();
  const std::size_t line =
      1 + static_cast<std::size_t>(std::count(first, first + static_cast<std::ptrdiff_t>(end), '\n'));
  const std::size_t line_start = end == 0 ? std::string::npos : content.rfind('\n', end - 1);
  const std::size_t column = line_start == std::string::npos ? end + 1 : end - line_start;
  return "line " + std::to_string(line) + ", column " + std::to_string(column) + ", " + at;
}

}  // namespace

std::string child_pointer(const std::string& pointer, const std::string& key) {
  return (Json::json_pointer(pointer) / key).to_string();
}

std::string child_pointer(const std::string& pointer, std::size_t index) {
  return (Json::json_pointer(pointer) / index).to_string();
}

Json parse_json_text(const std::string& content, const std::string& source) {
  if (content.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError(source + ": file is empty, expected a JSON object");
  if (content.size() > kMaxInputBytes)
    throw InputError(source + ": is " + std::to_string(content.size()) + " bytes; an input may have at most " +
                     std::to_string(kMaxInputBytes) + " (16 MiB)");
  // The parser takes a NUL as the end of the text and would accept what follows it unread.
  if (const std::size_t nul = content.find('\0'); nul != std::string::npos)
    throw InputError(source + ": not valid JSON at byte " + std::to_string(nul + 1) + ", " + where(content, nul + 1) +
                     ": a NUL byte (JSON text holds none; trailing bytes after the document?)");
  ErrorLocator structure;
  (void)Json::sax_parse(content, &structure, Json::input_format_t::json, /*strict=*/true);
  const std::string at = structure.pointer().empty() ? std::string("/") : structure.pointer();
  if (structure.refusal() == ErrorLocator::Refusal::kTooDeep)
    throw InputError(source + ":" + at + ": nested deeper than " + std::to_string(kMaxJsonDepth) +
                     " arrays and objects; no input of this tool needs more than a few");
  if (structure.refusal() == ErrorLocator::Refusal::kDuplicateKey)
    throw InputError(source + ":" + at + ": duplicate key: this object already has one; remove one of them");
  try {
    return Json::parse(content);
  } catch (const Json::parse_error& e) {
    std::ostringstream m;
    m << source << ": not valid JSON at byte " << e.byte << ", " << where(content, e.byte) << ": " << e.what();
    throw InputError(m.str());
  } catch (const Json::exception& e) {
    // e.g. 1e400: a number no double can hold. nlohmann reports no byte for it; the locator
    // stops at the same value, so it still names the field.
    throw InputError(source + ": cannot read a value " + where(content, 0) + ": " + e.what());
  }
}

std::string read_text_file(const std::string& path) { return read_input_file(path); }

Json read_json_file(const std::string& path) { return parse_json_text(read_text_file(path), path); }

void JsonIssues::add(const std::string& pointer, const std::string& message) {
  messages_.push_back((pointer.empty() ? std::string("/") : pointer) + ": " + message);
}

void JsonIssues::throw_if_any() const {
  if (messages_.empty()) return;
  std::string text =
      file_ + ": " + std::to_string(messages_.size()) + (messages_.size() == 1 ? " problem" : " problems");
  for (const std::string& m : messages_) text += "\n  " + file_ + ":" + m;
  throw InputError(text);
}

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::optional<std::string> did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

void add_unknown_name(JsonIssues& issues, const std::string& pointer, const std::string& what, const std::string& got,
                      const std::vector<std::string>& allowed) {
  std::string message = "unknown " + what + " \"" + got + "\"";
  if (auto s = did_you_mean(got, allowed)) {
    message += " (did you mean \"" + *s + "\"?)";
  } else {
    message += "; expected one of";
    for (const auto& a : allowed) message += " " + a;
  }
  issues.add(pointer, message);
}

void add_validation_issues(JsonIssues& issues, const std::string& pointer, const std::vector<std::string>& errors) {
  for (const std::string& e : errors) {
    const auto colon = e.find(':');
    issues.add((Json::json_pointer(pointer) / Json::json_pointer("/" + e.substr(0, colon))).to_string(),
               e.substr(colon + 2));
  }
}

bool valid_identifier(const std::string& s) {
  if (s.empty() || s.size() > 64 || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

std::string describe(const Json& value) {
  std::string text = value.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text + " (" + value.type_name() + ")";
}

ObjectReader::ObjectReader(const Json& object, std::string pointer, JsonIssues& issues)
    : object_(&object), pointer_(std::move(pointer)), issues_(issues), valid_(object.is_object()) {
  if (!valid_) issues_.add(pointer_, "must be an object, got " + describe(object));
}

bool ObjectReader::has(const char* key) const { return valid_ && object_->contains(key); }

const Json* ObjectReader::any(const char* key) {
  mark_known(key);
  if (!has(key)) return nullptr;
  return &(*object_)[key];
}

std::optional<double> read_number(const Json& value, const std::string& pointer, JsonIssues& issues) {
  if (!value.is_number()) {
    issues.add(pointer, "must be a number, got " + describe(value));
    return std::nullopt;
  }
  const double v = value.get<double>();
  if (!std::isfinite(v)) {
    issues.add(pointer, "must be a finite number, got " + value.dump());
    return std::nullopt;
  }
  return v;
}

double ObjectReader::number(const char* key, double fallback) {
  const Json* v = any(key);
  if (!v) return fallback;
  return read_number(*v, pointer(key), issues_).value_or(fallback);
}

double ObjectReader::positive(const char* key, double fallback) {
  const Json* v = any(key);
  if (!v) return fallback;
  const auto n = read_number(*v, pointer(key), issues_);
  if (!n) return fallback;
  if (*n <= 0.0) {
    issues_.add(pointer(key), "must be positive, got " + v->dump());
    return fallback;
  }
  return *n;
}

double ObjectReader::non_negative(const char* key, double fallback) {
  const Json* v = any(key);
  if (!v) return fallback;
  const auto n = read_number(*v, pointer(key), issues_);
  if (!n) return fallback;
  if (*n < 0.0) {
    issues_.add(pointer(key), "must be >= 0, got " + v->dump());
    return fallback;
  }
  return *n;
}

long long ObjectReader::integer(const char* key, long long fallback, long long min, long long max) {
  const Json* v = any(key);
  if (!v) return fallback;
  const bool integral =
      v->is_number_integer() || (v->is_number_float() && std::isfinite(v->get<double>()) &&
                                 std::floor(v->get<double>()) == v->get<double>() && std::abs(v->get<double>()) < 9e15);
  if (!integral) {
    issues_.add(pointer(key), "must be an integer, got " + describe(*v));
    return fallback;
  }
  long long n = 0;
  if (v->is_number_unsigned()) {
    const auto u = v->get<unsigned long long>();
    if (u > static_cast<unsigned long long>(max)) {
      issues_.add(pointer(key),
                  "must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + v->dump());
      return fallback;
    }
    n = static_cast<long long>(u);
  } else {
    n = v->is_number_integer() ? v->get<long long>() : static_cast<long long>(v->get<double>());
  }
  if (n < min || n > max) {
    issues_.add(pointer(key),
                "must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + v->dump());
    return fallback;
  }
  return n;
}

std::string ObjectReader::string(const char* key, const std::string& fallback) {
  const Json* v = any(key);
  if (!v) return fallback;
  if (!v->is_string()) {
    issues_.add(pointer(key), "must be a string, got " + describe(*v));
    return fallback;
  }
  return v->get<std::string>();
}

bool ObjectReader::boolean(const char* key, bool fallback) {
  const Json* v = any(key);
  if (!v) return fallback;
  if (!v->is_boolean()) {
    issues_.add(pointer(key), "must be true or false, got " + describe(*v));
    return fallback;
  }
  return v->get<bool>();
}

std::optional<ObjectReader> ObjectReader::object(const char* key) {
  const Json* v = any(key);
  if (!v) return std::nullopt;
  ObjectReader child(*v, pointer(key), issues_);
  if (!child.valid()) return std::nullopt;
  return child;
}

const Json* ObjectReader::array(const char* key) {
  const Json* v = any(key);
  if (!v) return nullptr;
  if (!v->is_array()) {
    issues_.add(pointer(key), "must be an array, got " + describe(*v));
    return nullptr;
  }
  return v;
}

void ObjectReader::finish() {
  if (!valid_) return;
  for (const auto& [key, value] : object_->items()) {
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    std::string message = "unknown key \"" + key + "\"";
    if (const auto suggestion = did_you_mean(key, known_)) message += " (did you mean \"" + *suggestion + "\"?)";
    issues_.add(pointer(key), message);
  }
}

}  // namespace ladrc::config
