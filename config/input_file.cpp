#include "config/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "config/input_error.hpp"

namespace ladrc::config {
namespace {

std::string too_large(const std::string& path, unsigned long long bytes) {
  return path + ": is " + std::to_string(bytes) + " bytes; an input file may have at most " +
         std::to_string(kMaxInputBytes) + " (16 MiB)";
}

// Closes the descriptor on every path out of read_regular.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

std::optional<std::string> read_regular(const std::string& path, bool missing_is_error) {
  // stat first, so that a FIFO or device is not even opened (opening some devices acts).
  struct stat before {};
  if (::stat(path.c_str(), &before) != 0) {
    const int error = errno;
    if ((error == ENOENT || error == ENOTDIR) && !missing_is_error) return std::nullopt;
    if (error == ENOENT) throw InputError(path + ": no such file");
    throw InputError(path + ": cannot read: " + std::strerror(error));
  }
  if (!S_ISREG(before.st_mode))
    throw InputError(path + ": " + "is " + file_type_name(before.st_mode) + ", expected a JSON file");
  if (static_cast<unsigned long long>(before.st_size) > kMaxInputBytes)
    throw InputError(too_large(path, static_cast<unsigned long long>(before.st_size)));
  // O_NONBLOCK: should the path have become a FIFO since the stat, open does not wait for
  // a writer; fstat below then refuses it.
  const Descriptor file{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (file.fd < 0) throw InputError(path + ": cannot open file for reading: " + std::strerror(errno));
  struct stat opened {};
  if (::fstat(file.fd, &opened) != 0) throw InputError(path + ": cannot read: " + std::strerror(errno));
  if (!S_ISREG(opened.st_mode))
    throw InputError(path + ": " + "is " + file_type_name(opened.st_mode) + ", expected a JSON file");
  std::string text;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(file.fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path + ": read error: " + std::strerror(errno));
    if (n == 0) break;
    // The file may grow while it is read.
    if (text.size() + static_cast<std::size_t>(n) > kMaxInputBytes)
      throw InputError(too_large(path, text.size() + static_cast<std::size_t>(n)));
    text.append(buffer, static_cast<std::size_t>(n));
  }
  return text;
}

}  // namespace

std::string file_type_name(unsigned mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISREG(mode)) return "a regular file";
  return "a special file";
}

std::string read_input_file(const std::string& path) { return *read_regular(path, true); }

std::optional<std::string> read_input_file_if_exists(const std::string& path) { return read_regular(path, false); }

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::string hash_hex(std::uint64_t hash) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text(16, '0');
  for (int i = 15; i >= 0; --i, hash >>= 4) text[static_cast<std::size_t>(i)] = kDigits[hash & 0xf];
  return text;
}

bool valid_utf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t extra = 0;
    unsigned min = 0;
    if (c < 0x80) {
      ++i;
      continue;
    }
    if ((c & 0xe0) == 0xc0) {
      extra = 1;
      min = 0x80;
    } else if ((c & 0xf0) == 0xe0) {
      extra = 2;
      min = 0x800;
    } else if ((c & 0xf8) == 0xf0) {
      extra = 3;
      min = 0x10000;
    } else {
      return false;
    }
    if (i + extra >= text.size()) return false;  // truncated sequence
    unsigned code = c & (0x3f >> extra);
    for (std::size_t k = 1; k <= extra; ++k) {
      const auto next = static_cast<unsigned char>(text[i + k]);
      if ((next & 0xc0) != 0x80) return false;
      code = (code << 6) | (next & 0x3f);
    }
    // Overlong forms, surrogates and code points past U+10FFFF are not UTF-8.
    if (code < min || (code >= 0xd800 && code <= 0xdfff) || code > 0x10ffff) return false;
    i += extra + 1;
  }
  return true;
}

}  // namespace ladrc::config
