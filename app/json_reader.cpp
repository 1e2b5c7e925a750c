#include "app/json_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "app/input_error.hpp"

namespace ladrc::app {

Json parse_json_text(const std::string& content, const std::string& source) {
  if (content.find_first_not_of(" \t\r\n") == std::string::npos) throw InputError(source + ": file is empty, expected a JSON object");
  try {
    return Json::parse(content);
  } catch (const Json::parse_error& e) {
    std::ostringstream m;
    m << source << ": not valid JSON at byte " << e.byte << ": " << e.what();
    throw InputError(m.str());
  } catch (const Json::exception& e) {
    // e.g. 1e400: a number no double can hold.
    throw InputError(source + ": cannot read a value: " + e.what());
  }
}

Json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": read error");
  return parse_json_text(text.str(), path);
}

void JsonIssues::add(const std::string& pointer, const std::string& message) {
  messages_.push_back((pointer.empty() ? std::string("/") : pointer) + ": " + message);
}

void JsonIssues::throw_if_any() const {
  if (messages_.empty()) return;
  std::string text = file_ + ": " + std::to_string(messages_.size()) + (messages_.size() == 1 ? " problem" : " problems");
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
  const bool integral = v->is_number_integer() ||
                        (v->is_number_float() && std::isfinite(v->get<double>()) &&
                         std::floor(v->get<double>()) == v->get<double>() && std::abs(v->get<double>()) < 9e15);
  if (!integral) {
    issues_.add(pointer(key), "must be an integer, got " + describe(*v));
    return fallback;
  }
  long long n = 0;
  if (v->is_number_unsigned()) {
    const auto u = v->get<unsigned long long>();
    n = u > static_cast<unsigned long long>(max) ? max + 1 : static_cast<long long>(u);
    if (u > static_cast<unsigned long long>(max)) {
      issues_.add(pointer(key), "must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + v->dump());
      return fallback;
    }
  } else {
    n = v->is_number_integer() ? v->get<long long>() : static_cast<long long>(v->get<double>());
  }
  if (n < min || n > max) {
    issues_.add(pointer(key), "must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " + v->dump());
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

}  // namespace ladrc::app
