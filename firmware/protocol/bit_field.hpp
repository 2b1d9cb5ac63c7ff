#pragma once
// The vocabulary of the protocol table (joint_protocol_table.hpp): a field is
// a run of bits at a big-endian bit offset, with a rule that maps its raw
// integer to a physical value. Encode and decode of every frame are the
// generic functions below applied to a table row, so a layout is written
// once, in the table, and nowhere else.
#include <cstdint>

namespace wbc::protocol {

enum class FieldKind : uint8_t {
  kRaw,          ///< unsigned integer as is (counter, mode, fault bits, checksum)
  kLinear,       ///< value = raw * scale + offset, raw signed or unsigned
  kRangeMapped,  ///< "MIT mode": value = min + raw * (max - min) / (2^width - 1), range at run time
};

struct FieldSpec {
  const char* name;
  uint8_t bit_offset;  ///< from the most significant bit of byte 0 (big-endian, MSB first)
  uint8_t bit_width;   ///< 1..32
  bool is_signed;      ///< two's complement raw (kLinear only)
  FieldKind kind;
  float scale;         ///< kLinear: physical units per LSB
  float offset;        ///< kLinear: physical value of raw 0
  float min;           ///< kLinear: smallest value a valid frame may carry
  float max;           ///< kLinear: largest value a valid frame may carry
  uint8_t range_slot;  ///< kRangeMapped: which per-joint range applies (see MitRanges)
};

/// A run-time range for kRangeMapped fields (per joint, from configuration).
struct ValueRange {
  float min = 0.0f;
  float max = 0.0f;
};

/// Bits [bit_offset, bit_offset + width) of `data`, MSB first.
constexpr uint32_t ReadBits(const uint8_t* data, unsigned bit_offset, unsigned width) {
  const unsigned first_byte = bit_offset / 8u;
  const unsigned last_byte = (bit_offset + width - 1u) / 8u;
  uint64_t window = 0;
  for (unsigned i = first_byte; i <= last_byte; ++i) window = (window << 8) | data[i];
  const unsigned bits_after = (last_byte + 1u) * 8u - (bit_offset + width);
  const uint64_t mask = (width >= 32u) ? 0xFFFFFFFFull : ((1ull << width) - 1ull);
  return static_cast<uint32_t>((window >> bits_after) & mask);
}

/// Writes the low `width` bits of `value` at bits [bit_offset, bit_offset + width).
constexpr void WriteBits(uint8_t* data, unsigned bit_offset, unsigned width, uint32_t value) {
  const unsigned first_byte = bit_offset / 8u;
  const unsigned last_byte = (bit_offset + width - 1u) / 8u;
  const unsigned bits_after = (last_byte + 1u) * 8u - (bit_offset + width);
  const uint64_t mask = ((width >= 32u) ? 0xFFFFFFFFull : ((1ull << width) - 1ull)) << bits_after;
  uint64_t window = 0;
  for (unsigned i = first_byte; i <= last_byte; ++i) window = (window << 8) | data[i];
  window = (window & ~mask) | ((static_cast<uint64_t>(value) << bits_after) & mask);
  for (unsigned i = last_byte + 1u; i-- > first_byte;) {
    data[i] = static_cast<uint8_t>(window & 0xFFu);
    window >>= 8;
  }
}

constexpr int32_t SignExtend(uint32_t raw, unsigned width) {
  if (width >= 32u) return static_cast<int32_t>(raw);
  const uint32_t sign = 1u << (width - 1u);
  return static_cast<int32_t>((raw ^ sign)) - static_cast<int32_t>(sign);
}

/// The table is checked at compile time: fields inside the frame, no overlap,
/// in order. Returns true when consistent.
constexpr bool FieldsAreConsistent(const FieldSpec* fields, unsigned count, unsigned frame_bytes) {
  unsigned next_free_bit = 0;
  for (unsigned i = 0; i < count; ++i) {
    if (fields[i].bit_width == 0 || fields[i].bit_width > 32) return false;
    if (fields[i].bit_offset < next_free_bit) return false;
    next_free_bit = fields[i].bit_offset + fields[i].bit_width;
    if (fields[i].kind == FieldKind::kLinear && !(fields[i].min <= fields[i].max)) return false;
    if (fields[i].kind == FieldKind::kLinear && fields[i].scale <= 0.0f) return false;
  }
  return next_free_bit <= frame_bytes * 8u;
}

/// Rounds half away from zero without libm (same result on every target).
constexpr int32_t RoundToInt(float value) {
  return value >= 0.0f ? static_cast<int32_t>(value + 0.5f) : -static_cast<int32_t>(-value + 0.5f);
}

constexpr bool IsFinite(float value) {
  // NaN compares false with itself; the infinities exceed the largest float.
  return value == value && value <= 3.402823466e+38f && value >= -3.402823466e+38f;
}

enum class EncodeStatus : uint8_t { kOk, kClamped, kNonFinite };

/// Raw integer for a physical value: non-finite values are refused; values
/// outside [min, max] (table or run-time range) are clamped first and
/// reported as such, so what goes on the wire is always decodable.
EncodeStatus EncodeField(const FieldSpec& field, const ValueRange* ranges, float value, uint32_t& raw);

/// Physical value of a raw integer; false when it lies outside [min, max]
/// (an out-of-range frame, to be rejected).
bool DecodeField(const FieldSpec& field, const ValueRange* ranges, uint32_t raw, float& value);

}  // namespace wbc::protocol
