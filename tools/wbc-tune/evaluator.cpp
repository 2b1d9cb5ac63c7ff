#include "tools/wbc-tune/evaluator.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>

namespace wbc::tune {
namespace {

bool WriteAll(int fd, const void* data, size_t bytes) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t w = ::write(fd, p, bytes);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    bytes -= static_cast<size_t>(w);
  }
  return true;
}

bool ReadAll(int fd, void* data, size_t bytes) {
  char* p = static_cast<char*>(data);
  while (bytes > 0) {
    const ssize_t r = ::read(fd, p, bytes);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    p += r;
    bytes -= static_cast<size_t>(r);
  }
  return true;
}

}  // namespace

std::vector<std::vector<double>> ForkMap(int jobs, size_t n, size_t result_size,
                                         const std::function<std::vector<double>(size_t)>& fn) {
  std::vector<std::vector<double>> results(n, std::vector<double>(result_size, std::numeric_limits<double>::quiet_NaN()));
  struct Child {
    size_t index;
    int fd;
  };
  std::map<pid_t, Child> running;
  size_t next = 0;
  std::fflush(nullptr);  // the children must not flush the parent's buffers again
  auto reap_one = [&]() {
    int status = 0;
    pid_t pid;
    do {
      pid = ::waitpid(-1, &status, 0);
    } while (pid < 0 && errno == EINTR);
    if (pid < 0) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
    const auto it = running.find(pid);
    if (it == running.end()) return;  // not one of ours
    std::vector<double> r(result_size);
    const bool ok = ReadAll(it->second.fd, r.data(), r.size() * sizeof(double));
    ::close(it->second.fd);
    if (ok && WIFEXITED(status) && WEXITSTATUS(status) == 0) {
      results[it->second.index] = r;
    } else {
      std::fprintf(stderr, "wbc-tune: evaluation %zu failed (%s %d); it scores as failed\n", it->second.index,
                   WIFSIGNALED(status) ? "signal" : "exit", WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status));
    }
    running.erase(it);
  };
  while (next < n || !running.empty()) {
    while (next < n && static_cast<int>(running.size()) < std::max(jobs, 1)) {
      int fds[2];
      if (::pipe(fds) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
      const pid_t pid = ::fork();
      if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
      if (pid == 0) {
        // The child: the parent handles Ctrl-C (it finishes the generation).
        std::signal(SIGINT, SIG_IGN);
        ::close(fds[0]);
        int code = 0;
        try {
          std::vector<double> r = fn(next);
          r.resize(result_size, std::numeric_limits<double>::quiet_NaN());
          if (!WriteAll(fds[1], r.data(), r.size() * sizeof(double))) code = 3;
        } catch (const std::exception& e) {
          std::fprintf(stderr, "wbc-tune: evaluation %zu: %s\n", next, e.what());
          code = 2;
        }
        std::fflush(stderr);
        ::close(fds[1]);
        ::_exit(code);
      }
      ::close(fds[1]);
      running[pid] = Child{next, fds[0]};
      ++next;
    }
    reap_one();
  }
  return results;
}

Evaluator::Evaluator(const TuningSpec& spec, const ControllerTemplate& controller, const RobotContext& robot,
                     std::string scratch_dir, int jobs)
    : spec_(spec), controller_(controller), robot_(robot), scratch_dir_(std::move(scratch_dir)), jobs_(jobs) {
  std::filesystem::create_directories(scratch_dir_);
}

std::vector<double> Evaluator::BatchMetrics(const std::vector<double>& flat_x, ScenarioSet set) const {
  const size_t dim = Dimension();
  const size_t n = dim > 0 ? flat_x.size() / dim : 0;
  const std::vector<ScenarioRun>& runs = Runs(set);
  const size_t per_x = runs.size() * kNumMetrics;
  const auto results = ForkMap(jobs_, n, per_x, [&](size_t i) {
    const std::vector<double> x(flat_x.begin() + static_cast<long>(i * dim), flat_x.begin() + static_cast<long>((i + 1) * dim));
    const std::string path = scratch_dir_ + "/candidate_" + std::to_string(::getpid()) + ".yaml";
    {
      std::ofstream f(path);
      if (!f) throw std::runtime_error(path + ": cannot write");
      f << controller_.Emit(x);
    }
    std::vector<double> out;
    for (const ScenarioRun& run : runs) {
      const Metrics m = RunScenario(robot_, run, path);
      out.insert(out.end(), m.begin(), m.end());
    }
    std::filesystem::remove(path);
    return out;
  });
  std::vector<double> flat;
  flat.reserve(n * per_x);
  for (const auto& r : results) flat.insert(flat.end(), r.begin(), r.end());
  return flat;
}

double Evaluator::ObjectiveOfRun(size_t o, const double* run_metrics) const {
  double v = 0.0;
  for (const auto& [metric, coefficient] : spec_.objectives[o].terms) v += coefficient * run_metrics[metric];
  return v;
}

std::vector<double> Evaluator::Objectives(const double* metrics, ScenarioSet set) const {
  const size_t runs = Runs(set).size();
  std::vector<double> f(spec_.objectives.size(), 0.0);
  for (size_t r = 0; r < runs; ++r) {
    for (int k = 0; k < kNumMetrics; ++k) {
      if (!std::isfinite(metrics[r * kNumMetrics + static_cast<size_t>(k)])) return std::vector<double>(f.size(), kFailedScore);
    }
    for (size_t o = 0; o < f.size(); ++o) f[o] += ObjectiveOfRun(o, metrics + r * kNumMetrics) / static_cast<double>(runs);
  }
  return f;
}

}  // namespace wbc::tune
