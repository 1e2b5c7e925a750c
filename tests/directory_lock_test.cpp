// One run per output directory (output/directory_lock.hpp). flock locks belong to an open
// file description, so a second lock taken in this same process conflicts as another
// process's would.

#include "output/directory_lock.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <string>

#include "config/input_error.hpp"
#include "test_support.hpp"

namespace ladrc::output {
namespace {

TEST(DirectoryLock, SecondLockOnTheSameDirectoryIsRefusedNamingTheHoldersPid) {
  testing::TempDir dir;
  const std::string out = dir.path().string();
  std::optional<DirectoryLock> first(std::in_place, out, "--out");
  try {
    DirectoryLock second(out, "--out");
    FAIL() << "two locks on one directory";
  } catch (const config::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--out " + out + ": another ladrc-tune run (pid " +
                                         std::to_string(::getpid()) + ")"),
              std::string::npos)
        << e.what();
  }
  first.reset();  // released: the next run may lock it
  EXPECT_NO_THROW(DirectoryLock(out, "--out"));
}

TEST(DirectoryLock, ASymlinkPlacedAtTheLockFileIsNotFollowed) {
  testing::TempDir dir;
  const std::string victim = dir.write("victim", "keep\n");
  std::filesystem::create_directory(dir.file("out"));
  std::filesystem::create_symlink(victim, dir.file("out/.lock"));
  EXPECT_THROW(DirectoryLock(dir.file("out"), "--out"), config::InputError);
  EXPECT_EQ(testing::read_text(victim), "keep\n");
}

}  // namespace
}  // namespace ladrc::output
