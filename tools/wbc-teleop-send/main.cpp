// wbc-teleop-send: plays a motion file (control/teleop/motion_file.hpp) as a
// live stream of authenticated messages (motion_message.hpp), one UDP
// datagram per sample, at the recorded times.
//
//   wbc-teleop-send --motion FILE (--key KEY | --key-file PATH) [--host 127.0.0.1]
//                   --port PORT [--speed X] [--first-sequence N] [--inject]
//   --inject: after 1 s also sends one message of each bad kind (wrong key,
//   replayed, out-of-range angle, NaN) so the receiver's counters can be
//   checked; the good stream goes on.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "control/teleop/motion_file.hpp"
#include "control/teleop/motion_message.hpp"
#include "hal/udp/udp_endpoint.hpp"

namespace {

int Usage(const char* why) {
  std::fprintf(stderr,
               "wbc-teleop-send: %s\n"
               "usage: wbc-teleop-send --motion FILE (--key KEY | --key-file PATH) --port PORT\n"
               "                       [--host 127.0.0.1] [--speed X] [--first-sequence N] [--inject]\n",
               why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string motion_path, key, host = "127.0.0.1";
  long port = 0;
  double speed = 1.0;
  unsigned long long first_sequence = 1;
  bool inject = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--motion" && has_value) {
      motion_path = argv[++i];
    } else if (arg == "--key" && has_value) {
      key = argv[++i];
    } else if (arg == "--key-file" && has_value) {
      std::ifstream in(argv[++i], std::ios::binary);
      if (!in) return Usage((std::string("cannot open key file ") + argv[i]).c_str());
      std::stringstream s;
      s << in.rdbuf();
      key = s.str();
      while (!key.empty() && (key.back() == '\n' || key.back() == '\r')) key.pop_back();
    } else if (arg == "--host" && has_value) {
      host = argv[++i];
    } else if (arg == "--port" && has_value) {
      port = std::strtol(argv[++i], nullptr, 10);
    } else if (arg == "--speed" && has_value) {
      speed = std::strtod(argv[++i], nullptr);
    } else if (arg == "--first-sequence" && has_value) {
      first_sequence = std::strtoull(argv[++i], nullptr, 10);
    } else if (arg == "--inject") {
      inject = true;
    } else {
      return Usage(("unknown or incomplete argument '" + arg + "'").c_str());
    }
  }
  if (motion_path.empty()) return Usage("no --motion FILE");
  if (key.empty()) return Usage("no key (--key or --key-file)");
  if (port <= 0 || port > 65535) return Usage("--port must be in 1..65535");
  if (!(speed > 0.0)) return Usage("--speed must be positive");

  std::vector<wbc::teleop::HumanMotionFrame> frames;
  std::string error;
  if (!wbc::teleop::LoadMotionFile(motion_path, frames, error)) {
    std::fprintf(stderr, "wbc-teleop-send: %s\n", error.c_str());
    return 1;
  }
  wbc::hal::UdpEndpoint endpoint;
  wbc::hal::UdpEndpointConfig config;
  config.bind_address = "0.0.0.0";
  config.peer_address = host;
  config.peer_port = static_cast<uint16_t>(port);
  if (!endpoint.Open(config, error)) {
    std::fprintf(stderr, "wbc-teleop-send: %s\n", error.c_str());
    return 1;
  }
  const auto* key_bytes = reinterpret_cast<const uint8_t*>(key.data());
  const wbc::teleop::HmacSha256 mac(key_bytes, key.size());
  wbc::teleop::MessageBuffer buffer{}, previous{};
  uint64_t sequence = first_sequence;
  int sent = 0, failed = 0, injected = 0;
  bool injected_done = false;
  const auto start = std::chrono::steady_clock::now();
  const double t0 = frames.front().time_s;
  for (const auto& frame : frames) {
    const auto due = start + std::chrono::duration<double>((frame.time_s - t0) / speed);
    std::this_thread::sleep_until(due);
    wbc::teleop::EncodeMessage(frame, sequence++, mac, buffer);
    if (endpoint.Send(buffer.data(), buffer.size())) {
      ++sent;
    } else {
      ++failed;
    }
    if (inject && !injected_done && frame.time_s - t0 >= 1.0) {
      injected_done = true;
      const uint8_t wrong[] = "not the key";
      wbc::teleop::MessageBuffer bad{};
      wbc::teleop::EncodeMessage(frame, sequence++, wbc::teleop::HmacSha256(wrong, sizeof wrong - 1), bad);
      injected += endpoint.Send(bad.data(), bad.size());
      injected += endpoint.Send(previous.data(), previous.size());  // replay
      wbc::teleop::HumanMotionFrame odd = frame;
      odd.time_s += 1e-4;
      odd.q_parent_child[wbc::teleop::Index(wbc::teleop::HumanJoint::kLeftKnee)] =
          wbc::teleop::QuaternionFromEulerYxz(3.0, 0.0, 0.0);
      wbc::teleop::EncodeMessage(odd, sequence++, mac, bad);
      injected += endpoint.Send(bad.data(), bad.size());
      odd = frame;
      odd.time_s += 2e-4;
      odd.p_W_com.x() = std::numeric_limits<double>::quiet_NaN();
      wbc::teleop::EncodeMessage(odd, sequence++, mac, bad);
      injected += endpoint.Send(bad.data(), bad.size());
    }
    previous = buffer;
  }
  std::printf("sent %d messages (%d failed, %d injected bad) to %s:%ld, sequences %llu..%llu\n", sent, failed,
              injected, host.c_str(), port, first_sequence, static_cast<unsigned long long>(sequence - 1));
  return failed == 0 ? 0 : 1;
}
