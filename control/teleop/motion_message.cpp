#include "control/teleop/motion_message.hpp"

#include <cstring>

namespace wbc::teleop {
namespace {

constexpr uint8_t kMagic[4] = {'W', 'B', 'T', 'M'};

void PutU16(uint8_t* p, uint16_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}
void PutU64(uint8_t* p, uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
void PutF32(uint8_t*& p, double value) {
  const float f = static_cast<float>(value);
  uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(bits >> (8 * i));
  p += 4;
}
uint16_t GetU16(const uint8_t* p) { return static_cast<uint16_t>(p[0] | (p[1] << 8)); }
uint64_t GetU64(const uint8_t* p) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= uint64_t{p[i]} << (8 * i);
  return v;
}
double GetF32(const uint8_t*& p) {
  uint32_t bits = 0;
  for (int i = 0; i < 4; ++i) bits |= uint32_t{p[i]} << (8 * i);
  p += 4;
  float f = 0.0f;
  std::memcpy(&f, &bits, sizeof f);
  return static_cast<double>(f);
}
void PutQuaternion(uint8_t*& p, const Eigen::Quaterniond& q) {
  PutF32(p, q.w());
  PutF32(p, q.x());
  PutF32(p, q.y());
  PutF32(p, q.z());
}
void PutVector(uint8_t*& p, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) PutF32(p, v[i]);
}
Eigen::Quaterniond GetQuaternion(const uint8_t*& p) {
  const double w = GetF32(p), x = GetF32(p), y = GetF32(p), z = GetF32(p);
  return Eigen::Quaterniond(w, x, y, z);
}
Eigen::Vector3d GetVector(const uint8_t*& p) {
  const double x = GetF32(p), y = GetF32(p), z = GetF32(p);
  return {x, y, z};
}

}  // namespace

void EncodeMessage(const HumanMotionFrame& frame, uint64_t sequence, const HmacSha256& mac, MessageBuffer& out) {
  uint8_t* p = out.data();
  std::memcpy(p, kMagic, 4);
  PutU16(p + 4, kMessageVersion);
  PutU16(p + 6, 0);
  PutU64(p + 8, sequence);
  const double time_us = frame.time_s > 0.0 ? frame.time_s * 1e6 + 0.5 : 0.0;
  PutU64(p + 16, static_cast<uint64_t>(time_us));
  p += 24;
  for (const auto& q : frame.q_parent_child) PutQuaternion(p, q);
  PutQuaternion(p, frame.q_W_pelvis);
  PutVector(p, frame.p_W_pelvis);
  PutVector(p, frame.p_W_left_foot);
  PutVector(p, frame.p_W_right_foot);
  PutVector(p, frame.p_W_com);
  const Sha256Digest tag = mac.Compute(out.data(), kMessageBodyBytes);
  std::memcpy(out.data() + kMessageBodyBytes, tag.data(), tag.size());
}

bool DecodeHeader(const uint8_t* bytes, std::size_t size, MessageHeader& header) {
  if (size < 24 || std::memcmp(bytes, kMagic, 4) != 0) return false;
  header.version = GetU16(bytes + 4);
  header.flags = GetU16(bytes + 6);
  header.sequence = GetU64(bytes + 8);
  header.time_us = GetU64(bytes + 16);
  return true;
}

void DecodePayload(const uint8_t* bytes, HumanMotionFrame& frame) {
  const uint8_t* p = bytes + 24;
  for (auto& q : frame.q_parent_child) q = GetQuaternion(p);
  frame.q_W_pelvis = GetQuaternion(p);
  frame.p_W_pelvis = GetVector(p);
  frame.p_W_left_foot = GetVector(p);
  frame.p_W_right_foot = GetVector(p);
  frame.p_W_com = GetVector(p);
  frame.time_s = static_cast<double>(GetU64(bytes + 16)) * 1e-6;
}

bool TagValid(const uint8_t* bytes, std::size_t size, const HmacSha256& mac) {
  if (size != kMessageBytes) return false;
  const Sha256Digest tag = mac.Compute(bytes, kMessageBodyBytes);
  return DigestsEqual(tag.data(), bytes + kMessageBodyBytes, tag.size());
}

}  // namespace wbc::teleop
