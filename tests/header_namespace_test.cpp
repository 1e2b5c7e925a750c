// The generated gains.hpp compiles in another build whatever name the job gives its
// namespace (config/header_namespace.hpp): a keyword, alternative token, reserved name or
// common macro is refused at /header_namespace; every accepted name of a tricky sample
// compiles with g++ in -std=c++17 and -std=gnu++17 (which defines `linux` and `unix`) after
// the C library headers that define the macros.

#include "config/header_namespace.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "config/input_error.hpp"
#include "tune_test_support.hpp"
#include "tuning/tune_outputs.hpp"

namespace ladrc {
namespace {

using namespace ladrc::testing;

std::string refusal(const std::string& name) {
  nlohmann::json job = tiny_job_json();
  job["header_namespace"] = name;
  try {
    parse_tiny_job(job);
  } catch (const config::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(HeaderNamespace, KeywordsAlternativeTokensReservedAndMacroNamesAreRefusedAtThePointer) {
  for (const char* name :
       {"int",    "class",    "namespace", "nullptr", "and",     "or",       "not",      "bitand", "bitor",
        "xor",    "compl",    "and_eq",    "not_eq",  "char8_t", "co_await", "requires", "__x",    "a__b",
        "_Gains", "_lower",   "NULL",      "EOF",     "errno",   "main",     "linux",    "unix",   "assert",
        "stdin",  "stdout",   "stderr",    "std",     "1x",      "a-b",      "",         "ERANGE", "EDOM",
        "EILSEQ", "LC_CTYPE", "SIGHUP",    "SIGKILL", "GAINS2"}) {
    const std::string message = refusal(name);
    EXPECT_NE(message.find("/header_namespace"), std::string::npos) << "accepted: \"" << name << "\"";
  }
}

TEST(HeaderNamespace, AcceptedNamesCompileInCxx17AndGnuxx17AfterTheCLibraryHeaders) {
  TempDir dir;
  for (const char* name : {"tuned_gains", "linux_gains", "unix2", "Main", "and_gains", "x", "Erange"}) {
    nlohmann::json json = tiny_job_json();
    json["header_namespace"] = name;
    const config::Job job = parse_tiny_job(json);
    tuning::TuneOutcome outcome;
    outcome.gains = job.initial_gains;
    dir.write(std::string(name) + ".hpp", tuning::gains_header(job, outcome));
    const std::string source = dir.write(
        std::string(name) + ".cpp",
        "#include <cassert>\n#include <cerrno>\n#include <csignal>\n#include <cstdio>\n#include <cstdlib>\n"
        "#include <cstddef>\n#include \"" +
            std::string(name) + ".hpp\"\nstatic_assert(" + name + "::kTuned.loops[8].order == 2);\nint main() {}\n");
    for (const char* mode : {"-std=c++17", "-std=gnu++17"}) {
      const std::string compile = "g++ " + std::string(mode) + " -fsyntax-only -Wall -Werror " + source;
      EXPECT_EQ(std::system(compile.c_str()), 0) << name << " " << mode;
    }
  }
}

}  // namespace
}  // namespace ladrc
