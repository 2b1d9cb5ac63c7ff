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

/// Packs the raw values of a frame's fields (in table order, which the
/// table's static_asserts guarantee is ascending) into `data`, MSB first, in
/// one pass: a streaming writer costs a few instructions per field, where a
/// read-modify-write of each field would cost tens (the joint tick's budget).
/// Gaps between fields and bits after the last field up to the byte are zero.
/// The inverse: the raw value of every field, in table order.


// Everything below is inline: the codecs call it in loops over constexpr
// tables, and inlined, the compiler resolves each row's kind and widths at
// compile time (the joint tick's instruction budget depends on it).

/// Raw integer for a physical value: non-finite values are refused; values
/// outside [min, max] (table or run-time range) are clamped first and
/// reported as such, so what goes on the wire is always decodable.

/// Physical value of a raw integer; false when it lies outside [min, max]
/// (an out-of-range frame, to be rejected).

// Implementations.


namespace detail {

inline float MaxRaw(unsigned width) {
  return static_cast<float>((width >= 32u) ? 0xFFFFFFFFu : ((1u << width) - 1u));
}

// Accumulates at most 7 pending bits plus one chunk of up to 16 bits, so a
// 32-bit accumulator never overflows.
class BitWriter {
 public:
  explicit BitWriter(uint8_t* out) : out_(out) {}
  void Put(uint32_t value, unsigned width) {
    while (width > 16u) {
      width -= 16u;
      PutChunk(value >> width, 16u);
    }
    PutChunk(value, width);
  }
  void Finish() {
    if (pending_ > 0u) *out_++ = static_cast<uint8_t>(acc_ << (8u - pending_));
    pending_ = 0u;
  }

 private:
  void PutChunk(uint32_t value, unsigned width) {
    acc_ = (acc_ << width) | (value & ((1u << width) - 1u));
    pending_ += width;
    while (pending_ >= 8u) {
      pending_ -= 8u;
      *out_++ = static_cast<uint8_t>(acc_ >> pending_);
    }
    acc_ &= (1u << pending_) - 1u;
  }
  uint8_t* out_;
  uint32_t acc_ = 0u;
  unsigned pending_ = 0u;
};

class BitReader {
 public:
  explicit BitReader(const uint8_t* in) : in_(in) {}
  uint32_t Get(unsigned width) {
    uint32_t value = 0u;
    while (width > 16u) {
      width -= 16u;
      value = (value << 16u) | GetChunk(16u);
    }
    return (value << width) | GetChunk(width);
  }

 private:
  uint32_t GetChunk(unsigned width) {
    while (available_ < width) {
      acc_ = (acc_ << 8u) | *in_++;
      available_ += 8u;
    }
    available_ -= width;
    const uint32_t value = (acc_ >> available_) & ((1u << width) - 1u);
    acc_ &= (1u << available_) - 1u;
    return value;
  }
  const uint8_t* in_;
  uint32_t acc_ = 0u;
  unsigned available_ = 0u;
};

}  // namespace detail

inline void PackFields(const FieldSpec* fields, unsigned count, const uint32_t* raw, uint8_t* data) {
  detail::BitWriter writer(data);
  unsigned cursor = 0u;
#pragma GCC unroll 16
  for (unsigned i = 0; i < count; ++i) {
    if (fields[i].bit_offset > cursor) writer.Put(0u, fields[i].bit_offset - cursor);
    writer.Put(raw[i], fields[i].bit_width);
    cursor = fields[i].bit_offset + fields[i].bit_width;
  }
  writer.Finish();
}

inline void UnpackFields(const FieldSpec* fields, unsigned count, const uint8_t* data, uint32_t* raw) {
  detail::BitReader reader(data);
  unsigned cursor = 0u;
#pragma GCC unroll 16
  for (unsigned i = 0; i < count; ++i) {
    if (fields[i].bit_offset > cursor) (void)reader.Get(fields[i].bit_offset - cursor);
    raw[i] = reader.Get(fields[i].bit_width);
    cursor = fields[i].bit_offset + fields[i].bit_width;
  }
}

inline EncodeStatus EncodeField(const FieldSpec& field, const ValueRange* ranges, float value, uint32_t& raw) {
  if (!IsFinite(value)) return EncodeStatus::kNonFinite;
  EncodeStatus status = EncodeStatus::kOk;
  switch (field.kind) {
    case FieldKind::kRaw: {
      const float max_raw = detail::MaxRaw(field.bit_width);
      if (value < 0.0f || value > max_raw) status = EncodeStatus::kClamped;
      const float clamped = value < 0.0f ? 0.0f : (value > max_raw ? max_raw : value);
      raw = static_cast<uint32_t>(clamped);
      return status;
    }
    case FieldKind::kLinear: {
      float clamped = value;
      if (clamped < field.min) clamped = field.min, status = EncodeStatus::kClamped;
      if (clamped > field.max) clamped = field.max, status = EncodeStatus::kClamped;
      const int32_t counts = RoundToInt((clamped - field.offset) / field.scale);
      raw = field.is_signed ? (static_cast<uint32_t>(counts) & ((field.bit_width >= 32u) ? 0xFFFFFFFFu : ((1u << field.bit_width) - 1u)))
                            : static_cast<uint32_t>(counts);
      return status;
    }
    case FieldKind::kRangeMapped: {
      const ValueRange& range = ranges[field.range_slot];
      float clamped = value;
      if (clamped < range.min) clamped = range.min, status = EncodeStatus::kClamped;
      if (clamped > range.max) clamped = range.max, status = EncodeStatus::kClamped;
      // Truncation, not rounding: the de-facto MIT-mode firmware converts with
      // (int)((x - min) * (2^n - 1) / span), and a compatible encoder must put
      // the same integer on the wire.
      const float span = range.max - range.min;
      const float counts = span > 0.0f ? (clamped - range.min) * detail::MaxRaw(field.bit_width) / span : 0.0f;
      raw = static_cast<uint32_t>(counts);
      return status;
    }
  }
  return EncodeStatus::kNonFinite;
}

inline bool DecodeField(const FieldSpec& field, const ValueRange* ranges, uint32_t raw, float& value) {
  switch (field.kind) {
    case FieldKind::kRaw:
      value = static_cast<float>(raw);
      return true;
    case FieldKind::kLinear: {
      const float counts = field.is_signed ? static_cast<float>(SignExtend(raw, field.bit_width))
                                           : static_cast<float>(raw);
      value = counts * field.scale + field.offset;
      // Half an LSB of slack: the encoder rounds to the nearest count, so the
      // limit itself may come back a fraction of an LSB outside.
      const float slack = 0.5f * field.scale;
      return value >= field.min - slack && value <= field.max + slack;
    }
    case FieldKind::kRangeMapped: {
      const ValueRange& range = ranges[field.range_slot];
      value = static_cast<float>(raw) * (range.max - range.min) / detail::MaxRaw(field.bit_width) + range.min;
      return true;  // every raw value of a mapped field is inside its range
    }
  }
  return false;
}

}  // namespace wbc::protocol
