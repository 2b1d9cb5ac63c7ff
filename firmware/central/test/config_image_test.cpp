// The configuration image (config_image/): the field walk on small structs
// of each kind of member, the format's refusals, and the default robot's
// built-in image decoded on this target (its schema as this compiler lays
// out the structs; re-encoded to the same bytes).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "firmware/central/config_image/config_compare.hpp"
#include "firmware/central/config_image/config_image.hpp"
#include "firmware/central/default_robot_config.hpp"
#include "firmware/central/test/perturb_leaf.hpp"
#include "tests/harness/test_scale.hpp"

namespace wbc::robots::default_robot {
extern const std::uint8_t kConfigImage[];
extern const std::size_t kConfigImageSize;
}  // namespace wbc::robots::default_robot

namespace wbc::central::config_image {
namespace {

enum class Colour : std::uint8_t { kRed, kGreen, kBlue };

struct Inner {
  double x = 1.5;
  int n = -3;
};

struct WithCArray {  // a C array swallows several plain probes (brace elision)
  char name[8] = {'a', 'b'};
  Inner pair[2] = {};
  bool flag = true;
};

struct WithEigen {  // an Eigen member refuses a braced probe
  Eigen::Vector3d v = Eigen::Vector3d(1.0, 2.0, 3.0);
  Eigen::Matrix<float, 2, 2> m = Eigen::Matrix<float, 2, 2>::Identity();
  double after = 4.0;
};

struct Everything {
  Colour colour = Colour::kGreen;
  std::uint32_t id = 0x123;
  float f = 0.25f;
  std::array<Inner, 3> inners{};
  WithCArray c_array{};
  WithEigen eigen{};
  std::string text = "hello";
  std::vector<Inner> list = {Inner{}, Inner{7.0, 8}};
  std::vector<std::string> names = {"a", "bc"};
};

static_assert(FieldCount<Inner>() == 2);
static_assert(FieldCount<WithCArray>() == 3);
static_assert(FieldCount<WithEigen>() == 3);
static_assert(FieldCount<Everything>() == 9);
static_assert(FieldCount<whole_body::ControllerConfig>() == 20);

Everything Modified() {
  Everything e;
  e.colour = Colour::kBlue;
  e.id = 0xABCDEF;
  e.f = -1.0f;
  e.inners[2].n = 99;
  e.c_array.name[5] = 'z';
  e.c_array.pair[1].x = -2.5;
  e.c_array.flag = false;
  e.eigen.v.z() = 30.0;
  e.eigen.m(1, 0) = 0.5f;
  e.eigen.after = -4.0;
  e.text = "a longer string";
  e.list.push_back(Inner{9.0, 10});
  e.names = {"x"};
  return e;
}

TEST(ConfigImage, RoundTripsEveryKindOfMember) {
  const Everything original = Modified();
  const std::vector<std::uint8_t> image = Encode(original);
  Everything decoded;  // the defaults differ from `original` in every member changed above
  ASSERT_FALSE(FirstDifference(original, decoded).empty());
  const char* error = nullptr;
  ASSERT_TRUE(Decode(image.data(), image.size(), decoded, error)) << error;
  EXPECT_EQ(FirstDifference(original, decoded), "");
  EXPECT_EQ(Encode(decoded), image);
}

TEST(ConfigImage, FirstDifferenceNamesTheMember) {
  Everything a, b;
  b.eigen.after = 5.0;
  const std::string d = FirstDifference(a, b);
  EXPECT_NE(d.find(".5{"), std::string::npos) << d;  // member 5 (eigen) of Everything
  EXPECT_NE(d.find("WithEigen}.2 (double): 4.000000 != 5.000000"), std::string::npos) << d;
  b = a;
  b.names[1] = "bd";
  EXPECT_NE(FirstDifference(a, b).find(".8[1] (string): 'bc' != 'bd'"), std::string::npos) << FirstDifference(a, b);
}

// Every leaf, changed alone, changes the image and comes back changed.
TEST(ConfigImage, EveryLeafIsCarried) {
  const Everything original = Modified();
  int leaves = 0;
  Everything probe = original;
  ForEachLeaf(probe, [&](auto& leaf) {
    const auto saved = leaf;
    wbc::central::testing::PerturbLeaf(leaf);
    const std::vector<std::uint8_t> image = Encode(probe);
    Everything decoded;
    const char* error = nullptr;
    ASSERT_TRUE(Decode(image.data(), image.size(), decoded, error)) << error;
    EXPECT_EQ(FirstDifference(probe, decoded), "") << "leaf " << leaves;
    EXPECT_NE(FirstDifference(original, decoded), "") << "leaf " << leaves;
    leaf = saved;
    ++leaves;
  });
  // colour, id, f, inners 3x2, c_array (8 + 2x2 + 1), eigen (3 + 4 + 1), text 15, list 3x2, names 1
  EXPECT_EQ(leaves, 1 + 1 + 1 + 6 + 13 + 8 + 15 + 6 + 1);
}

std::vector<std::uint8_t> WithFixedCrc(std::vector<std::uint8_t> image) {
  const std::uint32_t crc = Crc32(image.data() + kHeaderBytes, image.size() - kHeaderBytes);
  for (int i = 0; i < 4; ++i) image[20 + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(crc >> (8 * i));
  return image;
}

TEST(ConfigImage, RefusesBadImagesWithTheReason) {
  const std::vector<std::uint8_t> good = Encode(Modified());
  Everything out;
  const char* error = nullptr;
  auto refused = [&](const std::vector<std::uint8_t>& image, const char* expected) {
    error = nullptr;
    const bool ok = Decode(image.data(), image.size(), out, error);
    return !ok && error != nullptr && std::strstr(error, expected) != nullptr;
  };
  EXPECT_TRUE(refused({good.begin(), good.begin() + 10}, "header"));
  auto bad = good;
  bad[0] = 'X';
  EXPECT_TRUE(refused(bad, "magic"));
  bad = good;
  bad[4] = 2;
  EXPECT_TRUE(refused(bad, "format version"));
  bad = good;
  bad[9] ^= 1;
  EXPECT_TRUE(refused(bad, "regenerate"));
  bad = good;
  bad[kHeaderBytes + 3] ^= 0x10;
  EXPECT_TRUE(refused(bad, "CRC"));
  bad = good;
  bad.pop_back();
  EXPECT_TRUE(refused(bad, "payload size"));
  // An image of another struct: its schema differs.
  const std::vector<std::uint8_t> inner = Encode(Inner{});
  EXPECT_TRUE(refused(inner, "regenerate"));
  // Consistent header and CRC but a bad payload.
  bad = good;
  bad[kHeaderBytes + 1 + 4 + 4 + 3 * 12 + 8 + 2 * 12] = 2;  // c_array.flag: neither 0 nor 1
  EXPECT_TRUE(refused(WithFixedCrc(bad), "bool"));
  bad = good;
  bad.push_back(0);
  bad[16] = static_cast<std::uint8_t>(bad.size() - kHeaderBytes);
  bad[17] = static_cast<std::uint8_t>((bad.size() - kHeaderBytes) >> 8);
  EXPECT_TRUE(refused(WithFixedCrc(bad), "left over"));
  // A truncated payload whose header says so: a string's length runs past the end.
  bad = good;
  const std::size_t text_at = good.size() - (4 + 15) - (4 + 3 * 12) - (4 + 4 + 1);
  ASSERT_EQ(bad[text_at], 15);  // "a longer string"
  bad[text_at] = 200;
  EXPECT_TRUE(refused(WithFixedCrc(bad), "longer than the bytes left"));
}

TEST(ConfigImage, BuiltInImageDecodesOnThisTarget) {
  auto config = std::make_unique<DefaultRobotConfig>();
  const char* error = nullptr;
  ASSERT_TRUE(LoadBuiltInConfig(*config, error)) << error;
  EXPECT_EQ(protocol::ValidateCanConfig(config->can), "");
  EXPECT_GT(config->whole_body.controller.num_tasks, 0);
  // Re-encoded on this target: the same bytes (nothing lost or reordered).
  const std::vector<std::uint8_t> image = Encode(*config);
  ASSERT_EQ(image.size(), robots::default_robot::kConfigImageSize);
  EXPECT_EQ(std::memcmp(image.data(), robots::default_robot::kConfigImage, image.size()), 0);
  std::string why;
  EXPECT_NE(MakeWholeBodyController(*config, why), nullptr) << why;
}

// The board's image file (wbc-central --config-image): the built-in image
// written out reads back equal; a missing or truncated file is refused by name.
TEST(ConfigImage, ImageFileReadsBackAndRefusesBadFiles) {
  const std::string path = ::testing::TempDir() + "central_config_image_test.wbci";
  auto write = [&](std::size_t bytes) {
    std::FILE* f = std::fopen(path.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    ASSERT_EQ(std::fwrite(robots::default_robot::kConfigImage, 1, bytes, f), bytes);
    std::fclose(f);
  };
  auto built_in = std::make_unique<DefaultRobotConfig>();
  const char* image_error = nullptr;
  ASSERT_TRUE(LoadBuiltInConfig(*built_in, image_error)) << image_error;
  write(robots::default_robot::kConfigImageSize);
  auto from_file = std::make_unique<DefaultRobotConfig>();
  std::string error;
  ASSERT_TRUE(LoadConfigImageFile(path, *from_file, error)) << error;
  EXPECT_EQ(FirstDifference(*built_in, *from_file), "");
  write(robots::default_robot::kConfigImageSize - 1);
  EXPECT_FALSE(LoadConfigImageFile(path, *from_file, error));
  EXPECT_EQ(error, path + ": config image: the header's payload size differs from the image's");
  std::remove(path.c_str());
  EXPECT_FALSE(LoadConfigImageFile(path, *from_file, error));
  EXPECT_EQ(error, path + ": cannot open");
}

}  // namespace
}  // namespace wbc::central::config_image
