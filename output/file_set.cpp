#include "output/file_set.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <optional>
#include <system_error>

#include "config/input_error.hpp"
#include "output/file_descriptor.hpp"
#include "output/output_error.hpp"
#include "output/output_path.hpp"
#include "output/unique_name.hpp"

namespace ladrc::output {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCurrent = ".current";
constexpr const char* kGenerationPrefix = ".gen-";
constexpr const char* kLinkPrefix = ".current.tmp-";

std::string link_target(const std::string& name) { return std::string(kCurrent) + "/" + name; }

std::string in_dir(const std::string& dir, const std::string& name) { return (fs::path(dir) / name).string(); }

[[noreturn]] void fail(const std::string& what, const char* doing, int error) {
  throw OutputError(what + ": " + doing + " (" + std::strerror(error) + ")");
}

// The target of the symlink `name` in `dir_fd`; nullopt when it is not a symlink.
std::optional<std::string> read_link(int dir_fd, const std::string& name) {
  char buffer[4096];
  const ssize_t n = ::readlinkat(dir_fd, name.c_str(), buffer, sizeof buffer);
  if (n < 0 || static_cast<std::size_t>(n) >= sizeof buffer) return std::nullopt;
  return std::string(buffer, static_cast<std::size_t>(n));
}

// Exactly the names create_unique_directory gives: a directory of the user's that merely
// starts alike (".gen-mynotes") is never taken for one of ours, nor removed.
bool is_generation_name(const std::string& s) { return is_unique_name(s, kGenerationPrefix); }

// What DIR/NAME is, for the set.
enum class Slot { kAbsent, kLink, kRegular, kForeign };

Slot slot_of(int dir_fd, const std::string& name, const std::string& expected_link, unsigned* mode) {
  struct stat st {};
  if (::fstatat(dir_fd, name.c_str(), &st, AT_SYMLINK_NOFOLLOW) != 0)
    return errno == ENOENT ? Slot::kAbsent : Slot::kForeign;
  *mode = st.st_mode;
  if (S_ISREG(st.st_mode)) return Slot::kRegular;
  if (S_ISLNK(st.st_mode)) {
    const std::optional<std::string> target = read_link(dir_fd, name);
    if (target && (expected_link.empty() ? is_generation_name(*target) : *target == expected_link)) return Slot::kLink;
  }
  return Slot::kForeign;
}

[[noreturn]] void refuse(const std::string& flag, const std::string& dir, const std::string& name, unsigned mode) {
  const std::string prefix = flag.empty() ? "" : flag + " ";
  throw config::InputError(
      prefix + in_dir(dir, name) + ": exists and is " +
      (S_ISLNK(mode) ? std::string("a symbolic link not made by ladrc-tune") : file_type_name(mode)) +
      "; tune replaces only its own outputs: remove it or choose another --out");
}

void check_slots(int dir_fd, const std::string& dir, const std::vector<std::string>& names, const std::string& flag) {
  unsigned mode = 0;
  if (slot_of(dir_fd, kCurrent, "", &mode) == Slot::kForeign) refuse(flag, dir, kCurrent, mode);
  for (const std::string& name : names) {
    if (slot_of(dir_fd, name, link_target(name), &mode) == Slot::kForeign) refuse(flag, dir, name, mode);
  }
}

// A generation being written: removed unless the commit took it.
class PendingGeneration {
 public:
  PendingGeneration(std::string dir, std::string name) : dir_(std::move(dir)), name_(std::move(name)) {}
  ~PendingGeneration() {
    if (name_.empty()) return;
    std::error_code ignored;
    fs::remove_all(in_dir(dir_, name_), ignored);
  }
  PendingGeneration(const PendingGeneration&) = delete;
  PendingGeneration& operator=(const PendingGeneration&) = delete;
  void committed() { name_.clear(); }

