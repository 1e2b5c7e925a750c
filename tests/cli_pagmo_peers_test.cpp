// The pagmo: peers of `compare` and `optimize` as a user meets them: libpagmo is loaded only
// by a run that names one (optimizer/pagmo/pagmo_module.hpp: its load costs ~55 ms), and a
// bad name or a missing module is bad input naming the option. Compiled only in a build that
// found pagmo2 (LADRC_HAVE_PAGMO, set by linking ladrc::optimizer_pagmo).

#ifdef LADRC_HAVE_PAGMO

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "optimizer/pagmo/pagmo_module.hpp"
#include "test_support.hpp"

namespace {

using namespace ladrc::testing;

// glibc's loader names every shared object it opens on stderr under LD_DEBUG=files.
bool loads_libpagmo(const CommandResult& r) { return r.output.find("libpagmo.so") != std::string::npos; }

CommandResult run_cli_tracing_loads(const std::string& arguments) {
  return run_shell("LD_DEBUG=files " + std::string(LADRC_CLI_PATH) + " " + arguments);
}

const std::string kPagmoRun = "optimize --problem sphere --dim 3 --budget 40 --threads 1 --json --optimizer ";

TEST(CliPagmoPeers, LoadLibpagmoOnlyWhenARunNamesOne) {
  for (const std::string& args : {std::string("--version"), std::string("tune --help"), kPagmoRun + "hpso"}) {
    const CommandResult r = run_cli_tracing_loads(args);
    EXPECT_EQ(r.exit_code, 0) << args << "\n" << r.output;
    EXPECT_FALSE(loads_libpagmo(r)) << args;
  }
  const CommandResult r = run_cli_tracing_loads(kPagmoRun + "pagmo:cmaes");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(loads_libpagmo(r)) << r.output;
}

TEST(CliPagmoPeers, RunBesideOurOwnOptimisersInCompare) {
  TempDir dir;
  const auto r = run_cli("compare " + source_path("configs/quick.json") +
                         " --stage yaw --optimizers hpso,pagmo:cmaes --seeds 1 --budget 60 --threads 1 --quiet --out " +
                         dir.file("out"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto report = nlohmann::json::parse(read_text(dir.file("out/compare.json")));
  ASSERT_EQ(report["runs"].size(), 2u);
  EXPECT_EQ(report["runs"][1]["optimizer"], "pagmo:cmaes");
  for (const auto& run : report["runs"]) EXPECT_LE(run["evaluations"].get<int>(), 60);
}

TEST(CliPagmoPeers, ExitTwoNamingTheOptionWithoutLoadingPagmoWhenTheNameIsUnknown) {
  const CommandResult r = run_cli_tracing_loads(kPagmoRun + "pagmo:nsga2");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--optimizer"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nsga2"), std::string::npos) << r.output;
  EXPECT_FALSE(loads_libpagmo(r));

  TempDir dir;
  expect_refused(
      "compare " + source_path("configs/quick.json") + " --optimizers hpso,pagmo:NOPE --out " + dir.file("out"),
      "--optimizers pagmo:NOPE");
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
}

TEST(CliPagmoPeers, ExitTwoNamingTheOptionAndTheModuleWhenTheModuleIsMissingOrBroken) {
  // A copy of the tool without the module beside it, as an install that lost it.
  TempDir dir;
  std::filesystem::create_directories(dir.file("bin"));
  std::filesystem::copy_file(LADRC_CLI_PATH, dir.file("bin/ladrc-tune"));
  const std::string tool = dir.file("bin/ladrc-tune") + " ";
  const std::filesystem::path module = std::filesystem::path(dir.file("bin")) / ladrc::optimizer::kPagmoModulePath;

  const CommandResult ours = run_shell(tool + kPagmoRun + "hpso");
  EXPECT_EQ(ours.exit_code, 0) << ours.output;  // the tool needs no module for its own optimisers
  const CommandResult missing = run_shell(tool + kPagmoRun + "pagmo:cmaes");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("--optimizer"), std::string::npos) << missing.output;
  EXPECT_NE(missing.output.find(module.lexically_normal().string()), std::string::npos) << missing.output;
  const CommandResult compare = run_shell(tool + "compare " + source_path("configs/quick.json") +
                                          " --optimizers hpso,pagmo:sade --out " + dir.file("out"));
  EXPECT_EQ(compare.exit_code, 2) << compare.output;
  EXPECT_NE(compare.output.find("--optimizers pagmo:sade"), std::string::npos) << compare.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));

  std::filesystem::create_directories(module.parent_path());
  dir.write(module.lexically_relative(dir.path()).string(), "not a shared object\n");
  const CommandResult broken = run_shell(tool + kPagmoRun + "pagmo:cmaes");
  EXPECT_EQ(broken.exit_code, 2) << broken.output;
  EXPECT_NE(broken.output.find("--optimizer"), std::string::npos) << broken.output;
  EXPECT_NE(broken.output.find("cannot be loaded"), std::string::npos) << broken.output;
}

}  // namespace

#endif  // LADRC_HAVE_PAGMO
