// A directory replaced whole (output/staged_directory.hpp): the new tree appears in one
// step, what it does not write is kept, an unfinished stage changes nothing, and what a
// killed run left beside the directory is removed by the next, but not a live run's stage.

#include "output/staged_directory.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include "config/input_error.hpp"
#include "output/output_error.hpp"
#include "test_support.hpp"

namespace ladrc {
namespace {

namespace fs = std::filesystem;
using output::StagedDirectory;
using testing::read_text;
using testing::TempDir;

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// Every name in `parent`, so a test sees a stage left behind.
std::set<std::string> names_in(const fs::path& parent) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(parent)) names.insert(e.path().filename().string());
  return names;
}

// The run's own outputs in these tests: claims.csv and data/.
const StagedDirectory::IsOurs kOurs = [](const fs::path& relative) {
  return relative == "claims.csv" || *relative.begin() == "data";
};

ino_t inode_of(const fs::path& path) {
  struct stat st {};
  return ::lstat(path.c_str(), &st) == 0 ? st.st_ino : 0;
}

TEST(StagedDirectory, CommitReplacesTheTreeWholeKeepingWhatIsNotOursWithItsModeAndNothingOfOursItDidNotWrite) {
  TempDir dir;
  const fs::path out = dir.path() / "rep";
  write(out / "claims.csv", "old\n");
  write(out / "data" / "fig.dat", "old data\n");
  write(out / "data" / "retired.dat", "from a figure no longer drawn\n");
  write(out / ".gitignore", "data/\n");
  write(out / "tune" / "gains.json", "{}\n");
  fs::create_symlink("gains.json", out / "tune" / "link");
  const ino_t kept_inode = inode_of(out / ".gitignore");
  fs::permissions(out, fs::perms::owner_all);  // a private report stays private
  {
    StagedDirectory staged(out.string(), "--out", kOurs);
    EXPECT_EQ(staged.target(), fs::canonical(out).string());
    write(fs::path(staged.path()) / "claims.csv", "new\n");
    write(fs::path(staged.path()) / "data" / "fig.dat", "new data\n");
    EXPECT_EQ(read_text((out / "claims.csv").string()), "old\n") << "nothing visible before the commit";
    staged.commit();
  }
  EXPECT_EQ(read_text((out / "claims.csv").string()), "new\n");
  EXPECT_EQ(read_text((out / "data" / "fig.dat").string()), "new data\n");
  EXPECT_FALSE(fs::exists(out / "data" / "retired.dat")) << "an output of ours the new tree does not write is dropped";
  EXPECT_EQ(read_text((out / ".gitignore").string()), "data/\n");
  EXPECT_EQ(inode_of(out / ".gitignore"), kept_inode) << "kept as the same file, not a copy";
  EXPECT_EQ(read_text((out / "tune" / "gains.json").string()), "{}\n");
  EXPECT_EQ(fs::read_symlink(out / "tune" / "link"), "gains.json");
  EXPECT_EQ(names_in(dir.path()), std::set<std::string>{"rep"}) << "the previous tree is removed";
  EXPECT_EQ(fs::status(out).permissions(), fs::perms::owner_all);
}

TEST(StagedDirectory, AUsersDirectoryWhereTheNewTreeWritesAFileFailsTheCommitAndIsKept) {
  TempDir dir;
  const fs::path out = dir.path() / "rep";
  write(out / "notes" / "mine.txt", "keep\n");
  {
    StagedDirectory staged(out.string(), "--out", kOurs);
    write(fs::path(staged.path()) / "notes", "a file of the run's");
    EXPECT_THROW(staged.commit(), output::OutputError);
  }
  EXPECT_EQ(read_text((out / "notes" / "mine.txt").string()), "keep\n");
}

TEST(StagedDirectory, AMissingDirectoryIsCreatedByTheCommitAloneATrailingSlashIncluded) {
  TempDir dir;
  const fs::path out = dir.path() / "a" / "rep";
  {
    StagedDirectory staged(out.string() + "/", "--out", kOurs);
    write(fs::path(staged.path()) / "report.md", "# new\n");
    EXPECT_FALSE(fs::exists(out));
    staged.commit();
  }
  EXPECT_EQ(read_text((out / "report.md").string()), "# new\n");
  EXPECT_EQ(names_in(out.parent_path()), std::set<std::string>{"rep"});
}

