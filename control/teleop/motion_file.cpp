#include "control/teleop/motion_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "control/config/text_file.hpp"

namespace wbc::teleop {

bool ParseMotionText(const std::string& text, std::vector<HumanMotionFrame>& frames, std::string& error) {
  frames.clear();
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  bool header = false;
  std::vector<double> values;
  values.reserve(kMotionFileColumns + 1);
  while (std::getline(in, line)) {
    ++line_number;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::string where = "line " + std::to_string(line_number) + ": ";
    if (!header) {
      if (line.compare(first, 18, "wbc-teleop-motion ") != 0) {
        error = where + "expected the header 'wbc-teleop-motion 1'";
        return false;
      }
      if (std::atoi(line.c_str() + first + 18) != 1) {
        error = where + "unsupported motion file version (this reader knows version 1)";
        return false;
      }
      header = true;
      continue;
    }
    values.clear();
    const char* p = line.c_str();
    while (true) {
      while (*p == ' ' || *p == '\t' || *p == '\r') ++p;
      if (*p == '\0') break;
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(p, &end);
      if (end == p) {
        error = where + "not a number: '" + std::string(p).substr(0, 20) + "'";
        return false;
      }
      if (!std::isfinite(v)) {
        error = where + "column " + std::to_string(values.size() + 1) + " is not finite";
        return false;
      }
      values.push_back(v);
      p = end;
    }
    if (static_cast<int>(values.size()) != kMotionFileColumns) {
      error = where + "expected " + std::to_string(kMotionFileColumns) + " numbers, found " +
              std::to_string(values.size());
      return false;
    }
    HumanMotionFrame f;
    std::size_t k = 0;
    f.time_s = values[k++];
    const auto quaternion = [&]() {
      const double w = values[k], x = values[k + 1], y = values[k + 2], z = values[k + 3];
      k += 4;
      return Eigen::Quaterniond(w, x, y, z);
    };
    const auto vector = [&]() {
      const Eigen::Vector3d v(values[k], values[k + 1], values[k + 2]);
      k += 3;
      return v;
    };
    for (auto& q : f.q_parent_child) q = quaternion();
    f.q_W_pelvis = quaternion();
    f.p_W_pelvis = vector();
    f.p_W_left_foot = vector();
    f.p_W_right_foot = vector();
    f.p_W_com = vector();
    if (!frames.empty() && !(f.time_s > frames.back().time_s)) {
      error = where + "time " + std::to_string(f.time_s) + " does not increase";
      return false;
    }
    frames.push_back(f);
  }
  if (!header) {
    error = "no 'wbc-teleop-motion 1' header (empty file?)";
    return false;
  }
  if (frames.empty()) {
    error = "no samples";
    return false;
  }
  return true;
}

bool LoadMotionFile(const std::string& path, std::vector<HumanMotionFrame>& frames, std::string& error) {
  return config::ParseTextFile(path, error,
                               [&](const std::string& text, std::string& e) { return ParseMotionText(text, frames, e); });
}

std::string MotionText(const std::vector<HumanMotionFrame>& frames, const std::string& comment) {
  std::string out = "wbc-teleop-motion 1\n";
  if (!comment.empty()) out += "# " + comment + "\n";
  out += "# t, 22 joint quaternions (w x y z) in HumanJoint order, pelvis quaternion, pelvis, left foot, right foot, "
         "CoM positions (m)\n";
  char buf[40];
  const auto put = [&](double v) {
    std::snprintf(buf, sizeof buf, " %.9g", v);
    out += buf;
  };
  for (const HumanMotionFrame& f : frames) {
    std::snprintf(buf, sizeof buf, "%.6f", f.time_s);
    out += buf;
    const auto q4 = [&](const Eigen::Quaterniond& q) {
      put(q.w());
      put(q.x());
      put(q.y());
      put(q.z());
    };
    const auto v3 = [&](const Eigen::Vector3d& v) {
      for (int i = 0; i < 3; ++i) put(v[i]);
    };
    for (const auto& q : f.q_parent_child) q4(q);
    q4(f.q_W_pelvis);
    v3(f.p_W_pelvis);
    v3(f.p_W_left_foot);
    v3(f.p_W_right_foot);
    v3(f.p_W_com);
    out += '\n';
  }
  return out;
}

bool SaveMotionFile(const std::string& path, const std::vector<HumanMotionFrame>& frames, std::string& error,
                    const std::string& comment) {
  std::ofstream out(path);
  if (!out) {
    error = path + ": cannot open for writing";
    return false;
  }
  out << MotionText(frames, comment);
  if (!out) {
    error = path + ": write failed";
    return false;
  }
  return true;
}

}  // namespace wbc::teleop
