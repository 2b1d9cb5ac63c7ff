#include "control/dcm/time_varying_dcm_planner.hpp"

#include <algorithm>
#include <cmath>

namespace wbc::dcm {

const char* ToString(DcmPlanStatus status) {
  switch (status) {
    case DcmPlanStatus::kOk: return "ok";
    case DcmPlanStatus::kNoSegments: return "no segments";
    case DcmPlanStatus::kTooManySegments: return "more segments than kMaxDcmSegments";
    case DcmPlanStatus::kBadDuration: return "a segment duration is not finite and positive";
    case DcmPlanStatus::kNonFinite: return "a CoP, height or start value is not finite";
    case DcmPlanStatus::kComTooLow: return "CoM height above the CoP below the minimum";
    case DcmPlanStatus::kNoPositiveOmega: return "(z'' + g) / (z - z_cop) <= 0: no positive omega";
  }
  return "unknown";
}

namespace {

// The explicit CoP and vertical CoM trajectories at one instant.
struct Explicit {
  Eigen::Vector3d p_WCop;
  double z, z_dot, z_ddot;
  double c;  // omega^2 - omega' = (z'' + g) / (z - z_cop)
  int segment;
};

struct Timeline {
  const DcmPlanRequest* request;
  const double* start_s;   // num_segments + 1 entries
  const double* z_start;   // num_segments entries
};

// Segment i's pieces at time t (t may sit on either end point of segment i).
Explicit ExplicitIn(const Timeline& tl, int i, double t) {
  const VrpSegment& seg = tl.request->segments[static_cast<std::size_t>(i)];
  const double T = seg.duration_s;
  const double s = std::clamp((t - tl.start_s[i]) / T, 0.0, 1.0);
  Explicit e{};
  e.segment = i;
  e.p_WCop = seg.p_WCopStart + s * (seg.p_WCopEnd - seg.p_WCopStart);
  // Minimum-jerk height change, zero vertical velocity and acceleration at
  // both ends, so z'' (and with it c and omega') is continuous across segments.
  const double dz = seg.com_z_end_W - tl.z_start[i];
  const double s2 = s * s, s3 = s2 * s;
  e.z = tl.z_start[i] + dz * (10.0 * s3 - 15.0 * s3 * s + 6.0 * s3 * s2);
  e.z_dot = dz * (30.0 * s2 - 60.0 * s3 + 30.0 * s3 * s) / T;
  e.z_ddot = dz * (60.0 * s - 180.0 * s2 + 120.0 * s3) / (T * T);
  const double height = e.z - e.p_WCop.z();
  e.c = (e.z_ddot + tl.request->gravity_mps2) / height;
  return e;
}

Explicit ExplicitAt(const Timeline& tl, double t) {
  const int n = tl.request->num_segments;
  // Bounded search over at most kMaxDcmSegments segments.
  int i = 0;
  while (i < n - 1 && t >= tl.start_s[i + 1]) ++i;
  return ExplicitIn(tl, i, t);
}

// Reverse-time derivatives of the state (omega, xi): d/dtau = -d/dt.
struct ReverseState {
  double omega;
  Eigen::Vector3d xi;
};

ReverseState ReverseDerivative(const Timeline& tl, int segment, double t, const ReverseState& x) {
  const Explicit e = ExplicitIn(tl, segment, t);
  const Eigen::Vector3d p_WVrp = e.p_WCop + Eigen::Vector3d::UnitZ() * (tl.request->gravity_mps2 / e.c);
  ReverseState d;
  d.omega = -(x.omega * x.omega - e.c);            // omega' = omega^2 - c
  d.xi = -(e.c / x.omega) * (x.xi - p_WVrp);       // Hopkins (4) with omega - omega'/omega = c/omega
  return d;
}

ReverseState Axpy(const ReverseState& x, double h, const ReverseState& d) {
  return ReverseState{x.omega + h * d.omega, x.xi + h * d.xi};
}

template <typename Derived>
bool AllFinite(const Eigen::MatrixBase<Derived>& m) {
  return m.allFinite();
}

}  // namespace

DcmPlanStatus TimeVaryingDcmPlanner::Plan(const DcmPlanRequest& request) {
  const int n = request.num_segments;
  if (n <= 0) return DcmPlanStatus::kNoSegments;
  if (n > kMaxDcmSegments) return DcmPlanStatus::kTooManySegments;
  if (!AllFinite(request.p_WComStart) || !std::isfinite(request.gravity_mps2) || !(request.gravity_mps2 > 0.0) ||
      !std::isfinite(request.max_dt_s) || !(request.max_dt_s > 0.0) || !std::isfinite(request.min_com_height_m)) {
    return DcmPlanStatus::kNonFinite;
  }
  std::array<double, kMaxDcmSegments + 1> start_s{};
  std::array<double, kMaxDcmSegments> z_start{};
  double z = request.p_WComStart.z();
  for (int i = 0; i < n; ++i) {
    const VrpSegment& seg = request.segments[static_cast<std::size_t>(i)];
    if (!std::isfinite(seg.duration_s) || !(seg.duration_s > 0.0)) return DcmPlanStatus::kBadDuration;
    if (!AllFinite(seg.p_WCopStart) || !AllFinite(seg.p_WCopEnd) || !std::isfinite(seg.com_z_end_W)) {
      return DcmPlanStatus::kNonFinite;
    }
    start_s[static_cast<std::size_t>(i) + 1] = start_s[static_cast<std::size_t>(i)] + seg.duration_s;
    z_start[static_cast<std::size_t>(i)] = z;
    z = seg.com_z_end_W;
  }
  const double duration = start_s[static_cast<std::size_t>(n)];
  // Knots on every segment boundary (the CoP and c(t) have kinks there, which
  // would cost RK4 its order inside a step), evenly spaced inside a segment.
  double max_dt = request.max_dt_s;
  if (duration / max_dt + n > kMaxDcmKnots - 1) max_dt = duration / static_cast<double>(kMaxDcmKnots - 1 - n);
  std::array<int, kMaxDcmSegments> first_knot{};
  std::array<double, kMaxDcmSegments> seg_dt{};
  int knots = 1;
  double largest_dt = 0.0;
  for (int i = 0; i < n; ++i) {
    const double T = request.segments[static_cast<std::size_t>(i)].duration_s;
    const int pieces = std::max(1, static_cast<int>(std::ceil(T / max_dt - 1e-9)));
    first_knot[static_cast<std::size_t>(i)] = knots - 1;
    seg_dt[static_cast<std::size_t>(i)] = T / static_cast<double>(pieces);
    largest_dt = std::max(largest_dt, seg_dt[static_cast<std::size_t>(i)]);
    knots += pieces;
  }
  if (knots > kMaxDcmKnots) return DcmPlanStatus::kBadDuration;  // unreachable by the choice of max_dt
  const Timeline tl{&request, start_s.data(), z_start.data()};
  auto knot_time = [&](int i, int k) {  // time of knot k counted from the start of segment i
    return start_s[static_cast<std::size_t>(i)] + seg_dt[static_cast<std::size_t>(i)] * static_cast<double>(k);
  };

  // Validation before any knot is written: every point the RK4 stages and
  // Evaluate() will touch (knots and midpoints) needs a CoM above the CoP and
  // c > 0. With c > 0 the reverse Riccati flow d omega/d tau = c - omega^2
  // keeps omega > 0 (at omega = 0 it points up), so the integration below
  // cannot fail afterwards.
  for (int i = 0; i < n; ++i) {
    const int pieces = (i + 1 < n ? first_knot[static_cast<std::size_t>(i) + 1] : knots - 1) -
                       first_knot[static_cast<std::size_t>(i)];
    for (int k = 0; k <= 2 * pieces; ++k) {
      const Explicit e = ExplicitIn(tl, i, knot_time(i, 0) + 0.5 * seg_dt[static_cast<std::size_t>(i)] * k);
      if (!(e.z - e.p_WCop.z() > request.min_com_height_m)) return DcmPlanStatus::kComTooLow;
      if (!(e.c > 0.0) || !std::isfinite(e.c)) return DcmPlanStatus::kNoPositiveOmega;
    }
  }

  request_ = request;
  segment_start_s_ = start_s;
  segment_z_start_ = z_start;
  segment_first_knot_ = first_knot;
  segment_dt_s_ = seg_dt;
  num_knots_ = knots;
  dt_s_ = largest_dt;
  duration_s_ = duration;
  const Timeline mine{&request_, segment_start_s_.data(), segment_z_start_.data()};
  // Cache the explicit trajectories at the knots (Evaluate() needs them at
  // both ends of its interval), each from the segment that starts there.
  for (int i = 0; i < n; ++i) {
    const int first = segment_first_knot_[static_cast<std::size_t>(i)];
    const int last_knot = i + 1 < n ? segment_first_knot_[static_cast<std::size_t>(i) + 1] : knots - 1;
    for (int k = first; k < last_knot + (i + 1 == n ? 1 : 0); ++k) {
      const Explicit e = ExplicitIn(mine, i, knot_time(i, k - first));
      Knot& knot = knots_[static_cast<std::size_t>(k)];
      knot.c = e.c;
      knot.p_WVrp = e.p_WCop + Eigen::Vector3d::UnitZ() * (request_.gravity_mps2 / e.c);
    }
  }

  // Final boundary condition: at rest over the final VRP, omega at its rest value.
  {
    const Explicit e = ExplicitAt(mine, duration);
    ReverseState x{std::sqrt(e.c), e.p_WCop + Eigen::Vector3d::UnitZ() * (request_.gravity_mps2 / e.c)};
    Knot& last = knots_[static_cast<std::size_t>(knots - 1)];
    last.omega = x.omega;
    last.xi = x.xi;
    // Reverse-time RK4 from the final step to the first (Hopkins IV-B.1).
    for (int i = n - 1; i >= 0; --i) {
      const double h = segment_dt_s_[static_cast<std::size_t>(i)];  // step in tau = -t
      const int first = segment_first_knot_[static_cast<std::size_t>(i)];
      const int last_knot = i + 1 < n ? segment_first_knot_[static_cast<std::size_t>(i) + 1] : knots - 1;
      for (int k = last_knot; k > first; --k) {
        // Stage times inside this segment only: the segment's own pieces of
        // the explicit trajectories, exact at its end points.
        const double t = segment_start_s_[static_cast<std::size_t>(i)] + h * static_cast<double>(k - first);
        const ReverseState k1 = ReverseDerivative(mine, i, t, x);
        const ReverseState k2 = ReverseDerivative(mine, i, t - 0.5 * h, Axpy(x, 0.5 * h, k1));
        const ReverseState k3 = ReverseDerivative(mine, i, t - 0.5 * h, Axpy(x, 0.5 * h, k2));
        const ReverseState k4 = ReverseDerivative(mine, i, t - h, Axpy(x, h, k3));
        x.omega += h / 6.0 * (k1.omega + 2.0 * k2.omega + 2.0 * k3.omega + k4.omega);
        x.xi += h / 6.0 * (k1.xi + 2.0 * k2.xi + 2.0 * k3.xi + k4.xi);
        Knot& knot = knots_[static_cast<std::size_t>(k - 1)];
        knot.omega = x.omega;
        knot.xi = x.xi;
      }
    }
  }

  // CoM reference: Hopkins (2), forward (stable) RK4 with the DCM and omega
  // interpolated between knots (the same Hermite interpolation as Evaluate()).
  knots_[0].p_WCom = request_.p_WComStart;
  for (int i = 0; i < n; ++i) {
    const double h = segment_dt_s_[static_cast<std::size_t>(i)];
    const int first = segment_first_knot_[static_cast<std::size_t>(i)];
    const int last_knot = i + 1 < n ? segment_first_knot_[static_cast<std::size_t>(i) + 1] : knots - 1;
    auto f = [&](double tt, const Eigen::Vector3d& p) {
      DcmReference r;
      EvaluateDcm(tt, i, r);
      return Eigen::Vector3d(r.omega * (r.xi - p));
    };
    for (int k = first; k < last_knot; ++k) {
      const double t = segment_start_s_[static_cast<std::size_t>(i)] + h * static_cast<double>(k - first);
      const Eigen::Vector3d p = knots_[static_cast<std::size_t>(k)].p_WCom;
      const Eigen::Vector3d k1 = f(t, p);
      const Eigen::Vector3d k2 = f(t + 0.5 * h, p + 0.5 * h * k1);
      const Eigen::Vector3d k3 = f(t + 0.5 * h, p + 0.5 * h * k2);
      const Eigen::Vector3d k4 = f(t + h, p + h * k3);
      knots_[static_cast<std::size_t>(k) + 1].p_WCom = p + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    }
  }
  return DcmPlanStatus::kOk;
}

double TimeVaryingDcmPlanner::StartCopSensitivity() const {
  if (num_knots_ < 2) return 0.0;
  const double T0 = request_.segments[0].duration_s;
  const double h = segment_dt_s_[0];
  const int pieces = request_.num_segments > 1 ? segment_first_knot_[1] : num_knots_ - 1;
  auto a = [&](double t) {
    DcmReference r;
    EvaluateDcm(t, 0, r);
    return r.omega - r.omega_dot / r.omega;
  };
  // d s / d tau = -a(t) (s - w(t)), tau = T0 - t.
  auto f = [&](double t, double sens) { return -a(t) * (sens - (1.0 - t / T0)); };
  double sens = 0.0;
  for (int k = pieces; k > 0; --k) {
    const double t = h * static_cast<double>(k);
    const double k1 = f(t, sens);
    const double k2 = f(t - 0.5 * h, sens + 0.5 * h * k1);
    const double k3 = f(t - 0.5 * h, sens + 0.5 * h * k2);
    const double k4 = f(t - h, sens + h * k3);
    sens += h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  }
  return sens;
}

bool TimeVaryingDcmPlanner::Evaluate(double t, DcmReference& reference) const {
  if (num_knots_ < 2 || !std::isfinite(t)) return false;
  t = std::clamp(t, 0.0, duration_s_);
  const int n = request_.num_segments;
  int i = 0;
  while (i < n - 1 && t >= segment_start_s_[static_cast<std::size_t>(i) + 1]) ++i;
  EvaluateDcm(t, i, reference);
  return true;
}

void TimeVaryingDcmPlanner::EvaluateDcm(double t, int i, DcmReference& reference) const {
  const Timeline tl{&request_, segment_start_s_.data(), segment_z_start_.data()};
  const int n = request_.num_segments;
  const double g = request_.gravity_mps2;
  const std::size_t si = static_cast<std::size_t>(i);
  const double h = segment_dt_s_[si];
  const int first = segment_first_knot_[si];
  const int last_knot = i + 1 < n ? segment_first_knot_[si + 1] : num_knots_ - 1;
  const double t0 = segment_start_s_[si];
  int k = first + static_cast<int>((t - t0) / h);
  k = std::clamp(k, first, last_knot - 1);
  const double ta = t0 + h * static_cast<double>(k - first);
  const double s = std::clamp((t - ta) / h, 0.0, 1.0);
  const Explicit e = ExplicitIn(tl, i, t);
  const Eigen::Vector3d p_WVrp = e.p_WCop + Eigen::Vector3d::UnitZ() * (g / e.c);
  const Knot& a = knots_[static_cast<std::size_t>(k)];
  const Knot& b = knots_[static_cast<std::size_t>(k) + 1];
  // The cache holds each knot as seen from the segment starting there; the
  // end knot of this segment is recomputed from this segment (the CoP may
  // jump between segments).
  double cb = b.c;
  Eigen::Vector3d vrp_b = b.p_WVrp;
  if (k + 1 == last_knot && i + 1 < n) {
    const Explicit eb = ExplicitIn(tl, i, ta + h);
    cb = eb.c;
    vrp_b = eb.p_WCop + Eigen::Vector3d::UnitZ() * (g / eb.c);
  }
  // Cubic Hermite between knots, the slopes from the ODEs themselves, so the
  // interpolation error is of the order of the RK4 error.
  const double h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s), h10 = s * (1.0 - s) * (1.0 - s);
  const double h01 = s * s * (3.0 - 2.0 * s), h11 = s * s * (s - 1.0);
  const double wa_dot = a.omega * a.omega - a.c, wb_dot = b.omega * b.omega - cb;
  const double omega = h00 * a.omega + h10 * h * wa_dot + h01 * b.omega + h11 * h * wb_dot;
  const Eigen::Vector3d xa_dot = (a.c / a.omega) * (a.xi - a.p_WVrp);
  const Eigen::Vector3d xb_dot = (cb / b.omega) * (b.xi - vrp_b);
  const Eigen::Vector3d xi = h00 * a.xi + h10 * h * xa_dot + h01 * b.xi + h11 * h * xb_dot;
  const Eigen::Vector3d com_a_dot = a.omega * (a.xi - a.p_WCom);
  const Eigen::Vector3d com_b_dot = b.omega * (b.xi - b.p_WCom);
  const Eigen::Vector3d p_WCom = h00 * a.p_WCom + h10 * h * com_a_dot + h01 * b.p_WCom + h11 * h * com_b_dot;

  reference.xi = xi;
  reference.omega = omega;
  reference.omega_dot = omega * omega - e.c;
  // The DCM velocity from Hopkins (4) at the interpolated state: the tracker's
  // feed-forward then reproduces the planned VRP exactly.
  reference.xi_dot = (e.c / omega) * (xi - p_WVrp);
  reference.p_WVrp = p_WVrp;
  reference.p_WCop = e.p_WCop;
  reference.p_WCom = p_WCom;
  reference.v_WCom = omega * (xi - p_WCom);  // Hopkins (2)
  reference.com_z = e.z;
  reference.com_z_dot = e.z_dot;
  reference.com_z_ddot = e.z_ddot;
  reference.segment = e.segment;
}

}  // namespace wbc::dcm
