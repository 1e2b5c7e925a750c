// The JSON reader (config/json_reader.cpp): pointers it builds and reports.

#include <gtest/gtest.h>

#include <string>

#include "config/input_error.hpp"
#include "config/json_reader.hpp"

namespace ladrc {
namespace {

using config::Json;

TEST(JsonReader, EscapesKeysOfChildPointersAsRfc6901Says) {
  EXPECT_EQ(config::child_pointer("", "we/ird~key"), "/we~1ird~0key");
  EXPECT_EQ(config::child_pointer("/stages", std::size_t{3}), "/stages/3");
  EXPECT_EQ(config::child_pointer("/a~1b", "c"), "/a~1b/c");
  // What it builds resolves back to the value under that key.
  const Json doc = {{"we/ird~key", {{"x", 1}}}};
  EXPECT_EQ(doc.at(Json::json_pointer(config::child_pointer(config::child_pointer("", "we/ird~key"), "x"))), 1);
}

TEST(JsonReader, AppendsAValidationPathWithoutEscapingItsSlashes) {
  config::JsonIssues issues("f.json");
  config::add_validation_issues(issues, "/stages/0/cost", {"weights/x: must be a finite weight >= 0, got -1"});
  ASSERT_EQ(issues.messages().size(), 1u);
  EXPECT_EQ(issues.messages()[0], "/stages/0/cost/weights/x: must be a finite weight >= 0, got -1");
}

TEST(JsonReader, NamesTheEscapedPointerOfASyntaxError) {
  try {
    config::parse_json_text("{\"a/b\": {\"c~d\": [1, }}", "broken.json");
    FAIL() << "expected InputError";
  } catch (const config::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("at /a~1b/c~0d/1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ladrc
