#pragma once
// Six-axis force/torque sensor: the wrench the sensor frame S receives,
// expressed in S (torque first, Featherstone order).
#include <cstdint>

namespace wbc::hal {

struct WrenchSample {
  float torque_S_Nm[3] = {};
  float force_S_N[3] = {};
  uint64_t timestamp_ns = 0;
  bool valid = false;
};

class ForceTorqueSensor {
 public:
  virtual ~ForceTorqueSensor() = default;
  virtual WrenchSample Latest() = 0;
  /// Stores the current reading as the zero offset (sensor unloaded).
  virtual void Tare() = 0;

 protected:
  ForceTorqueSensor() = default;
  ForceTorqueSensor(const ForceTorqueSensor&) = default;
  ForceTorqueSensor& operator=(const ForceTorqueSensor&) = default;
};

}  // namespace wbc::hal
