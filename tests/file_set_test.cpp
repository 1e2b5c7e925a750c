// tune's outputs as one set (output/file_set.hpp): a commit switches every file at once,
// the previous generation goes, an earlier version's plain files are adopted without a moment
// of mix, a failure leaves the previous set whole, and what killed runs left is removed.

#include "output/file_set.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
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

const std::vector<std::string> kNames = {"a.json", "b.hpp", "c.md"};

std::vector<SetFile> set_of(const std::string& tag) {
  std::vector<SetFile> files;
  for (const std::string& n : kNames) files.push_back({n, tag + " " + n + "\n"});
  return files;
}

void expect_set(const std::string& dir, const std::string& tag) {
  for (const std::string& n : kNames) EXPECT_EQ(read_text(dir + "/" + n), tag + " " + n + "\n") << n;
}

std::set<std::string> listing(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

std::size_t generations(const std::string& dir) {
  std::size_t n = 0;
  for (const std::string& name : listing(dir)) n += name.rfind(".gen-", 0) == 0 ? 1 : 0;
  return n;
}

TEST(FileSet, CommitSwitchesEveryFileAndKeepsOnlyTheCommittedGeneration) {
  TempDir dir;
  const std::string out = dir.path().string();
  commit_file_set(out, set_of("first"));
  expect_set(out, "first");
  commit_file_set(out, set_of("second"));
  expect_set(out, "second");
  EXPECT_EQ(generations(out), 1u);
  for (const std::string& n : kNames) EXPECT_EQ(fs::read_symlink(out + "/" + n).string(), ".current/" + n);
  EXPECT_EQ(listing(out), (std::set<std::string>{".current", fs::read_symlink(out + "/.current").string(), "a.json",
                                                 "b.hpp", "c.md"}));
}

TEST(FileSet, CommitWorksInTheCurrentDirectory) {
  TempDir dir;
  const fs::path before = fs::current_path();
  fs::current_path(dir.path());
  commit_file_set(".", set_of("here"));
  commit_file_set(".", set_of("again"));
  fs::current_path(before);
  expect_set(dir.path().string(), "again");
}

TEST(FileSet, PlainFilesOfAnEarlierVersionAreAdoptedAndThenReplacedWhole) {
  TempDir dir;
  const std::string out = dir.path().string();
  for (const std::string& n : kNames) dir.write(n, "old " + n + "\n");
  check_file_set(out, kNames, "--out");  // accepted: they are ours
  commit_file_set(out, set_of("new"));
  expect_set(out, "new");
  EXPECT_EQ(generations(out), 1u);
}

TEST(FileSet, FailedWriteLeavesThePreviousSetWholeAndNoGeneration) {
  TempDir dir;
  const std::string out = dir.path().string();
  commit_file_set(out, set_of("previous"));
  const std::set<std::string> before = listing(out);
  std::vector<SetFile> big = set_of("next");
  big[1].content = std::string(100000, 'x');  // the second file does not fit
  const std::string message = testing::output_error_under_file_size_limit(4096, [&] { commit_file_set(out, big); });
  EXPECT_NE(message.find(out + "/b.hpp: write failed"), std::string::npos) << message;
  expect_set(out, "previous");
  EXPECT_EQ(listing(out), before);
}

TEST(FileSet, OccupiedNameIsRefusedBeforeAndAtTheCommitLeavingThePreviousSet) {
  TempDir dir;
  const std::string out = dir.path().string();
  commit_file_set(out, set_of("previous"));
  fs::remove(out + "/c.md");
  fs::create_directory(out + "/c.md");
  EXPECT_THROW(check_file_set(out, kNames, "--out"), config::InputError);
  EXPECT_THROW(commit_file_set(out, set_of("next")), config::InputError);
  EXPECT_EQ(read_text(out + "/a.json"), "previous a.json\n");
  EXPECT_EQ(generations(out), 1u);
  fs::remove(out + "/c.md");
  fs::create_symlink(dir.write("theirs", "x\n"), out + "/c.md");  // a link that is not the set's own
  EXPECT_THROW(check_file_set(out, kNames, "--out"), config::InputError);
  EXPECT_EQ(fs::read_symlink(out + "/c.md").string(), dir.file("theirs"));
}

TEST(FileSet, WhatAKilledRunLeftIsRemovedAndTheCommittedSetAndLookAlikesKept) {
  TempDir dir;
  const std::string out = dir.path().string();
  commit_file_set(out, set_of("kept"));
  fs::create_directory(out + "/.gen-killedRun123");
  dir.write(".gen-killedRun123/a.json", "half\n");
  fs::create_symlink(".gen-killedRun123", out + "/.current.tmp-abcdefghijkl");
  dir.write(".a.json.abcdefghijkl.tmp", "half\n");
  dir.write(".c.md.tmp.4242", "an earlier version's temporary\n");
  dir.write("notes.txt", "the user's\n");
  fs::create_directory(out + "/.gen-mynotes");  // the user's, named alike
  dir.write(".gen-mynotes/a.txt", "keep\n");
  remove_stale_generations(out, kNames);
  expect_set(out, "kept");
  EXPECT_EQ(read_text(out + "/.gen-mynotes/a.txt"), "keep\n");
  fs::remove_all(out + "/.gen-mynotes");
  EXPECT_EQ(generations(out), 1u);
  const std::set<std::string> left = listing(out);
  EXPECT_EQ(
      left.count(".current.tmp-abcdefghijkl") + left.count(".a.json.abcdefghijkl.tmp") + left.count(".c.md.tmp.4242"),
      0u);
  EXPECT_EQ(left.count("notes.txt"), 1u);
}

}  // namespace
}  // namespace ladrc::output
