#pragma once
// SHA-256 (FIPS 180-4 section 6.2) and HMAC-SHA256 (RFC 2104) for the
// teleoperation channel's message authentication. Written here rather than
// taken from a crypto library because the firmware links no OS library and
// the same code must run on the Cortex-M4; streaming interface, fixed
// 64-byte block buffer, no heap. Tests: FIPS 180-4 example vectors and
// RFC 4231 test cases (test/channel_test.cpp).
#include <array>
#include <cstddef>
#include <cstdint>

namespace wbc::teleop {

using Sha256Digest = std::array<uint8_t, 32>;

class Sha256 {
 public:
  Sha256() { Reset(); }
  void Reset();
  void Update(const uint8_t* data, std::size_t size);
  /// Pads, writes the digest; the object must be Reset before reuse.
  void Final(Sha256Digest& digest);

  static Sha256Digest Hash(const uint8_t* data, std::size_t size) {
    Sha256 h;
    h.Update(data, size);
    Sha256Digest d;
    h.Final(d);
    return d;
  }

 private:
  void Compress(const uint8_t* block);
  std::array<uint32_t, 8> state_{};
  std::array<uint8_t, 64> block_{};
  std::size_t block_used_ = 0;
  uint64_t total_bytes_ = 0;
};

/// HMAC-SHA256 with a key of any length (keys longer than the 64-byte block
/// are hashed first, as RFC 2104 says). The key's pads are computed once.
class HmacSha256 {
 public:
  HmacSha256() = default;
  HmacSha256(const uint8_t* key, std::size_t key_size) { SetKey(key, key_size); }
  void SetKey(const uint8_t* key, std::size_t key_size);
  Sha256Digest Compute(const uint8_t* data, std::size_t size) const;

 private:
  std::array<uint8_t, 64> inner_pad_{};
  std::array<uint8_t, 64> outer_pad_{};
};

/// Compares two digests in time independent of where they differ (no early
/// exit), so a forger cannot learn the MAC byte by byte from timing.
bool DigestsEqual(const uint8_t* a, const uint8_t* b, std::size_t size);

}  // namespace wbc::teleop
