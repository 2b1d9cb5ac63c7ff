#pragma once
// What a generated model is made of, and the workspace its algorithms use.
//
// The generator (wbc-codegen) writes one struct per robot with compile-time
// tables (bodies in depth-first preorder, one 1-DoF joint each, frames, joint
// limits, actuator data) in double; the algorithms in this folder are
// templates over that struct and the scalar (double on the central
// controller, float on the joint boards), so every loop bound and table entry
// is a compile-time constant. No heap, no exceptions, no virtual calls:
// builds for every target. Conventions: codegen/CONVENTIONS.md.

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <array>

namespace wbc::model {

enum class JointType : unsigned char { kBase, kRevolute, kPrismatic };

/// One body of the tree, with the joint that connects it to its parent.
struct BodyData {
  const char* name;
  int parent;          // -1 for the base; parent < own index
  JointType type;
  int joint_index;     // independent joint coordinate (the master's for a mimic joint)
  double multiplier;   // q_body = multiplier * q[joint_index] + offset (1, 0 unless mimic)
  double offset;
  double axis[3];      // unit joint axis in the joint (= body) frame
  int axis_index;      // k when axis = axis_sign * e_k (the common case, cheaper), else -1
  double axis_sign;
  bool R_PJ_is_identity;
  double R_PJ[9];      // joint frame in the parent body frame at q = 0, row-major
  double p_PJ[3];
  double mass;
  double p_BCm[3];     // centre of mass in the body frame
  double I_Cm[6];      // rotational inertia about the CoM, body axes: xx yy zz xy xz yz
  double h_B[3];       // first moment mass * p_BCm (precomputed for the recursions)
  double I_Bo[6];      // rotational inertia about the body origin, body axes
};

struct FrameData {
  const char* name;
  int body;
  double R_BF[9];  // row-major
  double p_BF[3];
};

struct JointData {
  const char* name;
  int body;
  double lower, upper;       // position limits (rad or m); lower > upper: unlimited
  double velocity_limit;     // rad/s or m/s
  double torque_limit;       // N m or N (robot configuration overrides the URDF)
  double gear_ratio;
  double rotor_inertia;      // kg m^2 at the rotor
  double spring_stiffness;   // N m/rad of a series-elastic spring; 0 = rigid
};

template <class Model, typename S>
using ConfigVector = Eigen::Matrix<S, Model::kNq, 1>;
template <class Model, typename S>
using TangentVector = Eigen::Matrix<S, Model::kNv, 1>;
template <class Model, typename S>
using MassMatrixType = Eigen::Matrix<S, Model::kNv, Model::kNv>;
template <class Model, typename S>
using JacobianMatrix = Eigen::Matrix<S, 6, Model::kNv>;
template <typename S>
using Vector6 = Eigen::Matrix<S, 6, 1>;

/// Scratch and results of the algorithms. Big (kilobytes): keep one per
/// thread, statically or in a long-lived object, never per call on a small stack.
template <class Model, typename S>
struct Data {
  using Vec3 = Eigen::Matrix<S, 3, 1>;
  using Mat3 = Eigen::Matrix<S, 3, 3>;
  static constexpr int kN = Model::kNumBodies;
  // Forward kinematics.
  std::array<S, kN> q_body{};
  std::array<Mat3, kN> R_PB, R_WB;
  std::array<Vec3, kN> p_PB, p_WB;
  std::array<Vec3, kN> axis_W;  // joint axis in the world
  std::array<Eigen::Matrix<S, 6, 1>, kN> S_W;  // joint motion axis about the world origin
  // Velocities and accelerations, body frame; spatial forces, body frame.
  std::array<S, kN> qd_body{}, qdd_body{};
  std::array<Vec3, kN> v, w, a, alpha, f, n;
  // Composite inertias about the world origin, world axes.
  std::array<S, kN> m_c{};
  std::array<Vec3, kN> h_c;  // first moment m c
  std::array<Mat3, kN> I_c;  // rotational inertia about the world origin
};

namespace detail {

template <typename S>
constexpr S C(double x) {
  return static_cast<S>(x);
}

template <typename S>
Eigen::Matrix<S, 3, 1> Vec(const double (&x)[3]) {
  return {C<S>(x[0]), C<S>(x[1]), C<S>(x[2])};
}

template <typename S>
Eigen::Matrix<S, 3, 3> Mat(const double (&x)[9]) {
  Eigen::Matrix<S, 3, 3> R;
  R << C<S>(x[0]), C<S>(x[1]), C<S>(x[2]), C<S>(x[3]), C<S>(x[4]), C<S>(x[5]), C<S>(x[6]),
      C<S>(x[7]), C<S>(x[8]);
  return R;
}

template <typename S>
Eigen::Matrix<S, 3, 3> Inertia(const double (&x)[6]) {
  Eigen::Matrix<S, 3, 3> I;
  I << C<S>(x[0]), C<S>(x[3]), C<S>(x[4]), C<S>(x[3]), C<S>(x[1]), C<S>(x[5]), C<S>(x[4]),
      C<S>(x[5]), C<S>(x[2]);
  return I;
}

/// -[x]^2 = |x|^2 1 - x x^T: the inertia of a unit point mass at x.
template <typename S>
Eigen::Matrix<S, 3, 3> PointInertia(const Eigen::Matrix<S, 3, 1>& x) {
  return x.squaredNorm() * Eigen::Matrix<S, 3, 3>::Identity() - x * x.transpose();
}

}  // namespace detail

/// Standard gravity along -z of the world, m/s^2.
inline constexpr double kStandardGravity = 9.81;

template <class Model>
constexpr double TotalMass() {
  double m = 0.0;
  for (const BodyData& b : Model::kBodies) m += b.mass;
  return m;
}

}  // namespace wbc::model

namespace wbc::model {

enum class ShapeKind : unsigned char { kBox, kCylinder, kSphere };

/// A collision primitive for the simulator. size: box full lengths (x, y, z);
/// cylinder (radius, length, 0) along its z; sphere (radius, 0, 0).
struct ShapeData {
  int body;
  ShapeKind kind;
  double size[3];
  double R_BS[9];
  double p_BS[3];
};

/// A contact point of a named frame (a sole corner), in that frame.
struct ContactPointData {
  int frame;
  double p_FC[3];
};

}  // namespace wbc::model
