// Generated vs generic vs MuJoCo, same robot, same state: RNEA, M(q),
// Jacobians of 4 frames, CoM with the centroidal momentum matrix. Prints a
// ratio table after Google Benchmark's own. Robot: WBC_ROBOT_HEADER /
// WBC_ROBOT_NAMESPACE / WBC_ROBOT_URDF (+ WBC_ROBOT_CONFIG).
//
//   model_benchmark_<robot>                 the benchmark
//   model_benchmark_<robot> --once rnea|crba  one call, for callgrind:
//     valgrind --tool=callgrind --toggle-collect='OnceRnea*' ... --once rnea
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <map>

#include "codegen/fixed/centroidal.hpp"
#include "codegen/fixed/crba.hpp"
#include "codegen/fixed/jacobian.hpp"
#include "codegen/fixed/rnea.hpp"
#include "codegen/generic/centroidal.hpp"
#include "codegen/generic/crba.hpp"
#include "codegen/generic/jacobian.hpp"
#include "codegen/generic/rnea.hpp"
#include "codegen/test/mujoco_urdf.hpp"
#include WBC_ROBOT_HEADER

namespace {

namespace gen = wbc::model;
namespace generic = wbc::codegen::generic;
using Model = wbc::robots::WBC_ROBOT_NAMESPACE::Model;

struct Fixture {
  wbc::codegen::RobotModel model;
  std::unique_ptr<wbc::codegen::Mujoco> mj;
  Eigen::VectorXd q, v, a;
  int frames[4];
  int mj_bodies[4];
  Eigen::Vector3d mj_points[4];
  Fixture() {
    const std::string config_path = WBC_ROBOT_CONFIG;
    wbc::codegen::RobotConfig config;
    if (!config_path.empty()) config = wbc::codegen::ParseRobotConfigFile(config_path);
    model = wbc::codegen::BuildRobotModel(wbc::codegen::ParseUrdfFile(WBC_ROBOT_URDF),
                                          config_path.empty() ? nullptr : &config);
    std::mt19937 rng(1);
    q = generic::RandomConfiguration(model, rng);
    v = generic::RandomVelocity(model, rng);
    a = generic::RandomVelocity(model, rng);
    const char* names[2][4] = {{"l_sole", "r_sole", "l_hand", "r_hand"}, {"l_foot", "r_foot", "l_hand", "r_hand"}};
    for (int k = 0; k < 4; ++k) {
      frames[k] = model.FindFrame(names[0][k]);
      if (frames[k] < 0) frames[k] = model.FindFrame(names[1][k]);
      if (frames[k] < 0) frames[k] = static_cast<int>(model.frames.size()) - 1 - k;
    }
    mj = wbc::codegen::LoadMujoco(wbc::codegen::UrdfForMujoco(WBC_ROBOT_URDF, model.bodies[0].name));
    // The same state in MuJoCo (mimic joints: MuJoCo sees them as free dofs,
    // set to their mimicked values).
    const Eigen::VectorXd qb = generic::BodyJointPositions(model, q);
    for (int k = 0; k < 3; ++k) mj->d->qpos[k] = q(k);
    mj->d->qpos[3] = q(6);
    for (int k = 0; k < 3; ++k) mj->d->qpos[4 + k] = q(3 + k);
    for (int b = 1; b < model.num_bodies(); ++b) {
      const int id = mj_name2id(mj->m, mjOBJ_JOINT, model.bodies[static_cast<size_t>(b)].joint_name.c_str());
      if (id >= 0) mj->d->qpos[mj->m->jnt_qposadr[id]] = qb(b);
    }
    for (int i = 0; i < mj->m->nv; ++i) {
      mj->d->qvel[i] = 0.5;
      mj->d->qacc[i] = 0.25;
    }
    for (int k = 0; k < 4; ++k) {
      const wbc::codegen::Frame& f = model.frames[static_cast<size_t>(frames[k])];
      mj_bodies[k] = mj_name2id(mj->m, mjOBJ_BODY, model.bodies[static_cast<size_t>(f.body)].name.c_str());
      mj_points[k] = f.X_BF.p;
    }
  }
};

Fixture& F() {
  static Fixture f;
  return f;
}

gen::Data<Model, double> g_data;
gen::ConfigVector<Model, double> g_q;
gen::TangentVector<Model, double> g_v, g_a, g_tau;
gen::MassMatrixType<Model, double> g_M;
gen::JacobianMatrix<Model, double> g_J, g_A;

void Load() {
  g_q = F().q;
  g_v = F().v;
  g_a = F().a;
}

void BM_Rnea_Generated(benchmark::State& s) {
  Load();
  for (auto _ : s) {
    gen::InverseDynamics(g_data, g_q, g_v, g_a, g_tau);
    benchmark::DoNotOptimize(g_tau.data());
  }
}
void BM_Rnea_Generic(benchmark::State& s) {
  for (auto _ : s) benchmark::DoNotOptimize(generic::InverseDynamics(F().model, F().q, F().v, F().a));
}
void BM_Rnea_Mujoco(benchmark::State& s) {
  const mjModel* m = F().mj->m;
  mjData* d = F().mj->d;
  std::vector<mjtNum> out(static_cast<size_t>(m->nv));
  for (auto _ : s) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
    mj_rne(m, d, 1, out.data());
    benchmark::DoNotOptimize(out.data());
  }
}

