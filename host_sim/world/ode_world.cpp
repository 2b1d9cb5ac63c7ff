#include "host_sim/world/ode_world.hpp"

#include <ode/ode.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace wbc::sim {

static_assert(sizeof(dReal) == sizeof(double), "the simulator expects libode built in double precision (dDOUBLE)");

namespace {

constexpr int kMaxContactJoints = 512;

void EnsureOdeInitialised() {
  static const bool initialised = [] {
    dInitODE2(0);
    dAllocateODEDataForThread(dAllocateMaskAll);
    return true;
  }();
  (void)initialised;
}

Eigen::Matrix3d FromOde(const dReal* R) {
  Eigen::Matrix3d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = R[r * 4 + c];
  return out;
}

void ToOde(const Eigen::Matrix3d& R, dMatrix3 out) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out[r * 4 + c] = R(r, c);
    out[r * 4 + 3] = 0.0;
  }
}

Eigen::Vector3d V(const dReal* p) { return {p[0], p[1], p[2]}; }

codegen::Pose JointMotion(const codegen::Body& body, double q) {
  codegen::Pose X;
  if (body.type == codegen::JointType::kPrismatic) {
    X.p = body.axis * q;
  } else {
    X.R = Eigen::AngleAxisd(q, body.axis).toRotationMatrix();
  }
  return X;
}

double BodyCoordinate(const codegen::Body& body, const Eigen::VectorXd& q_joints) {
  if (body.joint_index < 0) return 0.0;
  const double q = q_joints[body.joint_index];
  return body.is_mimic ? body.multiplier * q + body.offset : q;
}

}  // namespace

void ContactErpCfm(double stiffness, double damping, double h, double& erp, double& cfm) {
  erp = h * stiffness / (h * stiffness + damping);
  cfm = 1.0 / (h * stiffness + damping);
}

void BodyPosesAt(const codegen::RobotModel& model, const Eigen::VectorXd& q_joints, const Eigen::Matrix3d& R_WB,
                 const Eigen::Vector3d& p_WB, std::vector<codegen::Pose>& X_WB_out) {
  X_WB_out.assign(model.bodies.size(), codegen::Pose{});
  X_WB_out[0].R = R_WB;
  X_WB_out[0].p = p_WB;
  for (size_t i = 1; i < model.bodies.size(); ++i) {
    const codegen::Body& b = model.bodies[i];
    X_WB_out[i] = X_WB_out[static_cast<size_t>(b.parent)] * b.X_PJ * JointMotion(b, BodyCoordinate(b, q_joints));
  }
}

double BaseHeightForSoles(const codegen::RobotModel& model, const Eigen::VectorXd& q_joints, double ground_z) {
  std::vector<codegen::Pose> X;
  BodyPosesAt(model, q_joints, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), X);
  double lowest = 0.0;
  bool any = false;
  for (const codegen::Frame& f : model.frames) {
    if (f.role != "sole") continue;
    const double z = (X[static_cast<size_t>(f.body)] * f.X_BF).p.z();
    lowest = any ? std::min(lowest, z) : z;
    any = true;
  }
  return ground_z - lowest;
}

struct OdeWorld::Impl {
  struct GeomInfo {
    int body = -1;
    int foot_frame = -1;  // frame index of the sole on this body, or -1
  };
  struct ContactRecord {
    int body;
    int foot_frame;
    Eigen::Vector3d p_W;
    dJointFeedback* feedback;
  };
  dWorldID world = nullptr;
  dSpaceID robot_space = nullptr;
  dSpaceID env_space = nullptr;
  dJointGroupID contact_group = nullptr;
  std::vector<dBodyID> bodies;
  std::vector<dJointID> joints;  // per body (index 0 unused / base weld)
  std::vector<GeomInfo> geom_info;  // stable: reserved before geoms take pointers
  std::vector<dGeomID> geoms;
  dBodyID board = nullptr;
  dJointID board_hinge = nullptr;
  double board_damping = 0.0;
  std::array<dJointFeedback, kMaxContactJoints> feedback{};
  std::vector<ContactRecord> contacts;
  double erp = 0.2, cfm = 1e-5, mu = 0.8;
  int max_contacts = 8;
  int non_foot = 0;
  uint64_t dropped_contacts = 0;

