#pragma once
// Time-varying DCM planner (Hopkins, Hong, Leonessa 2015, section II and
// IV-B.1, after their reference [25]).
//
// The plan is built from explicit trajectories: a piecewise-linear CoP on the
// ground and a piecewise minimum-jerk vertical CoM trajectory, one piece per
// segment (a double or single support phase). From them:
//
//  * the natural frequency omega(t): the eCMP must stay on the ground (at the
//    CoP height z_cop) while the CoM moves vertically with z'' (Hopkins (5),
//    (6): r_vrp = r_ecmp + g / (omega^2 - omega') e_z). The vertical part of
//    Newton's law then gives the Riccati equation
//        omega^2 - omega' = c(t) := (z'' + g) / (z - z_cop),
//    unstable forward in time and stable in reverse, so it is integrated
//    backwards from the rest value omega(T) = sqrt(c(T)).
//  * the VRP:  r_vrp = p_cop + e_z g / c(t)   (Hopkins (5) with r_ecmp = p_cop:
//    no horizontal moment about the CoM, so CMP = CoP, section II-A).
//  * the DCM: Hopkins (4), xi' = (omega - omega'/omega)(xi - r_vrp)
//    = (c / omega)(xi - r_vrp), integrated in reverse time from the final
//    boundary condition xi(T) = r_vrp(T) (at rest over the final VRP).
//  * the CoM reference: Hopkins (2), x' = omega (xi - x), integrated forward
//    from the CoM at the start of the plan (it is stable forward).
//
// With constant height (z'' = 0) c = g / dz is constant, omega = sqrt(g/dz)
// and the plan is the classic constant-omega DCM of Englsberger et al.
//
// Fixed capacity, no heap: the knots live in the planner object (about
// 360 KiB: keep it static or allocate it once at start-up). Plan() runs once
// per step onset (bounded: at most kMaxDcmKnots RK4 steps); Evaluate() runs
// every tick in O(1).
#include <Eigen/Core>
#include <array>
#include <cstdint>

namespace wbc::dcm {

inline constexpr int kMaxDcmSegments = 32;
inline constexpr int kMaxDcmKnots = 4096;

/// One phase of the plan: the CoP moves linearly from start to end, the CoM
/// height moves with a minimum-jerk quintic from the previous segment's end
/// height (or the plan's start height) to com_z_end_W.
struct VrpSegment {
  double duration_s = 0.0;
  Eigen::Vector3d p_WCopStart = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_WCopEnd = Eigen::Vector3d::Zero();
  double com_z_end_W = 0.0;
};

struct DcmPlanRequest {
  std::array<VrpSegment, kMaxDcmSegments> segments{};
  int num_segments = 0;
  Eigen::Vector3d p_WComStart = Eigen::Vector3d::Zero();  // CoM at t = 0 (vertically at rest)
  double gravity_mps2 = 9.81;
  double max_dt_s = 0.01;           // knot spacing (knots also sit on every segment boundary, where the
                                    // CoP has a kink); larger when the horizon does not fit kMaxDcmKnots
  double min_com_height_m = 0.05;   // z - z_cop below this is refused
};

enum class DcmPlanStatus : std::uint8_t {
  kOk,
  kNoSegments,
  kTooManySegments,
  kBadDuration,      // a segment's duration is not finite or <= 0
  kNonFinite,        // a CoP or height is NaN/Inf
  kComTooLow,        // z - z_cop <= min_com_height_m somewhere
  kNoPositiveOmega,  // c(t) <= 0 (the CoM would have to fall faster than g) or omega collapsed
};

const char* ToString(DcmPlanStatus status);

/// Everything the tracker and the whole-body controller need at one instant.
struct DcmReference {
  Eigen::Vector3d xi = Eigen::Vector3d::Zero();      // DCM
  Eigen::Vector3d xi_dot = Eigen::Vector3d::Zero();  // DCM velocity, Hopkins (4) at this instant
  Eigen::Vector3d p_WVrp = Eigen::Vector3d::Zero();  // VRP, Hopkins (5)
  Eigen::Vector3d p_WCop = Eigen::Vector3d::Zero();  // planned CoP = eCMP (on the ground)
  Eigen::Vector3d p_WCom = Eigen::Vector3d::Zero();  // CoM reference, Hopkins (2) integrated
  Eigen::Vector3d v_WCom = Eigen::Vector3d::Zero();
  double omega = 0.0;
  double omega_dot = 0.0;
  double com_z = 0.0;  // the explicit vertical trajectory (the CoM reference's z follows it)
  double com_z_dot = 0.0;
  double com_z_ddot = 0.0;
  int segment = -1;
};

class TimeVaryingDcmPlanner {
 public:
  /// Builds the plan. Every input is checked before a knot is written, so on
  /// failure the previous plan is kept and the reason returned.
  DcmPlanStatus Plan(const DcmPlanRequest& request);

  /// The reference at time t since the start of the plan; t is clamped to
  /// [0, Duration()] (after the end the plan is at rest). False when there is
  /// no plan or t is not finite (reference left untouched).
  bool Evaluate(double t, DcmReference& reference) const;

  /// d xi_h(0) / d p_h: how the horizontal DCM at t = 0 moves when the start
  /// point of the first CoP segment moves horizontally by p_h (the same
  /// scalar for x and y; omega does not depend on horizontal positions).
  /// Only the first segment's VRP depends on that point, with the weight
  /// w(t) = 1 - t/T_0, so s = d xi/d p obeys s' = (omega - omega'/omega)(s - w)
  /// on the first segment with s(T_0) = 0, integrated in reverse time like
  /// the DCM itself. Lets a caller meet an initial DCM with one more Plan().
  double StartCopSensitivity() const;

  bool HasPlan() const { return num_knots_ > 1; }
  double Duration() const { return duration_s_; }
  int NumKnots() const { return num_knots_; }
  double LargestKnotSpacing() const { return dt_s_; }
  double SegmentStart(int i) const { return segment_start_s_[static_cast<std::size_t>(i)]; }
  int NumSegments() const { return request_.num_segments; }

 private:
  void EvaluateDcm(double t, int segment, DcmReference& reference) const;

  struct Knot {
    Eigen::Vector3d xi;
    Eigen::Vector3d p_WCom;
    Eigen::Vector3d p_WVrp;  // cached explicit trajectory, from the segment starting at this knot
    double omega;
    double c;                // omega^2 - omega'
  };

  DcmPlanRequest request_{};
  std::array<double, kMaxDcmSegments + 1> segment_start_s_{};
  std::array<double, kMaxDcmSegments> segment_z_start_{};
  std::array<int, kMaxDcmSegments> segment_first_knot_{};
  std::array<double, kMaxDcmSegments> segment_dt_s_{};
  std::array<Knot, kMaxDcmKnots> knots_{};
  int num_knots_ = 0;
  double dt_s_ = 0.0;
  double duration_s_ = 0.0;
};

}  // namespace wbc::dcm
