// The MPI layer's packets: values in order and bit for bit, malformed lengths refused.

#include "distributed/packet.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace {

TEST(DistributedPacket, ValuesComeBackInOrderAndBitForBit) {
  ladrc::distributed::Packet p;
  const std::vector<double> v{0.1, -0.0, 1e-310};
  p.put_u64(42).put_f64s(v).put_string("stage x").put_f64(3.5);
  ladrc::distributed::Packet q(p.bytes());
  EXPECT_EQ(q.u64(), 42u);
  const std::vector<double> back = q.f64s();
  ASSERT_EQ(back.size(), 3u);
  for (std::size_t i = 0; i < v.size(); ++i)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(back[i]), std::bit_cast<std::uint64_t>(v[i]));
  EXPECT_EQ(q.string(), "stage x");
  EXPECT_EQ(q.f64(), 3.5);
  EXPECT_TRUE(q.fully_read());
  EXPECT_THROW(q.u64(), std::runtime_error);
}

TEST(DistributedPacket, ALengthPastTheEndIsAProtocolError) {
  ladrc::distributed::Packet p;
  p.put_u64(1000);  // claims 1000 doubles, holds none
  ladrc::distributed::Packet q(p.bytes());
  EXPECT_THROW(q.f64s(), std::runtime_error);
}

}  // namespace
