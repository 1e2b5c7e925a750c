#pragma once
// The body of one message between ranks: values appended in order and read back in the
// same order. Values travel as the raw bytes of this build's representation, so doubles
// arrive bit for bit; every rank must run the same build (docs/distributed.md), which the
// tuner's handshake checks.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ladrc::distributed {

class Packet {
 public:
  Packet() = default;
  explicit Packet(std::vector<std::byte> bytes) : bytes_(std::move(bytes)) {}

  Packet& put_u64(std::uint64_t v);
  Packet& put_f64(double v);
  Packet& put_f64s(std::span<const double> v);  // length, then the values
  Packet& put_string(std::string_view v);       // length, then the characters
  Packet& put_packet(const Packet& v);          // v's bytes as they are (read on with this packet)

  // Readers throw std::runtime_error when the packet holds fewer bytes than asked for:
  // a message that does not match what the reader expects is a protocol error.
  std::uint64_t u64();
  double f64();
  std::vector<double> f64s();
  std::string string();

  const std::vector<std::byte>& bytes() const { return bytes_; }
  bool fully_read() const { return read_ == bytes_.size(); }

 private:
  void append(const void* data, std::size_t size);
  void take(void* data, std::size_t size);

  std::vector<std::byte> bytes_;
  std::size_t read_ = 0;
};

}  // namespace ladrc::distributed
