// What a single-file output may name, checked before any work (output/output_path.hpp).

#include "output/output_path.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <string>

#include "config/input_error.hpp"
#include "test_support.hpp"

namespace ladrc::output {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

std::string refusal(const std::string& path) {
  try {
    check_output_path(path, "--metrics");
  } catch (const config::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(OutputPath, DashIsStandardOutputAndAFileOrNothingIsAFile) {
  TempDir dir;
  EXPECT_EQ(check_output_path("-", "--metrics"), OutputTarget::kStandardOutput);
  EXPECT_EQ(check_output_path(dir.file("new.json"), "--metrics"), OutputTarget::kFile);
  EXPECT_EQ(check_output_path(dir.write("old.json", "{}"), "--metrics"), OutputTarget::kFile);
}

TEST(OutputPath, FifoIsAStreamAndDirectorySymlinkAndSocketAreRefusedNamingWhatTheyAre) {
  TempDir dir;
  ASSERT_EQ(::mkfifo(dir.file("fifo").c_str(), 0600), 0);
  EXPECT_EQ(check_output_path(dir.file("fifo"), "--metrics"), OutputTarget::kStream);
  fs::create_directory(dir.file("dir"));
  EXPECT_NE(refusal(dir.file("dir")).find("--metrics " + dir.file("dir") + ": exists and is a directory"),
            std::string::npos);
  fs::create_symlink(dir.write("file", "x"), dir.file("link"));
  EXPECT_NE(refusal(dir.file("link")).find("is a symbolic link"), std::string::npos);
  const int s = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  const std::string socket_path = dir.file("sock");
  ASSERT_LT(socket_path.size(), sizeof address.sun_path);
  std::strcpy(address.sun_path, socket_path.c_str());
  ASSERT_EQ(::bind(s, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  EXPECT_NE(refusal(socket_path).find("is a socket"), std::string::npos);
  ::close(s);
  EXPECT_NE(refusal(dir.file("missing/x.json")).find("does not exist"), std::string::npos);
}

TEST(OutputPath, AnInputOfTheRunOrTwoOutputsOnOneFileAreRefused) {
  TempDir dir;
  const std::string job = dir.write("job.json", "{}");
  EXPECT_THROW(refuse_input_as_output(job, "--log-jsonl", {"other.json", job}), config::InputError);
  // The same file under another name.
  fs::create_directory(dir.file("sub"));
  EXPECT_THROW(refuse_input_as_output(dir.file("sub/../job.json"), "--log-jsonl", {job}), config::InputError);
  EXPECT_NO_THROW(refuse_input_as_output(dir.file("log.jsonl"), "--log-jsonl", {job}));
  EXPECT_THROW(refuse_shared_outputs({{"--trace", "-"}, {"--metrics", "-"}}), config::InputError);
  EXPECT_THROW(refuse_shared_outputs({{"--trace", dir.file("a")}, {"--metrics", dir.file("sub/../a")}}),
               config::InputError);
  EXPECT_NO_THROW(refuse_shared_outputs({{"--trace", "-"}, {"--metrics", dir.file("a")}, {"--sweep-json", ""}}));
}

}  // namespace
}  // namespace ladrc::output
