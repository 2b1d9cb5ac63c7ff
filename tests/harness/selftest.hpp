#pragma once
// A minimal check framework for self-test images on bare-metal targets, where
// GoogleTest cannot run (no OS, no exceptions). Checks report through the
// board console; main returns End(), and the board turns that into the
// emulator's exit code: 0 when every check passed, 1 otherwise.

namespace wbc::selftest {

void Begin(const char* suite_name);
/// Records one check; prints it when it failed.
void Check(bool ok, const char* expression, const char* file, int line);
void CheckNear(float actual, float expected, float tolerance, const char* expression,
               const char* file, int line);
/// Prints the summary and returns the exit code.
int End();
/// Formats a float as text without printf's float path (which would pull in
/// malloc on newlib-nano). Writes at most 24 characters including the NUL.
void FormatFloat(float value, char (&out)[24]);

}  // namespace wbc::selftest

#define WBC_SELFTEST_CHECK(condition) \
  ::wbc::selftest::Check((condition), #condition, __FILE__, __LINE__)
#define WBC_SELFTEST_NEAR(actual, expected, tolerance)                                         \
  ::wbc::selftest::CheckNear(static_cast<float>(actual), static_cast<float>(expected),          \
                             static_cast<float>(tolerance), #actual " ~= " #expected, __FILE__, \
                             __LINE__)
