#include "firmware/protocol/bit_field.hpp"

namespace wbc::protocol {

namespace {

float MaxRaw(unsigned width) {
  return static_cast<float>((width >= 32u) ? 0xFFFFFFFFu : ((1u << width) - 1u));
}

}  // namespace

EncodeStatus EncodeField(const FieldSpec& field, const ValueRange* ranges, float value, uint32_t& raw) {
  if (!IsFinite(value)) return EncodeStatus::kNonFinite;
  EncodeStatus status = EncodeStatus::kOk;
  switch (field.kind) {
    case FieldKind::kRaw: {
      const float max_raw = MaxRaw(field.bit_width);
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
      const float counts = span > 0.0f ? (clamped - range.min) * MaxRaw(field.bit_width) / span : 0.0f;
      raw = static_cast<uint32_t>(counts);
      return status;
    }
  }
  return EncodeStatus::kNonFinite;
}

bool DecodeField(const FieldSpec& field, const ValueRange* ranges, uint32_t raw, float& value) {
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
      value = static_cast<float>(raw) * (range.max - range.min) / MaxRaw(field.bit_width) + range.min;
      return true;  // every raw value of a mapped field is inside its range
    }
  }
  return false;
}

}  // namespace wbc::protocol
