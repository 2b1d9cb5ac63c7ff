#include "control/teleop/channel.hpp"

#include <cmath>

namespace wbc::teleop {

const char* ToString(Verdict verdict) {
  switch (verdict) {
    case Verdict::kAccepted: return "accepted";
    case Verdict::kWrongSize: return "wrong_size";
    case Verdict::kBadHeader: return "bad_header";
    case Verdict::kBadTag: return "bad_tag";
    case Verdict::kReplayed: return "replayed";
    case Verdict::kOutOfOrder: return "out_of_order";
    case Verdict::kNonFinite: return "non_finite";
    case Verdict::kOutOfRange: return "out_of_range";
    case Verdict::kRateLimited: return "rate_limited";
  }
  return "unknown";
}

bool ReplayWindow::Accept(uint64_t sequence) {
  if (!any_) {
    any_ = true;
    highest_ = sequence;
    seen_ = 1;
    return true;
  }
  if (sequence > highest_) {
    const uint64_t shift = sequence - highest_;
    seen_ = shift >= 64 ? 0 : seen_ << shift;
    seen_ |= 1;
    highest_ = sequence;
    return true;
  }
  const uint64_t age = highest_ - sequence;
  if (age >= 64) return false;  // too old to tell: refused as a replay
  const uint64_t bit = uint64_t{1} << age;
  if ((seen_ & bit) != 0) return false;
  seen_ |= bit;
  return true;
}

TeleopChannel::TeleopChannel(const ChannelConfig& config, const uint8_t* key, std::size_t key_size)
    : config_(config), mac_(key, key_size) {}

Verdict TeleopChannel::Receive(const uint8_t* bytes, std::size_t size, double now_s) {
  ++counters_.received;
  const Verdict verdict = Check(bytes, size, now_s);
  switch (verdict) {
    case Verdict::kAccepted:
      ++counters_.accepted;
      latest_ = candidate_;
      has_frame_ = true;
      fresh_ = true;
      last_accept_s_ = now_s;
      break;
    case Verdict::kWrongSize: ++counters_.wrong_size; break;
    case Verdict::kBadHeader: ++counters_.bad_header; break;
    case Verdict::kBadTag: ++counters_.bad_tag; break;
    case Verdict::kReplayed: ++counters_.replayed; break;
    case Verdict::kOutOfOrder: ++counters_.out_of_order; break;
    case Verdict::kNonFinite: ++counters_.non_finite; break;
    case Verdict::kOutOfRange: ++counters_.out_of_range; break;
    case Verdict::kRateLimited: ++counters_.rate_limited; break;
  }
  return verdict;
}

Verdict TeleopChannel::Check(const uint8_t* bytes, std::size_t size, double now_s) {
  if (bytes == nullptr || size != kMessageBytes) return Verdict::kWrongSize;
  MessageHeader header;
  if (!DecodeHeader(bytes, size, header) || header.version != kMessageVersion || header.flags != 0) {
    return Verdict::kBadHeader;
  }
  if (!TagValid(bytes, size, mac_)) return Verdict::kBadTag;
  if (!window_.Accept(header.sequence)) return Verdict::kReplayed;
  DecodePayload(bytes, candidate_);
  if (has_frame_ && !(candidate_.time_s > latest_.time_s)) return Verdict::kOutOfOrder;
  if (!Finite(candidate_)) return Verdict::kNonFinite;
  if (!InRange(candidate_)) return Verdict::kOutOfRange;
  // Token bucket.
  if (!tokens_started_) {
    tokens_started_ = true;
    tokens_ = config_.burst;
    tokens_time_s_ = now_s;
  }
  const double elapsed = now_s > tokens_time_s_ ? now_s - tokens_time_s_ : 0.0;
  tokens_time_s_ = now_s > tokens_time_s_ ? now_s : tokens_time_s_;
  tokens_ = std::fmin(config_.burst, tokens_ + elapsed * config_.max_rate_hz);
  if (tokens_ < 1.0) return Verdict::kRateLimited;
  tokens_ -= 1.0;
  // Normalise what passed the unit-norm check (float32 rounding).
  for (auto& q : candidate_.q_parent_child) q.normalize();
  candidate_.q_W_pelvis.normalize();
  latest_sequence_ = header.sequence;
  return Verdict::kAccepted;
}

bool TeleopChannel::Finite(const HumanMotionFrame& f) const {
  bool finite = std::isfinite(f.time_s);
  for (const auto& q : f.q_parent_child) finite = finite && q.coeffs().allFinite();
  finite = finite && f.q_W_pelvis.coeffs().allFinite() && f.p_W_pelvis.allFinite() &&
           f.p_W_left_foot.allFinite() && f.p_W_right_foot.allFinite() && f.p_W_com.allFinite();
  return finite;
}

bool TeleopChannel::InRange(const HumanMotionFrame& f) const {
  const auto unit = [&](const Eigen::Quaterniond& q) {
    return std::fabs(q.norm() - 1.0) <= config_.max_quaternion_norm_error;
  };
  for (int j = 0; j < kNumHumanJoints; ++j) {
    const Eigen::Quaterniond& q = f.q_parent_child[j];
    if (!unit(q)) return false;
    // Rotation angle 2 acos(|w|), from the normalised quaternion.
    const double w = std::fmin(1.0, std::fabs(q.w()) / q.norm());
    if (2.0 * std::acos(w) > config_.max_joint_rotation_rad[j]) return false;
  }
  if (!unit(f.q_W_pelvis)) return false;
  const auto horizontal_ok = [&](const Eigen::Vector3d& p) {
    return std::fabs(p.x()) <= config_.max_abs_position_m && std::fabs(p.y()) <= config_.max_abs_position_m;
  };
  if (!horizontal_ok(f.p_W_pelvis) || !horizontal_ok(f.p_W_left_foot) || !horizontal_ok(f.p_W_right_foot) ||
      !horizontal_ok(f.p_W_com)) {
    return false;
  }
  if (f.p_W_pelvis.z() < config_.min_pelvis_height_m || f.p_W_pelvis.z() > config_.max_pelvis_height_m) {
    return false;
  }
  // A standing or walking operator's feet are below the pelvis.
  if (f.p_W_left_foot.z() >= f.p_W_pelvis.z() || f.p_W_right_foot.z() >= f.p_W_pelvis.z()) return false;
  if ((f.p_W_left_foot - f.p_W_pelvis).norm() > config_.max_foot_from_pelvis_m ||
      (f.p_W_right_foot - f.p_W_pelvis).norm() > config_.max_foot_from_pelvis_m ||
      (f.p_W_com - f.p_W_pelvis).norm() > config_.max_com_from_pelvis_m) {
    return false;
  }
  return true;
}

void TeleopChannel::Update(double now_s) {
  if (fresh_ && now_s - last_accept_s_ > config_.stale_timeout_s) {
    fresh_ = false;
    ++counters_.stream_timeouts;
  }
}

}  // namespace wbc::teleop
