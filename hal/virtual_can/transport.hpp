#pragma once
// The virtual bus across processes: a userspace transport over a Unix-domain
// SOCK_SEQPACKET socket. One process owns the VirtualCanBus and runs a
// VirtualBusServer on a socket path; other processes open a RemoteCanBus on
// that path and use it like any CanBus. Each remote process gets a proxy node
// on the bus, so arbitration, timing, load and faults apply to its frames as
// to local ones.
//
// Wire format: every datagram is one WireMessage (88 bytes, native byte
// order: both ends run on one host):
//   uint32 type      1 = HELLO (client→server, name in data), 2 = SEND (client→server),
//                    3 = DELIVER (server→client), 4 = BYE
//   uint32 id        CAN identifier
//   uint64 time_ns   DELIVER: end of the frame on the bus (simulated clock)
//   uint8  flags     bit 0 extended, 1 FD, 2 BRS, 3 ESI, 4 remote
//   uint8  length    payload bytes
//   uint16, uint32   reserved (zero)
//   uint8  data[64]
// Timing: the server reads SEND messages when it advances, so a remote
// frame is queued at the server's time of that step; the step (the caller's
// AdvanceTo granularity, e.g. the 100 us board period) bounds how precisely
// remote release times are modelled. Frame durations, arbitration and
// delivery times on the bus are exact, as in-process.
#include <cstdint>
#include <string>
#include <vector>

#include "hal/can_bus.hpp"
#include "hal/virtual_can/virtual_bus.hpp"

namespace wbc::hal {

struct WireMessage {
  uint32_t type;
  uint32_t id;
  uint64_t time_ns;
  uint8_t flags;
  uint8_t length;
  uint16_t reserved0;
  uint32_t reserved1;
  uint8_t data[64];
};
static_assert(sizeof(WireMessage) == 88, "the wire format is 88 bytes, no padding");

enum WireType : uint32_t { kWireHello = 1, kWireSend = 2, kWireDeliver = 3, kWireBye = 4 };

WireMessage ToWire(const CanFrame& frame, uint32_t type);
CanFrame FromWire(const WireMessage& message);

class VirtualBusServer {
 public:
  VirtualBusServer(VirtualCanBus& bus, std::string socket_path);
  ~VirtualBusServer();
  VirtualBusServer(const VirtualBusServer&) = delete;
  VirtualBusServer& operator=(const VirtualBusServer&) = delete;
  /// Creates the listening socket; false with a reason on failure.
  bool Listen(std::string& error);
  /// Accepts clients that connected meanwhile (non-blocking); returns how many are connected.
  size_t AcceptPending();
  /// Takes remote sends, runs the bus to `time_ns`, forwards deliveries.
  void AdvanceTo(uint64_t time_ns);
  size_t ClientCount() const { return clients_.size(); }

 private:
  struct Client {
    int fd;
    VirtualCanBus::Node* node;
    bool open;
  };
  void PollClient(Client& client);
  VirtualCanBus& bus_;
  std::string path_;
  int listen_fd_ = -1;
  std::vector<Client> clients_;
};

class RemoteCanBus final : public CanBus {
 public:
  RemoteCanBus() = default;
  ~RemoteCanBus() override;
  RemoteCanBus(const RemoteCanBus&) = delete;
  RemoteCanBus& operator=(const RemoteCanBus&) = delete;
  bool Connect(const std::string& socket_path, const std::string& node_name, std::string& error);
  CanSendResult Send(const CanFrame& frame) override;
  bool Receive(CanFrame& frame) override;
  CanErrorState ErrorState() const override { return CanErrorState::kErrorActive; }
  CanBusStatistics Statistics() const override { return stats_; }
  /// Blocks up to timeout_ms for a frame (for processes with nothing else to do).
  bool WaitReceive(CanFrame& frame, int timeout_ms);

 private:
  int fd_ = -1;
  CanBusStatistics stats_;
};

}  // namespace wbc::hal
