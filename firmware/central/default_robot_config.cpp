#include "firmware/central/default_robot_config.hpp"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "firmware/central/config_image/config_image.hpp"

namespace wbc::robots::default_robot {
// boards/default_robot/generated/default_robot_config_image.cpp
extern const std::uint8_t kConfigImage[];
extern const std::size_t kConfigImageSize;
}  // namespace wbc::robots::default_robot

namespace wbc::central {

bool LoadBuiltInConfig(DefaultRobotConfig& config, const char*& error) {
  return config_image::Decode(robots::default_robot::kConfigImage, robots::default_robot::kConfigImageSize, config,
                              error);
}

bool LoadConfigImageFile(const std::string& path, DefaultRobotConfig& config, std::string& error) {
  constexpr std::size_t kMaxImageBytes = 16u << 20;
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) {
    error = path + ": cannot open";
    return false;
  }
  std::vector<std::uint8_t> image;
  std::uint8_t chunk[4096];
  std::size_t n = 0;
  while ((n = std::fread(chunk, 1, sizeof(chunk), file)) > 0 && image.size() <= kMaxImageBytes) {
    image.insert(image.end(), chunk, chunk + n);
  }
  const bool read_error = std::ferror(file) != 0;
  std::fclose(file);
  if (read_error || image.size() > kMaxImageBytes) {
    error = path + (read_error ? ": read error" : ": larger than a configuration image can be (16 MiB)");
    return false;
  }
  const char* image_error = nullptr;
  if (!config_image::Decode(image.data(), image.size(), config, image_error)) {
    error = path + ": " + image_error;
    return false;
  }
  return true;
}

bool CanIndexOfModelJoints(const protocol::CanConfig& can,
                           std::array<int, DefaultRobotConfig::Model::kNumJoints>& can_index, std::string& error) {
  using Model = DefaultRobotConfig::Model;
  for (int k = 0; k < Model::kNumJoints; ++k) {
    const std::string name = Model::kJoints[static_cast<std::size_t>(k)].name;
    int flat = 0, found = -1;
    for (const protocol::CanBusConfig& bus : can.buses) {
      for (const protocol::JointCanEntry& joint : bus.joints) {
        if (joint.name == name) found = flat;
        ++flat;
      }
    }
    if (found < 0) {
      error = "joint " + name + " of the robot model is on no CAN bus";
      return false;
    }
    can_index[static_cast<std::size_t>(k)] = found;
  }
  return true;
}

std::unique_ptr<WholeBodyRobotController<DefaultRobotConfig::Model>> MakeWholeBodyController(
    const DefaultRobotConfig& config, std::string& error) {
  using Model = DefaultRobotConfig::Model;
  std::array<int, Model::kNumJoints> can_index{};
  if (!CanIndexOfModelJoints(config.can, can_index, error)) return nullptr;
  auto controller = std::make_unique<WholeBodyRobotController<Model>>(config.whole_body, can_index);
  if (!controller->ConfigOk()) {
    error = controller->ConfigError();
    return nullptr;
  }
  return controller;
}

}  // namespace wbc::central
