#include "firmware/protocol/bus_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "firmware/protocol/joint_protocol_table.hpp"

namespace wbc::protocol {

namespace {

constexpr int kMaxIterations = 1000;

// ceil for the busy-period equations, robust to values a hair above an integer
// from floating-point sums (1e-12 s is far below any bit time).
double Ceil(double x) { return std::ceil(x - 1e-12); }

}  // namespace

bool DavisResponseTimes(std::vector<FrameTiming>& frames, double bit_time_s) {
  std::sort(frames.begin(), frames.end(), [](const FrameTiming& a, const FrameTiming& b) { return a.id < b.id; });
  double utilization = 0.0;
  for (const FrameTiming& f : frames) utilization += f.transmission_s / f.period_s;
  if (utilization >= 1.0) return false;
  for (size_t m = 0; m < frames.size(); ++m) {
    const FrameTiming& fm = frames[m];
    double blocking = 0.0;
    for (size_t k = m + 1; k < frames.size(); ++k) blocking = std::max(blocking, frames[k].transmission_s);
    // Level-m busy period (hep(m): frames 0..m).
    double t = fm.transmission_s;
    for (int it = 0; it < kMaxIterations; ++it) {
      double next = blocking;
      for (size_t k = 0; k <= m; ++k) next += Ceil((t + frames[k].jitter_s) / frames[k].period_s) * frames[k].transmission_s;
      if (next <= t) break;
      t = next;
    }
    const int instances = static_cast<int>(Ceil((t + fm.jitter_s) / fm.period_s));
    double worst = 0.0;
    for (int q = 0; q < std::max(1, instances); ++q) {
      double w = blocking + q * fm.transmission_s;
      for (int it = 0; it < kMaxIterations; ++it) {
        double next = blocking + q * fm.transmission_s;
        for (size_t k = 0; k < m; ++k) {
          next += Ceil((w + frames[k].jitter_s + bit_time_s) / frames[k].period_s) * frames[k].transmission_s;
        }
        if (next <= w) break;
        w = next;
      }
      worst = std::max(worst, fm.jitter_s + w - q * fm.period_s + fm.transmission_s);
    }
    frames[m].response_s = worst;
  }
  return true;
}

ScheduleReport AnalyseSchedule(const CanConfig& config) {
  ScheduleReport report;
  report.accepted = true;
  const std::string invalid = ValidateCanConfig(config);
  if (!invalid.empty()) {
    report.accepted = false;
    report.reason = invalid;
    return report;
  }
  for (const CanBusConfig& bus : config.buses) {
    BusSchedule schedule;
    schedule.bus = bus.name;
    const double period = 1.0 / bus.rate_hz;
    const bool fd = config.format == WireFormat::kNative;
    const uint8_t command_bytes = fd ? kNativeFrameBytes : kMitCommandBytes;
    const uint8_t state_bytes = fd ? kNativeFrameBytes : kMitReplyBytes;
    const double c_command =
        static_cast<double>(hal::WorstCaseFrameDurationNs(fd, fd, false, command_bytes, bus.timing)) * 1e-9;
    const double c_state = static_cast<double>(hal::WorstCaseFrameDurationNs(fd, fd, false, state_bytes, bus.timing)) * 1e-9;
    for (const JointCanEntry& joint : bus.joints) {
      schedule.frames.push_back(FrameTiming{joint.name, true, joint.command_id, c_command, period, bus.send_jitter_s, 0.0});
      schedule.frames.push_back(
          FrameTiming{joint.name, false, joint.state_id, c_state, period, bus.send_jitter_s + config.board_period_s, 0.0});
    }
    // Sensor boards send one frame per sample at their own rate, released
    // with the bus's jitter; deadline: their sample period.
    for (const SensorCanEntry& sensor : bus.sensors) {
      const uint8_t bytes = sensor.kind == SensorKind::kImu ? kImuFrameBytes : kWrenchFrameBytes;
      const double c = static_cast<double>(hal::WorstCaseFrameDurationNs(true, true, false, bytes, bus.timing)) * 1e-9;
      FrameTiming f{sensor.name, false, sensor.id, c, 1.0 / sensor.rate_hz, bus.send_jitter_s, 0.0};
      f.is_sensor = true;
      schedule.frames.push_back(f);
    }
    for (const FrameTiming& f : schedule.frames) schedule.utilization += f.transmission_s / f.period_s;
    const double bit_time = 1.0 / bus.timing.nominal_bit_rate_bps;
    bool finite = true;
    // Holistic iteration: a reply's jitter is its command's response time
    // plus one board period; response times grow monotonically, so this
    // converges or exceeds the deadline.
    for (int round = 0; round < 50 && finite; ++round) {
      finite = DavisResponseTimes(schedule.frames, bit_time);
      bool changed = false;
      for (FrameTiming& reply : schedule.frames) {
        if (reply.is_command || reply.is_sensor) continue;
        for (const FrameTiming& command : schedule.frames) {
          if (command.is_command && command.joint == reply.joint) {
            const double jitter = command.response_s + config.board_period_s;
            if (jitter > reply.jitter_s + 1e-12) {
              reply.jitter_s = jitter;
              changed = true;
            }
          }
        }
      }
      if (!changed) break;
      bool over = false;
      for (const FrameTiming& f : schedule.frames) over = over || f.response_s > 10.0 * f.period_s;
      if (over) break;
    }
    schedule.within_limit = schedule.utilization <= config.utilization_limit;
    schedule.deadlines_met = finite;
    for (const FrameTiming& f : schedule.frames) {
      schedule.worst_response_s = std::max(schedule.worst_response_s, f.response_s);
      if (f.response_s > f.period_s) schedule.deadlines_met = false;
    }
    if (report.accepted && !schedule.within_limit) {
      report.accepted = false;
      char text[160];
      std::snprintf(text, sizeof text, "bus %s: utilisation %.1f %% above the limit of %.1f %%", bus.name.c_str(),
                    schedule.utilization * 100.0, config.utilization_limit * 100.0);
      report.reason = text;
    } else if (report.accepted && !schedule.deadlines_met) {
      report.accepted = false;
      report.reason = "bus " + bus.name + ": a frame's worst-case response time exceeds its period";
    }
    report.buses.push_back(schedule);
  }
  return report;
}

std::string FormatSchedule(const ScheduleReport& report, double limit) {
  std::string out;
  char line[200];
  for (const BusSchedule& bus : report.buses) {
    std::snprintf(line, sizeof line, "bus %-6s load %5.1f %% (limit %.0f %%), worst response %7.1f us, deadlines %s\n",
                  bus.bus.c_str(), bus.utilization * 100.0, limit * 100.0, bus.worst_response_s * 1e6,
                  bus.deadlines_met ? "met" : "MISSED");
    out += line;
    for (const FrameTiming& f : bus.frames) {
      std::snprintf(line, sizeof line, "  0x%03X %-18s %-7s C %6.1f us  T %7.1f us  J %6.1f us  R %7.1f us\n", f.id,
                    f.joint.c_str(), f.is_command ? "command" : (f.is_sensor ? "sensor" : "state"), f.transmission_s * 1e6, f.period_s * 1e6,
                    f.jitter_s * 1e6, f.response_s * 1e6);
      out += line;
    }
  }
  out += report.accepted ? "schedule accepted\n" : "schedule REFUSED: " + report.reason + "\n";
  return out;
}

}  // namespace wbc::protocol
