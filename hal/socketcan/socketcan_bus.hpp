#pragma once
// SocketCAN driver (Linux CAN_RAW): classic and FD frames, receive filters,
// error frames (bus-off, error-passive, controller restart, RX overflow),
// kernel receive timestamps, and a non-blocking socket whose full transmit
// queue (ENOBUFS / EAGAIN) is reported to the caller, never waited for.
//
// Every system call goes through SocketCanOs, the seam the tests replace:
// this kernel has no CAN sockets, so the logic is tested against a fake OS,
// and the one test that needs a real socket skips with a message saying so.
//
// Bus-off recovery is the kernel's: configure the interface with
// `ip link set canX type can restart-ms 100`; the driver refuses sends while
// bus-off and returns to error-active when the kernel reports the restart
// (CAN_ERR_RESTARTED).
#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "hal/can_bus.hpp"

namespace wbc::hal {

/// The system calls the driver makes, in the shapes it needs them.
class SocketCanOs {
 public:
  virtual ~SocketCanOs() = default;
  virtual int OpenRawCanSocket() = 0;  ///< socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK, CAN_RAW)
  virtual int InterfaceIndex(int fd, const std::string& name) = 0;  ///< SIOCGIFINDEX; <0 on error
  virtual int Bind(int fd, int interface_index) = 0;
  virtual int SetOption(int fd, int level, int name, const void* value, size_t size) = 0;
  virtual ssize_t Write(int fd, const void* data, size_t size) = 0;
  /// One datagram; the kernel receive time (SCM_TIMESTAMPNS) when present, else 0.
  virtual ssize_t Read(int fd, void* data, size_t size, uint64_t& timestamp_ns) = 0;
  virtual int Close(int fd) = 0;
  /// errno of the last failed call.
  virtual int LastError() const = 0;

 protected:
  SocketCanOs() = default;
  SocketCanOs(const SocketCanOs&) = default;
  SocketCanOs& operator=(const SocketCanOs&) = default;
};

/// The real system calls.
class LinuxSocketCanOs final : public SocketCanOs {
 public:
  int OpenRawCanSocket() override;
  int InterfaceIndex(int fd, const std::string& name) override;
  int Bind(int fd, int interface_index) override;
  int SetOption(int fd, int level, int name, const void* value, size_t size) override;
  ssize_t Write(int fd, const void* data, size_t size) override;
  ssize_t Read(int fd, void* data, size_t size, uint64_t& timestamp_ns) override;
  int Close(int fd) override;
  int LastError() const override { return last_error_; }

 private:
  int last_error_ = 0;
};

struct SocketCanFilter {
  uint32_t id;
  uint32_t mask;
  bool extended;
};

struct SocketCanOptions {
  bool fd_frames = true;
  static constexpr size_t kMaxFilters = 16;
  SocketCanFilter filters[kMaxFilters] = {};
  size_t filter_count = 0;  ///< 0: receive everything
  bool kernel_timestamps = true;
};

class SocketCanBus final : public CanBus {
 public:
  explicit SocketCanBus(SocketCanOs& os) : os_(os) {}
  ~SocketCanBus() override;
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  /// Opens and configures the socket; on failure returns false and says why.
  bool Open(const std::string& interface_name, const SocketCanOptions& options, std::string& error);
  void Close();

  CanSendResult Send(const CanFrame& frame) override;
  bool Receive(CanFrame& frame) override;
  CanErrorState ErrorState() const override { return state_; }
  CanBusStatistics Statistics() const override { return stats_; }

 private:
  void HandleErrorFrame(uint32_t can_id, const uint8_t* data);

  SocketCanOs& os_;
  int fd_ = -1;
  bool fd_frames_ = false;
  CanErrorState state_ = CanErrorState::kErrorActive;
  CanBusStatistics stats_;
};

}  // namespace wbc::hal