TEST(StagedDirectory, AnUncommittedStageLeavesThePreviousTreeAndNoStage) {
  TempDir dir;
  const fs::path out = dir.path() / "rep";
  write(out / "claims.csv", "old\n");
  {
    StagedDirectory staged(out.string(), "--out", kOurs);
    write(fs::path(staged.path()) / "claims.csv", "half-written");
  }  // an exception on the way to the commit ends here
  EXPECT_EQ(read_text((out / "claims.csv").string()), "old\n");
  EXPECT_EQ(names_in(dir.path()), std::set<std::string>{"rep"});
}

TEST(StagedDirectory, TheWorkingDirectoryOrAParentOfItAFileOrALinkToNothingIsRefused) {
  TempDir dir;
  fs::create_directories(dir.path() / "rep" / "inner");
  write(dir.path() / "file", "x");
  const fs::path cwd = fs::current_path();
  fs::current_path(dir.path() / "rep" / "inner");
  EXPECT_THROW(StagedDirectory(".", "--out", kOurs), config::InputError);
  EXPECT_THROW(StagedDirectory("..", "--out", kOurs), config::InputError);
  EXPECT_THROW(StagedDirectory((dir.path() / "file").string(), "--out", kOurs), config::InputError);
  fs::create_symlink(dir.path() / "nowhere", dir.path() / "dangling");
  EXPECT_THROW(StagedDirectory((dir.path() / "dangling").string(), "--out", kOurs), config::InputError);
  fs::current_path(cwd);
  EXPECT_EQ(names_in(dir.path()), (std::set<std::string>{"dangling", "file", "rep"}))
      << "no stage made before a refusal";
}

TEST(StagedDirectory, StagesLeftByAKilledRunAreRemovedALiveRunsAndLookAlikesAreKept) {
  TempDir dir;
  const fs::path out = dir.path() / "rep";
  write(out / "claims.csv", "old\n");
  write(dir.path() / ".rep.staged-killedXXXXXX" / "claims.csv", "a killed run's\n");
  write(dir.path() / ".rep.staged-liveXXXXXXXX" / "claims.csv", "a live run's\n");
  const int live = ::open((dir.path() / ".rep.staged-liveXXXXXXXX").c_str(), O_RDONLY | O_DIRECTORY);
  ASSERT_GE(live, 0);
  ASSERT_EQ(::flock(live, LOCK_EX | LOCK_NB), 0);
  write(dir.path() / ".other.staged-XXXXXXXXXXXX" / "f", "another directory's: not ours to judge\n");
  write(dir.path() / ".rep.staged-mybackup" / "thesis.tex", "only starts like a stage\n");
  write(dir.path() / ".rep.staged-mybackup.old" / "thesis.tex", "only starts like a stage\n");
  {
    StagedDirectory staged(out.string(), "--out", kOurs);
    EXPECT_FALSE(fs::exists(dir.path() / ".rep.staged-killedXXXXXX"));
    EXPECT_TRUE(fs::exists(dir.path() / ".rep.staged-liveXXXXXXXX"));
  }
  ::close(live);
  EXPECT_TRUE(fs::exists(dir.path() / ".other.staged-XXXXXXXXXXXX"));
  EXPECT_TRUE(fs::exists(dir.path() / ".rep.staged-mybackup" / "thesis.tex"));
  EXPECT_TRUE(fs::exists(dir.path() / ".rep.staged-mybackup.old" / "thesis.tex"));
}

TEST(StagedDirectory, ASymlinkNamingTheDirectoryIsFollowedAndStays) {
  TempDir dir;
  write(dir.path() / "real" / "claims.csv", "old\n");
  fs::create_directory_symlink("real", dir.path() / "link");
  {
    StagedDirectory staged((dir.path() / "link").string(), "--out", kOurs);
    write(fs::path(staged.path()) / "claims.csv", "new\n");
    staged.commit();
  }
  EXPECT_TRUE(fs::is_symlink(dir.path() / "link"));
  EXPECT_EQ(read_text((dir.path() / "real" / "claims.csv").string()), "new\n");
}

TEST(StagedDirectory, ASecondRunOnTheSameDirectoryIsRefusedNamingTheFirstsPid) {
  TempDir dir;
  const fs::path out = dir.path() / "rep";
  write(out / "claims.csv", "old\n");
  StagedDirectory first(out.string(), "--out", kOurs);
  try {
    StagedDirectory second(out.string(), "--out", kOurs);
    FAIL() << "a second run on a held --out must be refused";
  } catch (const config::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("pid " + std::to_string(::getpid())), std::string::npos) << e.what();
  }
  write(fs::path(first.path()) / "claims.csv", "new\n");
  first.commit();
  // After the exchange the name is the first run's stage, still held.
  EXPECT_THROW(StagedDirectory(out.string(), "--out", kOurs), config::InputError);
}

}  // namespace
}  // namespace ladrc
