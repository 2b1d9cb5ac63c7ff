#pragma once
// UDP/IPv4 datagram endpoint (Linux sockets). Open binds a local address and
// port (port 0: the OS picks one, see LocalPort) and sets the peer that Send
// writes to. The socket is nonblocking; Receive is one recvfrom with
// MSG_TRUNC so an oversized datagram is reported and dropped, not split.
#include <cstdint>
#include <string>

#include "hal/udp/datagram_endpoint.hpp"

namespace wbc::hal {

struct UdpEndpointConfig {
  std::string bind_address = "127.0.0.1";
  uint16_t bind_port = 0;
  std::string peer_address = "127.0.0.1";
  uint16_t peer_port = 0;  ///< 0: Send refuses (receive-only endpoint)
};

class UdpEndpoint final : public DatagramEndpoint {
 public:
  UdpEndpoint() = default;
  ~UdpEndpoint() override;
  UdpEndpoint(const UdpEndpoint&) = delete;
  UdpEndpoint& operator=(const UdpEndpoint&) = delete;

  /// False with a reason in `error` (socket, address or bind failure).
  bool Open(const UdpEndpointConfig& config, std::string& error);
  void Close();
  bool IsOpen() const { return fd_ >= 0; }
  uint16_t LocalPort() const { return local_port_; }

  DatagramResult Receive(uint8_t* buffer, std::size_t capacity) override;
  bool Send(const uint8_t* data, std::size_t size) override;

 private:
  int fd_ = -1;
  uint16_t local_port_ = 0;
  uint32_t peer_address_be_ = 0;
  uint16_t peer_port_ = 0;
};

}  // namespace wbc::hal
