// The SocketCAN driver's logic against a fake OS (the kernel here has no CAN
// sockets): socket options it sets, frame conversion both ways, a full TX
// queue reported without blocking, error frames driving bus-off and its
// recovery. One test opens a real socket and skips with a message when the
// kernel has no CAN support.
#include <gtest/gtest.h>

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <sys/socket.h>

#include <cerrno>
#include <cstring>
#include <deque>
#include <vector>

#include "hal/socketcan/socketcan_bus.hpp"

namespace wbc::hal {
namespace {

class FakeOs final : public SocketCanOs {
 public:
  int OpenRawCanSocket() override { return open_error ? (error = open_error, -1) : 7; }
  int InterfaceIndex(int, const std::string& name) override {
    if (name != "can0") return error = ENODEV, -1;
    return 3;
  }
  int Bind(int fd, int index) override {
    bound_fd = fd, bound_index = index;
    return 0;
  }
  int SetOption(int, int level, int name, const void* value, size_t size) override {
    const auto* bytes = static_cast<const uint8_t*>(value);
    options.push_back({level, name, std::vector<uint8_t>(bytes, bytes + size)});
    return 0;
  }
  ssize_t Write(int, const void* data, size_t size) override {
    if (write_error) return error = write_error, -1;
    const auto* bytes = static_cast<const uint8_t*>(data);
    written.emplace_back(bytes, bytes + size);
    return static_cast<ssize_t>(size);
  }
  ssize_t Read(int, void* data, size_t size, uint64_t& timestamp_ns) override {
    if (incoming.empty()) return error = EAGAIN, -1;
    const auto bytes = incoming.front();
    incoming.pop_front();
    std::memcpy(data, bytes.data(), std::min(size, bytes.size()));
    timestamp_ns = 1234;
    return static_cast<ssize_t>(bytes.size());
  }
  int Close(int) override { return ++closed, 0; }
  int LastError() const override { return error; }

