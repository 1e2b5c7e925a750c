// The output directory a command writes into: created with its parents, refused naming the
// flag and the path when something else stands there.

#include "output/output_directory.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "config/input_error.hpp"
#include "test_support.hpp"

namespace ladrc::output {
namespace {

TEST(OutputDirectory, CreatesTheDirectoryAndItsParents) {
  testing::TempDir dir;
  const std::string out = dir.file("a/b/c");
  prepare_output_directory(out, "--out");
  EXPECT_TRUE(std::filesystem::is_directory(out));
  prepare_output_directory(out, "--out");  // an existing directory is fine
  EXPECT_TRUE(std::filesystem::is_directory(out));
}

TEST(OutputDirectory, RefusesAFileNamingTheFlagAndThePath) {
  testing::TempDir dir;
  const std::string file = dir.write("taken", "not a directory\n");
  try {
    prepare_output_directory(file, "--out");
    FAIL() << "a file was accepted as the output directory";
  } catch (const config::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--out " + file + ": exists and is not a directory");
  }
}

}  // namespace
}  // namespace ladrc::output
