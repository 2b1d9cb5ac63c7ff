#pragma once
// Seeded sensor noise and the simulated sensors the central firmware reads
// through the HAL interfaces (hal/imu.hpp, hal/force_torque.hpp): the pelvis
// IMU and the two sole force/torque sensors, directly: used only for a sensor
// the CAN configuration has no board for; otherwise the sample goes over the
// bus (host_sim/sensor_boards.hpp, docs/sensor-bus.md).
#include <cmath>
#include <cstdint>

#include "hal/force_torque.hpp"
#include "hal/imu.hpp"

namespace wbc::sim {

/// xoshiro256** with splitmix64 seeding, Box-Muller normals: the same seed
/// gives the same sequence on every machine (std::normal_distribution does not).
class GaussianNoise {
 public:
  explicit GaussianNoise(uint64_t seed = 1) { Seed(seed); }
  void Seed(uint64_t seed) {
    for (uint64_t& s : s_) {
      seed += 0x9E3779B97F4A7C15ull;
      uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      s = z ^ (z >> 31);
    }
    has_spare_ = false;
  }
  uint64_t Next() {
    const uint64_t result = Rotl(s_[1] * 5, 7) * 9;
    const uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = Rotl(s_[3], 45);
    return result;
  }
  /// Uniform in (0, 1).
  double Uniform() { return (static_cast<double>(Next() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }
  double Normal(double sigma) {
    if (sigma <= 0.0) return 0.0;
    if (has_spare_) {
      has_spare_ = false;
      return sigma * spare_;
    }
    const double u1 = Uniform(), u2 = Uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(2.0 * M_PI * u2);
    has_spare_ = true;
    return sigma * r * std::cos(2.0 * M_PI * u2);
  }

 private:
  static uint64_t Rotl(uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  uint64_t s_[4] = {};
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// The pelvis IMU as the central sees it: the simulator writes the latest
/// sample, the firmware reads it through hal::Imu.
class SimImu final : public hal::Imu {
 public:
  hal::ImuSample Latest() override { return sample_; }
  void Publish(const hal::ImuSample& sample) { sample_ = sample; }

 private:
  hal::ImuSample sample_{};
};

class SimForceTorque final : public hal::ForceTorqueSensor {
 public:
  hal::WrenchSample Latest() override {
    hal::WrenchSample out = sample_;
    for (int k = 0; k < 3; ++k) {
      out.torque_S_Nm[k] -= offset_.torque_S_Nm[k];
      out.force_S_N[k] -= offset_.force_S_N[k];
    }
    return out;
  }
  void Tare() override { offset_ = sample_; }
  void Publish(const hal::WrenchSample& sample) { sample_ = sample; }

 private:
  hal::WrenchSample sample_{};
  hal::WrenchSample offset_{};
};

}  // namespace wbc::sim
