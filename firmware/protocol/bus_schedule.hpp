#pragma once
// The bus-schedule check: for every bus of a CAN configuration, the load and
// the worst-case response time of every frame by the CAN schedulability
// analysis of Davis, Burns, Bril and Lukkien, "Controller Area Network (CAN)
// schedulability analysis: Refuted, revisited and revised", Real-Time
// Systems 35 (2007), section 3 (eqs. 3-9):
//   blocking      B_m = max C_k over frames of lower priority
//   busy period   t_m = B_m + sum_{k in hep(m)} ceil((t_m + J_k) / T_k) C_k
//   instances     Q_m = ceil((t_m + J_m) / T_m)
//   queuing       w_m(q) = B_m + q C_m + sum_{k in hp(m)} ceil((w_m(q) + J_k + tau_bit) / T_k) C_k
//   response      R_m = max_{q < Q_m} J_m + w_m(q) - q T_m + C_m
// with C from frame_timing.hpp (worst-case stuffing; for CAN FD the same
// non-preemptive fixed-priority model holds with the FD frame's duration).
// Each joint has two frames per period: the command (released by the central
// with jitter J) and the state reply, released when the command has arrived
// and the board has ticked, so its jitter is the command's response time
// plus one board period; the two are iterated to a fixed point (holistic
// analysis). A sensor board's frame has its sample period and the bus's
// send jitter. Deadline: the period. A bus is refused when its utilisation
// exceeds the limit or any frame misses its deadline.
#include <string>
#include <vector>

#include "firmware/protocol/can_config.hpp"

namespace wbc::protocol {

struct FrameTiming {
  std::string joint;
  bool is_command = true;
  uint32_t id = 0;
  double transmission_s = 0.0;  ///< C
  double period_s = 0.0;        ///< T (= deadline)
  double jitter_s = 0.0;        ///< J
  double response_s = 0.0;      ///< R, worst case
  bool is_sensor = false;       ///< a sensor board's frame (`joint` is the sensor's name)
};

struct BusSchedule {
  std::string bus;
  double utilization = 0.0;
  double worst_response_s = 0.0;
  bool within_limit = false;    ///< utilisation <= limit
  bool deadlines_met = false;   ///< every R <= T
  std::vector<FrameTiming> frames;  ///< by priority, highest first
};

struct ScheduleReport {
  std::vector<BusSchedule> buses;
  bool accepted = false;
  std::string reason;  ///< why refused (first bus and cause), empty when accepted
};

ScheduleReport AnalyseSchedule(const CanConfig& config);

/// Response times of a frame set on one bus (exposed for the hand-checked
/// textbook example in the tests). `frames` in any order; R filled in.
/// Returns false when the utilisation reaches 1 (no finite busy period).
bool DavisResponseTimes(std::vector<FrameTiming>& frames, double bit_time_s);

/// A human-readable table of the report.
std::string FormatSchedule(const ScheduleReport& report, double limit);

}  // namespace wbc::protocol
