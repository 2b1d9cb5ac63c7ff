#pragma once
// The central's side of the sensor boards: hal::Imu and hal::ForceTorqueSensor
// fed by frames from the bus (sensor_codec.hpp). Offer() runs every check in
// this order and counts the first that fails: identifier, format, length,
// CRC, finiteness, range, sequence counter (SequenceChecker, as the joint
// frames), age of the sample's timestamp. Only a frame that passes them all
// replaces the held sample; Latest() gives it while it is younger than
// max_age at the time of the last SetTime(), otherwise valid = false.
// Fixed size, no heap: Offer, SetTime and Latest allocate nothing.
#include <cstdint>

#include "firmware/protocol/joint_codec.hpp"
#include "firmware/protocol/sensor_codec.hpp"

namespace wbc::protocol {

/// Sequence and age checks shared by both receivers.
class SensorFreshness {
 public:
  void Configure(uint64_t max_age_ns) { max_age_ns_ = max_age_ns, sequence_.Reset(); }
  /// The counter's verdict, then the timestamp's, against `now_ns`.
  SensorDecodeResult Check(uint8_t counter, uint64_t timestamp_ns, uint64_t now_ns);
  bool Fresh(uint64_t timestamp_ns, uint64_t now_ns) const;
  uint64_t MaxAgeNs() const { return max_age_ns_; }

 private:
  uint64_t max_age_ns_ = 3000000;
  SequenceChecker sequence_{3};
};

class BusImu final : public hal::Imu {
 public:
  void Configure(uint32_t can_id, const ImuLimits& limits, uint64_t max_age_ns);
  /// One received frame at `now_ns`; kWrongId when it is not this sensor's
  /// (not counted here: the caller routes by identifier and counts strays).
  SensorDecodeResult Offer(const hal::CanFrame& frame, uint64_t now_ns);
  /// The time Latest() judges the held sample's age against.
  void SetTime(uint64_t now_ns) { now_ns_ = now_ns; }
  hal::ImuSample Latest() override;
  uint32_t Id() const { return id_; }
  uint64_t Accepted() const { return accepted_; }
  const SensorRejectCounters& Rejected() const { return rejected_; }

 private:
  uint32_t id_ = 0;
  ImuLimits limits_;
  SensorFreshness freshness_;
  hal::ImuSample sample_{};
  uint64_t now_ns_ = 0;
  uint64_t accepted_ = 0;
  SensorRejectCounters rejected_;
};

class BusForceTorque final : public hal::ForceTorqueSensor {
 public:
  void Configure(uint32_t can_id, const WrenchLimits& limits, uint64_t max_age_ns);
  SensorDecodeResult Offer(const hal::CanFrame& frame, uint64_t now_ns);
  void SetTime(uint64_t now_ns) { now_ns_ = now_ns; }
  /// The held sample less the tare offset.
  hal::WrenchSample Latest() override;
  /// The held (valid) sample becomes the zero offset; without one, nothing changes.
  void Tare() override;
  uint32_t Id() const { return id_; }
  uint64_t Accepted() const { return accepted_; }
  const SensorRejectCounters& Rejected() const { return rejected_; }

 private:
  uint32_t id_ = 0;
  WrenchLimits limits_;
  SensorFreshness freshness_;
  hal::WrenchSample sample_{};
  hal::WrenchSample offset_{};
  uint64_t now_ns_ = 0;
  uint64_t accepted_ = 0;
  SensorRejectCounters rejected_;
};

}  // namespace wbc::protocol
