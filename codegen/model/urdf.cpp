#include "codegen/model/urdf.hpp"

#include <tinyxml2.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include "codegen/model/error.hpp"

namespace wbc::codegen {

Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy) {
  using Eigen::AngleAxisd;
  return (AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

namespace {

using tinyxml2::XMLElement;

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void Fail(const XMLElement* e, const std::string& message) const {
    std::string what = "<" + std::string(e->Name());
    if (const char* name = e->Attribute("name")) what += " name=\"" + std::string(name) + "\"";
    what += ">";
    throw ModelError(file_, e->GetLineNum(), what, message);
  }

  std::string RequiredString(const XMLElement* e, const char* attribute) const {
    const char* value = e->Attribute(attribute);
    if (value == nullptr || *value == '\0') {
      Fail(e, std::string("missing attribute '") + attribute + "'");
    }
    return value;
  }

  double Number(const XMLElement* e, const char* attribute, double fallback,
                bool required = false) const {
    const char* value = e->Attribute(attribute);
    if (value == nullptr) {
      if (required) Fail(e, std::string("missing attribute '") + attribute + "'");
      return fallback;
    }
    char* end = nullptr;
    const double x = std::strtod(value, &end);
    while (end != nullptr && (*end == ' ' || *end == '\t')) ++end;
    if (end == value || (end != nullptr && *end != '\0') || !std::isfinite(x)) {
      Fail(e, std::string("attribute '") + attribute + "' is not a finite number: '" + value + "'");
    }
    return x;
  }

  Eigen::Vector3d Triple(const XMLElement* e, const char* attribute,
                         const Eigen::Vector3d& fallback) const {
    const char* value = e->Attribute(attribute);
    if (value == nullptr) return fallback;
    std::istringstream in(value);
    Eigen::Vector3d v;
    std::string extra;
    if (!(in >> v.x() >> v.y() >> v.z()) || (in >> extra) || !v.allFinite()) {
      Fail(e, std::string("attribute '") + attribute + "' must be three finite numbers, got '" +
                  value + "'");
    }
    return v;
  }

  Pose Origin(const XMLElement* parent) const {
    Pose X;
    if (const XMLElement* o = parent->FirstChildElement("origin")) {
      X.p = Triple(o, "xyz", Eigen::Vector3d::Zero());
      X.R = RotationFromRpy(Triple(o, "rpy", Eigen::Vector3d::Zero()));
    }
    return X;
  }

  UrdfInertial Inertial(const XMLElement* link) const {
    UrdfInertial inertial;
    const XMLElement* e = link->FirstChildElement("inertial");
    if (e == nullptr) return inertial;
    inertial.present = true;
    inertial.line = e->GetLineNum();
    const Pose X_LI = Origin(e);
    const XMLElement* mass = e->FirstChildElement("mass");
    if (mass == nullptr) Fail(e, "inertial without <mass>");
    inertial.mass = Number(mass, "value", 0.0, true);
    if (inertial.mass < 0.0) Fail(mass, "negative mass " + std::to_string(inertial.mass));
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    if (const XMLElement* in = e->FirstChildElement("inertia")) {
      I(0, 0) = Number(in, "ixx", 0.0, true);
      I(1, 1) = Number(in, "iyy", 0.0, true);
      I(2, 2) = Number(in, "izz", 0.0, true);
      I(0, 1) = I(1, 0) = Number(in, "ixy", 0.0);
      I(0, 2) = I(2, 0) = Number(in, "ixz", 0.0);
      I(1, 2) = I(2, 1) = Number(in, "iyz", 0.0);
      CheckInertia(in, inertial.mass, I);
    } else if (inertial.mass > 0.0) {
      Fail(e, "inertial with positive mass but no <inertia>");
    }
    inertial.p_LCm = X_LI.p;
    inertial.I_Cm_L = X_LI.R * I * X_LI.R.transpose();
    return inertial;
  }

  // A physical rotational inertia is positive definite and its principal
  // moments satisfy the triangle inequality (each at most the sum of the
  // other two). A point mass (all zero) is tolerated: a massless link that
  // only carries a frame is common; the tree check catches a moving body
  // that ends up with nothing.
  void CheckInertia(const XMLElement* e, double mass, const Eigen::Matrix3d& I) const {
    if (mass == 0.0 && I.isZero(0.0)) return;
    const Eigen::Vector3d moments = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    const double scale = std::max(moments.cwiseAbs().maxCoeff(), 1e-300);
    if (moments.minCoeff() <= 1e-12 * scale || moments.minCoeff() <= 0.0) {
      std::ostringstream m;
      m << "inertia is not positive definite (principal moments " << moments.transpose() << ")";
      Fail(e, m.str());
    }
    // Relative slack: exporters round to a few digits, and a thin rod or disc
    // sits exactly on the boundary.
    if (moments(0) + moments(1) < moments(2) * (1.0 - 1e-6)) {
      std::ostringstream m;
      m << "inertia violates the triangle inequality: principal moments " << moments.transpose()
        << ", " << moments(0) << " + " << moments(1) << " < " << moments(2);
      Fail(e, m.str());
    }
  }

  std::vector<Shape> Collisions(const XMLElement* link) const {
    std::vector<Shape> shapes;
    for (const XMLElement* c = link->FirstChildElement("collision"); c != nullptr;
         c = c->NextSiblingElement("collision")) {
      const XMLElement* g = c->FirstChildElement("geometry");
      if (g == nullptr) continue;
      Shape s;
      s.X_LS = Origin(c);
      if (const XMLElement* box = g->FirstChildElement("box")) {
        s.kind = ShapeKind::kBox;
        s.size = Triple(box, "size", Eigen::Vector3d::Zero());
      } else if (const XMLElement* cyl = g->FirstChildElement("cylinder")) {
        s.kind = ShapeKind::kCylinder;
        s.size = {Number(cyl, "radius", 0.0, true), Number(cyl, "length", 0.0, true), 0.0};
      } else if (const XMLElement* sph = g->FirstChildElement("sphere")) {
        s.kind = ShapeKind::kSphere;
        s.size = {Number(sph, "radius", 0.0, true), 0.0, 0.0};
      } else {
        continue;  // meshes are ignored
      }
      shapes.push_back(s);
    }
    return shapes;
  }

  UrdfJoint Joint(const XMLElement* e) const {
    UrdfJoint j;
    j.name = RequiredString(e, "name");
    j.line = e->GetLineNum();
    const std::string type = RequiredString(e, "type");
    if (type == "revolute") {
      j.type = JointType::kRevolute;
    } else if (type == "continuous") {
      j.type = JointType::kContinuous;
    } else if (type == "prismatic") {
      j.type = JointType::kPrismatic;
    } else if (type == "fixed") {
      j.type = JointType::kFixed;
    } else if (type == "floating") {
      j.type = JointType::kFloating;
    } else {
      Fail(e, "unknown or unsupported joint type '" + type +
                  "' (supported: revolute, continuous, prismatic, fixed, and floating from the "
                  "root)");
    }
    const XMLElement* parent = e->FirstChildElement("parent");
    const XMLElement* child = e->FirstChildElement("child");
    if (parent == nullptr) Fail(e, "joint without <parent>");
    if (child == nullptr) Fail(e, "joint without <child>");
    j.parent = RequiredString(parent, "link");
    j.child = RequiredString(child, "link");
    j.X_PJ = Origin(e);
    if (const XMLElement* axis = e->FirstChildElement("axis")) {
      const Eigen::Vector3d a = Triple(axis, "xyz", Eigen::Vector3d::UnitX());
      // A fixed joint's axis means nothing (exporters write 0 0 0 there).
      if (j.type != JointType::kFixed) {
        if (a.norm() < 1e-9) Fail(axis, "zero joint axis");
        j.axis = a.normalized();
      }
    }
    if (const XMLElement* limit = e->FirstChildElement("limit")) {
      j.has_limit = true;
      j.lower = Number(limit, "lower", 0.0);
      j.upper = Number(limit, "upper", 0.0);
      j.effort = Number(limit, "effort", 0.0, j.type != JointType::kFixed);
      j.velocity = Number(limit, "velocity", 0.0, j.type != JointType::kFixed);
      if (j.effort < 0.0 || j.velocity < 0.0) Fail(limit, "negative effort or velocity limit");
      if ((j.type == JointType::kRevolute || j.type == JointType::kPrismatic) &&
          j.lower > j.upper) {
        Fail(limit, "lower limit above upper limit");
      }
    } else if (j.type == JointType::kRevolute || j.type == JointType::kPrismatic) {
      Fail(e, "a " + type + " joint needs <limit lower upper effort velocity>");
    }
    if (const XMLElement* mimic = e->FirstChildElement("mimic")) {
      j.has_mimic = true;
      j.mimic_joint = RequiredString(mimic, "joint");
      j.mimic_multiplier = Number(mimic, "multiplier", 1.0);
      j.mimic_offset = Number(mimic, "offset", 0.0);
    }
    return j;
  }

  UrdfRobot Robot(const tinyxml2::XMLDocument& doc) const {
    const XMLElement* root = doc.RootElement();
    if (root == nullptr || std::string(root->Name()) != "robot") {
      throw ModelError(file_, root ? root->GetLineNum() : 1, root ? root->Name() : "(document)",
                       "the root element must be <robot>");
    }
    UrdfRobot robot;
    robot.file = file_;
    robot.name = root->Attribute("name") ? root->Attribute("name") : "robot";
    std::set<std::string> link_names, joint_names;
    for (const XMLElement* e = root->FirstChildElement(); e != nullptr;
         e = e->NextSiblingElement()) {
      const std::string tag = e->Name();
      if (tag == "link") {
        UrdfLink link;
        link.name = RequiredString(e, "name");
        link.line = e->GetLineNum();
        if (!link_names.insert(link.name).second) Fail(e, "duplicate link name");
        link.inertial = Inertial(e);
        link.collisions = Collisions(e);
        robot.links.push_back(std::move(link));
      } else if (tag == "joint") {
        UrdfJoint joint = Joint(e);
        if (!joint_names.insert(joint.name).second) Fail(e, "duplicate joint name");
        robot.joints.push_back(std::move(joint));
      }
      // Everything else (<material>, <gazebo>, <transmission>, <mujoco>,
      // <drake:...>, <sensor>) belongs to other tools.
    }
    if (robot.links.empty()) {
      throw ModelError(file_, root->GetLineNum(), "<robot>", "no <link> elements");
    }
    return robot;
  }

 private:
  std::string file_;
};

}  // namespace

UrdfRobot ParseUrdfString(const std::string& text, const std::string& file_name) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw ModelError(file_name, doc.ErrorLineNum(), "(XML)",
                     std::string("malformed XML: ") + doc.ErrorStr());
  }
  return Reader(file_name).Robot(doc);
}

UrdfRobot ParseUrdfFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ModelError(path, 0, "(file)", "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseUrdfString(text.str(), path);
}

}  // namespace wbc::codegen