 private:
  std::string dir_;
  std::string name_;
};

// Replaces DIR/name (ours: a regular file or our link) by a fresh link to `target`.
void relink(int dir_fd, const std::string& dir, const std::string& name, const std::string& target) {
  const std::string temp = create_unique_symlink(dir_fd, kLinkPrefix, target, dir);
  if (::renameat(dir_fd, temp.c_str(), dir_fd, name.c_str()) != 0) {
    const int error = errno;
    ::unlinkat(dir_fd, temp.c_str(), 0);
    fail(in_dir(dir, name), "cannot replace", error);
  }
}

void write_generation_file(int gen_fd, const std::string& what, const SetFile& file) {
  FileDescriptor fd(::openat(gen_fd, file.name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666));
  if (!fd.valid()) fail(what, "cannot write", errno);
  if (const int error = write_all(fd.get(), file.content)) fail(what, "write failed", error);
  if (::fsync(fd.get()) != 0) fail(what, "write failed", errno);
  if (const int error = fd.close()) fail(what, "write failed", error);
}

// Outputs of a version before generations are regular files DIR/NAME. They become the
// current generation first — hard links into a new generation, .current made to name it,
// then each name turned into its link, every step leaving each name with the same bytes —
// so that the commit that follows switches them with the rest.
void adopt_regular_files(int dir_fd, const std::string& dir, const std::vector<std::string>& names) {
  std::vector<std::string> regular;
  for (const std::string& name : names) {
    unsigned mode = 0;
    if (slot_of(dir_fd, name, link_target(name), &mode) == Slot::kRegular) regular.push_back(name);
  }
  if (regular.empty()) return;
  if (!read_link(dir_fd, kCurrent)) {
    const std::string gen = create_unique_directory(dir_fd, kGenerationPrefix, dir);
    PendingGeneration pending(dir, gen);
    const FileDescriptor gen_fd(::openat(dir_fd, gen.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
    if (!gen_fd.valid()) fail(in_dir(dir, gen), "cannot open", errno);
    for (const std::string& name : regular) {
      if (::linkat(dir_fd, name.c_str(), gen_fd.get(), name.c_str(), 0) == 0) continue;
      // No hard links here (some FUSE file systems): a copy does the same.
      std::error_code error;
      fs::copy_file(in_dir(dir, name), in_dir(in_dir(dir, gen), name), error);
      if (error) throw OutputError(in_dir(dir, name) + ": cannot move into a generation (" + error.message() + ")");
    }
    ::fsync(gen_fd.get());
    if (::symlinkat(gen.c_str(), dir_fd, kCurrent) != 0) fail(in_dir(dir, kCurrent), "cannot create", errno);
    pending.committed();
    ::fsync(dir_fd);
  }
  for (const std::string& name : regular) relink(dir_fd, dir, name, link_target(name));
}

bool is_temporary_of(const std::string& entry, const std::vector<std::string>& names) {
  for (const std::string& name : names) {
    const std::string stem = "." + name + ".";
    if (entry.rfind(stem, 0) != 0) continue;
    const std::string rest = entry.substr(stem.size());
    // atomic_file.hpp's ".NAME.<12 random>.tmp"
    if (rest.size() == 16 && rest.compare(12, 4, ".tmp") == 0) return true;
    // earlier versions' ".NAME.tmp.<pid>"
    if (rest.rfind("tmp.", 0) == 0 && rest.size() > 4 &&
        std::all_of(rest.begin() + 4, rest.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
      return true;
  }
  return false;
}

}  // namespace

void check_file_set(const std::string& dir, const std::vector<std::string>& names, const std::string& flag) {
  const FileDescriptor dir_fd = open_directory(dir);
  if (!dir_fd.valid()) return;  // created later; prepare_output_directory reports what it is
  check_slots(dir_fd.get(), dir, names, flag);
}

void remove_stale_generations(const std::string& dir, const std::vector<std::string>& names) {
  const FileDescriptor dir_fd = open_directory(dir);
  if (!dir_fd.valid()) return;
  const std::string current = read_link(dir_fd.get(), kCurrent).value_or("");
  std::error_code error;
  std::vector<fs::path> stale;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, error)) {
    const std::string name = e.path().filename().string();
    const fs::file_status status = e.symlink_status(error);
    struct stat st {};
    if (is_generation_name(name) && name != current && fs::is_directory(status) &&
        ::lstat(e.path().c_str(), &st) == 0 && st.st_uid == ::geteuid())
      stale.push_back(e.path());
    if (name.rfind(kLinkPrefix, 0) == 0 && fs::is_symlink(status)) stale.push_back(e.path());
    if (is_temporary_of(name, names) && fs::is_regular_file(status)) stale.push_back(e.path());
  }
  for (const fs::path& p : stale) fs::remove_all(p, error);
}

StagedFileSet::StagedFileSet(std::string dir, const std::vector<std::string>& names)
    : dir_(std::move(dir)), dir_fd_(open_directory(dir_)) {
  if (!dir_fd_.valid()) fail(dir_, "cannot open the output directory", errno);
  // Every name the set may hold is checked now; only those written or adopted are linked.
  check_slots(dir_fd_.get(), dir_, names, "");
  generation_ = create_unique_directory(dir_fd_.get(), kGenerationPrefix, dir_);
  generation_fd_ =
      FileDescriptor(::openat(dir_fd_.get(), generation_.c_str(), O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC));
  if (!generation_fd_.valid()) {
    const int error = errno;
    ::unlinkat(dir_fd_.get(), generation_.c_str(), AT_REMOVEDIR);
    fail(in_dir(dir_, generation_), "cannot open", error);
  }
}

StagedFileSet::~StagedFileSet() {
  if (generation_.empty()) return;
  std::error_code ignored;
  fs::remove_all(in_dir(dir_, generation_), ignored);
}

std::string StagedFileSet::path() const { return in_dir(dir_, generation_); }

void StagedFileSet::write(const SetFile& file) {
  write_generation_file(generation_fd_.get(), in_dir(dir_, file.name), file);
  if (std::find(names_.begin(), names_.end(), file.name) == names_.end()) names_.push_back(file.name);
}

void StagedFileSet::adopt(const std::string& name) {
  const FileDescriptor fd(::openat(generation_fd_.get(), name.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC));
  struct stat st {};
  if (!fd.valid() || ::fstat(fd.get(), &st) != 0 || !S_ISREG(st.st_mode))
    fail(in_dir(dir_, name), "cannot take into the set", fd.valid() ? EINVAL : errno);
  if (::fsync(fd.get()) != 0) fail(in_dir(dir_, name), "write failed", errno);
  if (std::find(names_.begin(), names_.end(), name) == names_.end()) names_.push_back(name);
}

void StagedFileSet::commit() {
  const int dir_fd = dir_fd_.get();
  if (::fsync(generation_fd_.get()) != 0) fail(path(), "write failed", errno);
  adopt_regular_files(dir_fd, dir_, names_);
  // Names not there yet get their link now: it resolves through .current, so until the
  // switch it shows the previous generation's file, or nothing.
  for (const std::string& name : names_) {
    if (::symlinkat(link_target(name).c_str(), dir_fd, name.c_str()) != 0 && errno != EEXIST)
      fail(in_dir(dir_, name), "cannot create", errno);
  }
  check_slots(dir_fd, dir_, names_, "");
  const std::string previous = read_link(dir_fd, kCurrent).value_or("");
  relink(dir_fd, dir_, kCurrent, generation_);  // the commit
  const std::string committed = generation_;
  generation_.clear();
  ::fsync(dir_fd);
  if (!is_generation_name(previous) || previous == committed) return;
  // A name only the previous set had would now dangle: its link goes (a kill before this
  // leaves a dangling link of ours, which the next commit of that name reuses).
  std::error_code error;
  for (const fs::directory_entry& e : fs::directory_iterator(in_dir(dir_, previous), error)) {
    const std::string name = e.path().filename().string();
    unsigned mode = 0;
    if (std::find(names_.begin(), names_.end(), name) == names_.end() &&
        slot_of(dir_fd, name, link_target(name), &mode) == Slot::kLink)
      ::unlinkat(dir_fd, name.c_str(), 0);
  }
  fs::remove_all(in_dir(dir_, previous), error);  // a leftover is removed by the next run
}

void commit_file_set(const std::string& dir, const std::vector<SetFile>& files) {
  std::vector<std::string> names;
  for (const SetFile& f : files) names.push_back(f.name);
  StagedFileSet set(dir, names);
  for (const SetFile& f : files) set.write(f);
  set.commit();
}

}  // namespace ladrc::output
