// The controller runtime (control/) is what another build compiles: its headers may include
// only the C++ standard library and each other (no Eigen, NLopt, OpenMP or JSON), and the
// umbrella header control/runtime.hpp names every one of them.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <string>

#include "test_support.hpp"

namespace {

namespace fs = std::filesystem;

std::set<std::string> runtime_headers() {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(ladrc::testing::source_path("control"))) {
    if (entry.path().extension() == ".hpp") names.insert(entry.path().filename().string());
  }
  return names;
}

TEST(RuntimeHeaders, IncludeOnlyTheStandardLibraryAndEachOther) {
  const std::set<std::string> headers = runtime_headers();
  ASSERT_GT(headers.size(), 10u);
  // A standard header is <lower_case_name>: no folder, no extension (Eigen/Dense, omp.h,
  // nlopt.hpp and nlohmann/json.hpp all fail this). Quoted includes must be runtime headers
  // named by file alone, which resolves beside the includer wherever the folder is installed
  // (docs/integration.md): "control/x.hpp" would reach a firmware's own control/ folder.
  const std::regex include(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  const std::regex standard("[a-z_]+");
  const std::regex runtime("([a-z_]+\\.hpp)");
  for (const std::string& name : headers) {
    std::ifstream in(ladrc::testing::source_path("control/" + name));
    std::string line;
    while (std::getline(in, line)) {
      std::smatch m;
      if (!std::regex_search(line, m, include)) continue;
      const std::string target = m[2];
      std::smatch r;
      if (m[1] == "<") {
        EXPECT_TRUE(std::regex_match(target, standard)) << name << ": " << line;
      } else {
        EXPECT_TRUE(std::regex_match(target, r, runtime) && headers.count(r[1]) == 1) << name << ": " << line;
      }
    }
  }
}

TEST(RuntimeHeaders, UmbrellaHeaderIncludesEveryRuntimeHeader) {
  const std::string umbrella = ladrc::testing::read_text(ladrc::testing::source_path("control/runtime.hpp"));
  for (const std::string& name : runtime_headers()) {
    if (name == "runtime.hpp") continue;
    EXPECT_NE(umbrella.find("#include \"" + name + "\""), std::string::npos) << name;
  }
}

}  // namespace
