#pragma once
// hal::ImuSample (float, the HAL's plain-data struct) to the estimator's
// ImuMeasurement (double). The only place control/estimation sees the HAL:
// a header-only struct, no driver.
#include "control/estimation/floating_base_estimator.hpp"
#include "hal/imu.hpp"

namespace wbc::estimation {

inline ImuMeasurement FromHal(const hal::ImuSample& s) {
  ImuMeasurement m;
  for (int i = 0; i < 3; ++i) {
    m.angular_velocity_I(i) = static_cast<double>(s.angular_velocity_I_rad_per_s[i]);
    m.specific_force_I(i) = static_cast<double>(s.specific_force_I_m_per_s2[i]);
  }
  for (int i = 0; i < 4; ++i) m.orientation_WI_xyzw(i) = static_cast<double>(s.orientation_WI_xyzw[i]);
  m.valid = s.valid;
  return m;
}

}  // namespace wbc::estimation
