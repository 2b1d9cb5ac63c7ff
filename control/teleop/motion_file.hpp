#pragma once
// Recorded human motion as text (host only: tools and the simulator).
//
//   wbc-teleop-motion 1
//   # comment lines start with '#'
//   t  22 x (qw qx qy qz)  pelvis (qw qx qy qz)  pelvis (x y z)  left foot (x y z)
//      right foot (x y z)  CoM (x y z)
//
// One sample per line, 105 numbers separated by blanks, HumanJoint order,
// the same fields as the wire message (motion_message.hpp). Times strictly
// increase. The reader refuses a malformed line with its line number and
// every non-finite number: a recording is checked before it is replayed
// (the live channel checks each message again).
#include <string>
#include <vector>

#include "control/teleop/human_skeleton.hpp"

namespace wbc::teleop {

inline constexpr int kMotionFileColumns = 1 + 4 * kNumHumanJoints + 4 + 3 * 4;

/// Parses `text`; false with "line N: ..." in `error`.
bool ParseMotionText(const std::string& text, std::vector<HumanMotionFrame>& frames, std::string& error);
/// Reads a file; errors name it ("path: line N: ...").
bool LoadMotionFile(const std::string& path, std::vector<HumanMotionFrame>& frames, std::string& error);
std::string MotionText(const std::vector<HumanMotionFrame>& frames, const std::string& comment = "");
bool SaveMotionFile(const std::string& path, const std::vector<HumanMotionFrame>& frames, std::string& error,
                    const std::string& comment = "");

}  // namespace wbc::teleop
