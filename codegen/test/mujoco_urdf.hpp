#pragma once
// MuJoCo as a test and benchmark oracle: the same URDF, stripped of visuals,
// meshes and foreign elements, with a massless anchor link and a floating
// joint added (MuJoCo's free joint), static bodies fused, inertia from
// <inertial> only.

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace wbc::codegen {

struct Mujoco {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  Mujoco() = default;
  Mujoco(const Mujoco&) = delete;
  Mujoco& operator=(const Mujoco&) = delete;
  ~Mujoco() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

/// The URDF text MuJoCo loads; root_link gets the floating joint.
std::string UrdfForMujoco(const std::string& path, const std::string& root_link);
/// Throws std::runtime_error with MuJoCo's message.
std::unique_ptr<Mujoco> LoadMujoco(const std::string& urdf_text);

}  // namespace wbc::codegen
