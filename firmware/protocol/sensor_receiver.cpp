#include "firmware/protocol/sensor_receiver.hpp"

namespace wbc::protocol {

bool SensorFreshness::Fresh(uint64_t timestamp_ns, uint64_t now_ns) const {
  // Both directions: a sample from the future is a clock fault, not news.
  const uint64_t age = now_ns >= timestamp_ns ? now_ns - timestamp_ns : timestamp_ns - now_ns;
  return age <= max_age_ns_;
}

SensorDecodeResult SensorFreshness::Check(uint8_t counter, uint64_t timestamp_ns, uint64_t now_ns) {
  switch (sequence_.Check(counter)) {
    case DecodeResult::kOk: break;
    case DecodeResult::kRepeatedCounter: return SensorDecodeResult::kRepeatedCounter;
    default: return SensorDecodeResult::kCounterJump;
  }
  return Fresh(timestamp_ns, now_ns) ? SensorDecodeResult::kOk : SensorDecodeResult::kStale;
}

namespace {

/// Both receivers' Offer: decode, then sequence and age; only a frame that
/// passes every check replaces the held sample.
template <class Sample, class Limits, class Decode>
SensorDecodeResult OfferFrame(const hal::CanFrame& frame, uint64_t now_ns, uint32_t id, const Limits& limits,
                              Decode decode, SensorFreshness& freshness, Sample& held, uint64_t& accepted,
                              SensorRejectCounters& rejected) {
  if (frame.id != id || frame.extended_id) return SensorDecodeResult::kWrongId;
  Sample sample;
  uint8_t counter = 0;
  SensorDecodeResult result = decode(frame, id, limits, sample, counter);
  if (result == SensorDecodeResult::kOk) result = freshness.Check(counter, sample.timestamp_ns, now_ns);
  if (result != SensorDecodeResult::kOk) {
    rejected.Count(result);
    return result;
  }
  held = sample;
  ++accepted;
  return result;
}

}  // namespace

void BusImu::Configure(uint32_t can_id, const ImuLimits& limits, uint64_t max_age_ns) {
  id_ = can_id;
  limits_ = limits;
  freshness_.Configure(max_age_ns);
  sample_ = hal::ImuSample{};
}

SensorDecodeResult BusImu::Offer(const hal::CanFrame& frame, uint64_t now_ns) {
  return OfferFrame(frame, now_ns, id_, limits_, DecodeImuFrame, freshness_, sample_, accepted_, rejected_);
}

hal::ImuSample BusImu::Latest() {
  hal::ImuSample out = sample_;
  out.valid = sample_.valid && freshness_.Fresh(sample_.timestamp_ns, now_ns_);
  return out;
}

void BusForceTorque::Configure(uint32_t can_id, const WrenchLimits& limits, uint64_t max_age_ns) {
  id_ = can_id;
  limits_ = limits;
  freshness_.Configure(max_age_ns);
  sample_ = hal::WrenchSample{};
  offset_ = hal::WrenchSample{};
}

SensorDecodeResult BusForceTorque::Offer(const hal::CanFrame& frame, uint64_t now_ns) {
  return OfferFrame(frame, now_ns, id_, limits_, DecodeWrenchFrame, freshness_, sample_, accepted_, rejected_);
}

hal::WrenchSample BusForceTorque::Latest() {
  hal::WrenchSample out = sample_;
  for (int k = 0; k < 3; ++k) {
    out.torque_S_Nm[k] -= offset_.torque_S_Nm[k];
    out.force_S_N[k] -= offset_.force_S_N[k];
  }
  out.valid = sample_.valid && freshness_.Fresh(sample_.timestamp_ns, now_ns_);
  return out;
}

void BusForceTorque::Tare() {
  if (sample_.valid) offset_ = sample_;
}

}  // namespace wbc::protocol
