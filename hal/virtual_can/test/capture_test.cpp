// Captures of the virtual bus read back by the real tools: tshark decodes the
// pcap (link type 227), and can-utils' log2asc and log2long read the candump
// log (they share canplayer's line parser, lib.c parse_canframe). Tests that
// need a tool skip with a message when it is absent.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <unistd.h>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "hal/virtual_can/capture.hpp"

namespace wbc::hal {
namespace {

bool HaveTool(const char* name) {
  const std::string command = std::string("command -v ") + name + " >/dev/null 2>&1";
  return std::system(command.c_str()) == 0;
}

std::string RunCommand(const std::string& command) {
  std::string output;
  std::FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return output;
  char buffer[512];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  pclose(pipe);
  return output;
}

std::string TempPath(const char* suffix) {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir != nullptr ? dir : "/tmp") + "/wbc_capture_" + std::to_string(::getpid()) + suffix;
}

/// Three frames of the three kinds, through a bus, into both captures.
void RecordSample(const std::string& pcap, const std::string& log) {
  VirtualCanBus bus(CanBitTiming{1000000, 5000000});
  PcapWriter pcap_writer(pcap);
  CandumpLogWriter log_writer(log, "vcan0");
  ASSERT_TRUE(pcap_writer.Ok());
  ASSERT_TRUE(log_writer.Ok());
  bus.AddCaptureSink(&pcap_writer);
  bus.AddCaptureSink(&log_writer);
  auto& tx = bus.AddNode("tx");
  bus.AddNode("rx");
  CanFrame classic;
  classic.id = 0x123;
  classic.length = 4;
  classic.data[0] = 0xDE, classic.data[1] = 0xAD, classic.data[2] = 0xBE, classic.data[3] = 0xEF;
  CanFrame extended;
  extended.id = 0x1ABCDE0;
  extended.extended_id = true;
  extended.length = 2;
  extended.data[0] = 0x01, extended.data[1] = 0x02;
  CanFrame fd;
  fd.id = 0x101;
  fd.fd = true;
  fd.bit_rate_switch = true;
  fd.length = 12;
  for (uint8_t i = 0; i < 12; ++i) fd.data[i] = static_cast<uint8_t>(0xA0 + i);
  ASSERT_EQ(tx.Send(classic), CanSendResult::kQueued);
  bus.AdvanceTo(1000000);
  ASSERT_EQ(tx.Send(extended), CanSendResult::kQueued);
  bus.AdvanceTo(2000000);
  ASSERT_EQ(tx.Send(fd), CanSendResult::kQueued);
  bus.AdvanceTo(3000000);
}

TEST(Candump, FormatAndParseRoundTrip) {
  CanFrame fd;
  fd.id = 0x101;
  fd.fd = true;
  fd.bit_rate_switch = true;
  fd.length = 12;
  fd.data[0] = 0xAB;
  fd.timestamp_ns = 1234567890123ull;
  const std::string line = CandumpLogWriter::FormatLine(fd, "can0");
  EXPECT_EQ(line, "(1234.567890) can0 101##1AB0000000000000000000000");
  CanFrame back;
  std::string iface;
  ASSERT_TRUE(ParseCandumpLine(line, back, &iface));
  EXPECT_EQ(iface, "can0");
  EXPECT_EQ(back.id, 0x101u);
  EXPECT_TRUE(back.fd);
  EXPECT_TRUE(back.bit_rate_switch);
  EXPECT_EQ(back.length, 12);
  EXPECT_EQ(back.data[0], 0xAB);
  EXPECT_EQ(back.timestamp_ns, 1234567890000ull);
  EXPECT_FALSE(ParseCandumpLine("(1.0) can0 12#ZZ", back));
  EXPECT_FALSE(ParseCandumpLine("garbage", back));
}

TEST(Pcap, TsharkDecodesLinkType227) {
  if (!HaveTool("tshark")) GTEST_SKIP() << "tshark not installed (Debian package tshark); pcap check skipped";
  const std::string pcap = TempPath(".pcap"), log = TempPath(".log");
  RecordSample(pcap, log);
  const std::string out = RunCommand("tshark -r " + pcap +
                              " -T fields -E separator=, -e frame.time_epoch -e can.id -e can.flags.xtd -e can.len "
                              "-e data.data 2>/dev/null");
  std::istringstream lines(out);
  std::vector<std::string> rows;
  for (std::string row; std::getline(lines, row);) rows.push_back(row);
  ASSERT_EQ(rows.size(), 3u) << out;
  // Timestamps: end of each frame on the bus (classic 4 bytes: 34+32+13+16 = 95 us).
  EXPECT_NE(rows[0].find("0.000095000"), std::string::npos) << rows[0];
  // tshark prints identifiers in decimal: 0x123 = 291, 0x1ABCDE0 = 28036576, 0x101 = 257.
  EXPECT_NE(rows[0].find(",291,0,4,"), std::string::npos) << rows[0];
  EXPECT_NE(rows[0].find("deadbeef"), std::string::npos) << rows[0];
  EXPECT_NE(rows[1].find(",28036576,1,2,0102"), std::string::npos) << rows[1];  // extended flag set
  // FD frame: 1 ms + 1 ms + 64.6 us, 12 bytes.
  EXPECT_NE(rows[2].find("0.002064600,257,0,12,"), std::string::npos) << rows[2];
  EXPECT_NE(rows[2].find("a0a1a2a3a4a5a6a7a8a9aaab"), std::string::npos) << rows[2];
  std::remove(pcap.c_str());
  std::remove(log.c_str());
}

TEST(CandumpLog, CanUtilsReadIt) {
  if (!HaveTool("log2asc") || !HaveTool("log2long")) {
    GTEST_SKIP() << "can-utils not installed (log2asc, log2long); candump log check skipped";
  }
  const std::string pcap = TempPath("2.pcap"), log = TempPath("2.log");
  RecordSample(pcap, log);
  const std::string asc = RunCommand("log2asc -I " + log + " vcan0 2>&1");
  // log2asc: classic frames as "<time> <channel> <id> Rx d <dlc> <bytes>",
  // FD frames as "CANFD ..." lines, channel 1 for vcan0.
  EXPECT_NE(asc.find("123"), std::string::npos) << asc;
  EXPECT_NE(asc.find("DE AD BE EF"), std::string::npos) << asc;
  EXPECT_NE(asc.find("1ABCDE0x"), std::string::npos) << asc;
  EXPECT_NE(asc.find("CANFD"), std::string::npos) << asc;
  EXPECT_NE(asc.find("A0 A1 A2 A3 A4 A5 A6 A7 A8 A9 AA AB"), std::string::npos) << asc;
  const std::string longform = RunCommand("log2long < " + log + " 2>&1");
  EXPECT_NE(longform.find("DE AD BE EF"), std::string::npos) << longform;
  EXPECT_NE(longform.find("[12]"), std::string::npos) << longform;
  std::remove(pcap.c_str());
  std::remove(log.c_str());
}

}  // namespace
}  // namespace wbc::hal
