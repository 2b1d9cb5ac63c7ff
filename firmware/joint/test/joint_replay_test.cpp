// Records a joint-board run on the virtual bus and checks it against the
// committed trace (test/replay_trace.inc) that the Cortex-M4 image replays:
//   - a central node sends an impedance command every 1 ms over CAN FD;
//     a rogue node sends a foreign frame and replays an old one; the
//     central's link corrupts one frame (virtual-bus fault);
//   - the board runs at 10 kHz on the series-elastic plant;
//   - recorded: the frames the board received per tick and each tick's
//     sensor sample (inputs), its motor torque and state frames (outputs).
// The host build of RunReplay on the recorded inputs must give the recorded
// outputs, and the file must equal what this test generates, so the image
// compares against the host build's own responses. Regenerate with
// WBC_REGENERATE_REPLAY=1 after a deliberate change of the joint loop.
#include <gtest/gtest.h>

#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "firmware/joint/replay.hpp"
#include "hal/virtual_can/virtual_bus.hpp"
#include "host_sim/plant/series_elastic_plant.hpp"

namespace wbc::firmware::replay {
namespace {

constexpr uint32_t kTicks = 300;

struct Recording {
  std::vector<SensorRecord> sensors;
  std::vector<FrameRecord> frames;
  std::vector<uint32_t> torque_bits;
  std::vector<FrameRecord> states;
};

Recording Record() {
  Recording rec;
  hal::VirtualCanBus bus(hal::CanBitTiming{1000000, 5000000}, 7);
  auto& central = bus.AddNode("central");
  auto& rogue = bus.AddNode("rogue");
  auto& board_node = bus.AddNode("joint");
  const JointBoardConfig config = ReplayConfig();
  JointBoard board;
  EXPECT_EQ(board.Configure(config), ConfigError::kNone);
  sim::SeriesElasticParameters<double> p;
  sim::SeriesElasticPlant<double> plant(p);
  uint8_t counter = 0;
  hal::CanFrame old_frame;
  for (uint32_t tick = 0; tick < kTicks; ++tick) {
    const uint64_t t_ns = static_cast<uint64_t>(tick) * 100000u;
    if (tick % 10 == 0 && tick < 180) {  // then silence: timeout → damping → disabled
      hal::JointCommand c;
      c.mode = hal::JointMode::kImpedance;
      c.position_rad = 0.002f * static_cast<float>(tick);
      c.velocity_rad_per_s = 0.5f;
      c.stiffness_Nm_per_rad = 300.0f;
      c.damping_Nms_per_rad = 10.0f;
      c.feedforward_torque_Nm = 1.5f;
      hal::CanFrame frame;
      (void)protocol::EncodeJointCommand(c, counter, config.command_id, frame);
      counter = static_cast<uint8_t>((counter + 1) & 0xF);
      if (tick == 20) old_frame = frame;
      bus.SetFaults(central, hal::VirtualCanFaults{0.0, tick == 80 ? 1.0 : 0.0, 0});
      EXPECT_EQ(central.Send(frame), hal::CanSendResult::kQueued);
    }
    if (tick == 45) {
      hal::CanFrame foreign = old_frame;
      foreign.id = config.command_id + 2;
      EXPECT_EQ(rogue.Send(foreign), hal::CanSendResult::kQueued);
    }
    if (tick == 125) {
      EXPECT_EQ(rogue.Send(old_frame), hal::CanSendResult::kQueued);  // replay
    }
    bus.AdvanceTo(t_ns);
    hal::CanFrame received;
    while (board_node.Receive(received)) {
      rec.frames.push_back(FromFrame(received, static_cast<uint16_t>(tick)));
      board.OnCommandFrame(received);
    }
    const auto& x = plant.State();
    SensorRecord s{FloatBits(static_cast<float>(x.joint_angle_rad)), FloatBits(static_cast<float>(x.joint_velocity_rad_per_s)),
                   FloatBits(static_cast<float>(x.motor_angle_rad)), FloatBits(static_cast<float>(x.motor_velocity_rad_per_s)),
                   FloatBits(static_cast<float>(plant.SpringDeflectionRad())), FloatBits(41.5f)};
    rec.sensors.push_back(s);
    hal::CanFrame state;
    bool due = false;
    const hal::ActuatorCommand out = board.Tick(ToSample(s), state, due);
    if (due) {
      EXPECT_EQ(board_node.Send(state), hal::CanSendResult::kQueued);
    }
    plant.Step(1e-4, out.enabled ? out.motor_torque_Nm : 0.0, 0.0, 2);
  }
  EXPECT_EQ(board.Counters().rejected[protocol::DecodeResult::kWrongId], 1u);
  EXPECT_EQ(board.Counters().rejected[protocol::DecodeResult::kBadChecksum], 1u);
  EXPECT_EQ(board.Counters().rejected[protocol::DecodeResult::kCounterJump], 1u);
  EXPECT_EQ(board.Mode(), hal::JointMode::kDisabled);  // after the silence
  // The replayed outputs of the same inputs.
  rec.torque_bits.resize(kTicks);
  rec.states.resize(64);
  const uint32_t n = RunReplay(rec.sensors.data(), kTicks, rec.frames.data(), static_cast<uint32_t>(rec.frames.size()),
                               rec.torque_bits.data(), rec.states.data(), 64, nullptr, nullptr);
  rec.states.resize(n);
  return rec;
}

void Frames(std::ostringstream& out, const char* name, const std::vector<FrameRecord>& frames) {
  out << "static const wbc::firmware::replay::FrameRecord " << name << "[] = {\n";
  char line[160];
  for (const FrameRecord& f : frames) {
    std::snprintf(line, sizeof line, "  {%u, 0x%03X, %u, %u, {", f.tick, f.id, f.flags, f.length);
    out << line;
    for (int i = 0; i < 12; ++i) {
      std::snprintf(line, sizeof line, "0x%02X%s", f.data[i], i < 11 ? ", " : "}},\n");
      out << line;
    }
  }
  out << "};\n";
}

std::string Render(const Recording& rec) {
  std::ostringstream out;
  out << "// Generated by firmware/joint/test/joint_replay_test.cpp (host build); do not edit.\n"
         "// A joint-board run recorded on the virtual CAN bus: inputs (frames per tick,\n"
         "// sensor samples as float bits) and the host build's outputs (motor torque bits\n"
         "// per tick, state frames). Regenerate: WBC_REGENERATE_REPLAY=1 joint_replay_test.\n";
  out << "#define WBC_REPLAY_TICKS " << rec.sensors.size() << "u\n";
  out << "static const wbc::firmware::replay::SensorRecord kReplaySensors[] = {\n";
  char line[200];
  for (const SensorRecord& s : rec.sensors) {
    std::snprintf(line, sizeof line, "  {0x%08" PRIX32 ", 0x%08" PRIX32 ", 0x%08" PRIX32 ", 0x%08" PRIX32 ", 0x%08" PRIX32
                  ", 0x%08" PRIX32 "},\n", s.joint_position, s.joint_velocity, s.motor_position, s.motor_velocity,
                  s.spring_deflection, s.temperature);
    out << line;
  }
  out << "};\n";
  Frames(out, "kReplayFrames", rec.frames);
  out << "static const uint32_t kReplayTorqueBits[] = {\n";
  for (size_t i = 0; i < rec.torque_bits.size(); ++i) {
    std::snprintf(line, sizeof line, "%s0x%08" PRIX32 ",%s", i % 8 == 0 ? "  " : " ", rec.torque_bits[i],
                  i % 8 == 7 ? "\n" : "");
    out << line;
  }
  out << "\n};\n";
  Frames(out, "kReplayStates", rec.states);
  return out.str();
}

TEST(JointReplay, CommittedTraceIsTheHostBuildsRecording) {
  const Recording rec = Record();
  ASSERT_EQ(rec.sensors.size(), kTicks);
  EXPECT_GE(rec.frames.size(), 20u);  // 18 commands + foreign + replay
  EXPECT_GE(rec.states.size(), 15u);
  // Torque was applied, then the silence disabled the output.
  EXPECT_NE(rec.torque_bits[100], 0u);
  EXPECT_EQ(rec.torque_bits[kTicks - 1], 0u);
  const std::string text = Render(rec);
  const std::string path = std::string(WBC_SOURCE_DIR) + "/firmware/joint/test/replay_trace.inc";
  if (std::getenv("WBC_REGENERATE_REPLAY") != nullptr) {
    std::ofstream(path) << text;
    GTEST_SKIP() << "regenerated " << path;
  }
  std::ifstream in(path);
  ASSERT_TRUE(in.good()) << "missing " << path << " (run with WBC_REGENERATE_REPLAY=1)";
  std::stringstream committed;
  committed << in.rdbuf();
  EXPECT_TRUE(committed.str() == text)
      << "the joint loop's responses changed: the committed trace is not what this host build produces; if the change "
         "is deliberate, regenerate with WBC_REGENERATE_REPLAY=1";
}

}  // namespace
}  // namespace wbc::firmware::replay
