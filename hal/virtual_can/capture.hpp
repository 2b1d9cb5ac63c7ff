#pragma once
// Capture files of a (virtual) bus that standard tools read:
//  - pcap, link type 227 (LINKTYPE_CAN_SOCKETCAN), nanosecond timestamps:
//    each record is Linux's struct can_frame (16 bytes) or canfd_frame
//    (72 bytes) with the identifier word in network byte order, as libpcap
//    writes it; Wireshark / tshark decode it.
//  - candump's log format (candump -l, read by canplayer and log2asc):
//    "(seconds.microseconds) interface id#data" classic,
//    "(...) interface id##<flags>data" FD (flags: 1 = BRS, 2 = ESI).
#include <cstdint>
#include <cstdio>
#include <string>

#include "hal/virtual_can/virtual_bus.hpp"

namespace wbc::hal {

class PcapWriter final : public CanCaptureSink {
 public:
  /// Opens `path` for writing and writes the file header; Ok() says whether it worked.
  explicit PcapWriter(const std::string& path);
  ~PcapWriter() override;
  PcapWriter(const PcapWriter&) = delete;
  PcapWriter& operator=(const PcapWriter&) = delete;
  bool Ok() const { return file_ != nullptr; }
  void OnFrame(const CanFrame& frame) override;

 private:
  std::FILE* file_ = nullptr;
};

class CandumpLogWriter final : public CanCaptureSink {
 public:
  CandumpLogWriter(const std::string& path, std::string interface_name);
  ~CandumpLogWriter() override;
  CandumpLogWriter(const CandumpLogWriter&) = delete;
  CandumpLogWriter& operator=(const CandumpLogWriter&) = delete;
  bool Ok() const { return file_ != nullptr; }
  void OnFrame(const CanFrame& frame) override;
  /// One log line for a frame (no newline), e.g. "(0.000135) can0 101##1AB...".
  static std::string FormatLine(const CanFrame& frame, const std::string& interface_name);

 private:
  std::FILE* file_ = nullptr;
  std::string interface_name_;
};

/// Parses one candump log line back into a frame; false when it is not one.
bool ParseCandumpLine(const std::string& line, CanFrame& frame, std::string* interface_name = nullptr);

}  // namespace wbc::hal
