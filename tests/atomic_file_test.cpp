// One output file written atomically (output/atomic_file.hpp): the temporary file beside it
// has a name nobody can predict and never follows a symlink someone placed there; a failed
// write (a file-size limit stands in for a full disk) leaves the previous file and no
// temporary; a FIFO or character device is written through, never renamed over.

#include "output/atomic_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "config/input_error.hpp"
#include "file_size_limit.hpp"
#include "output/output_error.hpp"
#include "test_support.hpp"

namespace ladrc::output {
namespace {

namespace fs = std::filesystem;
using testing::read_text;
using testing::TempDir;

std::size_t entries(const TempDir& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++n;
  return n;
}

TEST(AtomicFile, TemporaryFileNeverFollowsASymlinkPlacedAtAPredictableName) {
  TempDir dir;
  const std::string victim = dir.write("victim", "keep me\n");
  // Where earlier versions wrote their temporary file: `.NAME.tmp.<pid>`.
  const std::string trap = dir.file(".out.json.tmp." + std::to_string(::getpid()));
  fs::create_symlink(victim, trap);
  write_file_atomically(dir.file("out.json"), "new\n");
  EXPECT_EQ(read_text(victim), "keep me\n");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(trap)));
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir.file("out.json"))));
  EXPECT_EQ(read_text(dir.file("out.json")), "new\n");
  EXPECT_EQ(entries(dir), 3u);  // victim, trap, out.json: no temporary left
}

TEST(AtomicFile, FailedWriteKeepsThePreviousFileAndLeavesNoTemporary) {
  TempDir dir;
  const std::string out = dir.write("metrics.json", "previous\n");
  const std::string message =
      testing::output_error_under_file_size_limit(4096, [&] { write_file_atomically(out, std::string(100000, 'x')); });
  EXPECT_NE(message.find(out + ": write failed"), std::string::npos) << message;
  EXPECT_EQ(read_text(out), "previous\n");
  EXPECT_EQ(entries(dir), 1u);
}

TEST(AtomicFile, OutputsKeepTheUsualPermissionsNotATemporaryFilesOwnerOnlyMode) {
  TempDir dir;
  const mode_t mask = ::umask(022);
  write_file_atomically(dir.file("gains.hpp"), "// x\n");
  ::umask(mask);
  struct stat st {};
  ASSERT_EQ(::stat(dir.file("gains.hpp").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
}

TEST(AtomicFile, FifoIsWrittenThroughAndDirectoryOrSymlinkRefusedNeverRenamedOver) {
  TempDir dir;
  const std::string fifo = dir.file("fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Nobody reads it: refused at once, not waited for.
  EXPECT_THROW(write_file_atomically(fifo, "x\n"), OutputError);
  EXPECT_TRUE(fs::is_fifo(fs::symlink_status(fifo)));
  fs::create_directory(dir.file("dir"));
  EXPECT_THROW(write_file_atomically(dir.file("dir"), "x\n"), config::InputError);
  EXPECT_TRUE(fs::is_directory(dir.file("dir")));
  const std::string target = dir.write("target", "theirs\n");
  fs::create_symlink(target, dir.file("link"));
  EXPECT_THROW(write_file_atomically(dir.file("link"), "x\n"), config::InputError);
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir.file("link"))));
  EXPECT_EQ(read_text(target), "theirs\n");
}

TEST(AtomicFile, CharacterDeviceCopyIsWrittenThroughAndAFullOneFailsNamingIt) {
  TempDir dir;
  // Copies of /dev/null and /dev/full made here (root only): the real nodes are never named.
  const std::string null_copy = dir.file("null"), full_copy = dir.file("full");
  if (::mknod(null_copy.c_str(), S_IFCHR | 0600, makedev(1, 3)) != 0 ||
      ::mknod(full_copy.c_str(), S_IFCHR | 0600, makedev(1, 7)) != 0)
    GTEST_SKIP() << "mknod is not permitted here";
  write_file_atomically(null_copy, "discarded\n");
  EXPECT_TRUE(fs::is_character_file(fs::symlink_status(null_copy)));
  try {
    write_file_atomically(full_copy, "x\n");
    FAIL() << "a write to a full device succeeded";
  } catch (const OutputError& e) {
    EXPECT_NE(std::string(e.what()).find(full_copy + ": write failed (No space left on device)"), std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::is_character_file(fs::symlink_status(full_copy)));
  EXPECT_EQ(entries(dir), 2u);
}

}  // namespace
}  // namespace ladrc::output