  static void NearCallback(void* data, dGeomID o1, dGeomID o2) {
    auto* self = static_cast<Impl*>(data);
    if (dGeomIsSpace(o1) || dGeomIsSpace(o2)) {
      dSpaceCollide2(o1, o2, data, &NearCallback);
      return;
    }
    // Robot geom first, so the normal points into the robot and body1 is the robot's.
    auto* info1 = static_cast<GeomInfo*>(dGeomGetData(o1));
    auto* info2 = static_cast<GeomInfo*>(dGeomGetData(o2));
    if (info1 == nullptr && info2 == nullptr) return;  // terrain-terrain
    if (info1 != nullptr && info2 != nullptr) return;  // no self-collision
    if (info1 == nullptr) {
      std::swap(o1, o2);
      std::swap(info1, info2);
    }
    std::array<dContact, 16> c{};
    const int n = dCollide(o1, o2, std::min(self->max_contacts, 16), &c[0].geom, sizeof(dContact));
    for (int i = 0; i < n; ++i) {
      if (self->contacts.size() >= static_cast<size_t>(kMaxContactJoints)) {
        ++self->dropped_contacts;
        continue;
      }
      c[static_cast<size_t>(i)].surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
      c[static_cast<size_t>(i)].surface.mu = self->mu;
      c[static_cast<size_t>(i)].surface.soft_erp = self->erp;
      c[static_cast<size_t>(i)].surface.soft_cfm = self->cfm;
      dJointID j = dJointCreateContact(self->world, self->contact_group, &c[static_cast<size_t>(i)]);
      dJointAttach(j, dGeomGetBody(o1), dGeomGetBody(o2));
      dJointFeedback* fb = &self->feedback[self->contacts.size()];
      dJointSetFeedback(j, fb);
      self->contacts.push_back({info1->body, info1->foot_frame, V(c[static_cast<size_t>(i)].geom.pos), fb});
      if (info1->foot_frame < 0) ++self->non_foot;
    }
  }
};

