#include "config/job_files.hpp"

#include <filesystem>

#include "config/embedded_config_files.hpp"
#include "config/input_error.hpp"
#include "config/input_file.hpp"

namespace ladrc::config {

std::optional<std::string> embedded_config(std::string_view relative) {
  for (const auto& f : embedded::config_files) {
    if (f.path == relative) return std::string(f.content);
  }
  return std::nullopt;
}

std::vector<std::string> embedded_config_paths() {
  std::vector<std::string> paths;
  for (const auto& f : embedded::config_files) paths.emplace_back(f.path);
  return paths;
}

void require_utf8_path(const std::string& path, const std::string& what) {
  if (!valid_utf8(path))
    throw InputError(path + ": the " + what +
                     " name is not valid UTF-8; the tool writes names into JSON, which holds UTF-8 only: rename it");
}

std::optional<JobFile> read_job_file(const std::string& relative, const std::string& base_dir) {
  if (base_dir.empty()) {
    std::string key = relative;
    if (key.rfind("./", 0) == 0) key = key.substr(2);
    std::optional<std::string> text = embedded_config(key);
    if (!text) return std::nullopt;
    return JobFile{std::string(kBuiltinPrefix) + key, std::move(*text)};
  }
  const std::filesystem::path path = std::filesystem::path(relative).is_absolute()
                                         ? std::filesystem::path(relative)
                                         : std::filesystem::path(base_dir) / relative;
  require_utf8_path(path.string(), "file");
  std::optional<std::string> text = read_input_file_if_exists(path.string());
  if (!text) return std::nullopt;
  return JobFile{path.lexically_normal().string(), std::move(*text)};
}

std::optional<std::string> read_recorded_input(const std::string& path) {
  if (path.rfind(kBuiltinPrefix, 0) == 0) return embedded_config(std::string_view(path).substr(kBuiltinPrefix.size()));
  return read_input_file_if_exists(path);
}

}  // namespace ladrc::config
