#include "codegen/model/robot_model.hpp"

#include <map>
#include <set>

#include "codegen/model/error.hpp"

namespace wbc::codegen {

double RobotModel::total_mass() const {
  double m = 0.0;
  for (const Body& b : bodies) m += b.mass;
  return m;
}

int RobotModel::FindFrame(const std::string& frame_name) const {
  for (int i = static_cast<int>(frames.size()) - 1; i >= 0; --i) {
    if (frames[static_cast<size_t>(i)].name == frame_name) return i;
  }
  return -1;
}

int RobotModel::FindBody(const std::string& body_name) const {
  for (int i = 0; i < num_bodies(); ++i) {
    if (bodies[static_cast<size_t>(i)].name == body_name) return i;
  }
  return -1;
}

std::vector<int> RobotModel::NamedFrames() const {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(frames.size()); ++i) {
    if (frames[static_cast<size_t>(i)].from_config) out.push_back(i);
  }
  if (out.empty()) {
    for (const Body& b : bodies) out.push_back(FindFrame(b.name));
  }
  return out;
}

namespace {

std::string LinkElement(const std::string& name) { return "<link name=\"" + name + "\">"; }
std::string JointElement(const std::string& name) { return "<joint name=\"" + name + "\">"; }

// Adds a rigid inertia (mass m, CoM c, rotational inertia I about c, all in
// the body frame) to a body's: the combined CoM and the parallel-axis sum.
void AddInertia(Body& body, double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& I) {
  if (m <= 0.0 && I.isZero(0.0)) return;
  const double total = body.mass + m;
  const Eigen::Vector3d c_new = total > 0.0 ? ((body.mass * body.p_BCm + m * c) / total).eval()
                                            : body.p_BCm;
  auto shift = [](double mass, const Eigen::Vector3d& d) {
    return (mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose())).eval();
  };
  body.I_Cm_B = body.I_Cm_B + shift(body.mass, body.p_BCm - c_new) + I + shift(m, c - c_new);
  body.p_BCm = c_new;
  body.mass = total;
}

}  // namespace

