#pragma once
// CRC-8/SAE-J1850 (poly 0x1D, init 0xFF, xorout 0xFF, not reflected), the
// checksum of AUTOSAR E2E profile 1. Table-driven: 256 bytes of flash buy a
// ~5-instruction step per byte, which the joint tick's budget needs.
#include <cstddef>
#include <cstdint>

namespace wbc::protocol {

namespace detail {
struct Crc8Table {
  uint8_t entry[256];
};
constexpr Crc8Table MakeCrc8Table() {
  Crc8Table table{};
  for (unsigned byte = 0; byte < 256; ++byte) {
    uint8_t crc = static_cast<uint8_t>(byte);
    for (int bit = 0; bit < 8; ++bit) {
      crc = static_cast<uint8_t>((crc & 0x80u) ? ((crc << 1) ^ 0x1Du) : (crc << 1));
    }
    table.entry[byte] = crc;
  }
  return table;
}
inline constexpr Crc8Table kCrc8Table = MakeCrc8Table();
}  // namespace detail

/// Continues a CRC over more bytes; start from kCrc8Init, finish with Crc8Finish.
inline constexpr uint8_t kCrc8Init = 0xFFu;
constexpr uint8_t Crc8Update(uint8_t crc, const uint8_t* data, size_t size) {
  for (size_t i = 0; i < size; ++i) crc = detail::kCrc8Table.entry[crc ^ data[i]];
  return crc;
}
constexpr uint8_t Crc8Finish(uint8_t crc) { return static_cast<uint8_t>(crc ^ 0xFFu); }
constexpr uint8_t Crc8(const uint8_t* data, size_t size) {
  return Crc8Finish(Crc8Update(kCrc8Init, data, size));
}

}  // namespace wbc::protocol
