// The command line as a whole: --version and --help on every subcommand.

#include <gtest/gtest.h>

#include <string>

#include "test_support.hpp"

namespace {

using ladrc::testing::run_cli;

TEST(Cli, VersionAndHelpExitZero) {
  const auto version = run_cli("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.output.find("ladrc-tune"), std::string::npos);
  EXPECT_EQ(run_cli("--help").exit_code, 0);
  EXPECT_EQ(run_cli("simulate --help").exit_code, 0);
  EXPECT_EQ(run_cli("simulate --version").exit_code, 0);
  EXPECT_EQ(run_cli("no-such-command").exit_code, 2);
}

}  // namespace
