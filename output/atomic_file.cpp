#include "output/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "config/input_error.hpp"

namespace ladrc::output {

void write_file_atomically(const std::string& path, std::string_view content, bool sync) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.filename().empty()) throw config::InputError(path + ": is a directory, expected a file name");
  const fs::path temp =
      target.parent_path() / ("." + target.filename().string() + ".tmp." + std::to_string(::getpid()));
  std::FILE* f = std::fopen(temp.c_str(), "wb");
  if (!f) throw config::InputError(path + ": cannot write (" + std::strerror(errno) + ")");
  const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const bool flushed = std::fflush(f) == 0 && (!sync || ::fsync(::fileno(f)) == 0);
  const bool closed = std::fclose(f) == 0;
  if (!written || !flushed || !closed) {
    const std::string reason = std::strerror(errno);
    std::remove(temp.c_str());
    throw config::InputError(path + ": write failed (" + reason + ")");
  }
  if (std::rename(temp.c_str(), target.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temp.c_str());
    throw config::InputError(path + ": cannot replace (" + reason + ")");
  }
}

}  // namespace ladrc::output
