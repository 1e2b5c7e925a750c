// Replays every input in tests/fuzz/crashes/ through the entry points the libFuzzer targets
// use (tests/fuzz/fuzz_entry.hpp): each must load or be refused with InputError, never
// crash or throw anything else. The file name says which parser it is for
// (job-*, scenario-*, gains-*) and what it broke; docs/hardening.md lists them.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "tests/fuzz/fuzz_entry.hpp"

namespace ladrc {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> crash_inputs() {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(testing::source_path("tests/fuzz/crashes"))) {
    if (e.is_regular_file() && e.path().filename() != "README.md") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(FuzzRegression, EveryRecordedCrashInputLoadsOrIsRefusedWithInputError) {
  const std::vector<fs::path> files = crash_inputs();
  ASSERT_FALSE(files.empty()) << "tests/fuzz/crashes/ holds the inputs that once broke a parser";
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    const std::string name = file.filename().string();
    const std::string text = testing::read_text(file.string());
    if (name.rfind("job-", 0) == 0)
      EXPECT_NO_THROW((void)fuzz::job_text(text));
    else if (name.rfind("scenario-", 0) == 0)
      EXPECT_NO_THROW((void)fuzz::scenario_text(text));
    else if (name.rfind("gains-", 0) == 0)
      EXPECT_NO_THROW((void)fuzz::gains_text(text));
    else
      ADD_FAILURE() << name << ": name it job-*, scenario-* or gains-* so it replays through its parser";
  }
}

// The seed corpus is the shipped configs: each must load, or the fuzzer starts from refusals.
TEST(FuzzRegression, ShippedConfigsAreAcceptedByTheFuzzEntryPoints) {
  for (const char* job : {"configs/paper.json", "configs/quick.json"})
    EXPECT_EQ(fuzz::job_text(testing::read_text(testing::source_path(job))), fuzz::Outcome::kAccepted) << job;
  for (const auto& e : fs::directory_iterator(testing::source_path("configs/scenarios")))
    EXPECT_EQ(fuzz::scenario_text(testing::read_text(e.path().string())), fuzz::Outcome::kAccepted) << e.path();
  EXPECT_EQ(fuzz::gains_text(testing::read_text(testing::source_path("configs/gains/hand_picked.json"))),
            fuzz::Outcome::kAccepted);
}

}  // namespace
}  // namespace ladrc
