#include "hal/virtual_can/transport.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace wbc::hal {

namespace {

bool MakeAddress(const std::string& path, sockaddr_un& address, std::string& error) {
  address = sockaddr_un{};
  address.sun_family = AF_UNIX;
  if (path.size() >= sizeof address.sun_path) {
    error = "socket path too long: " + path;
    return false;
  }
  std::memcpy(address.sun_path, path.c_str(), path.size() + 1);
  return true;
}

}  // namespace

WireMessage ToWire(const CanFrame& frame, uint32_t type) {
  WireMessage m{};
  m.type = type;
  m.id = frame.id;
  m.flags = static_cast<uint8_t>((frame.extended_id ? 1u : 0u) | (frame.fd ? 2u : 0u) | (frame.bit_rate_switch ? 4u : 0u) |
                                 (frame.error_state_indicator ? 8u : 0u) | (frame.remote ? 16u : 0u));
  m.length = frame.length;
  m.time_ns = frame.timestamp_ns;
  std::memcpy(m.data, frame.data, sizeof m.data);
  return m;
}

CanFrame FromWire(const WireMessage& m) {
  CanFrame f;
  f.id = m.id;
  f.extended_id = (m.flags & 1u) != 0;
  f.fd = (m.flags & 2u) != 0;
  f.bit_rate_switch = (m.flags & 4u) != 0;
  f.error_state_indicator = (m.flags & 8u) != 0;
  f.remote = (m.flags & 16u) != 0;
  f.length = m.length > kCanFdMaxPayload ? kCanFdMaxPayload : m.length;
  f.timestamp_ns = m.time_ns;
  std::memcpy(f.data, m.data, sizeof f.data);
  return f;
}

VirtualBusServer::VirtualBusServer(VirtualCanBus& bus, std::string socket_path) : bus_(bus), path_(std::move(socket_path)) {}

VirtualBusServer::~VirtualBusServer() {
  for (Client& c : clients_) ::close(c.fd);
  if (listen_fd_ >= 0) {
    ::close(listen_fd_);
    ::unlink(path_.c_str());
  }
}

bool VirtualBusServer::Listen(std::string& error) {
  sockaddr_un address;
  if (!MakeAddress(path_, address, error)) return false;
  listen_fd_ = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) {
    error = std::string("socket(AF_UNIX, SOCK_SEQPACKET): ") + std::strerror(errno);
    return false;
  }
  ::unlink(path_.c_str());
  if (::bind(listen_fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) < 0 ||
      ::listen(listen_fd_, 16) < 0) {
    error = "bind/listen " + path_ + ": " + std::strerror(errno);
    ::close(listen_fd_);
    listen_fd_ = -1;
    return false;
  }
  return true;
}

size_t VirtualBusServer::AcceptPending() {
  for (;;) {
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) break;
    // The first message names the node; wait briefly for it.
    pollfd p{fd, POLLIN, 0};
    WireMessage hello{};
    std::string name = "remote";
    if (::poll(&p, 1, 1000) == 1 && ::recv(fd, &hello, sizeof hello, 0) == static_cast<ssize_t>(sizeof hello) &&
        hello.type == kWireHello) {
      hello.data[sizeof hello.data - 1] = 0;
      name = reinterpret_cast<const char*>(hello.data);
    }
    clients_.push_back(Client{fd, &bus_.AddNode(name), true});
  }
  return clients_.size();
}

void VirtualBusServer::PollClient(Client& client) {
  for (int n = 0; n < 1024; ++n) {  // bounded per step
    WireMessage m{};
    const ssize_t got = ::recv(client.fd, &m, sizeof m, MSG_DONTWAIT);
    if (got == 0 || (got < 0 && errno != EAGAIN && errno != EWOULDBLOCK)) {
      client.open = false;
      return;
    }
    if (got != static_cast<ssize_t>(sizeof m)) return;
    if (m.type == kWireBye) {
      client.open = false;
      return;
    }
    if (m.type == kWireSend) (void)client.node->Send(FromWire(m));
  }
}

void VirtualBusServer::AdvanceTo(uint64_t time_ns) {
  for (Client& c : clients_) {
    if (c.open) PollClient(c);
  }
  bus_.AdvanceTo(time_ns);
  for (Client& c : clients_) {
    CanFrame frame;
    while (c.node->Receive(frame)) {
      if (!c.open) continue;  // drain what a departed client would have got
      const WireMessage m = ToWire(frame, kWireDeliver);
      (void)::send(c.fd, &m, sizeof m, MSG_DONTWAIT | MSG_NOSIGNAL);
    }
  }
}

RemoteCanBus::~RemoteCanBus() {
  if (fd_ >= 0) {
    WireMessage bye{};
    bye.type = kWireBye;
    (void)::send(fd_, &bye, sizeof bye, MSG_DONTWAIT | MSG_NOSIGNAL);
    ::close(fd_);
  }
}

bool RemoteCanBus::Connect(const std::string& socket_path, const std::string& node_name, std::string& error) {
  sockaddr_un address;
  if (!MakeAddress(socket_path, address, error)) return false;
  fd_ = ::socket(AF_UNIX, SOCK_SEQPACKET | SOCK_CLOEXEC, 0);
  if (fd_ < 0 || ::connect(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) < 0) {
    error = "connect " + socket_path + ": " + std::strerror(errno);
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    return false;
  }
  WireMessage hello{};
  hello.type = kWireHello;
  std::strncpy(reinterpret_cast<char*>(hello.data), node_name.c_str(), sizeof hello.data - 1);
  if (::send(fd_, &hello, sizeof hello, MSG_NOSIGNAL) != static_cast<ssize_t>(sizeof hello)) {
    error = std::string("hello: ") + std::strerror(errno);
    return false;
  }
  return true;
}

CanSendResult RemoteCanBus::Send(const CanFrame& frame) {
  if (!IsWellFormed(frame)) return CanSendResult::kInvalid;
  if (fd_ < 0) return CanSendResult::kIoError;
  const WireMessage m = ToWire(frame, kWireSend);
  const ssize_t n = ::send(fd_, &m, sizeof m, MSG_DONTWAIT | MSG_NOSIGNAL);
  if (n == static_cast<ssize_t>(sizeof m)) {
    ++stats_.frames_sent;
    return CanSendResult::kQueued;
  }
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
    ++stats_.send_queue_full;
    return CanSendResult::kQueueFull;
  }
  return CanSendResult::kIoError;
}

bool RemoteCanBus::Receive(CanFrame& frame) {
  if (fd_ < 0) return false;
  WireMessage m{};
  if (::recv(fd_, &m, sizeof m, MSG_DONTWAIT) != static_cast<ssize_t>(sizeof m) || m.type != kWireDeliver) return false;
  frame = FromWire(m);
  ++stats_.frames_received;
  return true;
}

bool RemoteCanBus::WaitReceive(CanFrame& frame, int timeout_ms) {
  if (Receive(frame)) return true;
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) != 1) return false;
  return Receive(frame);
}

}  // namespace wbc::hal
