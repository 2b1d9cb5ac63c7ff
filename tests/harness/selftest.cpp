#include "tests/harness/selftest.hpp"

#include <cmath>
#include <cstdint>

#include "wbc/board/board.h"

namespace wbc::selftest {
namespace {

struct Tally {
  const char* suite = "selftest";
  std::uint32_t checks = 0;
  std::uint32_t failures = 0;
};
Tally tally;

void FormatUnsigned(std::uint32_t value, char* out, int& pos) {
  char digits[11];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + value % 10u);
    value /= 10u;
  } while (value != 0u && n < 10);
  while (n > 0) {
    out[pos++] = digits[--n];
  }
}

void WriteUnsigned(std::uint32_t value) {
  char text[12];
  int pos = 0;
  FormatUnsigned(value, text, pos);
  text[pos] = '\0';
  wbc_board_console_write(text);
}

void WriteLocation(const char* file, int line) {
  wbc_board_console_write(file);
  wbc_board_console_write(":");
  WriteUnsigned(static_cast<std::uint32_t>(line));
}

}  // namespace

void FormatFloat(float value, char (&out)[24]) {
  int pos = 0;
  if (std::isnan(value)) {
    out[0] = 'n', out[1] = 'a', out[2] = 'n', out[3] = '\0';
    return;
  }
  if (std::signbit(value)) {
    out[pos++] = '-';
    value = -value;
  }
  if (std::isinf(value)) {
    out[pos++] = 'i', out[pos++] = 'n', out[pos++] = 'f', out[pos] = '\0';
    return;
  }
  // d.dddddde[+-]xx: normalise into [1, 10) by powers of ten.
  int exponent = 0;
  if (value != 0.0f) {
    exponent = static_cast<int>(std::floor(std::log10(value)));
    value = value / std::pow(10.0f, static_cast<float>(exponent));
    if (value >= 10.0f) {
      value /= 10.0f;
      ++exponent;
    }
  }
  auto scaled = static_cast<std::uint32_t>(std::lround(value * 1e6f));
  if (scaled >= 10000000u) {
    scaled /= 10u;
    ++exponent;
  }
  out[pos++] = static_cast<char>('0' + scaled / 1000000u);
  out[pos++] = '.';
  for (std::uint32_t divisor = 100000u; divisor > 0u; divisor /= 10u) {
    out[pos++] = static_cast<char>('0' + (scaled / divisor) % 10u);
  }
  out[pos++] = 'e';
  out[pos++] = exponent < 0 ? '-' : '+';
  FormatUnsigned(static_cast<std::uint32_t>(exponent < 0 ? -exponent : exponent), out, pos);
  out[pos] = '\0';
}

void Begin(const char* suite_name) {
  tally = Tally{};
  tally.suite = suite_name;
  wbc_board_console_write("[ selftest ] ");
  wbc_board_console_write(suite_name);
  wbc_board_console_write("\n");
}

void Check(bool ok, const char* expression, const char* file, int line) {
  ++tally.checks;
  if (ok) {
    return;
  }
  ++tally.failures;
  wbc_board_console_write("[  FAILED  ] ");
  WriteLocation(file, line);
  wbc_board_console_write(": ");
  wbc_board_console_write(expression);
  wbc_board_console_write("\n");
}

void CheckNear(float actual, float expected, float tolerance, const char* expression,
               const char* file, int line) {
  // Written so that NaN fails: every comparison with NaN is false.
  const bool ok = std::fabs(actual - expected) <= tolerance;
  Check(ok, expression, file, line);
  if (!ok) {
    char a[24], e[24], t[24];
    FormatFloat(actual, a);
    FormatFloat(expected, e);
    FormatFloat(tolerance, t);
    wbc_board_console_write("             actual ");
    wbc_board_console_write(a);
    wbc_board_console_write(", expected ");
    wbc_board_console_write(e);
    wbc_board_console_write(" +- ");
    wbc_board_console_write(t);
    wbc_board_console_write("\n");
  }
}

int End() {
  wbc_board_console_write(tally.failures == 0u ? "[  PASSED  ] " : "[  FAILED  ] ");
  wbc_board_console_write(tally.suite);
  wbc_board_console_write(": ");
  WriteUnsigned(tally.checks - tally.failures);
  wbc_board_console_write(" of ");
  WriteUnsigned(tally.checks);
  wbc_board_console_write(" checks passed\n");
  return tally.failures == 0u ? 0 : 1;
}

}  // namespace wbc::selftest
