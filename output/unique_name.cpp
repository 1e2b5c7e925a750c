#include "output/unique_name.hpp"

#include <fcntl.h>
#include <sys/random.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <random>

#include "output/output_error.hpp"

namespace ladrc::output {
namespace {

constexpr int kAttempts = 100;

template <typename Create>
std::string create_unique(std::string_view prefix, std::string_view suffix, const std::string& what, Create create) {
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    const std::string name = std::string(prefix) + random_name_part() + std::string(suffix);
    if (create(name)) return name;
    if (errno != EEXIST) throw OutputError(what + ": cannot create a temporary name (" + std::strerror(errno) + ")");
  }
  throw OutputError(what + ": cannot create a temporary name (every name tried exists)");
}

}  // namespace

std::string random_name_part() {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
  unsigned char bytes[12];
  std::size_t got = 0;
  while (got < sizeof bytes) {
    const ssize_t n = ::getrandom(bytes + got, sizeof bytes - got, 0);
    if (n > 0) {
      got += static_cast<std::size_t>(n);
    } else if (errno != EINTR) {
      // No getrandom (a very old kernel): std::random_device reads /dev/urandom.
      std::random_device device;
      for (unsigned char& b : bytes) b = static_cast<unsigned char>(device());
      got = sizeof bytes;
    }
  }
  std::string out;
  for (unsigned char b : bytes) out += kAlphabet[b % (sizeof kAlphabet - 1)];
  return out;
}

bool is_unique_name(std::string_view name, std::string_view prefix) {
  if (name.size() != prefix.size() + 12 || name.substr(0, prefix.size()) != prefix) return false;
  for (const char c : name.substr(prefix.size())) {
    if (!((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9'))) return false;
  }
  return true;
}

CreatedFile create_unique_file(int dir_fd, std::string_view prefix, std::string_view suffix, const std::string& what) {
  CreatedFile created;
  created.name = create_unique(prefix, suffix, what, [&](const std::string& name) {
    created.fd = ::openat(dir_fd, name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    return created.fd >= 0;
  });
  return created;
}

std::string create_unique_directory(int dir_fd, std::string_view prefix, const std::string& what) {
  return create_unique(prefix, "", what,
                       [&](const std::string& name) { return ::mkdirat(dir_fd, name.c_str(), 0777) == 0; });
}

std::string create_unique_symlink(int dir_fd, std::string_view prefix, const std::string& target,
                                  const std::string& what) {
  return create_unique(prefix, "", what,
                       [&](const std::string& name) { return ::symlinkat(target.c_str(), dir_fd, name.c_str()) == 0; });
}

}  // namespace ladrc::output
