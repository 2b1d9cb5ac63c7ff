// Loopback: two endpoints exchange datagrams; nonblocking receive reports
// "none" when empty, an oversized datagram is reported and dropped, the
// receive path does not allocate. Skipped (with the reason) where the
// sandbox has no IPv4 sockets.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <string>
#include <thread>

#include "hal/udp/udp_endpoint.hpp"
#include "tests/harness/allocation_counter.hpp"

namespace wbc::hal {
namespace {

/// Loopback delivery is immediate on Linux, but poll a little to be safe.
DatagramResult ReceiveSoon(UdpEndpoint& endpoint, uint8_t* buffer, std::size_t capacity) {
  DatagramResult r;
  for (int i = 0; i < 200; ++i) {
    r = endpoint.Receive(buffer, capacity);
    if (r.status != DatagramStatus::kNone) return r;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return r;
}

struct Pair {
  UdpEndpoint receiver, sender;
  std::string error;
  bool Open() {
    if (!receiver.Open(UdpEndpointConfig{}, error)) return false;
    UdpEndpointConfig to_receiver;
    to_receiver.peer_port = receiver.LocalPort();
    return sender.Open(to_receiver, error);
  }
};

TEST(UdpEndpoint, LoopbackDatagramsArriveWholeAndInOrder) {
  Pair pair;
  if (!pair.Open()) GTEST_SKIP() << "no UDP loopback here: " << pair.error;
  std::array<uint8_t, 512> buffer{};
  EXPECT_EQ(pair.receiver.Receive(buffer.data(), buffer.size()).status, DatagramStatus::kNone);
  for (uint8_t k = 0; k < 5; ++k) {
    std::array<uint8_t, 472> message{};
    message.fill(k);
    ASSERT_TRUE(pair.sender.Send(message.data(), message.size()));
  }
  for (uint8_t k = 0; k < 5; ++k) {
    const DatagramResult r = ReceiveSoon(pair.receiver, buffer.data(), buffer.size());
    ASSERT_EQ(r.status, DatagramStatus::kDatagram);
    EXPECT_EQ(r.size, 472u);
    EXPECT_EQ(buffer[0], k);
    EXPECT_EQ(buffer[471], k);
  }
  EXPECT_EQ(pair.receiver.Receive(buffer.data(), buffer.size()).status, DatagramStatus::kNone);
}

TEST(UdpEndpoint, OversizedDatagramIsReportedNotSplit) {
  Pair pair;
  if (!pair.Open()) GTEST_SKIP() << "no UDP loopback here: " << pair.error;
  std::array<uint8_t, 1000> big{};
  ASSERT_TRUE(pair.sender.Send(big.data(), big.size()));
  std::array<uint8_t, 472> buffer{};
  const DatagramResult r = ReceiveSoon(pair.receiver, buffer.data(), buffer.size());
  EXPECT_EQ(r.status, DatagramStatus::kTruncated);
  EXPECT_EQ(r.size, 1000u);
  EXPECT_EQ(pair.receiver.Receive(buffer.data(), buffer.size()).status, DatagramStatus::kNone);
}

TEST(UdpEndpoint, ReceivePathAllocatesNothing) {
  Pair pair;
  if (!pair.Open()) GTEST_SKIP() << "no UDP loopback here: " << pair.error;
  std::array<uint8_t, 64> message{};
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(pair.sender.Send(message.data(), message.size()));
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  std::array<uint8_t, 512> buffer{};
  int received = 0;
  wbc::testing::AllocationCounter counter;
  for (int i = 0; i < 20; ++i) {
    received += pair.receiver.Receive(buffer.data(), buffer.size()).status == DatagramStatus::kDatagram;
  }
  EXPECT_EQ(counter.Count(), 0u);
  EXPECT_EQ(received, 10);
}

TEST(UdpEndpoint, BadAddressesAndClosedEndpointsFailClearly) {
  UdpEndpoint endpoint;
  std::string error;
  UdpEndpointConfig config;
  config.bind_address = "not-an-ip";
  EXPECT_FALSE(endpoint.Open(config, error));
  EXPECT_NE(error.find("not-an-ip"), std::string::npos);
  std::array<uint8_t, 8> buffer{};
  EXPECT_EQ(endpoint.Receive(buffer.data(), buffer.size()).status, DatagramStatus::kError);
  EXPECT_FALSE(endpoint.Send(buffer.data(), buffer.size()));
  if (endpoint.Open(UdpEndpointConfig{}, error)) {
    EXPECT_FALSE(endpoint.Send(buffer.data(), buffer.size()));  // no peer configured
  }
}

}  // namespace
}  // namespace wbc::hal
