#pragma once
// The control experiments, all in the simulator with the EKF in the loop and the same
// seed for both thrust laws:
//  hover      - 20 s at 1 m, full and 50 % battery: position RMSE
//  pulses     - 120 s hover with six 15 N horizontal force pulses (0.25 s and 1 s half-sines):
//               peak offset, recovery time
//  grasp      - a ~300 g apple gripped at the jaw 0.84 m ahead and pulled off its stem while the
//               vehicle holds y and z: peak pitch and position excursion
//  attach     - a 300 g mass attached at the jaw in one step while hovering (no stem): peak
//               pitch and position excursion
//  servo      - x in velocity mode toward a point while y and z hold, stop 0.20 m before it
//  bound      - no controller: an oracle that knows the push tilts fully against it after a set
//               reaction time; what the autopilot's attitude response allows any controller
#include <cstdint>
#include <string>
#include <vector>

#include "experiments/control/closed_loop.hpp"

namespace dronebee::experiments {

/// The 15 N pulse we score against the paper's 0.07 m: a 0.25 s half-sine (2.4 N s). The paper
/// calls its disturbance a sudden push/pull without giving its length; a push by hand or a jerk on
/// a line lasts a few tenths of a second, and a 1 s push (9.5 N s, kept as a second case) would
/// move a 3.4 kg vehicle by 0.7 m if unopposed for that second, ten times the paper's figure.
constexpr double kScoredPulseDuration = 0.25;

struct ExperimentOptions {
  std::string vehicle_yaml = "configs/vehicle/drone_bee.yaml";
  std::string world_yaml = "configs/worlds/nominal.yaml";
  std::string sensors_yaml = "configs/sensors/default.yaml";
  std::string controller_yaml = "configs/control/flight_controller.yaml";
  std::string ekf_yaml = "configs/estimation/ekf.yaml";
  std::uint64_t seed = 1;
  double hover_seconds = 20.0;
  double pulse_seconds = 120.0;
  /// Half-sine pulse durations (s) to run; the first is the one scored against the paper.
  std::vector<double> pulse_durations = {kScoredPulseDuration, 1.0};
  std::vector<std::string> experiments = {"hover", "pulses", "grasp", "attach", "servo", "bound"};
};

/// One named figure of one run (e.g. "rmse_m" = 0.021).
struct Metric {
  std::string name;
  double value = 0.0;
  std::string unit;
};

/// One experiment with one thrust law under one condition, with its trace for plots.
struct CaseResult {
  std::string experiment;  // hover | pulses | grasp | attach | servo | bound
  std::string law;         // TMAF | DA-style | oracle (bound)
  std::string condition;   // e.g. "battery 50 %"
  std::vector<Metric> metrics;
  std::vector<LoopSample> trace;  // the scored window only
  std::string note;               // what went wrong, if anything

  double metric(const std::string& name) const;
};

/// Runs the chosen experiments for both laws; throws std::runtime_error on bad configuration.
std::vector<CaseResult> runControlExperiments(const ExperimentOptions& options);

}  // namespace dronebee::experiments
