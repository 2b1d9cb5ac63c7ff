#include "hal/udp/udp_endpoint.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace wbc::hal {

UdpEndpoint::~UdpEndpoint() { Close(); }

void UdpEndpoint::Close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  local_port_ = 0;
}

bool UdpEndpoint::Open(const UdpEndpointConfig& config, std::string& error) {
  Close();
  in_addr bind_address{};
  if (::inet_pton(AF_INET, config.bind_address.c_str(), &bind_address) != 1) {
    error = "bind address '" + config.bind_address + "' is not an IPv4 address";
    return false;
  }
  in_addr peer_address{};
  if (::inet_pton(AF_INET, config.peer_address.c_str(), &peer_address) != 1) {
    error = "peer address '" + config.peer_address + "' is not an IPv4 address";
    return false;
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    error = std::string("socket(AF_INET, SOCK_DGRAM) failed: ") + std::strerror(errno);
    return false;
  }
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_addr = bind_address;
  local.sin_port = htons(config.bind_port);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    error = "bind " + config.bind_address + ":" + std::to_string(config.bind_port) + " failed: " +
            std::strerror(errno);
    ::close(fd);
    return false;
  }
  socklen_t length = sizeof local;
  if (::getsockname(fd, reinterpret_cast<sockaddr*>(&local), &length) != 0) {
    error = std::string("getsockname failed: ") + std::strerror(errno);
    ::close(fd);
    return false;
  }
  fd_ = fd;
  local_port_ = ntohs(local.sin_port);
  peer_address_be_ = peer_address.s_addr;
  peer_port_ = config.peer_port;
  return true;
}

DatagramResult UdpEndpoint::Receive(uint8_t* buffer, std::size_t capacity) {
  if (fd_ < 0) return {DatagramStatus::kError, 0};
  const ssize_t n = ::recv(fd_, buffer, capacity, MSG_DONTWAIT | MSG_TRUNC);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return {DatagramStatus::kNone, 0};
    return {DatagramStatus::kError, 0};
  }
  const auto size = static_cast<std::size_t>(n);
  if (size > capacity) return {DatagramStatus::kTruncated, size};
  return {DatagramStatus::kDatagram, size};
}

bool UdpEndpoint::Send(const uint8_t* data, std::size_t size) {
  if (fd_ < 0 || peer_port_ == 0) return false;
  sockaddr_in peer{};
  peer.sin_family = AF_INET;
  peer.sin_addr.s_addr = peer_address_be_;
  peer.sin_port = htons(peer_port_);
  const ssize_t n = ::sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&peer), sizeof peer);
  return n == static_cast<ssize_t>(size);
}

}  // namespace wbc::hal