OdeWorld::OdeWorld(const codegen::RobotModel& model, const WorldOptions& options, const Eigen::VectorXd& q_joints,
                   const Eigen::Matrix3d& R_WB, const Eigen::Vector3d& p_WB)
    : model_(model), options_(options), impl_(std::make_unique<Impl>()) {
  EnsureOdeInitialised();
  dRandSetSeed(options.seed);
  Impl& w = *impl_;
  w.world = dWorldCreate();
  dWorldSetGravity(w.world, 0, 0, -options.gravity_m_per_s2);
  dWorldSetQuickStepNumIterations(w.world, options.quickstep_iterations);
  dWorldSetAutoDisableFlag(w.world, 0);
  // Joint-limit and joint-error correction: ODE's default global ERP/CFM
  // (0.2, 1e-5 in double) keep the articulated chain tight at our step.
  dWorldSetERP(w.world, 0.2);
  dWorldSetCFM(w.world, 1e-9);
  w.robot_space = dSimpleSpaceCreate(nullptr);
  w.env_space = dSimpleSpaceCreate(nullptr);
  w.contact_group = dJointGroupCreate(0);
  ContactErpCfm(options.contact.stiffness_N_per_m, options.contact.damping_Ns_per_m, options.time_step_s, w.erp, w.cfm);
  w.mu = options.contact.friction_coefficient;
  w.max_contacts = options.contact.max_contacts_per_pair;

  std::vector<codegen::Pose> X;
  BodyPosesAt(model, q_joints, R_WB, p_WB, X);
  // Which bodies are feet: those that hold a sole frame.
  std::vector<int> foot_frame(model.bodies.size(), -1);
  for (size_t f = 0; f < model.frames.size(); ++f) {
    if (model.frames[f].role == "sole") foot_frame[static_cast<size_t>(model.frames[f].body)] = static_cast<int>(f);
  }
  size_t geom_count = 0;
  for (const codegen::Body& b : model.bodies) geom_count += b.collisions.size();
  w.geom_info.reserve(geom_count);

  joints_.assign(static_cast<size_t>(model.num_joints()), -1);
  q0_.assign(static_cast<size_t>(model.num_joints()), 0.0);
  joint_torque_.assign(static_cast<size_t>(model.num_joints()), 0.0);
  w.joints.assign(model.bodies.size(), nullptr);
  for (size_t i = 0; i < model.bodies.size(); ++i) {
    const codegen::Body& b = model.bodies[i];
    dBodyID body = dBodyCreate(w.world);
    dMass m;
    Eigen::Matrix3d I = b.I_Cm_B;
    if (options.lump_rigid_rotor_inertia && i > 0 && b.joint_index >= 0 && !b.is_mimic) {
      const codegen::Actuator& a = model.actuators[static_cast<size_t>(b.joint_index)];
      if (a.spring_stiffness <= 0.0) {
        I += a.rotor_inertia * a.gear_ratio * a.gear_ratio * b.axis * b.axis.transpose();
      }
    }
    dMassSetParameters(&m, b.mass, 0, 0, 0, I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
    dBodySetMass(body, &m);
    const Eigen::Vector3d p_com = X[i].p + X[i].R * b.p_BCm;
    dBodySetPosition(body, p_com.x(), p_com.y(), p_com.z());
    dMatrix3 R;
    ToOde(X[i].R, R);
    dBodySetRotation(body, R);
    // Gyroscopic term on (ODE's default): the generated model has it too.
    dBodySetGyroscopicMode(body, 1);
    w.bodies.push_back(body);
    total_mass_ += b.mass;

    for (const codegen::Shape& s : b.collisions) {
      const bool is_foot = foot_frame[i] >= 0;
      if (!is_foot && !options.limb_collisions) continue;
      dGeomID g = nullptr;
      switch (s.kind) {
        case codegen::ShapeKind::kBox: g = dCreateBox(w.robot_space, s.size.x(), s.size.y(), s.size.z()); break;
        case codegen::ShapeKind::kCylinder: g = dCreateCylinder(w.robot_space, s.size.x(), s.size.y()); break;
        case codegen::ShapeKind::kSphere: g = dCreateSphere(w.robot_space, s.size.x()); break;
      }
      w.geom_info.push_back({static_cast<int>(i), foot_frame[i]});
      dGeomSetData(g, &w.geom_info.back());
      dGeomSetBody(g, body);
      const Eigen::Vector3d offset = s.X_LS.p - b.p_BCm;
      dGeomSetOffsetPosition(g, offset.x(), offset.y(), offset.z());
      dMatrix3 Rs;
      ToOde(s.X_LS.R, Rs);
      dGeomSetOffsetRotation(g, Rs);
      w.geoms.push_back(g);
    }

    if (i == 0) {
      if (options.fixed_base) {
        dJointID weld = dJointCreateFixed(w.world, nullptr);
        dJointAttach(weld, body, nullptr);
        dJointSetFixed(weld);
        w.joints[0] = weld;
      }
      continue;
    }
    dBodyID parent = w.bodies[static_cast<size_t>(b.parent)];
    const Eigen::Vector3d axis_W = X[i].R * b.axis;
    dJointID j = nullptr;
    if (b.is_mimic || b.joint_index < 0) {
      // ODE has no joint coupling: a mimic joint is welded at its initial value.
      j = dJointCreateFixed(w.world, nullptr);
      dJointAttach(j, body, parent);
      dJointSetFixed(j);
    } else if (b.type == codegen::JointType::kPrismatic) {
      j = dJointCreateSlider(w.world, nullptr);
      dJointAttach(j, body, parent);
      dJointSetSliderAxis(j, axis_W.x(), axis_W.y(), axis_W.z());
    } else {
      j = dJointCreateHinge(w.world, nullptr);
      // body1 = child, body2 = parent: the hinge rate is axis . (w_child - w_parent) = qdot.
      dJointAttach(j, body, parent);
      dJointSetHingeAnchor(j, X[i].p.x(), X[i].p.y(), X[i].p.z());
      dJointSetHingeAxis(j, axis_W.x(), axis_W.y(), axis_W.z());
    }
    w.joints[i] = j;
    if (b.joint_index >= 0 && !b.is_mimic) {
      const size_t k = static_cast<size_t>(b.joint_index);
      joints_[k] = static_cast<int>(i);
      q0_[k] = q_joints[b.joint_index];
      if (b.has_position_limit && options.joint_limits) {
        const bool hinge = b.type != codegen::JointType::kPrismatic;
        double lo = b.lower - q0_[k], hi = b.upper - q0_[k];
        if (hinge) {
          lo = std::max(lo, -M_PI + 1e-3);
          hi = std::min(hi, M_PI - 1e-3);
        }
        // ODE wants the low stop set first when moving it up past 0.
        const int lo_param = dParamLoStop, hi_param = dParamHiStop;
        if (hinge) {
          dJointSetHingeParam(j, lo_param, lo);
          dJointSetHingeParam(j, hi_param, hi);
        } else {
          dJointSetSliderParam(j, lo_param, lo);
          dJointSetSliderParam(j, hi_param, hi);
        }
      }
    }
  }

  // Terrain.
  const TerrainSpec& t = options.terrain;
  dCreatePlane(w.env_space, 0, 0, 1, 0);
  auto static_box = [&](const Eigen::Vector3d& size, const Eigen::Vector3d& centre, const Eigen::Matrix3d& R) {
    dGeomID g = dCreateBox(w.env_space, size.x(), size.y(), size.z());
    dGeomSetPosition(g, centre.x(), centre.y(), centre.z());
    dMatrix3 Ro;
    ToOde(R, Ro);
    dGeomSetRotation(g, Ro);
  };
  switch (t.kind) {
    case TerrainKind::kFlat: break;
    case TerrainKind::kSlope: {
      if (t.slope_deg < 0.0) {
        // Downhill: a plateau up to x = step_start_x_m, then a ramp down to
        // the ground over ramp_length_m (the robot starts on the plateau).
        const double a = -t.slope_deg * M_PI / 180.0, T = 0.5, H = StartGroundHeight(t);
        const double L = t.ramp_length_m / std::cos(a);
        static_box({t.step_start_x_m + 3.0, 4.0, H}, {(t.step_start_x_m - 3.0) / 2, 0, H / 2},
                   Eigen::Matrix3d::Identity());
        const Eigen::Vector3d d(std::cos(a), 0, -std::sin(a)), n(std::sin(a), 0, std::cos(a));
        const Eigen::Vector3d centre = Eigen::Vector3d(t.step_start_x_m, 0, H) + d * (L / 2) - n * (T / 2);
        static_box({L, 4.0, T}, centre, Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix());
        break;
      }
      // A ramp whose top face rises from the ground at x = step_start_x_m.
      const double a = t.slope_deg * M_PI / 180.0, L = 6.0, T = 0.5;
      const Eigen::Vector3d d(std::cos(a), 0, std::sin(a)), n(-std::sin(a), 0, std::cos(a));
      const Eigen::Vector3d centre = Eigen::Vector3d(t.step_start_x_m, 0, 0) + d * (L / 2) - n * (T / 2);
      static_box({L, 4.0, T}, centre, Eigen::AngleAxisd(-a, Eigen::Vector3d::UnitY()).toRotationMatrix());
      break;
    }
    case TerrainKind::kSteps:
      if (t.step_height_m < 0.0) {
        // Down: the robot starts on a plateau step_count × |step_height| high
        // up to x = step_start_x_m; each step after it is |step_height| lower,
        // the last one the ground itself.
        const double H = StartGroundHeight(t), drop = -t.step_height_m;
        static_box({t.step_start_x_m + 3.0, 3.0, H}, {(t.step_start_x_m - 3.0) / 2, 0, H / 2},
                   Eigen::Matrix3d::Identity());
        for (int s = 1; s < t.step_count; ++s) {
          const double h = H - s * drop;
          const double x0 = t.step_start_x_m + (s - 1) * t.step_depth_m;
          static_box({t.step_depth_m, 3.0, h}, {x0 + t.step_depth_m / 2, 0, h / 2}, Eigen::Matrix3d::Identity());
        }
        break;
      }
      for (int s = 1; s <= t.step_count; ++s) {
        const double h = s * t.step_height_m;
        const double x0 = t.step_start_x_m + (s - 1) * t.step_depth_m;
        const double depth = s == t.step_count ? 2.0 : t.step_depth_m;
        static_box({depth, 3.0, h}, {x0 + depth / 2, 0, h / 2}, Eigen::Matrix3d::Identity());
      }
      break;
    case TerrainKind::kBox:
      // A debris box across the path: up onto it at step_start_x_m, down off
      // it step_depth_m later.
      static_box({t.step_depth_m, 3.0, t.step_height_m}, {t.step_start_x_m + t.step_depth_m / 2, 0, t.step_height_m / 2},
                 Eigen::Matrix3d::Identity());
      break;
    case TerrainKind::kDebris: {
      // Seeded layout (not ODE's generator: the layout must not depend on how
      // many random numbers ODE drew before).
      uint64_t state = 0x9E3779B97F4A7C15ull ^ options.seed;
      auto uniform = [&state] {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        return static_cast<double>((state * 2685821657736338717ull) >> 11) * (1.0 / 9007199254740992.0);
      };
      for (int k = 0; k < t.debris_count; ++k) {
        const double x = 0.25 + 0.8 * uniform(), y = -0.35 + 0.7 * uniform(), yaw = M_PI * uniform();
        const double s = t.debris_size_m * (0.5 + uniform());
        static_box({s * 2, s * 2, s}, {x, y, s / 2}, Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix());
      }
      break;
    }
    case TerrainKind::kBalanceBoard: {
      // Hopkins et al. 2015, Fig. 8: the robot stands on a plank that pivots
      // on a rod under its centre; the rod is a hinge to the world.
      w.board = dBodyCreate(w.world);
      dMass m;
      dMassSetBoxTotal(&m, t.board_mass_kg, t.board_length_m, t.board_width_m, t.board_thickness_m);
      dBodySetMass(w.board, &m);
      dBodySetPosition(w.board, 0, 0, t.pivot_height_m + t.board_thickness_m / 2);
      dGeomID g = dCreateBox(w.env_space, t.board_length_m, t.board_width_m, t.board_thickness_m);
      dGeomSetBody(g, w.board);
      w.board_hinge = dJointCreateHinge(w.world, nullptr);
      dJointAttach(w.board_hinge, w.board, nullptr);
      dJointSetHingeAnchor(w.board_hinge, 0, 0, t.pivot_height_m);
      if (t.board_pivot_about_x) {
        dJointSetHingeAxis(w.board_hinge, 1, 0, 0);
      } else {
        dJointSetHingeAxis(w.board_hinge, 0, 1, 0);
      }
      // The plank's edges touch the ground at the tilt where they reach it.
      const double half = (t.board_pivot_about_x ? t.board_width_m : t.board_length_m) / 2;
      const double limit = std::atan2(t.pivot_height_m, half);
      dJointSetHingeParam(w.board_hinge, dParamLoStop, -limit);
      dJointSetHingeParam(w.board_hinge, dParamHiStop, limit);
      w.board_damping = t.board_pivot_damping_Nms;
      break;
    }
  }
}

double StartGroundHeight(const TerrainSpec& t) {
  if (t.kind == TerrainKind::kBalanceBoard) return t.pivot_height_m + t.board_thickness_m;
  if (t.kind == TerrainKind::kSlope && t.slope_deg < 0.0) {
    return t.ramp_length_m * std::tan(-t.slope_deg * M_PI / 180.0);
  }
  if (t.kind == TerrainKind::kSteps && t.step_height_m < 0.0) return -t.step_height_m * t.step_count;
  return 0.0;
}

OdeWorld::~OdeWorld() {
  Impl& w = *impl_;
  dJointGroupDestroy(w.contact_group);
  dSpaceDestroy(w.robot_space);
  dSpaceDestroy(w.env_space);
  dWorldDestroy(w.world);
}

void OdeWorld::AddExternalForce(int body, const Eigen::Vector3d& f_W, const Eigen::Vector3d& p_W) {
  dBodyAddForceAtPos(impl_->bodies[static_cast<size_t>(body)], f_W.x(), f_W.y(), f_W.z(), p_W.x(), p_W.y(), p_W.z());
}

void OdeWorld::Step() {
  Impl& w = *impl_;
  for (size_t k = 0; k < joints_.size(); ++k) {
    if (joints_[k] < 0) continue;
    dJointID j = w.joints[static_cast<size_t>(joints_[k])];
    if (dJointGetType(j) == dJointTypeSlider) {
      dJointAddSliderForce(j, joint_torque_[k]);
    } else {
      dJointAddHingeTorque(j, joint_torque_[k]);
    }
  }
  if (w.board_hinge != nullptr) dJointAddHingeTorque(w.board_hinge, -w.board_damping * dJointGetHingeAngleRate(w.board_hinge));
  dJointGroupEmpty(w.contact_group);
  w.contacts.clear();
  w.non_foot = 0;
  dSpaceCollide2(reinterpret_cast<dGeomID>(w.robot_space), reinterpret_cast<dGeomID>(w.env_space), &w,
                 &Impl::NearCallback);
  if (options_.exact_solver) {
    dWorldStep(w.world, options_.time_step_s);
  } else {
    dWorldQuickStep(w.world, options_.time_step_s);
  }
  non_foot_contacts_ = w.non_foot;
  ++steps_;
}

double OdeWorld::JointPosition(int joint) const {
  const int b = joints_[static_cast<size_t>(joint)];
  if (b < 0) return q0_[static_cast<size_t>(joint)];
  dJointID j = impl_->joints[static_cast<size_t>(b)];
  const double rel = dJointGetType(j) == dJointTypeSlider ? dJointGetSliderPosition(j) : dJointGetHingeAngle(j);
  return q0_[static_cast<size_t>(joint)] + rel;
}

double OdeWorld::JointVelocity(int joint) const {
  const int b = joints_[static_cast<size_t>(joint)];
  if (b < 0) return 0.0;
  dJointID j = impl_->joints[static_cast<size_t>(b)];
  return dJointGetType(j) == dJointTypeSlider ? dJointGetSliderPositionRate(j) : dJointGetHingeAngleRate(j);
}

void OdeWorld::BodyPose(int body, Eigen::Matrix3d& R_WB, Eigen::Vector3d& p_WB) const {
  dBodyID b = impl_->bodies[static_cast<size_t>(body)];
  R_WB = FromOde(dBodyGetRotation(b));
  p_WB = V(dBodyGetPosition(b)) - R_WB * model_.bodies[static_cast<size_t>(body)].p_BCm;
}

Eigen::Vector3d OdeWorld::PointVelocity(int body, const Eigen::Vector3d& p_W) const {
  dVector3 v;
  dBodyGetPointVel(impl_->bodies[static_cast<size_t>(body)], p_W.x(), p_W.y(), p_W.z(), v);
  return V(v);
}

Eigen::Vector3d OdeWorld::AngularVelocity(int body) const {
  return V(dBodyGetAngularVel(impl_->bodies[static_cast<size_t>(body)]));
}

void OdeWorld::GetState(Eigen::VectorXd& q, Eigen::VectorXd& v) const {
  const int nj = model_.num_joints();
  const int base_q = model_.floating_base ? 7 : 0, base_v = model_.floating_base ? 6 : 0;
  q.resize(base_q + nj);
  v.resize(base_v + nj);
  if (model_.floating_base) {
    Eigen::Matrix3d R;
    Eigen::Vector3d p;
    BodyPose(0, R, p);
    const Eigen::Quaterniond quat(R);
    q.head<3>() = p;
    q.segment<4>(3) << quat.x(), quat.y(), quat.z(), quat.w();
    v.head<3>() = R.transpose() * PointVelocity(0, p);
    v.segment<3>(3) = R.transpose() * AngularVelocity(0);
  }
  for (int j = 0; j < nj; ++j) {
    q[base_q + j] = JointPosition(j);
    v[base_v + j] = JointVelocity(j);
  }
}

Eigen::Vector3d OdeWorld::CenterOfMass() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < impl_->bodies.size(); ++i) sum += model_.bodies[i].mass * V(dBodyGetPosition(impl_->bodies[i]));
  return sum / total_mass_;
}

