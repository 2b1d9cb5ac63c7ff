// summary.json, the one-screen summary, and the SVG plots (written by hand:
// polylines on a grid, no plotting library).
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "host_sim/simulation.hpp"

namespace wbc::sim {

namespace {

nlohmann::json Records(const std::vector<FaultRecord>& records) {
  nlohmann::json out = nlohmann::json::array();
  for (const FaultRecord& r : records) out.push_back({{"what", r.what}, {"subject", r.subject}, {"time_s", r.time_s}});
  return out;
}

struct Axis {
  double lo, hi;
  double Map(double v, double px0, double px1) const { return px0 + (v - lo) / (hi - lo) * (px1 - px0); }
};

Axis Range(std::vector<double> values, double min_span) {
  if (values.empty()) return {-1, 1};
  const auto [mn, mx] = std::minmax_element(values.begin(), values.end());
  double lo = *mn, hi = *mx;
  if (hi - lo < min_span) {
    const double c = 0.5 * (hi + lo);
    lo = c - min_span / 2;
    hi = c + min_span / 2;
  }
  const double pad = 0.05 * (hi - lo);
  return {lo - pad, hi + pad};
}

struct Series {
  std::string name, colour;
  std::vector<double> x, y;
};

std::string Polyline(const Series& s, const Axis& ax, const Axis& ay, double x0, double x1, double y0, double y1) {
  std::ostringstream o;
  o << "<polyline fill=\"none\" stroke=\"" << s.colour << "\" stroke-width=\"1.5\" points=\"";
  for (size_t i = 0; i < s.x.size(); ++i) {
    o << ax.Map(s.x[i], x0, x1) << "," << ay.Map(s.y[i], y1, y0) << " ";
  }
  o << "\"/>\n";
  return o.str();
}

void Frame(std::ostringstream& o, double x0, double y0, double x1, double y1, const Axis& ax, const Axis& ay,
           const std::string& xlabel, const std::string& ylabel, const std::string& title) {
  o << "<rect x=\"" << x0 << "\" y=\"" << y0 << "\" width=\"" << x1 - x0 << "\" height=\"" << y1 - y0
    << "\" fill=\"white\" stroke=\"black\"/>\n";
  for (int k = 0; k <= 4; ++k) {
    const double vx = ax.lo + (ax.hi - ax.lo) * k / 4, vy = ay.lo + (ay.hi - ay.lo) * k / 4;
    const double px = ax.Map(vx, x0, x1), py = ay.Map(vy, y1, y0);
    o << "<line x1=\"" << px << "\" y1=\"" << y0 << "\" x2=\"" << px << "\" y2=\"" << y1
      << "\" stroke=\"#ddd\"/>\n<text x=\"" << px << "\" y=\"" << y1 + 14 << "\" font-size=\"10\" text-anchor=\"middle\">"
      << std::round(vx * 1000) / 1000 << "</text>\n";
    o << "<line x1=\"" << x0 << "\" y1=\"" << py << "\" x2=\"" << x1 << "\" y2=\"" << py
      << "\" stroke=\"#ddd\"/>\n<text x=\"" << x0 - 4 << "\" y=\"" << py + 3 << "\" font-size=\"10\" text-anchor=\"end\">"
      << std::round(vy * 1000) / 1000 << "</text>\n";
  }
  o << "<text x=\"" << (x0 + x1) / 2 << "\" y=\"" << y1 + 30 << "\" font-size=\"12\" text-anchor=\"middle\">" << xlabel
    << "</text>\n<text x=\"" << x0 - 48 << "\" y=\"" << (y0 + y1) / 2 << "\" font-size=\"12\" text-anchor=\"middle\" "
    << "transform=\"rotate(-90 " << x0 - 48 << " " << (y0 + y1) / 2 << ")\">" << ylabel << "</text>\n"
    << "<text x=\"" << (x0 + x1) / 2 << "\" y=\"" << y0 - 8 << "\" font-size=\"13\" text-anchor=\"middle\">" << title
    << "</text>\n";
}

void Legend(std::ostringstream& o, const std::vector<Series>& series, double x, double y) {
  for (size_t i = 0; i < series.size(); ++i) {
    const double yy = y + 14.0 * static_cast<double>(i);
    o << "<line x1=\"" << x << "\" y1=\"" << yy << "\" x2=\"" << x + 18 << "\" y2=\"" << yy << "\" stroke=\""
      << series[i].colour << "\" stroke-width=\"2\"/><text x=\"" << x + 22 << "\" y=\"" << yy + 4
      << "\" font-size=\"11\">" << series[i].name << "</text>\n";
  }
}

}  // namespace

void WriteSummaryJson(const std::string& path, const SimulationSummary& s) {
  nlohmann::json j;
  j["scenario"] = s.scenario;
  j["placeholder"] = s.placeholder;
  if (s.placeholder) j["placeholder_reason"] = s.placeholder_reason;
  j["controller"] = s.controller;
  j["duration_s"] = s.duration_s;
  j["simulated_s"] = s.simulated_s;
  j["fell"] = s.fell;
  j["fall_time_s"] = s.fell ? nlohmann::json(s.fall_time_s) : nlohmann::json(nullptr);
  if (s.fell) j["fall_reason"] = s.fall_reason;
  j["com_error_m"] = {{"max", s.com_error_max_m}, {"rms", s.com_error_rms_m}, {"reference", "CoM xy at t = 0.5 s"}};
  j["cop_error_m"] = {{"max", s.cop_error_max_m}, {"rms", s.cop_error_rms_m}, {"reference", "CoM xy"}};
  j["dcm_error_m"] = {{"max", s.dcm_error_max_m}, {"rms", s.dcm_error_rms_m}, {"reference", "CoM xy at t = 0.5 s"}};
  if (s.controller_statistics.empty()) {
    j["qp"] = nullptr;  // the interim controller solves no QP
  } else {
    nlohmann::json qp = nlohmann::json::object();
    for (const auto& [name, value] : s.controller_statistics) qp[name] = value;
    j["qp"] = qp;
  }
  if (!s.teleop_statistics.empty()) {
    nlohmann::json teleop = nlohmann::json::object();
    for (const auto& [name, value] : s.teleop_statistics) teleop[name] = value;
    j["teleop"] = teleop;
  }
  j["base_height_min_m"] = s.base_height_min_m;
  j["cop_margin_min_m"] = s.cop_margin_min_m;
  j["cop_tracking_error_m"] = {{"max", s.cop_tracking_error_max_m}, {"rms", s.cop_tracking_error_rms_m},
                               {"p95", s.cop_tracking_error_p95_m}, {"p99", s.cop_tracking_error_p99_m},
                               {"reference", "the controller's commanded CoP, both relative to the middle of the soles"}};
  j["feet_travel_m"] = {s.feet_travel_m[0], s.feet_travel_m[1]};
  j["heading_change_deg"] = s.heading_change_rad * 180.0 / M_PI;
  nlohmann::json buses = nlohmann::json::object();
  for (size_t b = 0; b < s.bus_names.size(); ++b) buses[s.bus_names[b]] = s.bus_load[b];
  j["bus_load"] = buses;
  j["frames_on_bus"] = s.frames_on_bus;
  j["central_cycles"] = s.central_cycles;
  j["deadline_misses"] = {{"central_compute", s.central_deadline_misses},
                           {"bus_commands", s.command_deadline_misses},
                           {"joint_replies", s.reply_deadline_misses}};
  j["frames_rejected"] = {{"central_states", s.states_rejected_central}, {"board_commands", s.commands_rejected_boards}};
  nlohmann::json sensor_reasons = nlohmann::json::object();
  for (const auto& [reason, n] : s.sensor_rejections) sensor_reasons[reason] = n;
  j["sensor_frames"] = {{"accepted_central", s.sensor_frames_accepted_central},
                        {"rejected_central", s.sensor_frames_rejected_central},
                        {"rejected_by_reason", sensor_reasons}};
  j["controller_log_columns_dropped"] = s.controller_log_columns_dropped;
  j["send_failures"] = s.send_failures;
  j["board_command_timeouts"] = s.board_timeouts;
  j["faults_injected"] = Records(s.injected);
  j["faults_detected"] = Records(s.detected);
  std::ofstream(path) << j.dump(2) << "\n";
}

void PrintSummary(std::FILE* out, const SimulationSummary& s) {
  std::fprintf(out, "wbc-sim: scenario %s, %.2f s simulated, controller %s\n", s.scenario.c_str(), s.simulated_s,
               s.controller.c_str());
  for (const auto& [name, value] : s.controller_statistics) std::fprintf(out, "  %s: %g\n", name.c_str(), value);
  for (const auto& [name, value] : s.teleop_statistics) std::fprintf(out, "  teleop %s: %g\n", name.c_str(), value);
  if (s.placeholder) std::fprintf(out, "  PLACEHOLDER scenario: %s\n", s.placeholder_reason.c_str());
  if (s.fell) {
    std::fprintf(out, "  FELL at %.3f s (%s)\n", s.fall_time_s, s.fall_reason.c_str());
  } else {
    std::fprintf(out, "  stood: did not fall (lowest pelvis height %.3f m)\n", s.base_height_min_m);
  }
  std::fprintf(out, "  CoM error (xy, vs t=0.5 s): max %.4f m, rms %.4f m; DCM: max %.4f m, rms %.4f m; "
               "CoP-CoM: max %.4f m, rms %.4f m\n",
               s.com_error_max_m, s.com_error_rms_m, s.dcm_error_max_m, s.dcm_error_rms_m, s.cop_error_max_m,
               s.cop_error_rms_m);
  std::fprintf(out, "  CoP margin to the support polygon: min %.4f m; CoP tracking (commanded vs measured): max %.4f m, "
               "rms %.4f m, p99 %.4f m; feet moved (%.3f, %.3f) m, heading %+.1f deg\n",
               s.cop_margin_min_m, s.cop_tracking_error_max_m, s.cop_tracking_error_rms_m,
               s.cop_tracking_error_p99_m, s.feet_travel_m[0],
               s.feet_travel_m[1], s.heading_change_rad * 180.0 / M_PI);
  std::fprintf(out, "  bus load:");
  for (size_t b = 0; b < s.bus_names.size(); ++b) std::fprintf(out, " %s %.0f%%", s.bus_names[b].c_str(), 100 * s.bus_load[b]);
  std::fprintf(out, "\n  central cycles %llu, deadline misses: compute %llu, bus commands %llu, joint replies %llu; "
               "frames rejected: central %llu, boards %llu; send failures %llu; board timeouts %llu\n",
               static_cast<unsigned long long>(s.central_cycles), static_cast<unsigned long long>(s.central_deadline_misses),
               static_cast<unsigned long long>(s.command_deadline_misses),
               static_cast<unsigned long long>(s.reply_deadline_misses),
               static_cast<unsigned long long>(s.states_rejected_central),
               static_cast<unsigned long long>(s.commands_rejected_boards), static_cast<unsigned long long>(s.send_failures),
               static_cast<unsigned long long>(s.board_timeouts));
  if (s.sensor_frames_accepted_central + s.sensor_frames_rejected_central > 0) {
    std::fprintf(out, "  sensor frames (IMU, F/T over CAN): accepted %llu, rejected %llu",
                 static_cast<unsigned long long>(s.sensor_frames_accepted_central),
                 static_cast<unsigned long long>(s.sensor_frames_rejected_central));
    for (const auto& [reason, n] : s.sensor_rejections) {
      std::fprintf(out, " %s %llu", reason.c_str(), static_cast<unsigned long long>(n));
    }
    std::fprintf(out, "\n");
  }
  std::fprintf(out, "  faults injected: %zu", s.injected.size());
  for (const FaultRecord& r : s.injected) std::fprintf(out, " [%s %s @%.3f s]", r.what.c_str(), r.subject.c_str(), r.time_s);
  std::fprintf(out, "\n  faults detected: %zu", s.detected.size());
  size_t shown = 0;
  for (const FaultRecord& r : s.detected) {
    if (++shown > 8) {
      std::fprintf(out, " ... (summary.json has all)");
      break;
    }
    std::fprintf(out, " [%s %s @%.3f s]", r.what.c_str(), r.subject.c_str(), r.time_s);
  }
  std::fprintf(out, "\n");
}

void WritePlots(const std::string& dir, const std::vector<TracePoint>& trace, double foot_length_m,
                double foot_width_m) {
  // 1. CoM and CoP against time (x: fore-aft, y: lateral), as in Hopkins et al. 2015's figures.
  {
    std::ostringstream o;
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"760\" height=\"560\" font-family=\"sans-serif\">\n"
      << "<rect width=\"760\" height=\"560\" fill=\"white\"/>\n";
    for (int axis = 0; axis < 2; ++axis) {
      Series com{"CoM", "#1f77b4", {}, {}}, cop{"CoP", "#d62728", {}, {}}, dcm{"DCM", "#2ca02c", {}, {}};
      std::vector<double> ys, ts;
      for (const TracePoint& p : trace) {
        com.x.push_back(p.t);
        com.y.push_back(p.com[axis]);
        dcm.x.push_back(p.t);
        dcm.y.push_back(p.dcm[axis]);
        ys.push_back(p.dcm[axis]);
        ts.push_back(p.t);
        ys.push_back(p.com[axis]);
        if (p.cop_valid) {
          cop.x.push_back(p.t);
          cop.y.push_back(p.cop[axis]);
          ys.push_back(p.cop[axis]);
        }
      }
      const Axis at = Range(ts, 1e-3), ay = Range(ys, 0.02);
      const double y0 = 40.0 + 260.0 * axis, y1 = y0 + 200.0;
      Frame(o, 80, y0, 720, y1, at, ay, "time (s)", axis == 0 ? "x (m)" : "y (m)",
            axis == 0 ? "CoM, DCM and CoP, fore-aft" : "CoM, DCM and CoP, lateral");
      o << Polyline(cop, at, ay, 80, 720, y0, y1) << Polyline(dcm, at, ay, 80, 720, y0, y1)
        << Polyline(com, at, ay, 80, 720, y0, y1);
      Legend(o, {com, dcm, cop}, 640, y0 + 14);
    }
    o << "</svg>\n";
    std::ofstream(dir + "/com_cop.svg") << o.str();
  }
  // 2. Top view: the feet (first and last pose), the CoM and CoP paths.
  {
    std::ostringstream o;
    Series com{"CoM", "#1f77b4", {}, {}}, cop{"CoP", "#d62728", {}, {}};
    std::vector<double> xs, ys;
    for (const TracePoint& p : trace) {
      com.x.push_back(p.com.y());
      com.y.push_back(p.com.x());
      if (p.cop_valid) {
        cop.x.push_back(p.cop.y());
        cop.y.push_back(p.cop.x());
      }
      for (const Eigen::Vector3d* f : {&p.l_foot, &p.r_foot}) {
        xs.push_back(f->y() - foot_width_m);
        xs.push_back(f->y() + foot_width_m);
        ys.push_back(f->x() - foot_length_m);
        ys.push_back(f->x() + foot_length_m);
      }
    }
    // Equal scales: lateral y to the left as seen from above (x forward is up).
    Axis ax = Range(xs, 0.4), ay = Range(ys, 0.4);
    const double span = std::max(ax.hi - ax.lo, ay.hi - ay.lo);
    ax = {0.5 * (ax.lo + ax.hi) - span / 2, 0.5 * (ax.lo + ax.hi) + span / 2};
    ay = {0.5 * (ay.lo + ay.hi) - span / 2, 0.5 * (ay.lo + ay.hi) + span / 2};
    const Axis ax_flipped{ax.hi, ax.lo};
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"600\" height=\"620\" font-family=\"sans-serif\">\n"
      << "<rect width=\"600\" height=\"620\" fill=\"white\"/>\n";
    Frame(o, 80, 40, 560, 520, ax_flipped, ay, "y (m), left is left", "x (m), forward", "Feet, CoM and CoP from above");
    if (!trace.empty()) {
      for (const TracePoint* p : {&trace.front(), &trace.back()}) {
        for (const Eigen::Vector3d* f : {&p->l_foot, &p->r_foot}) {
          const double px0 = ax_flipped.Map(f->y() + foot_width_m / 2, 80, 560);
          const double px1 = ax_flipped.Map(f->y() - foot_width_m / 2, 80, 560);
          const double py0 = ay.Map(f->x() + foot_length_m / 2, 520, 40);
          const double py1 = ay.Map(f->x() - foot_length_m / 2, 520, 40);
          o << "<rect x=\"" << std::min(px0, px1) << "\" y=\"" << std::min(py0, py1) << "\" width=\""
            << std::fabs(px1 - px0) << "\" height=\"" << std::fabs(py1 - py0)
            << "\" fill=\"none\" stroke=\"#555\" stroke-dasharray=\"4 2\"/>\n";
        }
      }
    }
    o << Polyline(cop, ax_flipped, ay, 80, 560, 40, 520) << Polyline(com, ax_flipped, ay, 80, 560, 40, 520);
    Legend(o, {com, cop}, 470, 60);
    o << "</svg>\n";
    std::ofstream(dir + "/footprint.svg") << o.str();
  }
}

namespace {

/// The value named `name` of a trace point's controller row (NaN when absent).
double Traced(const TracePoint& p, const char* name) {
  for (const auto& [k, v] : p.controller) {
    if (k == name) return v;
  }
  return std::nan("");
}

/// Time plots of named series, one panel per entry of `panels`.
void WriteTimePlot(const std::string& path, const std::vector<TracePoint>& trace,
                   const std::vector<std::pair<std::string, std::vector<Series>>>& panels, const char* ylabel) {
  std::ostringstream o;
  const double height = 40.0 + 260.0 * static_cast<double>(panels.size());
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"760\" height=\"" << height
    << "\" font-family=\"sans-serif\">\n<rect width=\"760\" height=\"" << height << "\" fill=\"white\"/>\n";
  std::vector<double> ts;
  for (const TracePoint& p : trace) ts.push_back(p.t);
  const Axis at = Range(ts, 1e-3);
  for (size_t k = 0; k < panels.size(); ++k) {
    std::vector<double> ys;
    for (const Series& s : panels[k].second) ys.insert(ys.end(), s.y.begin(), s.y.end());
    const Axis ay = Range(ys, 0.02);
    const double y0 = 40.0 + 260.0 * static_cast<double>(k), y1 = y0 + 200.0;
    Frame(o, 80, y0, 720, y1, at, ay, "time (s)", ylabel, panels[k].first);
    for (const Series& s : panels[k].second) o << Polyline(s, at, ay, 80, 720, y0, y1);
    Legend(o, panels[k].second, 600, y0 + 14);
  }
  o << "</svg>\n";
  std::ofstream(path) << o.str();
}

/// A series of the finite samples of f(p).
template <class F>
Series Sampled(const std::string& name, const std::string& colour, const std::vector<TracePoint>& trace, F f) {
  Series s{name, colour, {}, {}};
  for (const TracePoint& p : trace) {
    const double v = f(p);
    if (!std::isfinite(v)) continue;
    s.x.push_back(p.t);
    s.y.push_back(v);
  }
  return s;
}

}  // namespace

void WriteControllerPlots(const std::string& dir, const std::vector<TracePoint>& trace) {
  // Side view: the CoM and both soles, x against z (the papers' XZ plots).
  {
    std::ostringstream o;
    Series com{"CoM", "#1f77b4", {}, {}}, left{"left sole", "#2ca02c", {}, {}}, right{"right sole", "#d62728", {}, {}};
    std::vector<double> xs, zs;
    for (const TracePoint& p : trace) {
      com.x.push_back(p.com.x());
      com.y.push_back(p.com.z());
      left.x.push_back(p.l_foot.x());
      left.y.push_back(p.l_foot.z());
      right.x.push_back(p.r_foot.x());
      right.y.push_back(p.r_foot.z());
      xs.insert(xs.end(), {p.com.x(), p.l_foot.x(), p.r_foot.x()});
      zs.insert(zs.end(), {p.com.z(), p.l_foot.z(), p.r_foot.z()});
    }
    const Axis ax = Range(xs, 0.2), az = Range(zs, 0.2);
    o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"760\" height=\"420\" font-family=\"sans-serif\">\n"
      << "<rect width=\"760\" height=\"420\" fill=\"white\"/>\n";
    Frame(o, 80, 40, 720, 360, ax, az, "x (m), forward", "z (m)", "CoM and soles from the side");
    o << Polyline(left, ax, az, 80, 720, 40, 360) << Polyline(right, ax, az, 80, 720, 40, 360)
      << Polyline(com, ax, az, 80, 720, 40, 360);
    Legend(o, {com, left, right}, 600, 60);
    o << "</svg>\n";
    std::ofstream(dir + "/com_feet_xz.svg") << o.str();
  }
  if (trace.empty() || trace.front().controller.empty()) return;
  // DCM and VRP, reference against the controller's estimate / desired value
  // (controller frame: the estimator's world).
  std::vector<std::pair<std::string, std::vector<Series>>> panels;
  for (int axis = 0; axis < 2; ++axis) {
    const std::string a = axis == 0 ? "x" : "y";
    const std::string xi_ref = "xi_ref_" + a, xi = "xi_" + a, vrp_ref = "vrp_ref_" + a, vrp = "vrp_" + a;
    panels.push_back({std::string("DCM and VRP, ") + (axis == 0 ? "fore-aft" : "lateral"),
                      {Sampled("DCM reference", "#2ca02c", trace, [&](const TracePoint& p) { return Traced(p, xi_ref.c_str()); }),
                       Sampled("DCM estimate", "#1f77b4", trace, [&](const TracePoint& p) { return Traced(p, xi.c_str()); }),
                       Sampled("VRP reference", "#ff7f0e", trace, [&](const TracePoint& p) { return Traced(p, vrp_ref.c_str()); }),
                       Sampled("VRP desired", "#d62728", trace, [&](const TracePoint& p) { return Traced(p, vrp.c_str()); })}});
  }
  WriteTimePlot(dir + "/dcm_vrp.svg", trace, panels, "m");
  // CoP: measured against commanded (both relative to the middle of the
  // soles), and its margin to the support polygon (< 0: outside).
  panels.clear();
  for (int axis = 0; axis < 2; ++axis) {
    const std::string cmd = axis == 0 ? "cop_cmd_rel_x" : "cop_cmd_rel_y";
    panels.push_back(
        {std::string("CoP relative to the middle of the soles, ") + (axis == 0 ? "fore-aft" : "lateral"),
         {Sampled("commanded", "#ff7f0e", trace, [&](const TracePoint& p) { return Traced(p, cmd.c_str()); }),
          Sampled("measured", "#1f77b4", trace, [&](const TracePoint& p) {
            return p.cop_valid ? p.cop[axis] - 0.5 * (p.l_foot[axis] + p.r_foot[axis]) : std::nan("");
          })}});
  }
  panels.push_back({"measured CoP's margin to the support polygon",
                    {Sampled("margin", "#2ca02c", trace, [](const TracePoint& p) { return p.cop_margin; })}});
  WriteTimePlot(dir + "/cop_support.svg", trace, panels, "m");
}

}  // namespace wbc::sim
