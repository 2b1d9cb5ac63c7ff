// The virtual bus: arbitration order, timing and load against hand-computed
// values, filters, queue limits, and each injected fault.
#include <gtest/gtest.h>

#include <vector>

#include "hal/virtual_can/virtual_bus.hpp"

namespace wbc::hal {
namespace {

CanFrame Classic(uint32_t id, uint8_t length = 8) {
  CanFrame f;
  f.id = id;
  f.length = length;
  for (uint8_t i = 0; i < length; ++i) f.data[i] = static_cast<uint8_t>(i + id);
  return f;
}

std::vector<CanFrame> Drain(CanBus& node) {
  std::vector<CanFrame> frames;
  CanFrame f;
  while (node.Receive(f)) frames.push_back(f);
  return frames;
}

TEST(VirtualBus, LowestIdentifierWinsArbitration) {
  VirtualCanBus bus(CanBitTiming{1000000, 5000000});
  auto& a = bus.AddNode("a");
  auto& b = bus.AddNode("b");
  auto& c = bus.AddNode("c");
  auto& listener = bus.AddNode("listener");
  ASSERT_EQ(a.Send(Classic(0x300)), CanSendResult::kQueued);
  ASSERT_EQ(b.Send(Classic(0x100)), CanSendResult::kQueued);
  ASSERT_EQ(c.Send(Classic(0x200)), CanSendResult::kQueued);
  bus.AdvanceTo(1000000);
  const auto frames = Drain(listener);
  ASSERT_EQ(frames.size(), 3u);
  EXPECT_EQ(frames[0].id, 0x100u);
  EXPECT_EQ(frames[1].id, 0x200u);
  EXPECT_EQ(frames[2].id, 0x300u);
  // Back to back, 135 us each (8-byte classic frames at 1 Mbit/s).
  EXPECT_EQ(frames[0].timestamp_ns, 135000u);
  EXPECT_EQ(frames[1].timestamp_ns, 270000u);
  EXPECT_EQ(frames[2].timestamp_ns, 405000u);
  EXPECT_EQ(Drain(a).size(), 2u);  // a sender does not hear itself
}

TEST(VirtualBus, StandardBeatsExtendedWithSameBaseId) {
  CanFrame standard = Classic(0x123);
  CanFrame extended = Classic(0x123u << 18);
  extended.extended_id = true;
  EXPECT_LT(ArbitrationKey(standard), ArbitrationKey(extended));
  CanFrame lower_extended = Classic(0x122u << 18);
  lower_extended.extended_id = true;
  EXPECT_LT(ArbitrationKey(lower_extended), ArbitrationKey(standard));
}

TEST(VirtualBus, FrameIsDeliveredOnlyAtItsEnd) {
  VirtualCanBus bus(CanBitTiming{});
  auto& tx = bus.AddNode("tx");
  auto& rx = bus.AddNode("rx");
  bus.AdvanceTo(1000);
  ASSERT_EQ(tx.Send(Classic(0x10)), CanSendResult::kQueued);
  bus.AdvanceTo(1000 + 134999);
  EXPECT_TRUE(Drain(rx).empty());
  bus.AdvanceTo(1000 + 135000);
  const auto frames = Drain(rx);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].timestamp_ns, 136000u);
}

TEST(VirtualBus, LoadMatchesHandComputation) {
  // 4 FD 12-byte BRS frames (64.6 us each) and 2 classic 8-byte (135 us) per
  // 1 ms period for 10 periods: busy 528.4 us per ms → load 0.5284.
  VirtualCanBus bus(CanBitTiming{1000000, 5000000});
  auto& tx = bus.AddNode("tx");
  bus.AddNode("rx");
  for (int period = 0; period < 10; ++period) {
    bus.AdvanceTo(static_cast<uint64_t>(period) * 1000000u);
    for (uint32_t j = 0; j < 4; ++j) {
      CanFrame f;
      f.id = 0x100 + j;
      f.fd = true;
      f.bit_rate_switch = true;
      f.length = 12;
      ASSERT_EQ(tx.Send(f), CanSendResult::kQueued);
    }
    ASSERT_EQ(tx.Send(Classic(0x200)), CanSendResult::kQueued);
    ASSERT_EQ(tx.Send(Classic(0x201)), CanSendResult::kQueued);
  }
  bus.AdvanceTo(10000000);
  const BusLoadStatistics load = bus.Load();
  EXPECT_EQ(load.frames, 60u);
  EXPECT_EQ(load.busy_ns, 10u * (4u * 64600u + 2u * 135000u));
  EXPECT_NEAR(load.Load(), 0.5284, 1e-9);
}

TEST(VirtualBus, FiltersAndReceiveOverrun) {
  VirtualCanBus bus(CanBitTiming{});
  auto& tx = bus.AddNode("tx");
  auto& rx = bus.AddNode("rx");
  ASSERT_TRUE(rx.AddReceiveFilter(0x100, 0x700));
  ASSERT_EQ(tx.Send(Classic(0x123)), CanSendResult::kQueued);
  ASSERT_EQ(tx.Send(Classic(0x223)), CanSendResult::kQueued);
  bus.AdvanceTo(1000000);
  const auto frames = Drain(rx);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].id, 0x123u);
  // Never read: the receive queue overflows and counts it.
  for (size_t i = 0; i < VirtualCanBus::kQueueCapacity + 5; ++i) {
    ASSERT_EQ(tx.Send(Classic(0x101, 0)), CanSendResult::kQueued);
    bus.AdvanceTo(bus.NowNs() + 100000);
  }
  EXPECT_EQ(rx.Statistics().receive_overruns, 5u);
}

