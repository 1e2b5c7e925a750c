#include "distributed/packet.hpp"

#include <cstring>
#include <stdexcept>

namespace ladrc::distributed {

void Packet::append(const void* data, std::size_t size) {
  const auto* p = static_cast<const std::byte*>(data);
  bytes_.insert(bytes_.end(), p, p + size);
}

void Packet::take(void* data, std::size_t size) {
  if (bytes_.size() - read_ < size)
    throw std::runtime_error("message too short: wanted " + std::to_string(size) + " more bytes, " +
                             std::to_string(bytes_.size() - read_) + " left");
  if (size > 0) std::memcpy(data, bytes_.data() + read_, size);
  read_ += size;
}

Packet& Packet::put_u64(std::uint64_t v) {
  append(&v, sizeof v);
  return *this;
}

Packet& Packet::put_f64(double v) {
  append(&v, sizeof v);
  return *this;
}

Packet& Packet::put_f64s(std::span<const double> v) {
  put_u64(v.size());
  append(v.data(), v.size_bytes());
  return *this;
}

Packet& Packet::put_string(std::string_view v) {
  put_u64(v.size());
  append(v.data(), v.size());
  return *this;
}

Packet& Packet::put_packet(const Packet& v) {
  append(v.bytes_.data(), v.bytes_.size());
  return *this;
}

std::uint64_t Packet::u64() {
  std::uint64_t v = 0;
  take(&v, sizeof v);
  return v;
}

double Packet::f64() {
  double v = 0.0;
  take(&v, sizeof v);
  return v;
}

std::vector<double> Packet::f64s() {
  const std::uint64_t n = u64();
  if (n > (bytes_.size() - read_) / sizeof(double))
    throw std::runtime_error("message too short for " + std::to_string(n) + " doubles");
  std::vector<double> v(n);
  take(v.data(), n * sizeof(double));
  return v;
}

std::string Packet::string() {
  const std::uint64_t n = u64();
  if (n > bytes_.size() - read_)
    throw std::runtime_error("message too short for a string of " + std::to_string(n) + " bytes");
  std::string s(n, '\0');
  take(s.data(), n);
  return s;
}

}  // namespace ladrc::distributed