RobotModel BuildRobotModel(const UrdfRobot& urdf, const RobotConfig* config) {
  const std::string& file = urdf.file;
  RobotModel model;
  model.name = urdf.name;
  model.urdf_file = file;
  if (config) {
    model.config_file = config->file;
    model.floating_base = config->floating_base;
    model.joint_groups = config->joint_groups;
  }

  std::map<std::string, int> link_index;
  for (int i = 0; i < static_cast<int>(urdf.links.size()); ++i) {
    link_index[urdf.links[static_cast<size_t>(i)].name] = i;
  }
  std::vector<int> parent_joint(urdf.links.size(), -1);
  std::vector<std::vector<int>> child_joints(urdf.links.size());
  for (int j = 0; j < static_cast<int>(urdf.joints.size()); ++j) {
    const UrdfJoint& joint = urdf.joints[static_cast<size_t>(j)];
    if (!link_index.count(joint.parent)) {
      throw ModelError(file, joint.line, JointElement(joint.name),
                       "parent link '" + joint.parent + "' is not defined");
    }
    if (!link_index.count(joint.child)) {
      throw ModelError(file, joint.line, JointElement(joint.name),
                       "child link '" + joint.child + "' is not defined");
    }
    const int child = link_index[joint.child];
    if (parent_joint[static_cast<size_t>(child)] >= 0) {
      throw ModelError(file, joint.line, JointElement(joint.name),
                       "link '" + joint.child + "' already has a parent joint '" +
                           urdf.joints[static_cast<size_t>(parent_joint[static_cast<size_t>(child)])].name +
                           "' (a link has one parent; closed loops are not supported)");
    }
    parent_joint[static_cast<size_t>(child)] = j;
    child_joints[static_cast<size_t>(link_index[joint.parent])].push_back(j);
  }
  std::vector<int> roots;
  for (int i = 0; i < static_cast<int>(urdf.links.size()); ++i) {
    if (parent_joint[static_cast<size_t>(i)] < 0) roots.push_back(i);
  }
  if (roots.empty()) {
    const UrdfJoint& j = urdf.joints.front();
    throw ModelError(file, j.line, JointElement(j.name),
                     "no root link: the joints form a cycle (every link has a parent)");
  }
  if (roots.size() > 1) {
    const UrdfLink& second = urdf.links[static_cast<size_t>(roots[1])];
    throw ModelError(file, second.line, LinkElement(second.name),
                     "two roots: links '" + urdf.links[static_cast<size_t>(roots[0])].name +
                         "' and '" + second.name + "' both have no parent joint");
  }
  int root = roots[0];
  // A massless "world" link with one joint is the URDF way to say how the
  // robot is attached: through a floating joint (floating base) or a fixed
  // one (fixed base). The robot's own root is its child.
  {
    const UrdfLink& r = urdf.links[static_cast<size_t>(root)];
    const auto& kids = child_joints[static_cast<size_t>(root)];
    if (r.name == "world" && !r.inertial.present && kids.size() == 1) {
      const UrdfJoint& j = urdf.joints[static_cast<size_t>(kids[0])];
      if (j.type == JointType::kFloating || j.type == JointType::kFixed) {
        if (!config) model.floating_base = j.type == JointType::kFloating;
        root = link_index[j.child];
      }
    }
  }
  if (config && !config->base_link.empty() &&
      config->base_link != urdf.links[static_cast<size_t>(root)].name) {
    throw ModelError(config->file, config->base_line, "base.link",
                     "'" + config->base_link + "' is not the URDF's root link '" +
                         urdf.links[static_cast<size_t>(root)].name + "'");
  }

  // Depth-first walk; links reached through fixed joints join their parent's
  // body. Frames: one per link, in walk order.
  std::map<std::string, int> joint_by_name;
  for (int j = 0; j < static_cast<int>(urdf.joints.size()); ++j) {
    joint_by_name[urdf.joints[static_cast<size_t>(j)].name] = j;
  }
  std::vector<int> link_body(urdf.links.size(), -1);
  std::vector<Pose> X_BL(urdf.links.size());
  std::vector<int> visited(urdf.links.size(), 0);
  std::vector<int> stack = {root};
  std::map<std::string, int> body_of_joint;  // moving joint name -> body
  while (!stack.empty()) {
    const int l = stack.back();
    stack.pop_back();
    const UrdfLink& link = urdf.links[static_cast<size_t>(l)];
    visited[static_cast<size_t>(l)] = 1;
    const int pj = l == root ? -1 : parent_joint[static_cast<size_t>(l)];
    int body_index;
    if (pj < 0 || urdf.joints[static_cast<size_t>(pj)].type == JointType::kFixed) {
      if (pj < 0) {
        Body base;
        base.name = link.name;
        base.line = link.line;
        model.bodies.push_back(base);
        body_index = 0;
        X_BL[static_cast<size_t>(l)] = Pose{};
      } else {
        const UrdfJoint& joint = urdf.joints[static_cast<size_t>(pj)];
        const int parent_link = link_index[joint.parent];
        body_index = link_body[static_cast<size_t>(parent_link)];
        X_BL[static_cast<size_t>(l)] = X_BL[static_cast<size_t>(parent_link)] * joint.X_PJ;
      }
    } else {
      const UrdfJoint& joint = urdf.joints[static_cast<size_t>(pj)];
      if (joint.type == JointType::kFloating) {
        throw ModelError(file, joint.line, JointElement(joint.name),
                         "a floating joint is only supported from a massless 'world' root");
      }
      const int parent_link = link_index[joint.parent];
      Body body;
      body.name = link.name;
      body.line = link.line;
      body.parent = link_body[static_cast<size_t>(parent_link)];
      body.joint_name = joint.name;
      body.joint_line = joint.line;
      body.type = joint.type;
      body.X_PJ = X_BL[static_cast<size_t>(parent_link)] * joint.X_PJ;
      body.axis = joint.axis;
      body.lower = joint.lower;
      body.upper = joint.upper;
      body.has_position_limit = joint.type != JointType::kContinuous && joint.has_limit;
      body.velocity_limit = joint.velocity;
      body.effort_limit = joint.effort;
      body_index = static_cast<int>(model.bodies.size());
      model.bodies.push_back(body);
      body_of_joint[joint.name] = body_index;
      X_BL[static_cast<size_t>(l)] = Pose{};
    }
    link_body[static_cast<size_t>(l)] = body_index;
    Body& body = model.bodies[static_cast<size_t>(body_index)];
    const Pose& X = X_BL[static_cast<size_t>(l)];
    if (link.inertial.present) {
      AddInertia(body, link.inertial.mass, X.R * link.inertial.p_LCm + X.p,
                 X.R * link.inertial.I_Cm_L * X.R.transpose());
    }
    for (const Shape& s : link.collisions) body.collisions.push_back({s.kind, s.size, X * s.X_LS});
    model.frames.push_back({link.name, body_index, X, "link", {}, false});
    const auto& kids = child_joints[static_cast<size_t>(l)];
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) {
      stack.push_back(link_index[urdf.joints[static_cast<size_t>(*it)].child]);
    }
  }
  for (int i = 0; i < static_cast<int>(urdf.links.size()); ++i) {
    if (!visited[static_cast<size_t>(i)] && urdf.links[static_cast<size_t>(i)].name != "world") {
      const int j = parent_joint[static_cast<size_t>(i)];
      throw ModelError(file, urdf.joints[static_cast<size_t>(j)].line,
                       JointElement(urdf.joints[static_cast<size_t>(j)].name),
                       "link '" + urdf.links[static_cast<size_t>(i)].name +
                           "' is not reachable from the root '" +
                           urdf.links[static_cast<size_t>(root)].name + "': the joints form a cycle");
    }
  }

  // Coordinates: independent joints in body order; then mimic joints take
  // their master's.
  for (int b = 1; b < model.num_bodies(); ++b) {
    Body& body = model.bodies[static_cast<size_t>(b)];
    const UrdfJoint& joint = urdf.joints[static_cast<size_t>(joint_by_name[body.joint_name])];
    if (!joint.has_mimic) {
      body.joint_index = model.num_joints();
      model.joint_bodies.push_back(b);
    }
  }
  for (int b = 1; b < model.num_bodies(); ++b) {
    Body& body = model.bodies[static_cast<size_t>(b)];
    const UrdfJoint& joint = urdf.joints[static_cast<size_t>(joint_by_name[body.joint_name])];
    if (!joint.has_mimic) continue;
    auto master = body_of_joint.find(joint.mimic_joint);
    if (master == body_of_joint.end()) {
      throw ModelError(file, joint.line, JointElement(joint.name),
                       "mimics '" + joint.mimic_joint + "', which is not a moving joint");
    }
    const Body& m = model.bodies[static_cast<size_t>(master->second)];
    if (m.joint_index < 0) {
      throw ModelError(file, joint.line, JointElement(joint.name),
                       "mimics '" + joint.mimic_joint + "', itself a mimic joint (chains unsupported)");
    }
    body.is_mimic = true;
    body.joint_index = m.joint_index;
    body.multiplier = joint.mimic_multiplier;
    body.offset = joint.mimic_offset;
  }

  // A moving body with no mass and no inertia of its own and none below it
  // makes M(q) singular; the URDF would be silently wrong, so refuse it.
  // (A massless link between two joints with mass below is fine.)
  std::vector<double> subtree_mass(model.bodies.size(), 0.0);
  for (int b = model.num_bodies() - 1; b >= 0; --b) {
    const Body& body = model.bodies[static_cast<size_t>(b)];
    subtree_mass[static_cast<size_t>(b)] += body.mass;
    if (body.parent >= 0) subtree_mass[static_cast<size_t>(body.parent)] += subtree_mass[static_cast<size_t>(b)];
  }
  for (int b = 1; b < model.num_bodies(); ++b) {
    const Body& body = model.bodies[static_cast<size_t>(b)];
    if (subtree_mass[static_cast<size_t>(b)] <= 0.0) {
      throw ModelError(file, body.line, LinkElement(body.name),
                       "moving body (joint '" + body.joint_name +
                           "') has zero mass, and so has everything it carries");
    }
  }
  if (model.floating_base && model.total_mass() <= 0.0) {
    throw ModelError(file, model.bodies[0].line, LinkElement(model.bodies[0].name),
                     "floating robot with zero total mass");
  }

  // Actuators: URDF effort limits, overridden by the configuration.
  model.actuators.resize(model.joint_bodies.size());
  for (int j = 0; j < model.num_joints(); ++j) {
    model.actuators[static_cast<size_t>(j)].torque_limit =
        model.bodies[static_cast<size_t>(model.joint_bodies[static_cast<size_t>(j)])].effort_limit;
  }
  if (config) {
    auto joint_index_of = [&](const std::string& name, int line, const std::string& where) {
      for (int j = 0; j < model.num_joints(); ++j) {
        if (model.bodies[static_cast<size_t>(model.joint_bodies[static_cast<size_t>(j)])].joint_name == name) return j;
      }
      throw ModelError(config->file, line, where,
                       "'" + name + "' is not an independent moving joint of " + file);
    };
    for (const ActuatorSpec& a : config->actuators) {
      Actuator& act = model.actuators[static_cast<size_t>(joint_index_of(a.joint, a.line, "actuators." + a.joint))];
      act.gear_ratio = a.gear_ratio;
      act.rotor_inertia = a.rotor_inertia;
      act.spring_stiffness = a.spring_stiffness;
      if (a.has_torque_limit) act.torque_limit = a.torque_limit;
    }
    for (const JointGroup& g : config->joint_groups) {
      for (const std::string& j : g.joints) joint_index_of(j, g.line, "joint_groups." + g.name);
    }
    for (const FrameSpec& f : config->frames) {
      const int link_frame = model.FindFrame(f.link);
      if (link_frame < 0) {
        throw ModelError(config->file, f.line, "frames." + f.name,
                         "link '" + f.link + "' is not in " + file);
      }
      const Frame& lf = model.frames[static_cast<size_t>(link_frame)];
      Frame frame{f.name, lf.body, lf.X_BF * f.X_LF, f.role, f.contact_points, true};
      // A configuration frame named like a link replaces the link's frame.
      const int same = model.FindFrame(f.name);
      if (same >= 0) {
        model.frames[static_cast<size_t>(same)] = frame;
      } else {
        model.frames.push_back(frame);
      }
    }
  }
  return model;
}

}  // namespace wbc::codegen
