#include "hal/socketcan/socketcan_bus.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace wbc::hal {

// --- the real system calls --------------------------------------------------

int LinuxSocketCanOs::OpenRawCanSocket() {
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) last_error_ = errno;
  return fd;
}

int LinuxSocketCanOs::InterfaceIndex(int fd, const std::string& name) {
  ifreq request{};
  if (name.size() >= sizeof request.ifr_name) {
    last_error_ = ENAMETOOLONG;
    return -1;
  }
  std::memcpy(request.ifr_name, name.c_str(), name.size() + 1);
  if (::ioctl(fd, SIOCGIFINDEX, &request) < 0) {
    last_error_ = errno;
    return -1;
  }
  return request.ifr_ifindex;
}

int LinuxSocketCanOs::Bind(int fd, int interface_index) {
  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = interface_index;
  const int rc = ::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address);
  if (rc < 0) last_error_ = errno;
  return rc;
}

int LinuxSocketCanOs::SetOption(int fd, int level, int name, const void* value, size_t size) {
  const int rc = ::setsockopt(fd, level, name, value, static_cast<socklen_t>(size));
  if (rc < 0) last_error_ = errno;
  return rc;
}

ssize_t LinuxSocketCanOs::Write(int fd, const void* data, size_t size) {
  const ssize_t n = ::write(fd, data, size);
  if (n < 0) last_error_ = errno;
  return n;
}

ssize_t LinuxSocketCanOs::Read(int fd, void* data, size_t size, uint64_t& timestamp_ns) {
  iovec io{data, size};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
  msghdr message{};
  message.msg_iov = &io;
  message.msg_iovlen = 1;
  message.msg_control = control;
  message.msg_controllen = sizeof control;
  const ssize_t n = ::recvmsg(fd, &message, MSG_DONTWAIT);
  if (n < 0) {
    last_error_ = errno;
    return n;
  }
  timestamp_ns = 0;
  for (cmsghdr* c = CMSG_FIRSTHDR(&message); c != nullptr; c = CMSG_NXTHDR(&message, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec ts;
      std::memcpy(&ts, CMSG_DATA(c), sizeof ts);
      timestamp_ns = static_cast<uint64_t>(ts.tv_sec) * 1000000000ull + static_cast<uint64_t>(ts.tv_nsec);
    }
  }
  return n;
}

int LinuxSocketCanOs::Close(int fd) { return ::close(fd); }

// --- the driver ------------------------------------------------------------

SocketCanBus::~SocketCanBus() { Close(); }

bool SocketCanBus::Open(const std::string& interface_name, const SocketCanOptions& options, std::string& error) {
  Close();
  const int fd = os_.OpenRawCanSocket();
  if (fd < 0) {
    error = "socket(PF_CAN, SOCK_RAW, CAN_RAW): " + std::string(std::strerror(os_.LastError())) +
            (os_.LastError() == EAFNOSUPPORT ? " (this kernel has no CAN sockets: load can and can_raw)" : "");
    return false;
  }
  auto fail = [&](const std::string& what) {
    error = what + ": " + std::strerror(os_.LastError());
    os_.Close(fd);
    return false;
  };
  const int index = os_.InterfaceIndex(fd, interface_name);
  if (index < 0) return fail("interface " + interface_name);
  if (options.fd_frames) {
    const int on = 1;
    if (os_.SetOption(fd, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) < 0) {
      return fail("CAN_RAW_FD_FRAMES (interface without CAN FD?)");
    }
  }
  if (options.filter_count > 0) {
    can_filter filters[SocketCanOptions::kMaxFilters];
    const size_t count = options.filter_count < SocketCanOptions::kMaxFilters ? options.filter_count
                                                                               : SocketCanOptions::kMaxFilters;
    for (size_t i = 0; i < count; ++i) {
      const SocketCanFilter& f = options.filters[i];
      filters[i].can_id = f.id | (f.extended ? CAN_EFF_FLAG : 0u);
      // Match the frame format too, so an 11-bit filter never passes a 29-bit frame.
      filters[i].can_mask = f.mask | CAN_EFF_FLAG | CAN_RTR_FLAG;
    }
    if (os_.SetOption(fd, SOL_CAN_RAW, CAN_RAW_FILTER, filters, count * sizeof(can_filter)) < 0) {
      return fail("CAN_RAW_FILTER");
    }
  }
  const can_err_mask_t errors = CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_RESTARTED | CAN_ERR_PROT | CAN_ERR_ACK;
  if (os_.SetOption(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &errors, sizeof errors) < 0) return fail("CAN_RAW_ERR_FILTER");
  if (options.kernel_timestamps) {
    const int on = 1;
    if (os_.SetOption(fd, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on) < 0) return fail("SO_TIMESTAMPNS");
  }
  if (os_.Bind(fd, index) < 0) return fail("bind " + interface_name);
  fd_ = fd;
  fd_frames_ = options.fd_frames;
  state_ = CanErrorState::kErrorActive;
  return true;
}

