// The environment ctest gives every gtest (cmake/WbcTesting.cmake): its
// scratch files go under the build tree's own directory, not a /tmp path a
// second suite running at once would share (two runs of SimRun's
// byte-identity test once wrote the same /tmp/sim_determinism).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace {

TEST(TestEnvironment, TempDirIsTheBuildTreesOwn) {
  // Its subject is what ctest sets: run by hand, it fails unless given
  // TEST_TMPDIR=<build>/test-tmp/ as ctest does.
  ASSERT_NE(std::getenv("TEST_TMPDIR"), nullptr) << "TEST_TMPDIR unset: run through ctest";
  const std::string dir = ::testing::TempDir();
  EXPECT_EQ(dir, std::string(WBC_TEST_TMP_DIR));
  EXPECT_TRUE(std::filesystem::is_directory(dir)) << dir;
}

}  // namespace
