#include "hal/virtual_can/capture.hpp"

#include <cinttypes>
#include <cstdlib>
#include <cstring>

namespace wbc::hal {

namespace {

// pcap file format (https://www.tcpdump.org/manpages/pcap-savefile.5.html):
// the magic 0xa1b23c4d marks nanosecond timestamps.
constexpr uint32_t kPcapMagicNanoseconds = 0xA1B23C4Du;
constexpr uint32_t kLinkTypeCanSocketCan = 227;
constexpr uint32_t kCanEffFlag = 0x80000000u;  // extended frame format (linux/can.h)
constexpr uint32_t kCanRtrFlag = 0x40000000u;
constexpr uint8_t kCanFdBrs = 0x01;
constexpr uint8_t kCanFdEsi = 0x02;
constexpr uint8_t kCanFdFdf = 0x04;  // set by current kernels on every FD frame
constexpr size_t kCanMtu = 16;
constexpr size_t kCanFdMtu = 72;

void PutLe32(std::FILE* f, uint32_t v) {
  const uint8_t b[4] = {static_cast<uint8_t>(v), static_cast<uint8_t>(v >> 8), static_cast<uint8_t>(v >> 16),
                        static_cast<uint8_t>(v >> 24)};
  std::fwrite(b, 1, 4, f);
}
void PutLe16(std::FILE* f, uint16_t v) {
  const uint8_t b[2] = {static_cast<uint8_t>(v), static_cast<uint8_t>(v >> 8)};
  std::fwrite(b, 1, 2, f);
}

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

PcapWriter::PcapWriter(const std::string& path) : file_(std::fopen(path.c_str(), "wb")) {
  if (file_ == nullptr) return;
  PutLe32(file_, kPcapMagicNanoseconds);
  PutLe16(file_, 2);  // version 2.4
  PutLe16(file_, 4);
  PutLe32(file_, 0);  // this zone
  PutLe32(file_, 0);  // sigfigs
  PutLe32(file_, 65535);
  PutLe32(file_, kLinkTypeCanSocketCan);
}

PcapWriter::~PcapWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

void PcapWriter::OnFrame(const CanFrame& frame) {
  if (file_ == nullptr) return;
  const size_t size = frame.fd ? kCanFdMtu : kCanMtu;
  PutLe32(file_, static_cast<uint32_t>(frame.timestamp_ns / 1000000000ull));
  PutLe32(file_, static_cast<uint32_t>(frame.timestamp_ns % 1000000000ull));
  PutLe32(file_, static_cast<uint32_t>(size));
  PutLe32(file_, static_cast<uint32_t>(size));
  uint8_t record[kCanFdMtu] = {};
  uint32_t id_word = frame.id | (frame.extended_id ? kCanEffFlag : 0u) | (frame.remote ? kCanRtrFlag : 0u);
  record[0] = static_cast<uint8_t>(id_word >> 24);  // network byte order in captures
  record[1] = static_cast<uint8_t>(id_word >> 16);
  record[2] = static_cast<uint8_t>(id_word >> 8);
  record[3] = static_cast<uint8_t>(id_word);
  record[4] = frame.length;
  if (frame.fd) {
    record[5] = static_cast<uint8_t>(kCanFdFdf | (frame.bit_rate_switch ? kCanFdBrs : 0) |
                                     (frame.error_state_indicator ? kCanFdEsi : 0));
  }
  std::memcpy(record + 8, frame.data, frame.fd ? kCanFdMaxPayload : kCanClassicMaxPayload);
  std::fwrite(record, 1, size, file_);
  std::fflush(file_);
}

CandumpLogWriter::CandumpLogWriter(const std::string& path, std::string interface_name)
    : file_(std::fopen(path.c_str(), "w")), interface_name_(std::move(interface_name)) {}

CandumpLogWriter::~CandumpLogWriter() {
  if (file_ != nullptr) std::fclose(file_);
}

std::string CandumpLogWriter::FormatLine(const CanFrame& frame, const std::string& interface_name) {
  char text[256];
  int n = std::snprintf(text, sizeof text, "(%" PRIu64 ".%06" PRIu64 ") %s ", static_cast<uint64_t>(frame.timestamp_ns / 1000000000u),
                        static_cast<uint64_t>((frame.timestamp_ns % 1000000000u) / 1000u), interface_name.c_str());
  n += frame.extended_id ? std::snprintf(text + n, sizeof text - static_cast<size_t>(n), "%08" PRIX32, frame.id)
                         : std::snprintf(text + n, sizeof text - static_cast<size_t>(n), "%03" PRIX32, frame.id);
  if (frame.fd) {
    const unsigned flags = (frame.bit_rate_switch ? 1u : 0u) | (frame.error_state_indicator ? 2u : 0u);
    n += std::snprintf(text + n, sizeof text - static_cast<size_t>(n), "##%X", flags);
  } else {
    n += std::snprintf(text + n, sizeof text - static_cast<size_t>(n), "#");
    if (frame.remote) {
      n += std::snprintf(text + n, sizeof text - static_cast<size_t>(n), "R");
      return std::string(text, static_cast<size_t>(n));
    }
  }
  for (uint8_t i = 0; i < frame.length; ++i) {
    n += std::snprintf(text + n, sizeof text - static_cast<size_t>(n), "%02X", frame.data[i]);
  }
  return std::string(text, static_cast<size_t>(n));
}

void CandumpLogWriter::OnFrame(const CanFrame& frame) {
  if (file_ == nullptr) return;
  const std::string line = FormatLine(frame, interface_name_);
  std::fprintf(file_, "%s\n", line.c_str());
  std::fflush(file_);
}

bool ParseCandumpLine(const std::string& line, CanFrame& frame, std::string* interface_name) {
  frame = CanFrame{};
  unsigned long long seconds = 0, micros = 0;
  char iface[32] = {};
  char body[200] = {};
  if (std::sscanf(line.c_str(), "(%llu.%llu) %31s %199s", &seconds, &micros, iface, body) != 4) return false;
  frame.timestamp_ns = seconds * 1000000000ull + micros * 1000ull;
  if (interface_name != nullptr) *interface_name = iface;
  const char* hash = std::strchr(body, '#');
  if (hash == nullptr) return false;
  const auto id_digits = static_cast<size_t>(hash - body);
  if (id_digits != 3 && id_digits != 8) return false;
  frame.extended_id = id_digits == 8;
  uint32_t id = 0;
  for (size_t i = 0; i < id_digits; ++i) {
    const int v = HexValue(body[i]);
    if (v < 0) return false;
    id = (id << 4) | static_cast<uint32_t>(v);
  }
  frame.id = id;
  const char* p = hash + 1;
  if (*p == '#') {
    frame.fd = true;
    const int flags = HexValue(p[1]);
    if (flags < 0) return false;
    frame.bit_rate_switch = (flags & 1) != 0;
    frame.error_state_indicator = (flags & 2) != 0;
    p += 2;
  } else if (*p == 'R') {
    frame.remote = true;
    return true;
  }
  uint8_t length = 0;
  while (p[0] != '\0') {
    const int hi = HexValue(p[0]);
    const int lo = p[1] == '\0' ? -1 : HexValue(p[1]);
    if (hi < 0 || lo < 0 || length == kCanFdMaxPayload) return false;
    frame.data[length++] = static_cast<uint8_t>((hi << 4) | lo);
    p += 2;
  }
  frame.length = length;
  return IsValidLength(length, frame.fd);
}

}  // namespace wbc::hal