void SocketCanBus::Close() {
  if (fd_ >= 0) os_.Close(fd_);
  fd_ = -1;
}

CanSendResult SocketCanBus::Send(const CanFrame& frame) {
  if (!IsWellFormed(frame) || (frame.fd && !fd_frames_)) return CanSendResult::kInvalid;
  if (fd_ < 0) return CanSendResult::kIoError;
  if (state_ == CanErrorState::kBusOff) return CanSendResult::kBusOff;
  canfd_frame raw{};
  raw.can_id = frame.id | (frame.extended_id ? CAN_EFF_FLAG : 0u) | (frame.remote ? CAN_RTR_FLAG : 0u);
  raw.len = frame.length;
  if (frame.fd) raw.flags = static_cast<uint8_t>((frame.bit_rate_switch ? CANFD_BRS : 0) | (frame.error_state_indicator ? CANFD_ESI : 0));
  std::memcpy(raw.data, frame.data, frame.length);
  const size_t size = frame.fd ? CANFD_MTU : CAN_MTU;
  const ssize_t n = os_.Write(fd_, &raw, size);
  if (n == static_cast<ssize_t>(size)) {
    ++stats_.frames_sent;
    return CanSendResult::kQueued;
  }
  const int e = os_.LastError();
  if (n < 0 && (e == ENOBUFS || e == EAGAIN || e == EWOULDBLOCK)) {
    // The qdisc / driver queue is full: drop and say so (never block the loop).
    ++stats_.send_queue_full;
    return CanSendResult::kQueueFull;
  }
  if (n < 0 && e == ENETDOWN) {
    state_ = CanErrorState::kBusOff;
    ++stats_.bus_off_events;
    return CanSendResult::kBusOff;
  }
  return CanSendResult::kIoError;
}

void SocketCanBus::HandleErrorFrame(uint32_t can_id, const uint8_t* data) {
  ++stats_.error_frames;
  if (can_id & CAN_ERR_BUSOFF) {
    if (state_ != CanErrorState::kBusOff) ++stats_.bus_off_events;
    state_ = CanErrorState::kBusOff;
  }
  if (can_id & CAN_ERR_RESTARTED) {
    if (state_ == CanErrorState::kBusOff) ++stats_.bus_off_recoveries;
    state_ = CanErrorState::kErrorActive;
  }
  if (can_id & CAN_ERR_CRTL) {
    const uint8_t status = data[1];
    if (status & CAN_ERR_CRTL_RX_OVERFLOW) ++stats_.receive_overruns;
    if ((status & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) && state_ != CanErrorState::kBusOff) {
      state_ = CanErrorState::kErrorPassive;
    }
    if ((status & CAN_ERR_CRTL_ACTIVE) && state_ == CanErrorState::kErrorPassive) state_ = CanErrorState::kErrorActive;
  }
}

bool SocketCanBus::Receive(CanFrame& frame) {
  if (fd_ < 0) return false;
  // Bounded: error frames are consumed here, at most this many per call.
  for (int attempt = 0; attempt < 64; ++attempt) {
    canfd_frame raw{};
    uint64_t timestamp = 0;
    const ssize_t n = os_.Read(fd_, &raw, sizeof raw, timestamp);
    if (n != static_cast<ssize_t>(CAN_MTU) && n != static_cast<ssize_t>(CANFD_MTU)) return false;
    if (raw.can_id & CAN_ERR_FLAG) {
      HandleErrorFrame(raw.can_id & CAN_ERR_MASK, raw.data);
      continue;
    }
    frame = CanFrame{};
    frame.extended_id = (raw.can_id & CAN_EFF_FLAG) != 0;
    frame.remote = (raw.can_id & CAN_RTR_FLAG) != 0;
    frame.id = raw.can_id & (frame.extended_id ? CAN_EFF_MASK : CAN_SFF_MASK);
    frame.fd = n == static_cast<ssize_t>(CANFD_MTU);
    frame.bit_rate_switch = frame.fd && (raw.flags & CANFD_BRS) != 0;
    frame.error_state_indicator = frame.fd && (raw.flags & CANFD_ESI) != 0;
    const uint8_t max = frame.fd ? kCanFdMaxPayload : kCanClassicMaxPayload;
    frame.length = raw.len > max ? max : raw.len;
    std::memcpy(frame.data, raw.data, frame.length);
    frame.timestamp_ns = timestamp;
    ++stats_.frames_received;
    return true;
  }
  return false;
}

}  // namespace wbc::hal
