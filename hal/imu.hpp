#pragma once
// Inertial measurement unit: angular velocity and specific force of the IMU
// frame I measured in I, and the unit's own orientation estimate R_WI.
#include <cstdint>

namespace wbc::hal {

struct ImuSample {
  float angular_velocity_I_rad_per_s[3] = {};  ///< w_WI expressed in I
  float specific_force_I_m_per_s2[3] = {};     ///< accelerometer reading in I
  float orientation_WI_xyzw[4] = {0.0f, 0.0f, 0.0f, 1.0f};  ///< quaternion of R_WI
  uint64_t timestamp_ns = 0;
  bool valid = false;
};

class Imu {
 public:
  virtual ~Imu() = default;
  /// Latest sample; never blocks. valid = false when none arrived yet.
  virtual ImuSample Latest() = 0;

 protected:
  Imu() = default;
  Imu(const Imu&) = default;
  Imu& operator=(const Imu&) = default;
};

}  // namespace wbc::hal
