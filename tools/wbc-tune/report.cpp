#include "tools/wbc-tune/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>

#include <pagmo/utils/multi_objective.hpp>

#include "tools/wbc-tune/controller_template.hpp"

namespace wbc::tune {
namespace {

std::string G17(double v) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  return buf;
}

}  // namespace

void WriteFrontCsv(const std::string& path, const TuningSpec& spec, const ControllerTemplate& controller,
                   const TuningState& state, const std::vector<size_t>& front) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << "k,generation";
  for (const Objective& o : spec.objectives) out << "," << o.name;
  for (size_t i = 0; i < controller.Dimension(); ++i) out << "," << controller.ParameterAt(i).path;
  out << "\n";
  for (size_t k = 0; k < front.size(); ++k) {
    const Individual& ind = state.population[front[k]];
    out << k << "," << state.generation;
    for (double v : ind.f) out << "," << G17(v);
    for (size_t i = 0; i < ind.x.size(); ++i) {
      const double v = controller.NaturalValue(i, ind.x[i]);
      out << "," << (controller.ParameterAt(i).kind == ParameterKind::kLevel && v < 0 ? std::string("off") : G17(v));
    }
    out << "\n";
  }
}

void WriteFrontSvg(const std::string& path, const TuningSpec& spec, const TuningState& state,
                   const std::vector<size_t>& front) {
  const double W = 640, H = 480, L = 80, R = 20, T = 30, B = 60;
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  auto include = [&](const std::vector<double>& f) {
    if (f.size() < 2 || f[0] >= 1e5 || f[1] >= 1e5) return;  // failed evaluations stay off the axes
    x0 = std::min(x0, f[0]);
    x1 = std::max(x1, f[0]);
    y0 = std::min(y0, f[1]);
    y1 = std::max(y1, f[1]);
  };
  for (const Individual& ind : state.population) include(ind.f);
  include(state.default_f);
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (x1 - x0 < 1e-12) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 < 1e-12) y0 -= 0.5, y1 += 0.5;
  const double px = 0.05 * (x1 - x0), py = 0.05 * (y1 - y0);
  x0 -= px, x1 += px, y0 -= py, y1 += py;
  auto X = [&](double v) { return L + (v - x0) / (x1 - x0) * (W - L - R); };
  auto Y = [&](double v) { return H - B - (v - y0) / (y1 - y0) * (H - T - B); };
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  char buf[256];
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  out << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  std::snprintf(buf, sizeof(buf), "<rect x=\"%g\" y=\"%g\" width=\"%g\" height=\"%g\" fill=\"none\" stroke=\"black\"/>\n", L, T,
                W - L - R, H - T - B);
  out << buf;
  for (int k = 0; k <= 4; ++k) {
    const double vx = x0 + (x1 - x0) * k / 4.0, vy = y0 + (y1 - y0) * k / 4.0;
    std::snprintf(buf, sizeof(buf), "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">%.4g</text>\n", X(vx), H - B + 18, vx);
    out << buf;
    std::snprintf(buf, sizeof(buf), "<text x=\"%g\" y=\"%g\" text-anchor=\"end\">%.4g</text>\n", L - 6, Y(vy) + 4, vy);
    out << buf;
  }
  const std::string xn = spec.objectives[0].name, yn = spec.objectives.size() > 1 ? spec.objectives[1].name : "";
  std::snprintf(buf, sizeof(buf), "<text x=\"%g\" y=\"%g\" text-anchor=\"middle\">%s</text>\n", (L + W - R) / 2, H - 20, xn.c_str());
  out << buf;
  std::snprintf(buf, sizeof(buf), "<text x=\"20\" y=\"%g\" text-anchor=\"middle\" transform=\"rotate(-90 20 %g)\">%s</text>\n",
                (T + H - B) / 2, (T + H - B) / 2, yn.c_str());
  out << buf;
  std::snprintf(buf, sizeof(buf),
                "<text x=\"%g\" y=\"20\">generation %d: population (grey), Pareto front (red), starting configuration (blue)</text>\n",
                L, state.generation);
  out << buf;
  for (const Individual& ind : state.population) {
    if (ind.f[0] >= 1e5 || ind.f[1] >= 1e5) continue;
    std::snprintf(buf, sizeof(buf), "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"3\" fill=\"#999\"/>\n", X(ind.f[0]), Y(ind.f[1]));
    out << buf;
  }
  std::string points;
  for (size_t i : front) {
    const auto& f = state.population[i].f;
    if (f[0] >= 1e5 || f[1] >= 1e5) continue;
    std::snprintf(buf, sizeof(buf), "%.2f,%.2f ", X(f[0]), Y(f[1]));
    points += buf;
  }
  out << "<polyline points=\"" << points << "\" fill=\"none\" stroke=\"#c00\"/>\n";
  for (size_t i : front) {
    const auto& f = state.population[i].f;
    if (f[0] >= 1e5 || f[1] >= 1e5) continue;
    std::snprintf(buf, sizeof(buf), "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"4.5\" fill=\"#c00\"/>\n", X(f[0]), Y(f[1]));
    out << buf;
  }
  if (state.default_f.size() >= 2 && state.default_f[0] < 1e5 && state.default_f[1] < 1e5) {
    std::snprintf(buf, sizeof(buf), "<rect x=\"%.2f\" y=\"%.2f\" width=\"9\" height=\"9\" fill=\"none\" stroke=\"#00c\" stroke-width=\"2\"/>\n",
                  X(state.default_f[0]) - 4.5, Y(state.default_f[1]) - 4.5);
    out << buf;
  }
  out << "</svg>\n";
}

size_t ChooseCompromise(const TuningState& state, const std::vector<size_t>& front) {
  const size_t nobj = state.population.front().f.size();
  std::vector<double> scale(nobj, 1.0);
  for (size_t o = 0; o < nobj; ++o) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (size_t i : front) {
      lo = std::min(lo, state.population[i].f[o]);
      hi = std::max(hi, state.population[i].f[o]);
    }
    if (state.default_f.size() == nobj && std::fabs(state.default_f[o]) > 1e-12) {
      scale[o] = std::fabs(state.default_f[o]);
    } else if (hi - lo > 1e-12) {
      scale[o] = hi - lo;
    }
  }
  // Prefer the members that dominate the starting configuration (there is
  // one whenever the tuner improved on it in every objective at once).
  std::vector<size_t> candidates;
  if (state.default_f.size() == nobj) {
    for (size_t i : front) {
      if (pagmo::pareto_dominance(state.population[i].f, state.default_f)) candidates.push_back(i);
    }
  }
  if (candidates.empty()) candidates = front;
  size_t best = candidates.front();
  double best_score = std::numeric_limits<double>::infinity();
  for (size_t i : candidates) {
    double s = 0.0;
    for (size_t o = 0; o < nobj; ++o) s += state.population[i].f[o] / scale[o];
    if (s < best_score) best_score = s, best = i;
  }
  return best;
}

std::string VerdictAgainstDefault(const std::vector<double>& f_tuned, const std::vector<double>& f_default) {
  if (f_tuned == f_default) return "scores the same as the default on every objective";
  if (pagmo::pareto_dominance(f_tuned, f_default)) return "dominates the default (no objective worse, one better)";
  if (pagmo::pareto_dominance(f_default, f_tuned)) return "is dominated by the default";
  return "trades one objective against another with the default";
}

}  // namespace wbc::tune