void BM_MassMatrix_Generated(benchmark::State& s) {
  Load();
  for (auto _ : s) {
    gen::MassMatrix(g_data, g_q, g_M);
    benchmark::DoNotOptimize(g_M.data());
  }
}
void BM_MassMatrix_Generic(benchmark::State& s) {
  for (auto _ : s) benchmark::DoNotOptimize(generic::MassMatrix(F().model, F().q));
}
void BM_MassMatrix_Mujoco(benchmark::State& s) {
  const mjModel* m = F().mj->m;
  mjData* d = F().mj->d;
  for (auto _ : s) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_crb(m, d);  // MuJoCo's M in its native sparse form (d->qM)
    benchmark::DoNotOptimize(d->qM);
  }
}

void BM_Jacobians4_Generated(benchmark::State& s) {
  Load();
  for (auto _ : s) {
    gen::ForwardKinematics(g_data, g_q);
    for (int k = 0; k < 4; ++k) {
      gen::FrameJacobian(g_data, F().frames[k], g_J);
      benchmark::DoNotOptimize(g_J.data());
    }
  }
}
void BM_Jacobians4_Generic(benchmark::State& s) {
  for (auto _ : s) {
    for (int k = 0; k < 4; ++k) benchmark::DoNotOptimize(generic::FrameJacobian(F().model, F().q, F().frames[k]));
  }
}
void BM_Jacobians4_Mujoco(benchmark::State& s) {
  const mjModel* m = F().mj->m;
  mjData* d = F().mj->d;
  std::vector<mjtNum> jp(static_cast<size_t>(3 * m->nv)), jr(static_cast<size_t>(3 * m->nv));
  for (auto _ : s) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    for (int k = 0; k < 4; ++k) {
      const int b = F().mj_bodies[k];
      mjtNum point[3];
      // The frame origin in the world, from the body pose.
      for (int r = 0; r < 3; ++r) {
        point[r] = d->xpos[3 * b + r];
        for (int c = 0; c < 3; ++c) point[r] += d->xmat[9 * b + 3 * r + c] * F().mj_points[k](c);
      }
      mj_jac(m, d, jp.data(), jr.data(), point, b);
      benchmark::DoNotOptimize(jp.data());
    }
  }
}

void BM_CentroidalCmm_Generated(benchmark::State& s) {
  Load();
  Eigen::Vector3d com;
  for (auto _ : s) {
    gen::CentroidalMomentumMatrix(g_data, g_q, g_A, com);
    benchmark::DoNotOptimize(g_A.data());
  }
}
void BM_CentroidalCmm_Generic(benchmark::State& s) {
  for (auto _ : s) {
    benchmark::DoNotOptimize(generic::CenterOfMass(F().model, F().q));
    benchmark::DoNotOptimize(generic::CentroidalMomentumMatrix(F().model, F().q));
  }
}
// MuJoCo has no centroidal momentum matrix: its nearest functions, the
// subtree CoM (mj_comPos) and the CoM Jacobian (mj_jacSubtreeCom), which is
// A's top half over the mass.
void BM_CentroidalCmm_Mujoco(benchmark::State& s) {
  const mjModel* m = F().mj->m;
  mjData* d = F().mj->d;
  std::vector<mjtNum> jp(static_cast<size_t>(3 * m->nv));
  for (auto _ : s) {
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_jacSubtreeCom(m, d, jp.data(), 1);
    benchmark::DoNotOptimize(jp.data());
  }
}

BENCHMARK(BM_Rnea_Generated);
BENCHMARK(BM_Rnea_Generic);
BENCHMARK(BM_Rnea_Mujoco);
BENCHMARK(BM_MassMatrix_Generated);
BENCHMARK(BM_MassMatrix_Generic);
BENCHMARK(BM_MassMatrix_Mujoco);
BENCHMARK(BM_Jacobians4_Generated);
BENCHMARK(BM_Jacobians4_Generic);
BENCHMARK(BM_Jacobians4_Mujoco);
BENCHMARK(BM_CentroidalCmm_Generated);
BENCHMARK(BM_CentroidalCmm_Generic);
BENCHMARK(BM_CentroidalCmm_Mujoco);

// Keeps each run's CPU time per iteration for the ratio table.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> ns;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) ns[r.benchmark_name()] = r.GetAdjustedCPUTime();
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

__attribute__((noinline)) void OnceRnea() { gen::InverseDynamics(g_data, g_q, g_v, g_a, g_tau); }
__attribute__((noinline)) void OnceCrba() { gen::MassMatrix(g_data, g_q, g_M); }

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--once") == 0) {
    Load();
    if (std::strcmp(argv[2], "rnea") == 0) OnceRnea();
    if (std::strcmp(argv[2], "crba") == 0) OnceCrba();
    std::printf("%g %g\n", g_tau(0), g_M(0, 0));
    return 0;
  }
  benchmark::Initialize(&argc, argv);
  F();
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  auto t = [&](const std::string& n) { return reporter.ns.count(n) ? reporter.ns[n] : 0.0; };
  std::printf("\n%s (nv = %d): CPU time per call, ns, and ratios\n", Model::kRobotName, Model::kNv);
  std::printf("%-16s %12s %12s %12s %16s %16s\n", "quantity", "generated", "generic", "MuJoCo",
              "MuJoCo/generated", "generic/generated");
  for (const char* q : {"Rnea", "MassMatrix", "Jacobians4", "CentroidalCmm"}) {
    const double g = t(std::string("BM_") + q + "_Generated");
    const double r = t(std::string("BM_") + q + "_Generic");
    const double m = t(std::string("BM_") + q + "_Mujoco");
    std::printf("%-16s %12.1f %12.1f %12.1f %16.2f %16.2f\n", q, g, r, m, g > 0 ? m / g : 0.0,
                g > 0 ? r / g : 0.0);
  }
  std::printf("M(q) / RNEA, generated: %.2f\n", t("BM_MassMatrix_Generated") / t("BM_Rnea_Generated"));
  benchmark::Shutdown();
  return 0;
}
