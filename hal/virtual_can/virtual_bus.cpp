#include "hal/virtual_can/virtual_bus.hpp"

namespace wbc::hal {

namespace {
// Bus-off recovery: 128 occurrences of 11 consecutive recessive bits.
constexpr uint64_t kBusOffRecoveryBits = 128u * 11u;
constexpr size_t kMaxDelayedFrames = 256;
}  // namespace

uint64_t ArbitrationKey(const CanFrame& frame) {
  if (!frame.extended_id) return static_cast<uint64_t>(frame.id & kCanStandardIdMask) << 19;
  const uint64_t base = (frame.id >> 18) & kCanStandardIdMask;
  return (base << 19) | (1u << 18) | (frame.id & 0x3FFFFu);
}

CanSendResult VirtualCanBus::Node::Send(const CanFrame& frame) {
  if (!IsWellFormed(frame)) return CanSendResult::kInvalid;
  bus_.RecoverDueNodes(bus_.now_ns_);
  if (error_state_ == CanErrorState::kBusOff) return CanSendResult::kBusOff;
  if (!transmit_.Push(Pending{frame, bus_.now_ns_})) {
    ++statistics_.send_queue_full;
    return CanSendResult::kQueueFull;
  }
  return CanSendResult::kQueued;
}

bool VirtualCanBus::Node::Receive(CanFrame& frame) {
  if (!receive_.Pop(frame)) return false;
  ++statistics_.frames_received;
  return true;
}

bool VirtualCanBus::Node::AddReceiveFilter(uint32_t filter_id, uint32_t mask) {
  if (filter_count_ == kMaxFilters) return false;
  filter_id_[filter_count_] = filter_id;
  filter_mask_[filter_count_] = mask;
  ++filter_count_;
  return true;
}

bool VirtualCanBus::Node::Accepts(const CanFrame& frame) const {
  if (filter_count_ == 0) return true;
  for (size_t i = 0; i < filter_count_; ++i) {
    if ((frame.id & filter_mask_[i]) == (filter_id_[i] & filter_mask_[i])) return true;
  }
  return false;
}

VirtualCanBus::VirtualCanBus(CanBitTiming timing, uint64_t seed)
    : timing_(timing), rng_state_(seed == 0 ? 0x9E3779B97F4A7C15ull : seed) {
  delayed_.reserve(kMaxDelayedFrames);
}

VirtualCanBus::Node& VirtualCanBus::AddNode(const std::string& name) {
  nodes_.push_back(std::unique_ptr<Node>(new Node(*this, name)));
  return *nodes_.back();
}

double VirtualCanBus::NextUniform() {
  // xorshift64*: deterministic, no library state.
  rng_state_ ^= rng_state_ >> 12;
  rng_state_ ^= rng_state_ << 25;
  rng_state_ ^= rng_state_ >> 27;
  const uint64_t value = rng_state_ * 0x2545F4914F6CDD1Dull;
  return static_cast<double>(value >> 11) * (1.0 / 9007199254740992.0);
}

void VirtualCanBus::StartBabbling(Node& node, const CanFrame& frame) {
  node.babbling_ = true;
  node.babble_frame_ = frame;
}

void VirtualCanBus::ForceBusOff(Node& node, bool auto_recover) {
  node.error_state_ = CanErrorState::kBusOff;
  node.transmit_.Clear();
  node.babbling_ = false;
  node.auto_recover_ = auto_recover;
  ++node.statistics_.bus_off_events;
  const uint64_t recovery_ns = kBusOffRecoveryBits * 1000000000ull / timing_.nominal_bit_rate_bps;
  node.bus_off_until_ns_ = now_ns_ + recovery_ns;
}

void VirtualCanBus::RecoverBusOff(Node& node) {
  if (node.error_state_ != CanErrorState::kBusOff) return;
  node.error_state_ = CanErrorState::kErrorActive;
  ++node.statistics_.bus_off_recoveries;
}

void VirtualCanBus::RecoverDueNodes(uint64_t time_ns) {
  for (auto& node : nodes_) {
    if (node->error_state_ == CanErrorState::kBusOff && node->auto_recover_ && time_ns >= node->bus_off_until_ns_) {
      RecoverBusOff(*node);
    }
  }
}

void VirtualCanBus::Deliver(const Node* sender, const CanFrame& frame) {
  for (CanCaptureSink* sink : sinks_) sink->OnFrame(frame);
  for (auto& node : nodes_) {
    if (node.get() == sender || !node->Accepts(frame)) continue;
    if (!node->receive_.Push(frame)) ++node->statistics_.receive_overruns;
  }
}

void VirtualCanBus::DeliverDelayedUpTo(uint64_t time_ns) {
  // Few entries, delivered in due order (stable for equal times).
  for (;;) {
    size_t best = delayed_.size();
    for (size_t i = 0; i < delayed_.size(); ++i) {
      if (delayed_[i].due_ns <= time_ns && (best == delayed_.size() || delayed_[i].due_ns < delayed_[best].due_ns)) {
        best = i;
      }
    }
    if (best == delayed_.size()) return;
    CanFrame frame = delayed_[best].frame;
    frame.timestamp_ns = delayed_[best].due_ns;
    const Node* sender = delayed_[best].sender;
    delayed_.erase(delayed_.begin() + static_cast<std::ptrdiff_t>(best));
    Deliver(sender, frame);
  }
}

void VirtualCanBus::Complete(Node& sender, CanFrame frame) {
  ++sender.statistics_.frames_sent;
  const VirtualCanFaults& faults = sender.faults_;
  if (faults.drop_probability > 0.0 && NextUniform() < faults.drop_probability) return;
  if (faults.corrupt_probability > 0.0 && frame.length > 0 && NextUniform() < faults.corrupt_probability) {
    const auto bit = static_cast<unsigned>(NextUniform() * frame.length * 8.0);
    frame.data[bit / 8u] = static_cast<uint8_t>(frame.data[bit / 8u] ^ (0x80u >> (bit % 8u)));
  }
  if (faults.delay_ns > 0 && delayed_.size() < kMaxDelayedFrames) {
    delayed_.push_back(Delayed{frame, &sender, frame.timestamp_ns + faults.delay_ns});
    return;
  }
  Deliver(&sender, frame);
}

void VirtualCanBus::AdvanceTo(uint64_t time_ns) {
  for (;;) {
    if (in_flight_) {
      if (in_flight_end_ns_ > time_ns) break;
      in_flight_ = false;
      bus_free_ns_ = in_flight_end_ns_;
      // Load counts frames when they complete, so a window holds whole frames.
      window_busy_ns_ += WorstCaseFrameDurationNs(in_flight_frame_, timing_);
      ++window_frames_;
      DeliverDelayedUpTo(in_flight_end_ns_);
      Complete(*in_flight_sender_, in_flight_frame_);
      continue;
    }
    RecoverDueNodes(bus_free_ns_ > now_ns_ ? bus_free_ns_ : now_ns_);
    // The bus is idle from bus_free_ns_: the next frame starts when the first
    // pending frame is ready; every frame ready by then contends.
    uint64_t start = UINT64_MAX;
    for (auto& node : nodes_) {
      if (node->error_state_ == CanErrorState::kBusOff) continue;
      if (node->babbling_) start = bus_free_ns_;
      if (!node->transmit_.Empty()) {
        const uint64_t ready = node->transmit_.Front().ready_ns;
        const uint64_t candidate = ready > bus_free_ns_ ? ready : bus_free_ns_;
        if (candidate < start) start = candidate;
      }
    }
    if (start == UINT64_MAX || start > time_ns) break;
    Node* winner = nullptr;
    const CanFrame* winner_frame = nullptr;
    for (auto& node : nodes_) {
      if (node->error_state_ == CanErrorState::kBusOff) continue;
      const CanFrame* head = nullptr;
      if (node->babbling_) {
        head = &node->babble_frame_;
      } else if (!node->transmit_.Empty() && node->transmit_.Front().ready_ns <= start) {
        head = &node->transmit_.Front().frame;
      }
      if (head != nullptr && (winner_frame == nullptr || ArbitrationKey(*head) < ArbitrationKey(*winner_frame))) {
        winner = node.get();
        winner_frame = head;
      }
    }
    in_flight_frame_ = *winner_frame;
    if (!winner->babbling_) {
      Node::Pending done;
      (void)winner->transmit_.Pop(done);
    }
    const uint64_t duration = WorstCaseFrameDurationNs(in_flight_frame_, timing_);
    in_flight_ = true;
    in_flight_sender_ = winner;
    in_flight_end_ns_ = start + duration;
    in_flight_frame_.timestamp_ns = in_flight_end_ns_;
  }
  DeliverDelayedUpTo(time_ns);
  RecoverDueNodes(time_ns);
  if (time_ns > now_ns_) now_ns_ = time_ns;
}

BusLoadStatistics VirtualCanBus::Load() const {
  BusLoadStatistics load;
  load.elapsed_ns = now_ns_ - window_start_ns_;
  load.busy_ns = window_busy_ns_;
  load.frames = window_frames_;
  return load;
}

void VirtualCanBus::ResetLoadWindow() {
  window_start_ns_ = now_ns_;
  window_busy_ns_ = 0;
  window_frames_ = 0;
}

}  // namespace wbc::hal