Eigen::Vector3d OdeWorld::CenterOfMassVelocity() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (size_t i = 0; i < impl_->bodies.size(); ++i) sum += model_.bodies[i].mass * V(dBodyGetLinearVel(impl_->bodies[i]));
  return sum / total_mass_;
}

bool OdeWorld::BoardState(double& hinge_angle_rad, double& hinge_rate_rad_per_s, Eigen::Matrix3d& R_W_board,
                          Eigen::Vector3d& w_W_board) const {
  const Impl& w = *impl_;
  if (w.board == nullptr) return false;
  hinge_angle_rad = dJointGetHingeAngle(w.board_hinge);
  hinge_rate_rad_per_s = dJointGetHingeAngleRate(w.board_hinge);
  const dReal* R = dBodyGetRotation(w.board);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R_W_board(r, c) = R[4 * r + c];
  }
  w_W_board = V(dBodyGetAngularVel(w.board));
  return true;
}

FootContact OdeWorld::FootWrench(int frame) const {
  FootContact out;
  const codegen::Frame& f = model_.frames[static_cast<size_t>(frame)];
  Eigen::Matrix3d R;
  Eigen::Vector3d p;
  BodyPose(f.body, R, p);
  const Eigen::Vector3d p_WF = p + R * f.X_BF.p;
  for (const Impl::ContactRecord& c : impl_->contacts) {
    if (c.foot_frame != frame) continue;
    const Eigen::Vector3d force = V(c.feedback->f1);
    out.force_W += force;
    out.torque_W += (c.p_W - p_WF).cross(force);
    ++out.contacts;
  }
  return out;
}

}  // namespace wbc::sim
