#pragma once
// The controller seam of the central firmware: what a robot controller is
// given each cycle (joint states, the pelvis IMU, the two sole force/torque
// sensors, the time, the fault monitor's verdicts and a floating-base state)
// and what it returns (one command per joint). The whole-body QP controller
// (control/wbc/) plugs in here; until it does, PostureHoldController
// (posture_hold_controller.hpp) is the interim controller.
//
// The floating-base state comes from a BaseStateSource: the Hopkins et al.
// 2015 (section V) estimator from IMU and leg kinematics (control/estimation/)
// plugs in there; GroundTruthBaseSource ("cheater mode") exists only in the
// simulator and only when asked for.
#include <cstdint>
#include <vector>

#include "hal/force_torque.hpp"
#include "hal/imu.hpp"
#include "hal/joint_types.hpp"

namespace wbc::central {

struct JointSnapshot;

/// Floating-base state in the model's coordinates (codegen/CONVENTIONS.md).
struct BaseState {
  bool valid = false;
  double p_WB[3] = {0, 0, 0};
  double quaternion_WB_xyzw[4] = {0, 0, 0, 1};
  double v_B[3] = {0, 0, 0};  ///< base-origin velocity, base frame
  double w_B[3] = {0, 0, 0};  ///< angular velocity, base frame
};

/// Per-joint verdicts of the fault monitor the controller must honour.
enum JointHealth : uint8_t {
  kJointHealthy = 0,
  kJointStale = 1u << 0,        ///< no valid state within the stale window (board silent, bus off)
  kJointSensorFault = 1u << 1,  ///< the board reports a sensor / non-finite fault
  kJointStuckEncoder = 1u << 2, ///< position frozen (fault_monitor.hpp)
};

inline constexpr int kSoleCount = 2;  ///< 0 = left, 1 = right

struct RobotInput {
  uint64_t time_ns = 0;
  uint64_t cycle = 0;
  const std::vector<JointSnapshot>* joints = nullptr;  ///< flat CAN order (CentralCycle::JointIndex)
  const std::vector<uint8_t>* joint_health = nullptr;  ///< JointHealth bits, same order
  hal::ImuSample imu;                                  ///< valid = false when missing or non-finite
  hal::WrenchSample sole_wrench[kSoleCount];           ///< idem
  BaseState base;
};

class RobotController {
 public:
  virtual ~RobotController() = default;
  /// commands.size() == joints->size(), fixed at start-up. Must not allocate.
  virtual void Compute(const RobotInput& input, std::vector<hal::JointCommand>& commands) = 0;

 protected:
  RobotController() = default;
  RobotController(const RobotController&) = default;
  RobotController& operator=(const RobotController&) = default;
};

/// Where the floating-base state comes from (estimator seam).
class BaseStateSource {
 public:
  virtual ~BaseStateSource() = default;
  /// Fills `base` from this cycle's input (joints, IMU, F/T); false: no estimate.
  virtual bool Update(const RobotInput& input, BaseState& base) = 0;

 protected:
  BaseStateSource() = default;
  BaseStateSource(const BaseStateSource&) = default;
  BaseStateSource& operator=(const BaseStateSource&) = default;
};

/// The central's other sensors and clock (all optional: null = absent).
struct CentralSensors {
  hal::Imu* imu = nullptr;
  hal::ForceTorqueSensor* sole_ft[kSoleCount] = {nullptr, nullptr};
  BaseStateSource* base_source = nullptr;
};

}  // namespace wbc::central
