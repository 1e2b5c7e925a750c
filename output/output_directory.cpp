#include "output/output_directory.hpp"

#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "config/input_error.hpp"

namespace ladrc::output {

void prepare_output_directory(const std::string& dir, const std::string& flag) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::exists(dir, error) && !fs::is_directory(dir, error))
    throw config::InputError(flag + " " + dir + ": exists and is not a directory");
  fs::create_directories(dir, error);
  if (error) throw config::InputError(flag + " " + dir + ": cannot create (" + error.message() + ")");
  if (::access(dir.c_str(), W_OK) != 0) throw config::InputError(flag + " " + dir + ": directory is not writable");
}

}  // namespace ladrc::output
