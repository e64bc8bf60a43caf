#include "experiments/control/control_report.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "experiments/report/svg_plot.hpp"

namespace dronebee::experiments {
namespace {

/// The paper's figures (Kumar & Behera, RA-L 2024) for the rows that have one.
struct PaperFigure {
  const char* experiment;
  const char* condition;
  const char* metric;
  double tmaf;
  double da;
};
constexpr PaperFigure kPaper[] = {
    {"hover", "battery 100 %", "rmse", 0.03, 0.16},
    {"hover", "battery 50 %", "rmse", 0.02, 0.15},
    // The paper's push length is not given; its figure stands beside our scored 0.25 s pulse.
    {"pulses", "6 x 15 N half-sine 0.25 s", "peak_offset_max", 0.07, 0.25},
};

const PaperFigure* paperFor(const CaseResult& r, const std::string& metric) {
  for (const PaperFigure& p : kPaper) {
    if (r.experiment == p.experiment && r.condition == p.condition && metric == p.metric) return &p;
  }
  return nullptr;
}

std::string num(double v) {
  if (std::isnan(v)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

std::string slug(std::string s) {
  for (char& c : s) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return s;
}

std::string jsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

std::string jsonNumber(double v) {
  return std::isfinite(v) ? num(v) : "null";
}

/// The oracle bound against reaction time, with what the two laws and the paper reach on the
/// scored pulse drawn across it: where a law's line meets the oracle's curve is the reaction
/// time an oracle would need to do as well.
void writeBoundPlot(const std::vector<CaseResult>& results, const std::string& dir) {
  Panel panel{"peak displacement [m]", {}};
  const char* colors[] = {"#1f77b4", "#2ca02c"};
  int k = 0;
  for (const char* direction : {"at 0 deg", "at 45 deg"}) {
    Series oracle{std::string("oracle ") + (direction + 3), {}, {}, colors[k++]};
    for (const CaseResult& r : results) {
      if (r.experiment == "bound" && r.condition.find(direction) != std::string::npos) {
        oracle.x.push_back(r.metric("reaction_delay"));
        oracle.y.push_back(r.metric("peak_moved"));
      }
    }
    if (!oracle.x.empty()) panel.series.push_back(oracle);
  }
  if (panel.series.empty()) return;
  const double x0 = panel.series.front().x.front(), x1 = panel.series.front().x.back();
  const auto level = [&](const std::string& label, double y, const char* color) {
    if (std::isfinite(y)) panel.series.push_back({label, {x0, x1}, {y, y}, color});
  };
  for (const CaseResult& r : results) {
    if (r.experiment != "pulses" || r.condition != "6 x 15 N half-sine 0.25 s") continue;
    level(r.law + " moved (max)", r.metric("peak_moved_max"), r.law == "TMAF" ? "#d62728" : "#ff7f0e");
  }
  level("paper TMAF 0.07", 0.07, "#7f7f7f");
  writeSvgPlot(dir + "/bound.svg", "15 N half-sine 0.25 s: oracle (full tilt after a reaction time) vs the laws",
               "oracle reaction time after the push's onset [s]", {panel});
}

}  // namespace

void printResultTable(const std::vector<CaseResult>& results, std::ostream& out) {
  char line[256];
  std::snprintf(line, sizeof line, "%-7s %-9s %-30s %-24s %12s %8s\n", "exp", "law", "condition", "metric", "ours",
                "paper");
  out << line;
  for (const CaseResult& r : results) {
    for (const Metric& m : r.metrics) {
      const PaperFigure* p = paperFor(r, m.name);
      const std::string paper = p ? num(r.law == "TMAF" ? p->tmaf : p->da) : "";
      std::snprintf(line, sizeof line, "%-7s %-9s %-30s %-24s %12s %8s\n", r.experiment.c_str(), r.law.c_str(),
                    r.condition.c_str(), (m.name + " [" + m.unit + "]").c_str(), num(m.value).c_str(), paper.c_str());
      out << line;
    }
    if (!r.note.empty()) out << "        note: " << r.note << "\n";
  }
}

void writeResultFiles(const std::vector<CaseResult>& results, const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::ofstream summary(dir + "/summary.csv");
  if (!summary) throw std::runtime_error(dir + "/summary.csv: cannot write");
  summary << "experiment,law,condition,metric,unit,value,paper\n";
  for (const CaseResult& r : results) {
    for (const Metric& m : r.metrics) {
      const PaperFigure* p = paperFor(r, m.name);
      summary << r.experiment << "," << r.law << ",\"" << r.condition << "\"," << m.name << "," << m.unit << ","
              << num(m.value) << "," << (p ? num(r.law == "TMAF" ? p->tmaf : p->da) : "") << "\n";
    }
    if (r.trace.empty()) continue;  // e.g. the oracle bound: figures only
    std::ofstream trace(dir + "/" + slug(r.experiment + "_" + r.law + "_" + r.condition) + ".csv");
    trace << "t,x,y,z,x_est,y_est,z_est,x_sp,y_sp,z_sp,roll,pitch,yaw,thrust_percent,"
             "thrust_saturated,tilt_saturated,ax_sp,ay_sp,az_sp,ax_fb,ay_fb,az_fb,ax,ay,az,"
             "roll_cmd,pitch_cmd\n";
    for (const LoopSample& s : r.trace) {
      trace << s.t << "," << s.position.x() << "," << s.position.y() << "," << s.position.z() << "," << s.estimate.x()
            << "," << s.estimate.y() << "," << s.estimate.z() << "," << s.setpoint.x() << "," << s.setpoint.y() << ","
            << s.setpoint.z() << "," << s.rpy.x() << "," << s.rpy.y() << "," << s.rpy.z() << "," << s.thrust_percent
            << "," << s.thrust_saturated << "," << s.tilt_saturated;
      for (const Eigen::Vector3d* v : {&s.accel_desired, &s.accel_fed_back, &s.accel_true}) {
        trace << "," << v->x() << "," << v->y() << "," << v->z();
      }
      trace << "," << s.roll_command << "," << s.pitch_command << "\n";
    }
  }
  // One plot per experiment: position error (and pitch for the grasp), every case overlaid.
  const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b"};
  for (const char* experiment : {"hover", "pulses", "grasp", "attach", "servo"}) {
    Panel error{"|p - p_sp| [m]", {}}, z{"z - z_sp [m]", {}}, pitch{"pitch [deg]", {}}, x{"x [m]", {}};
    int k = 0;
    for (const CaseResult& r : results) {
      if (r.experiment != experiment || r.trace.empty()) continue;
      Series se{r.law + " " + r.condition, {}, {}, colors[k % 6]};
      Series sz = se, sp = se, sx = se;
      for (const LoopSample& s : r.trace) {
        se.x.push_back(s.t);
        se.y.push_back((s.position - s.setpoint).norm());
        sz.x.push_back(s.t);
        sz.y.push_back(s.position.z() - s.setpoint.z());
        sp.x.push_back(s.t);
        sp.y.push_back(s.rpy.y() * 180.0 / 3.14159265358979);
        sx.x.push_back(s.t);
        sx.y.push_back(s.position.x());
      }
      error.series.push_back(se);
      z.series.push_back(sz);
      pitch.series.push_back(sp);
      x.series.push_back(sx);
      ++k;
    }
    if (k == 0) continue;
    std::vector<Panel> panels{error, z};
    if (std::string(experiment) == "grasp" || std::string(experiment) == "pulses" ||
        std::string(experiment) == "attach") {
      panels.push_back(pitch);
    }
    if (std::string(experiment) == "servo") panels = {x, error, z};
    writeSvgPlot(dir + "/" + experiment + ".svg",
                 std::string("control experiment: ") + experiment + " (truth; EKF in the loop)", "t [s]", panels);
  }
  writeBoundPlot(results, dir);
}

void writeResultJson(const std::vector<CaseResult>& results, const ExperimentOptions& options,
                     const std::string& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << "{\n  \"seed\": " << options.seed << ",\n  \"note\": "
      << jsonString(
             "DA-style is Hamandi-style direct acceleration feedback as described in the "
             "issue, not the paper's exact law")
      << ",\n  \"cases\": [\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const CaseResult& r = results[i];
    out << "    {\"experiment\": " << jsonString(r.experiment) << ", \"law\": " << jsonString(r.law)
        << ", \"condition\": " << jsonString(r.condition) << ", \"note\": " << jsonString(r.note) << ", \"metrics\": {";
    for (std::size_t j = 0; j < r.metrics.size(); ++j) {
      const Metric& m = r.metrics[j];
      out << (j ? ", " : "") << jsonString(m.name) << ": " << jsonNumber(m.value);
    }
    out << "}, \"paper\": {";
    bool first = true;
    for (const Metric& m : r.metrics) {
      if (const PaperFigure* p = paperFor(r, m.name)) {
        out << (first ? "" : ", ") << jsonString(m.name) << ": " << jsonNumber(r.law == "TMAF" ? p->tmaf : p->da);
        first = false;
      }
    }
    out << "}}" << (i + 1 < results.size() ? "," : "") << "\n";
  }
  out << "  ]\n}\n";
}

}  // namespace dronebee::experiments
