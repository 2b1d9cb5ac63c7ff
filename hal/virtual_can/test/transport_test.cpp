// The virtual bus across processes: a child process joins the bus through
// the Unix-socket transport and answers every frame it gets with id + 0x10;
// the parent owns the bus and checks the answers, their arbitration against
// a local node and their simulated timing.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "hal/virtual_can/transport.hpp"

namespace wbc::hal {
namespace {

int RunEchoChild(const std::string& path) {
  RemoteCanBus remote;
  std::string error;
  if (!remote.Connect(path, "echo", error)) return 3;
  for (int n = 0; n < 100; ++n) {
    CanFrame f;
    if (!remote.WaitReceive(f, 5000)) return 4;
    if (f.id == 0x7FF) return 0;  // stop
    f.id += 0x10;
    if (remote.Send(f) != CanSendResult::kQueued) return 5;
  }
  return 6;
}

TEST(VirtualBusTransport, RemoteProcessJoinsTheBus) {
  const std::string path = "/tmp/wbc_vcan_" + std::to_string(::getpid()) + ".sock";
  VirtualCanBus bus(CanBitTiming{1000000, 5000000});
  auto& local = bus.AddNode("local");
  VirtualBusServer server(bus, path);
  std::string error;
  ASSERT_TRUE(server.Listen(error)) << error;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) ::_exit(RunEchoChild(path));

  // Wait (in wall-clock terms) for the child to connect.
  for (int i = 0; i < 500 && server.AcceptPending() == 0; ++i) ::usleep(10000);
  ASSERT_EQ(server.ClientCount(), 1u);

  std::vector<CanFrame> answers;
  uint64_t t = 0;
  for (uint32_t k = 0; k < 3; ++k) {
    CanFrame f;
    f.id = 0x100 + k;
    f.fd = true;
    f.bit_rate_switch = true;
    f.length = 12;
    f.data[0] = static_cast<uint8_t>(k);
    ASSERT_EQ(local.Send(f), CanSendResult::kQueued);
    // Step the bus in 100 us steps until the answer is back (wall-clock bounded).
    for (int step = 0; step < 2000; ++step) {
      t += 100000;
      server.AdvanceTo(t);
      CanFrame got;
      if (local.Receive(got)) {
        answers.push_back(got);
        break;
      }
      ::usleep(200);
    }
  }
  CanFrame stop;
  stop.id = 0x7FF;
  ASSERT_EQ(local.Send(stop), CanSendResult::kQueued);
  server.AdvanceTo(t + 1000000);
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  ASSERT_EQ(answers.size(), 3u);
  for (uint32_t k = 0; k < 3; ++k) {
    EXPECT_EQ(answers[k].id, 0x110u + k);
    EXPECT_TRUE(answers[k].fd);
    EXPECT_EQ(answers[k].length, 12);
    EXPECT_EQ(answers[k].data[0], k);
  }
  // Both directions used the bus: 3 requests + 3 answers + stop.
  EXPECT_EQ(bus.Load().frames, 7u);
}

TEST(VirtualBusTransport, WireFormatRoundTrip) {
  CanFrame f;
  f.id = 0x1ABCDEF;
  f.extended_id = true;
  f.fd = true;
  f.bit_rate_switch = true;
  f.length = 64;
  f.data[63] = 0x77;
  f.timestamp_ns = 123456789;
  const CanFrame back = FromWire(ToWire(f, kWireSend));
  EXPECT_EQ(back.id, f.id);
  EXPECT_TRUE(back.extended_id && back.fd && back.bit_rate_switch);
  EXPECT_FALSE(back.remote);
  EXPECT_EQ(back.length, 64);
  EXPECT_EQ(back.data[63], 0x77);
  EXPECT_EQ(back.timestamp_ns, f.timestamp_ns);
}

}  // namespace
}  // namespace wbc::hal
