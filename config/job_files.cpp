#include "config/job_files.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "config/embedded_config_files.hpp"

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

std::optional<std::string> read_job_file(const std::string& relative, const std::string& base_dir) {
  if (base_dir.empty()) {
    std::string key = relative;
    if (key.rfind("./", 0) == 0) key = key.substr(2);
    return embedded_config(key);
  }
  const std::filesystem::path path = std::filesystem::path(relative).is_absolute()
                                         ? std::filesystem::path(relative)
                                         : std::filesystem::path(base_dir) / relative;
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace ladrc::config
