// wbc-teleop-motion: a synthetic human motion (the teleoperation slides'
// sequences) as a motion file (control/teleop/motion_file.hpp).
//
//   wbc-teleop-motion -o FILE [--rate HZ] [--sequence SPEC]
//   SPEC: comma-separated kind[:duration_s[:repetitions[:amplitude]]],
//         kind one of still, wave, squat, arms_up, steps, reach_forward.
//   Default: still:1,wave:4:3,still:0.5,squat:6:2,still:0.5,arms_up:4:1,still:0.5,steps:4.8:4,still:1.5
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "control/teleop/motion_file.hpp"
#include "control/teleop/synthetic_motion.hpp"

namespace {

constexpr const char* kDefaultSequence =
    "still:1,wave:4:3,still:0.5,squat:6:2,still:0.5,arms_up:4:1,still:0.5,steps:4.8:4,still:1.5";

int Usage(const char* why) {
  std::fprintf(stderr,
               "wbc-teleop-motion: %s\n"
               "usage: wbc-teleop-motion -o FILE [--rate HZ] [--sequence SPEC]\n"
               "  SPEC: kind[:duration_s[:repetitions[:amplitude]]],... with kind one of\n"
               "        still, wave, squat, arms_up, steps, reach_forward\n"
               "  default SPEC: %s\n",
               why, kDefaultSequence);
  return 2;
}

bool ParseSequence(const std::string& spec, wbc::teleop::SyntheticMotion& motion, std::string& error) {
  std::stringstream items(spec);
  std::string item;
  while (std::getline(items, item, ',')) {
    std::stringstream fields(item);
    std::string field;
    std::vector<std::string> parts;
    while (std::getline(fields, field, ':')) parts.push_back(field);
    wbc::teleop::MotionSegment segment;
    if (parts.empty() || !wbc::teleop::ParseMotionSegmentKind(parts[0].c_str(), segment.kind)) {
      error = "unknown segment '" + item + "'";
      return false;
    }
    char* end = nullptr;
    if (parts.size() > 1) segment.duration_s = std::strtod(parts[1].c_str(), &end);
    if (parts.size() > 2) segment.repetitions = std::atoi(parts[2].c_str());
    if (parts.size() > 3) segment.amplitude = std::strtod(parts[3].c_str(), &end);
    if (parts.size() > 4 || !motion.Add(segment)) {
      error = "bad segment '" + item + "' (duration > 0, repetitions >= 1, at most 16 segments)";
      return false;
    }
  }
  return motion.NumSegments() > 0 || (error = "empty sequence", false);
}

}  // namespace

int main(int argc, char** argv) {
  std::string out, sequence = kDefaultSequence;
  double rate_hz = 100.0;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if ((arg == "-o" || arg == "--out") && has_value) {
      out = argv[++i];
    } else if (arg == "--rate" && has_value) {
      rate_hz = std::strtod(argv[++i], nullptr);
    } else if (arg == "--sequence" && has_value) {
      sequence = argv[++i];
    } else {
      return Usage(("unknown or incomplete argument '" + arg + "'").c_str());
    }
  }
  if (out.empty()) return Usage("no output file (-o FILE)");
  if (!(rate_hz >= 1.0 && rate_hz <= 1000.0)) return Usage("--rate must be in [1, 1000] Hz");
  wbc::teleop::SyntheticMotion motion;
  std::string error;
  if (!ParseSequence(sequence, motion, error)) return Usage(error.c_str());
  std::vector<wbc::teleop::HumanMotionFrame> frames;
  const int n = static_cast<int>(motion.Duration() * rate_hz) + 1;
  for (int k = 0; k < n; ++k) {
    wbc::teleop::HumanMotionFrame f = motion.Frame(k / rate_hz);
    f.time_s = k / rate_hz;
    frames.push_back(f);
  }
  if (!wbc::teleop::SaveMotionFile(out, frames, error, "synthetic: " + sequence)) {
    std::fprintf(stderr, "wbc-teleop-motion: %s\n", error.c_str());
    return 1;
  }
  std::printf("wrote %s: %d samples at %.0f Hz, %.2f s (%s)\n", out.c_str(), n, rate_hz, motion.Duration(),
              sequence.c_str());
  return 0;
}
