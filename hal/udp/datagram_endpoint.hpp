#pragma once
// A datagram endpoint as the teleoperation receiver sees it: nonblocking
// receive into the caller's buffer (no heap on the receive path), send of
// one datagram. UdpEndpoint (udp_endpoint.hpp) is the Linux driver; tests
// and the simulator may put anything else behind it.
#include <cstddef>
#include <cstdint>

namespace wbc::hal {

enum class DatagramStatus {
  kDatagram,   ///< one datagram, `size` bytes, in the buffer
  kNone,       ///< nothing waiting (would block)
  kTruncated,  ///< a datagram larger than the buffer arrived; it is dropped (size = its real length)
  kError,      ///< the OS reported an error (socket closed, ...)
};

struct DatagramResult {
  DatagramStatus status = DatagramStatus::kNone;
  std::size_t size = 0;
};

class DatagramEndpoint {
 public:
  virtual ~DatagramEndpoint() = default;
  /// Never blocks.
  virtual DatagramResult Receive(uint8_t* buffer, std::size_t capacity) = 0;
  /// One datagram to the configured peer; false when the OS refused it.
  virtual bool Send(const uint8_t* data, std::size_t size) = 0;
};

}  // namespace wbc::hal
