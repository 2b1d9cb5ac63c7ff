// The protocol on the joint-controller target: the same golden vectors and
// round trips as the host tests, in the Cortex-M4's float.
#include "firmware/protocol/crc8.hpp"
#include "firmware/protocol/joint_codec.hpp"
#include "firmware/protocol/mit_codec.hpp"
#include "tests/harness/selftest.hpp"

namespace {

using namespace wbc;
using namespace wbc::protocol;

void CrcCheckValue() {
  const uint8_t text[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
  WBC_SELFTEST_CHECK(Crc8(text, sizeof text) == 0x4B);
}

void MitGoldenVectors() {
  hal::CanFrame frame;
  WBC_SELFTEST_CHECK(EncodeMitCommand(MitCommand{1.0f, 1.0f, 50.0f, 1.0f, -1.0f}, MitRanges{}, 1, frame) ==
                     EncodeStatus::kOk);
  const uint8_t expected[8] = {0x8A, 0x3C, 0x81, 0xF1, 0x99, 0x33, 0x37, 0x8D};
  for (int i = 0; i < 8; ++i) WBC_SELFTEST_CHECK(frame.data[i] == expected[i]);
}

void NativeRoundTripAndRejection() {
  hal::JointCommand in;
  in.mode = hal::JointMode::kImpedance;
  in.position_rad = -3.2f;
  in.velocity_rad_per_s = 30.0f;
  in.feedforward_torque_Nm = -300.0f;
  in.stiffness_Nm_per_rad = 5000.0f;
  in.damping_Nms_per_rad = 500.0f;
  hal::CanFrame frame;
  WBC_SELFTEST_CHECK(EncodeJointCommand(in, 15, 0x101, frame) == EncodeStatus::kOk);
  hal::JointCommand out;
  uint8_t counter = 0;
  WBC_SELFTEST_CHECK(DecodeJointCommand(frame, 0x101, out, counter) == DecodeResult::kOk);
  WBC_SELFTEST_CHECK(counter == 15);
  WBC_SELFTEST_NEAR(out.position_rad, -3.2f, 5e-5f);
  WBC_SELFTEST_NEAR(out.damping_Nms_per_rad, 500.0f, 5e-3f);
  frame.data[3] ^= 0x10u;
  WBC_SELFTEST_CHECK(DecodeJointCommand(frame, 0x101, out, counter) == DecodeResult::kBadChecksum);
}

}  // namespace

int main() {
  selftest::Begin("protocol_codec");
  CrcCheckValue();
  MitGoldenVectors();
  NativeRoundTripAndRejection();
  return selftest::End();
}