  struct Option {
    int level, name;
    std::vector<uint8_t> value;
  };
  const Option* Find(int level, int name) const {
    for (const auto& o : options) {
      if (o.level == level && o.name == name) return &o;
    }
    return nullptr;
  }
  void Push(const canfd_frame& f, size_t size) {
    const auto* b = reinterpret_cast<const uint8_t*>(&f);
    incoming.emplace_back(b, b + size);
  }
  int error = 0, open_error = 0, write_error = 0, bound_fd = -1, bound_index = -1, closed = 0;
  std::vector<Option> options;
  std::vector<std::vector<uint8_t>> written;
  std::deque<std::vector<uint8_t>> incoming;
};

TEST(SocketCan, OpenConfiguresFdFiltersErrorsTimestamps) {
  FakeOs os;
  SocketCanBus bus(os);
  SocketCanOptions options;
  options.filters[0] = {0x181, 0x7FF, false};
  options.filter_count = 1;
  std::string error;
  ASSERT_TRUE(bus.Open("can0", options, error)) << error;
  EXPECT_EQ(os.bound_index, 3);
  ASSERT_NE(os.Find(SOL_CAN_RAW, CAN_RAW_FD_FRAMES), nullptr);
  const auto* filter = os.Find(SOL_CAN_RAW, CAN_RAW_FILTER);
  ASSERT_NE(filter, nullptr);
  ASSERT_EQ(filter->value.size(), sizeof(can_filter));
  can_filter f;
  std::memcpy(&f, filter->value.data(), sizeof f);
  EXPECT_EQ(f.can_id, 0x181u);
  EXPECT_EQ(f.can_mask, 0x7FFu | CAN_EFF_FLAG | CAN_RTR_FLAG);
  const auto* errors = os.Find(SOL_CAN_RAW, CAN_RAW_ERR_FILTER);
  ASSERT_NE(errors, nullptr);
  can_err_mask_t mask;
  std::memcpy(&mask, errors->value.data(), sizeof mask);
  EXPECT_TRUE(mask & CAN_ERR_BUSOFF);
  EXPECT_TRUE(mask & CAN_ERR_RESTARTED);
  EXPECT_NE(os.Find(SOL_SOCKET, SO_TIMESTAMPNS), nullptr);
}

TEST(SocketCan, OpenFailuresSayWhy) {
  FakeOs os;
  os.open_error = EAFNOSUPPORT;
  SocketCanBus bus(os);
  std::string error;
  EXPECT_FALSE(bus.Open("can0", {}, error));
  EXPECT_NE(error.find("this kernel has no CAN sockets"), std::string::npos) << error;
  os.open_error = 0;
  EXPECT_FALSE(bus.Open("can9", {}, error));
  EXPECT_NE(error.find("interface can9"), std::string::npos) << error;
  EXPECT_EQ(os.closed, 1);
}

TEST(SocketCan, SendConvertsClassicFdAndExtended) {
  FakeOs os;
  SocketCanBus bus(os);
  std::string error;
  ASSERT_TRUE(bus.Open("can0", {}, error));
  CanFrame classic;
  classic.id = 0x123;
  classic.length = 2;
  classic.data[0] = 0xAB;
  ASSERT_EQ(bus.Send(classic), CanSendResult::kQueued);
  CanFrame fd;
  fd.id = 0x1ABCDEF;
  fd.extended_id = true;
  fd.fd = true;
  fd.bit_rate_switch = true;
  fd.length = 12;
  fd.data[11] = 0x5A;
  ASSERT_EQ(bus.Send(fd), CanSendResult::kQueued);
  ASSERT_EQ(os.written.size(), 2u);
  ASSERT_EQ(os.written[0].size(), CAN_MTU);
  ASSERT_EQ(os.written[1].size(), CANFD_MTU);
  canfd_frame raw;
  std::memcpy(&raw, os.written[0].data(), CAN_MTU);
  EXPECT_EQ(raw.can_id, 0x123u);
  EXPECT_EQ(raw.len, 2);
  EXPECT_EQ(raw.data[0], 0xAB);
  std::memcpy(&raw, os.written[1].data(), CANFD_MTU);
  EXPECT_EQ(raw.can_id, 0x1ABCDEFu | CAN_EFF_FLAG);
  EXPECT_EQ(raw.flags & CANFD_BRS, CANFD_BRS);
  EXPECT_EQ(raw.data[11], 0x5A);
  EXPECT_EQ(bus.Statistics().frames_sent, 2u);
}

TEST(SocketCan, FullTransmitQueueIsReportedNotWaitedFor) {
  FakeOs os;
  SocketCanBus bus(os);
  std::string error;
  ASSERT_TRUE(bus.Open("can0", {}, error));
  CanFrame f;
  f.id = 1;
  os.write_error = ENOBUFS;
  EXPECT_EQ(bus.Send(f), CanSendResult::kQueueFull);
  os.write_error = EAGAIN;
  EXPECT_EQ(bus.Send(f), CanSendResult::kQueueFull);
  EXPECT_EQ(bus.Statistics().send_queue_full, 2u);
  os.write_error = 0;
  EXPECT_EQ(bus.Send(f), CanSendResult::kQueued);
}

TEST(SocketCan, ReceiveConvertsAndTimestamps) {
  FakeOs os;
  SocketCanBus bus(os);
  std::string error;
  ASSERT_TRUE(bus.Open("can0", {}, error));
  canfd_frame raw{};
  raw.can_id = 0x181;
  raw.len = 12;
  raw.flags = CANFD_BRS;
  raw.data[0] = 0x42;
  os.Push(raw, CANFD_MTU);
  raw = canfd_frame{};
  raw.can_id = 0x12345 | CAN_EFF_FLAG;
  raw.len = 3;
  os.Push(raw, CAN_MTU);
  CanFrame f;
  ASSERT_TRUE(bus.Receive(f));
  EXPECT_TRUE(f.fd);
  EXPECT_TRUE(f.bit_rate_switch);
  EXPECT_EQ(f.id, 0x181u);
  EXPECT_EQ(f.length, 12);
  EXPECT_EQ(f.data[0], 0x42);
  EXPECT_EQ(f.timestamp_ns, 1234u);
  ASSERT_TRUE(bus.Receive(f));
  EXPECT_FALSE(f.fd);
  EXPECT_TRUE(f.extended_id);
  EXPECT_EQ(f.id, 0x12345u);
  EXPECT_FALSE(bus.Receive(f));
}

TEST(SocketCan, ErrorFramesDriveBusOffAndRecovery) {
  FakeOs os;
  SocketCanBus bus(os);
  std::string error;
  ASSERT_TRUE(bus.Open("can0", {}, error));
  canfd_frame err{};
  err.can_id = CAN_ERR_FLAG | CAN_ERR_CRTL;
  err.len = CAN_ERR_DLC;
  err.data[1] = CAN_ERR_CRTL_TX_PASSIVE;
  os.Push(err, CAN_MTU);
  CanFrame f;
  EXPECT_FALSE(bus.Receive(f));  // error frames are consumed, not returned
  EXPECT_EQ(bus.ErrorState(), CanErrorState::kErrorPassive);
  err.can_id = CAN_ERR_FLAG | CAN_ERR_BUSOFF;
  os.Push(err, CAN_MTU);
  EXPECT_FALSE(bus.Receive(f));
  EXPECT_EQ(bus.ErrorState(), CanErrorState::kBusOff);
  CanFrame out;
  out.id = 1;
  EXPECT_EQ(bus.Send(out), CanSendResult::kBusOff);
  err.can_id = CAN_ERR_FLAG | CAN_ERR_RESTARTED;
  os.Push(err, CAN_MTU);
  EXPECT_FALSE(bus.Receive(f));
  EXPECT_EQ(bus.ErrorState(), CanErrorState::kErrorActive);
  EXPECT_EQ(bus.Send(out), CanSendResult::kQueued);
  EXPECT_EQ(bus.Statistics().bus_off_events, 1u);
  EXPECT_EQ(bus.Statistics().bus_off_recoveries, 1u);
  EXPECT_EQ(bus.Statistics().error_frames, 3u);
  err.can_id = CAN_ERR_FLAG | CAN_ERR_CRTL;
  err.data[1] = CAN_ERR_CRTL_RX_OVERFLOW;
  os.Push(err, CAN_MTU);
  EXPECT_FALSE(bus.Receive(f));
  EXPECT_EQ(bus.Statistics().receive_overruns, 1u);
}

TEST(SocketCan, RealSocketWhenTheKernelHasCan) {
  LinuxSocketCanOs os;
  const int fd = os.OpenRawCanSocket();
  if (fd < 0) {
    GTEST_SKIP() << "this kernel has no CAN sockets (socket(PF_CAN) failed: " << std::strerror(os.LastError())
                 << "); the driver's logic is covered by the fake-OS tests above";
  }
  os.Close(fd);
  SocketCanBus bus(os);
  std::string error;
  if (!bus.Open("vcan0", {}, error)) GTEST_SKIP() << "no vcan0 interface: " << error;
  CanFrame f;
  f.id = 0x10;
  EXPECT_EQ(bus.Send(f), CanSendResult::kQueued);
}

}  // namespace
}  // namespace wbc::hal
