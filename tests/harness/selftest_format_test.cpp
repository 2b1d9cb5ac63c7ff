// The self-test framework's float formatter runs on the board, where a wrong
// digit would make a failure report misleading; check it on the host.
#include <gtest/gtest.h>

#include <string>

#include "tests/harness/selftest.hpp"

namespace {

std::string Format(float v) {
  char out[24];
  wbc::selftest::FormatFloat(v, out);
  return out;
}

TEST(SelftestFormat, FormatsScientific) {
  EXPECT_EQ(Format(1.0f), "1.000000e+0");
  EXPECT_EQ(Format(-2.5f), "-2.500000e+0");
  EXPECT_EQ(Format(123456.0f), "1.234560e+5");
  EXPECT_EQ(Format(1e-6f), "1.000000e-6");
  EXPECT_EQ(Format(9.9999999f), "1.000000e+1");
  EXPECT_EQ(Format(0.0f), "0.000000e+0");
}

TEST(SelftestFormat, FormatsNonFinite) {
  EXPECT_EQ(Format(std::numeric_limits<float>::quiet_NaN()), "nan");
  EXPECT_EQ(Format(-std::numeric_limits<float>::infinity()), "-inf");
}

}  // namespace
