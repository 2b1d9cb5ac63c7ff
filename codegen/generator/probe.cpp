#include "codegen/generator/probe.hpp"

#include <unistd.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "codegen/generator/emit_cpp.hpp"
#include "codegen/model/error.hpp"

namespace wbc::codegen {
namespace {

using json = nlohmann::json;

std::vector<double> Numbers(const json& parent, const char* key, size_t n, const std::string& where) {
  std::vector<double> out(n, 0.0);
  if (!parent.contains(key)) return out;
  const json& j = parent[key];
  if (!j.is_array() || j.size() != n) {
    throw std::runtime_error(where + "." + key + ": expected " + std::to_string(n) + " numbers");
  }
  for (size_t i = 0; i < n; ++i) out[i] = j[i].get<double>();
  return out;
}

// The states file as the evaluator's plain-number input.
std::string EvaluatorInput(const RobotModel& model, const json& states) {
  std::ostringstream in;
  in.precision(17);
  if (!states.contains("states") || !states["states"].is_array()) {
    throw std::runtime_error("expected {\"states\": [...]}");
  }
  in << states["states"].size() << "\n";
  const int nb = model.base_dofs();
  int k = 0;
  for (const json& s : states["states"]) {
    const std::string where = "states[" + std::to_string(k++) + "]";
    std::vector<double> q(static_cast<size_t>(model.nq()), 0.0), v(static_cast<size_t>(model.nv()), 0.0),
        a(static_cast<size_t>(model.nv()), 0.0);
    if (model.floating_base) {
      const json base = s.value("base", json::object());
      const auto p = Numbers(base, "position", 3, where + ".base");
      auto quat = base.contains("quaternion") ? Numbers(base, "quaternion", 4, where + ".base")
                                              : std::vector<double>{0, 0, 0, 1};
      const double norm = std::sqrt(quat[0] * quat[0] + quat[1] * quat[1] + quat[2] * quat[2] + quat[3] * quat[3]);
      if (norm < 1e-9) throw std::runtime_error(where + ".base.quaternion: zero");
      for (int i = 0; i < 3; ++i) q[static_cast<size_t>(i)] = p[static_cast<size_t>(i)];
      for (int i = 0; i < 4; ++i) q[static_cast<size_t>(3 + i)] = quat[static_cast<size_t>(i)] / norm;
      const auto vb = Numbers(base, "velocity", 6, where + ".base");
      const auto ab = Numbers(base, "acceleration", 6, where + ".base");
      for (int i = 0; i < 6; ++i) {
        v[static_cast<size_t>(i)] = vb[static_cast<size_t>(i)];
        a[static_cast<size_t>(i)] = ab[static_cast<size_t>(i)];
      }
    }
    const json joints = s.value("joints", json::object());
    for (auto it = joints.begin(); it != joints.end(); ++it) {
      int index = -1;
      for (int j = 0; j < model.num_joints(); ++j) {
        if (model.bodies[static_cast<size_t>(model.joint_bodies[static_cast<size_t>(j)])].joint_name == it.key()) index = j;
      }
      if (index < 0) throw std::runtime_error(where + ".joints: unknown joint '" + it.key() + "'");
      q[static_cast<size_t>(model.nq() - model.num_joints() + index)] = it.value().value("q", 0.0);
      v[static_cast<size_t>(nb + index)] = it.value().value("v", 0.0);
      a[static_cast<size_t>(nb + index)] = it.value().value("a", 0.0);
    }
    for (double x : q) in << x << " ";
    for (double x : v) in << x << " ";
    for (double x : a) in << x << " ";
    in << "\n";
  }
  return in.str();
}

json Matrix(std::istream& in, int rows, int cols) {
  json m = json::array();
  for (int r = 0; r < rows; ++r) {
    json row = json::array();
    for (int c = 0; c < cols; ++c) {
      double x;
      in >> x;
      row.push_back(x);
    }
    m.push_back(row);
  }
  return m;
}

json Vector(std::istream& in, int n) { return Matrix(in, 1, n)[0]; }

}  // namespace

int RunProbe(const RobotModel& model, const std::string& header, const std::string& input_hash,
             const std::string& states_path,
             const std::string& work_dir) {
  namespace fs = std::filesystem;
  json states;
  try {
    std::ifstream s(states_path);
    if (!s) throw std::runtime_error("cannot open the file");
    states = json::parse(s);
  } catch (const std::exception& e) {
    std::cerr << "wbc-codegen probe: " << states_path << ": " << e.what() << "\n";
    return 1;
  }
  std::string input;
  try {
    input = EvaluatorInput(model, states);
  } catch (const std::exception& e) {
    std::cerr << "wbc-codegen probe: " << states_path << ": " << e.what() << "\n";
    return 1;
  }
  const fs::path dir = work_dir.empty() ? fs::temp_directory_path() / ("wbc-probe-" + std::to_string(::getpid()))
                                        : fs::path(work_dir);
  struct Cleanup {
    fs::path dir;
    bool remove;
    ~Cleanup() {
      if (remove) fs::remove_all(dir);
    }
  } cleanup{dir, work_dir.empty()};
  fs::create_directories(dir / "generated");
  std::ofstream(dir / "generated" / "probe_model.hpp", std::ios::binary) << header;
  std::ofstream(dir / "input.txt") << input;
  const fs::path exe = dir / "probe";
  const std::string compile = std::string(WBC_PROBE_CXX) + " -std=c++20 -O1 -I" + WBC_PROBE_SOURCE_DIR +
                              " -isystem " + WBC_PROBE_EIGEN_DIR + " -I" + dir.string() +
                              " -DWBC_PROBE_HEADER='\"generated/probe_model.hpp\"' " +
                              WBC_PROBE_SOURCE_DIR + "/codegen/generator/probe_main.cpp -o " + exe.string();
  if (std::system(compile.c_str()) != 0) {
    std::cerr << "wbc-codegen probe: building the evaluator failed: " << compile << "\n";
    return 1;
  }
  const std::string run = exe.string() + " < " + (dir / "input.txt").string() + " > " + (dir / "output.txt").string();
  if (std::system(run.c_str()) != 0) {
    std::cerr << "wbc-codegen probe: the evaluator failed\n";
    return 1;
  }
  std::ifstream result(dir / "output.txt");
  const int nv = model.nv();
  json out;
  out["robot"] = model.name;
  out["generator_version"] = kGeneratorVersion;
  out["input_hash"] = input_hash;
  out["floating_base"] = model.floating_base;
  out["nq"] = model.nq();
  out["nv"] = nv;
  json order = json::array();
  for (int j = 0; j < model.num_joints(); ++j) {
    order.push_back(model.bodies[static_cast<size_t>(model.joint_bodies[static_cast<size_t>(j)])].joint_name);
  }
  out["joint_order"] = order;
  const std::vector<int> named = model.NamedFrames();
  json frames = json::array();
  for (int f : named) frames.push_back(model.frames[static_cast<size_t>(f)].name);
  out["frames"] = frames;
  out["states"] = json::array();
  for (size_t s = 0; s < states["states"].size(); ++s) {
    json r;
    r["total_mass"] = Vector(result, 1)[0];
    r["com"] = Vector(result, 3);
    json bodies = json::object();
    for (const Body& b : model.bodies) {
      json pose;
      pose["position"] = Vector(result, 3);
      pose["quaternion"] = Vector(result, 4);
      bodies[b.name] = pose;
    }
    r["bodies"] = bodies;
    r["M"] = Matrix(result, nv, nv);
    r["h"] = Vector(result, nv);
    r["tau"] = Vector(result, nv);
    json jac = json::object();
    for (int f : named) jac[model.frames[static_cast<size_t>(f)].name] = Matrix(result, 6, nv);
    r["jacobians"] = jac;
    out["states"].push_back(r);
  }
  if (!result) {
    std::cerr << "wbc-codegen probe: the evaluator's output is short\n";
    return 1;
  }
  std::cout << out.dump(1) << "\n";
  return 0;
}

}  // namespace wbc::codegen
