// The gains.json loader of the full library (config/gains_file.hpp, issue 8 item 4): what a
// simulator linked against ladrc::app_lib reads instead of a compiled-in gains.hpp. It
// checks format and version and names every bad field by its JSON pointer, all at once.

#include <gtest/gtest.h>

#include <string>

#include "config/gains_file.hpp"
#include "config/input_error.hpp"
#include "config/json_reader.hpp"

namespace ladrc::app {
namespace {

std::string error_of(const std::string& text) {
  try {
    config::parse_gains(config::Json::parse(text), "g.json");
  } catch (const config::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RuntimeGainsFile, ReadsEveryLoopOfAWellFormedFile) {
  const config::GainsFile g = config::parse_gains(config::Json::parse(R"({"format": "ladrc-gains", "version": 1,
      "controllers": {"theta": {"order": 2, "b0": 100, "w0": 45, "wc": 15}},
      "fixed": {"vz": {"order": 1, "b0": 0.5, "w0": 18, "wc": 6}}})"),
                                                  "g.json");
  const int theta = control::loop_index(control::Loop::kTheta), vz = control::loop_index(control::Loop::kVz);
  EXPECT_TRUE(g.has_ladrc[theta]);
  EXPECT_TRUE(g.has_ladrc[vz]);
  EXPECT_FALSE(g.has_ladrc[control::loop_index(control::Loop::kX)]);
  EXPECT_EQ(g.ladrc[theta].b0, 100.0);
  EXPECT_EQ(g.ladrc[theta].w0, 45.0);
  EXPECT_EQ(g.ladrc[vz].wc, 6.0);
}

TEST(RuntimeGainsFile, RefusesAnotherFormatOrVersionNamingTheField) {
  const std::string wrong_format = error_of(R"({"format": "ladrc-gain", "version": 1, "controllers": {}})");
  EXPECT_NE(wrong_format.find("g.json:/format: must be \"ladrc-gains\""), std::string::npos) << wrong_format;
  const std::string wrong_version = error_of(R"({"format": "ladrc-gains", "version": 2, "controllers": {}})");
  EXPECT_NE(wrong_version.find("g.json:/version: unsupported version 2"), std::string::npos) << wrong_version;
  const std::string no_version = error_of(R"({"format": "ladrc-gains", "controllers": {}})");
  EXPECT_NE(no_version.find("/version: is required"), std::string::npos) << no_version;
}

TEST(RuntimeGainsFile, ReportsEveryBadFieldByItsPointer) {
  const std::string e = error_of(R"({"format": "ladrc-gains", "version": 1,
      "controllers": {"theta": {"order": 1, "b0": -3, "w0": "fast"}, "tehta": {}}})");
  for (const char* expected :
       {"/controllers/theta/order: loop theta is of order 2, got 1", "/controllers/theta/b0: must be positive",
        "/controllers/theta/w0: must be a number", "/controllers/theta/wc: is required",
        "/controllers/tehta: unknown loop \"tehta\" (did you mean \"theta\"?)"}) {
    EXPECT_NE(e.find(expected), std::string::npos) << expected << "\n" << e;
  }
}

}  // namespace
}  // namespace ladrc::app
