#pragma once
// A simulated CAN / CAN FD bus on a simulated clock: any number of nodes,
// arbitration by identifier whenever the bus falls idle, each frame holding
// the bus for its worst-case duration (frame_timing.hpp), delivery to every
// other node at the frame's end, bus-load statistics, and injected faults.
// Deterministic: the same calls give the same trace, bit for bit.
//
// Faults (per sending node):
//   drop      the frame uses the bus but no receiver gets it
//   corrupt   one payload bit flipped in what receivers get (models corruption
//             the CAN CRC missed, or a faulty gateway: what end-to-end
//             protection is for)
//   delay     receivers get the frame this much later than its end on the bus
//   babbling  the node transmits one frame back to back, for ever
//   bus-off   the node's controller goes bus-off: its queue is flushed, sends
//             are refused until recovery (automatic after 128 x 11 recessive
//             bits, ISO 11898-1, or on request)
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "hal/can_bus.hpp"
#include "hal/clock.hpp"
#include "hal/virtual_can/frame_timing.hpp"
#include "hal/virtual_can/ring_buffer.hpp"

namespace wbc::hal {

/// Receives a copy of every frame as it completes on the bus (captures).
class CanCaptureSink {
 public:
  virtual ~CanCaptureSink() = default;
  virtual void OnFrame(const CanFrame& frame) = 0;

 protected:
  CanCaptureSink() = default;
  CanCaptureSink(const CanCaptureSink&) = default;
  CanCaptureSink& operator=(const CanCaptureSink&) = default;
};

struct VirtualCanFaults {
  double drop_probability = 0.0;
  double corrupt_probability = 0.0;
  uint64_t delay_ns = 0;
};

struct BusLoadStatistics {
  uint64_t elapsed_ns = 0;   ///< since the start or the last ResetLoadWindow
  uint64_t busy_ns = 0;      ///< bus occupied by frames in that window
  uint64_t frames = 0;
  double Load() const { return elapsed_ns == 0 ? 0.0 : static_cast<double>(busy_ns) / static_cast<double>(elapsed_ns); }
};

class VirtualCanBus {
 public:
  static constexpr size_t kQueueCapacity = 64;
  static constexpr size_t kMaxFilters = 8;

  class Node final : public CanBus {
   public:
    CanSendResult Send(const CanFrame& frame) override;
    bool Receive(CanFrame& frame) override;
    CanErrorState ErrorState() const override { return error_state_; }
    CanBusStatistics Statistics() const override { return statistics_; }
    const std::string& Name() const { return name_; }
    /// Accept only frames with (id & mask) == (filter_id & mask); none = all.
    bool AddReceiveFilter(uint32_t filter_id, uint32_t mask);

   private:
    friend class VirtualCanBus;
    Node(VirtualCanBus& bus, std::string name) : bus_(bus), name_(std::move(name)) {}
    bool Accepts(const CanFrame& frame) const;
    struct Pending {
      CanFrame frame;
      uint64_t ready_ns;
    };
    VirtualCanBus& bus_;
    std::string name_;
    RingBuffer<Pending, kQueueCapacity> transmit_;
    RingBuffer<CanFrame, kQueueCapacity> receive_;
    uint32_t filter_id_[kMaxFilters] = {};
    uint32_t filter_mask_[kMaxFilters] = {};
    size_t filter_count_ = 0;
    VirtualCanFaults faults_;
    bool babbling_ = false;
    CanFrame babble_frame_;
    CanErrorState error_state_ = CanErrorState::kErrorActive;
    uint64_t bus_off_until_ns_ = 0;
    bool auto_recover_ = true;
    CanBusStatistics statistics_;
  };

  explicit VirtualCanBus(CanBitTiming timing, uint64_t seed = 1);
  VirtualCanBus(const VirtualCanBus&) = delete;
  VirtualCanBus& operator=(const VirtualCanBus&) = delete;

  /// Nodes are created before the run starts (the only allocation).
  Node& AddNode(const std::string& name);
  /// Runs the bus up to `time_ns`: arbitration, transmission, delivery.
  void AdvanceTo(uint64_t time_ns);
  uint64_t NowNs() const { return now_ns_; }
  const CanBitTiming& Timing() const { return timing_; }

  void SetFaults(Node& node, const VirtualCanFaults& faults) { node.faults_ = faults; }
  void StartBabbling(Node& node, const CanFrame& frame);
  void StopBabbling(Node& node) { node.babbling_ = false; }
  void ForceBusOff(Node& node, bool auto_recover = true);
  void RecoverBusOff(Node& node);

  void AddCaptureSink(CanCaptureSink* sink) { sinks_.push_back(sink); }
  BusLoadStatistics Load() const;
  void ResetLoadWindow();

 private:
  struct Delayed {
    CanFrame frame;
    const Node* sender;
    uint64_t due_ns;
  };
  double NextUniform();
  void Complete(Node& sender, CanFrame frame);
  void Deliver(const Node* sender, const CanFrame& frame);
  void DeliverDelayedUpTo(uint64_t time_ns);
  void RecoverDueNodes(uint64_t time_ns);

  CanBitTiming timing_;
  uint64_t rng_state_;
  std::vector<std::unique_ptr<Node>> nodes_;
  std::vector<CanCaptureSink*> sinks_;
  std::vector<Delayed> delayed_;
  uint64_t now_ns_ = 0;
  uint64_t bus_free_ns_ = 0;
  bool in_flight_ = false;
  Node* in_flight_sender_ = nullptr;
  CanFrame in_flight_frame_;
  uint64_t in_flight_end_ns_ = 0;
  uint64_t window_start_ns_ = 0;
  uint64_t window_busy_ns_ = 0;
  uint64_t window_frames_ = 0;
};

/// The bus's simulated time as a MonotonicClock.
class VirtualBusClock final : public MonotonicClock {
 public:
  explicit VirtualBusClock(const VirtualCanBus& bus) : bus_(bus) {}
  uint64_t NowNs() const override { return bus_.NowNs(); }

 private:
  const VirtualCanBus& bus_;
};

/// Arbitration priority: lower wins. A base-format frame beats an extended
/// one with the same 11 leading bits (its RTR/RRS bit is dominant where the
/// extended frame sends a recessive SRR).
uint64_t ArbitrationKey(const CanFrame& frame);

}  // namespace wbc::hal
