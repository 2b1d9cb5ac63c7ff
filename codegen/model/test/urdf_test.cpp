// The URDF front end: every way a URDF can be wrong fails with the file, the
// line and the element; foreign elements and CRLF line endings are fine;
// fixed links merge into their parent with their inertia; mimic joints get
// their master's coordinate.
#include <gtest/gtest.h>

#include <filesystem>

#include "codegen/model/error.hpp"
#include "codegen/model/robot_model.hpp"

namespace wbc::codegen {
namespace {

// A two-link arm on a base; %s slots let each test break one thing.
std::string Arm(const std::string& link2_inertial =
                    "<inertial><mass value=\"2\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\"/></inertial>",
                const std::string& joint2_type = "revolute",
                const std::string& joint2_parent = "link1",
                const std::string& extra = "") {
  return "<?xml version=\"1.0\"?>\n"
         "<robot name=\"arm\">\n"
         "  <link name=\"base\"><inertial><mass value=\"5\"/><inertia ixx=\"1\" iyy=\"1\" izz=\"1\"/></inertial></link>\n"
         "  <link name=\"link1\"><inertial><origin xyz=\"0 0 0.1\"/><mass value=\"1\"/>"
         "<inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\"/></inertial></link>\n"
         "  <link name=\"link2\">" + link2_inertial + "</link>\n"
         "  <joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"link1\"/>\n"
         "    <axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"5\"/></joint>\n"
         "  <joint name=\"j2\" type=\"" + joint2_type + "\"><parent link=\"" + joint2_parent + "\"/><child link=\"link2\"/>\n"
         "    <origin xyz=\"0 0 0.2\"/><axis xyz=\"0 1 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"5\"/></joint>\n" +
         extra + "</robot>\n";
}

// Expects BuildRobotModel(ParseUrdfString(text)) to fail at `line` naming
// `element`, with `message` in the text.
void ExpectError(const std::string& text, int line, const std::string& element,
                 const std::string& message) {
  try {
    BuildRobotModel(ParseUrdfString(text, "bad.urdf"), nullptr);
    FAIL() << "no error; expected " << message;
  } catch (const ModelError& e) {
    EXPECT_EQ(e.file(), "bad.urdf");
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_NE(e.element().find(element), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
  }
}

TEST(Urdf, GoodArmBuilds) {
  const RobotModel m = BuildRobotModel(ParseUrdfString(Arm(), "arm.urdf"), nullptr);
  EXPECT_EQ(m.num_bodies(), 3);
  EXPECT_EQ(m.num_joints(), 2);
  EXPECT_EQ(m.nq(), 9);
  EXPECT_EQ(m.nv(), 8);
  EXPECT_DOUBLE_EQ(m.total_mass(), 8.0);
}

TEST(Urdf, MalformedXmlNamesTheLine) {
  std::string text = Arm();
  text.replace(text.find("</link>\n  <joint"), 7, "</lnk>");
  ExpectError(text, 5, "(XML)", "malformed XML");
}

TEST(Urdf, CycleIsRejected) {
  // link1 -> link2 -> link1, and base alone: base is the only root, so the
  // cycle is unreachable from it.
  const std::string extra =
      "  <joint name=\"j3\" type=\"fixed\"><parent link=\"link2\"/><child link=\"link1\"/></joint>\n";
  std::string text = Arm();
  text = Arm("<inertial><mass value=\"2\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\"/></inertial>",
             "revolute", "link1", extra);
  // link1 now has two parents (j1 and j3): reported at j3.
  ExpectError(text, 10, "<joint name=\"j3\">", "already has a parent");
  // A pure cycle: every link has one parent, no root.
  const std::string ring =
      "<robot name=\"ring\">\n<link name=\"a\"/>\n<link name=\"b\"/>\n"
      "<joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
      "<joint name=\"ba\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>\n</robot>\n";
  ExpectError(ring, 4, "<joint name=\"ab\">", "cycle");
  // A cycle beside a rooted tree.
  const std::string side =
      "<robot name=\"side\">\n<link name=\"r\"/>\n<link name=\"a\"/>\n<link name=\"b\"/>\n"
      "<joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
      "<joint name=\"ba\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>\n</robot>\n";
  ExpectError(side, 6, "<joint name=\"ba\">", "cycle");
}

TEST(Urdf, TwoRootsAreRejected) {
  const std::string extra = "  <link name=\"stray\"/>\n";
  ExpectError(Arm(Arm().substr(0, 0) + "<inertial><mass value=\"2\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\"/></inertial>",
                  "revolute", "link1", extra),
              10, "<link name=\"stray\">", "two roots");
}

TEST(Urdf, MissingParentIsRejected) {
  ExpectError(Arm("<inertial><mass value=\"2\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\"/></inertial>",
                  "revolute", "nowhere"),
              8, "<joint name=\"j2\">", "parent link 'nowhere' is not defined");
}

TEST(Urdf, ZeroMassMovingBodyIsRejected) {
  ExpectError(Arm(""), 5, "<link name=\"link2\">", "zero mass");
  ExpectError(Arm("<inertial><mass value=\"0\"/><inertia ixx=\"0\" iyy=\"0\" izz=\"0\"/></inertial>"), 5,
              "<link name=\"link2\">", "zero mass");
}

TEST(Urdf, NegativeMassIsRejected) {
  ExpectError(Arm("<inertial><mass value=\"-1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\"/></inertial>"),
              5, "<mass>", "negative mass");
}

TEST(Urdf, InertiaNotPositiveDefiniteIsRejected) {
  ExpectError(Arm("<inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"-0.1\" izz=\"0.1\"/></inertial>"),
              5, "<inertia>", "not positive definite");
}

TEST(Urdf, InertiaViolatingTriangleInequalityIsRejected) {
  ExpectError(Arm("<inertial><mass value=\"1\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.5\"/></inertial>"),
              5, "<inertia>", "triangle inequality");
}

TEST(Urdf, UnknownJointTypeIsRejected) {
  ExpectError(Arm("<inertial><mass value=\"2\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\"/></inertial>",
                  "planar"),
              8, "<joint name=\"j2\">", "unknown or unsupported joint type 'planar'");
}

TEST(Urdf, MissingLimitsAreRejected) {
  std::string text = Arm();
  const auto at = text.find("<limit", text.find("name=\"j2\""));
  text.erase(at, text.find("/>", at) + 2 - at);
  ExpectError(text, 8, "<joint name=\"j2\">", "needs <limit");
  // Missing effort.
  std::string text2 = Arm();
  const auto e = text2.find(" effort=\"10\"", text2.find("name=\"j2\""));
  text2.erase(e, 12);
  ExpectError(text2, 9, "<limit>", "missing attribute 'effort'");
}

TEST(Urdf, ForeignElementsAndCrlfAreTolerated) {
  std::string text = Arm("<inertial><mass value=\"2\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\"/></inertial>",
                         "revolute", "link1",
                         "  <gazebo reference=\"link1\"><sensor type=\"camera\"/></gazebo>\n"
                         "  <transmission name=\"t\"><joint name=\"j1\"/></transmission>\n"
                         "  <mujoco><compiler meshdir=\"m\"/></mujoco>\n"
                         "  <drake:collision_filter_group name=\"g\"/>\n");
  text.insert(text.find("<robot name=\"arm\">") + 6, " xmlns:drake=\"http://drake.mit.edu\"");
  std::string crlf;
  for (char c : text) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  const RobotModel m = BuildRobotModel(ParseUrdfString(crlf, "crlf.urdf"), nullptr);
  EXPECT_EQ(m.num_joints(), 2);
  // Line numbers survive CRLF.
  try {
    std::string bad = crlf;
    bad.replace(bad.find("type=\"revolute\"><parent link=\"link1\""), 15, "type=\"screw\"");
    BuildRobotModel(ParseUrdfString(bad, "crlf.urdf"), nullptr);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_EQ(e.line(), 8);
  }
}

TEST(Urdf, FixedLinksMergeIntoTheirParentAndStayFrames) {
  const std::string extra =
      "  <link name=\"tool\"><inertial><origin xyz=\"0.1 0 0\"/><mass value=\"1\"/>"
      "<inertia ixx=\"0.01\" iyy=\"0.01\" izz=\"0.01\"/></inertial></link>\n"
      "  <joint name=\"tool_mount\" type=\"fixed\"><parent link=\"link2\"/><child link=\"tool\"/>"
      "<origin xyz=\"0 0 0.3\" rpy=\"0 0 1.5707963267948966\"/></joint>\n";
  const RobotModel m = BuildRobotModel(
      ParseUrdfString(Arm("<inertial><mass value=\"2\"/><inertia ixx=\"0.1\" iyy=\"0.1\" izz=\"0.1\"/></inertial>",
                          "revolute", "link1", extra),
                      "arm.urdf"),
      nullptr);
  ASSERT_EQ(m.num_bodies(), 3);
  const Body& b = m.bodies[2];
  EXPECT_DOUBLE_EQ(b.mass, 3.0);
  // tool CoM at (0, 0.1, 0.3) in link2 (rotated a quarter turn about z).
  EXPECT_NEAR((b.p_BCm - Eigen::Vector3d(0, 0.1, 0.3) / 3.0).norm(), 0.0, 1e-12);
  const int tool = m.FindFrame("tool");
  ASSERT_GE(tool, 0);
  EXPECT_EQ(m.frames[static_cast<size_t>(tool)].body, 2);
  EXPECT_NEAR(m.frames[static_cast<size_t>(tool)].X_BF.p.z(), 0.3, 1e-15);
}

TEST(Urdf, MimicJointTakesItsMastersCoordinate) {
  std::string text = Arm();
  text.insert(text.find("</joint>", text.find("name=\"j2\"")), "<mimic joint=\"j1\" multiplier=\"-2\" offset=\"0.5\"/>");
  const RobotModel m = BuildRobotModel(ParseUrdfString(text, "mimic.urdf"), nullptr);
  EXPECT_EQ(m.num_joints(), 1);
  EXPECT_TRUE(m.bodies[2].is_mimic);
  EXPECT_EQ(m.bodies[2].joint_index, 0);
  EXPECT_DOUBLE_EQ(m.bodies[2].multiplier, -2.0);
  EXPECT_DOUBLE_EQ(m.bodies[2].offset, 0.5);
  std::string bad = Arm();
  bad.insert(bad.find("</joint>", bad.find("name=\"j2\"")), "<mimic joint=\"nope\"/>");
  ExpectError(bad, 8, "<joint name=\"j2\">", "mimics 'nope'");
}

TEST(Urdf, EverySharedRobotBuilds) {
  const std::filesystem::path dir(WBC_SHARED_ROBOTS_DIR);
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << dir << " is absent";
  int count = 0;
  for (const auto& d : std::filesystem::directory_iterator(dir)) {
    if (!d.is_directory()) continue;
    for (const auto& f : std::filesystem::directory_iterator(d.path())) {
      if (f.path().extension() != ".urdf") continue;
      const RobotModel m = BuildRobotModel(ParseUrdfFile(f.path().string()), nullptr);
      EXPECT_GT(m.num_joints(), 10) << f.path();
      ++count;
    }
  }
  EXPECT_GT(count, 0);
}

}  // namespace
}  // namespace wbc::codegen
