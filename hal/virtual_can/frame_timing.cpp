#include "hal/virtual_can/frame_timing.hpp"

namespace wbc::hal {

namespace {

FrameBits Bits(bool fd, bool bit_rate_switch, bool extended_id, uint8_t payload_bytes) {
  const uint32_t s = payload_bytes;
  FrameBits bits;
  if (!fd) {
    const uint32_t g = extended_id ? 54u : 34u;
    bits.nominal_bits = g + 8u * s + 13u + (g + 8u * s - 1u) / 4u;
    return bits;
  }
  const uint32_t arbitration = extended_id ? 36u : 17u;
  const uint32_t stuff_in_arbitration = (arbitration - 1u) / 4u;
  const uint32_t dynamic_region = arbitration + 5u + 8u * s;
  const uint32_t stuff_total = (dynamic_region - 1u) / 4u;
  const uint32_t crc = s <= 16u ? 17u : 21u;
  const uint32_t fixed_stuff = (4u + crc + 3u) / 4u;
  const uint32_t tail = 13u;
  const uint32_t slow = arbitration + stuff_in_arbitration + tail;
  const uint32_t fast = 5u + 8u * s + (stuff_total - stuff_in_arbitration) + 4u + crc + fixed_stuff;
  if (bit_rate_switch) {
    bits.nominal_bits = slow;
    bits.data_bits = fast;
  } else {
    bits.nominal_bits = slow + fast;
  }
  return bits;
}

uint64_t DurationNs(const FrameBits& bits, const CanBitTiming& timing) {
  // Rounded up to whole nanoseconds, so sums never under-estimate.
  const uint64_t nominal = (static_cast<uint64_t>(bits.nominal_bits) * 1000000000ull +
                            timing.nominal_bit_rate_bps - 1u) / timing.nominal_bit_rate_bps;
  const uint64_t data = bits.data_bits == 0
                            ? 0
                            : (static_cast<uint64_t>(bits.data_bits) * 1000000000ull + timing.data_bit_rate_bps - 1u) /
                                  timing.data_bit_rate_bps;
  return nominal + data;
}

}  // namespace

FrameBits WorstCaseFrameBits(const CanFrame& frame) {
  return Bits(frame.fd, frame.fd && frame.bit_rate_switch, frame.extended_id, frame.length);
}

uint64_t WorstCaseFrameDurationNs(const CanFrame& frame, const CanBitTiming& timing) {
  return DurationNs(WorstCaseFrameBits(frame), timing);
}

uint64_t WorstCaseFrameDurationNs(bool fd, bool bit_rate_switch, bool extended_id, uint8_t payload_bytes,
                                  const CanBitTiming& timing) {
  return DurationNs(Bits(fd, fd && bit_rate_switch, extended_id, payload_bytes), timing);
}

}  // namespace wbc::hal