TEST(VirtualBus, TransmitQueueFullNeverBlocks) {
  VirtualCanBus bus(CanBitTiming{});
  auto& tx = bus.AddNode("tx");
  for (size_t i = 0; i < VirtualCanBus::kQueueCapacity; ++i) ASSERT_EQ(tx.Send(Classic(0x1)), CanSendResult::kQueued);
  EXPECT_EQ(tx.Send(Classic(0x1)), CanSendResult::kQueueFull);
  EXPECT_EQ(tx.Statistics().send_queue_full, 1u);
  CanFrame bad = Classic(0x1);
  bad.length = 9;
  EXPECT_EQ(tx.Send(bad), CanSendResult::kInvalid);
}

TEST(VirtualBus, DropCorruptAndDelayFaults) {
  VirtualCanBus bus(CanBitTiming{}, 42);
  auto& tx = bus.AddNode("tx");
  auto& rx = bus.AddNode("rx");
  bus.SetFaults(tx, VirtualCanFaults{1.0, 0.0, 0});
  ASSERT_EQ(tx.Send(Classic(0x10)), CanSendResult::kQueued);
  bus.AdvanceTo(1000000);
  EXPECT_TRUE(Drain(rx).empty());
  EXPECT_EQ(bus.Load().frames, 1u);  // it still used the bus

  bus.SetFaults(tx, VirtualCanFaults{0.0, 1.0, 0});
  const CanFrame original = Classic(0x11);
  ASSERT_EQ(tx.Send(original), CanSendResult::kQueued);
  bus.AdvanceTo(2000000);
  auto frames = Drain(rx);
  ASSERT_EQ(frames.size(), 1u);
  int differing_bits = 0;
  for (int i = 0; i < 8; ++i) differing_bits += __builtin_popcount(frames[0].data[i] ^ original.data[i]);
  EXPECT_EQ(differing_bits, 1);

  bus.SetFaults(tx, VirtualCanFaults{0.0, 0.0, 500000});
  ASSERT_EQ(tx.Send(Classic(0x12)), CanSendResult::kQueued);
  const uint64_t sent_at = bus.NowNs();
  bus.AdvanceTo(sent_at + 135000 + 499999);
  EXPECT_TRUE(Drain(rx).empty());
  bus.AdvanceTo(sent_at + 135000 + 500000);
  frames = Drain(rx);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].timestamp_ns, sent_at + 635000u);
}

TEST(VirtualBus, BabblingNodeStarvesLowerPriorities) {
  VirtualCanBus bus(CanBitTiming{});
  auto& babbler = bus.AddNode("babbler");
  auto& victim = bus.AddNode("victim");
  auto& rx = bus.AddNode("rx");
  bus.StartBabbling(babbler, Classic(0x001));
  ASSERT_EQ(victim.Send(Classic(0x100)), CanSendResult::kQueued);
  bus.AdvanceTo(1350000);  // ten frame times
  auto frames = Drain(rx);
  EXPECT_EQ(frames.size(), 10u);
  for (const auto& f : frames) EXPECT_EQ(f.id, 0x001u);
  EXPECT_NEAR(bus.Load().Load(), 1.0, 1e-9);
  bus.StopBabbling(babbler);
  bus.AdvanceTo(2000000);
  frames = Drain(rx);
  // The babbler's frame already on the bus finishes, then the victim's turn.
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].id, 0x001u);
  EXPECT_EQ(frames[1].id, 0x100u);
}

TEST(VirtualBus, BusOffRefusesThenRecovers) {
  VirtualCanBus bus(CanBitTiming{});
  auto& node = bus.AddNode("node");
  auto& rx = bus.AddNode("rx");
  ASSERT_EQ(node.Send(Classic(0x10)), CanSendResult::kQueued);
  bus.ForceBusOff(node);
  EXPECT_EQ(node.ErrorState(), CanErrorState::kBusOff);
  EXPECT_EQ(node.Send(Classic(0x10)), CanSendResult::kBusOff);
  bus.AdvanceTo(1000000);
  EXPECT_TRUE(Drain(rx).empty());  // the queued frame was flushed
  // Recovery after 128 x 11 bits = 1408 us at 1 Mbit/s.
  bus.AdvanceTo(1407999);
  EXPECT_EQ(node.ErrorState(), CanErrorState::kBusOff);
  bus.AdvanceTo(1408000);
  EXPECT_EQ(node.ErrorState(), CanErrorState::kErrorActive);
  EXPECT_EQ(node.Statistics().bus_off_events, 1u);
  EXPECT_EQ(node.Statistics().bus_off_recoveries, 1u);
  EXPECT_EQ(node.Send(Classic(0x10)), CanSendResult::kQueued);
  bus.ForceBusOff(node, /*auto_recover=*/false);
  bus.AdvanceTo(10000000);
  EXPECT_EQ(node.ErrorState(), CanErrorState::kBusOff);
  bus.RecoverBusOff(node);
  EXPECT_EQ(node.ErrorState(), CanErrorState::kErrorActive);
}

}  // namespace
}  // namespace wbc::hal
