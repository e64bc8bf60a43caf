// `dronebee experiment control`: the control experiments (hover, force pulses, grasp,
// per-axis servoing) for TMAF and the DA-style baseline, in the simulator with the EKF in the loop.
#include <iostream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/command_registry.hpp"
#include "apps/config_lookup.hpp"
#include "apps/option_checks.hpp"
#include "experiments/control/control_experiments.hpp"
#include "experiments/control/control_report.hpp"

namespace dronebee::apps {
namespace {

struct ControlOptions {
  experiments::ExperimentOptions experiment;
  std::string out = "out/control";
  std::string json;
};

int runExperimentControl(ControlOptions& c) {
  experiments::ExperimentOptions& o = c.experiment;
  o.vehicle_yaml = findConfig(o.vehicle_yaml, "vehicle", "--vehicle");
  o.world_yaml = findConfig(o.world_yaml, "worlds", "--world");
  o.sensors_yaml = findConfig(o.sensors_yaml, "sensors", "--sensors");
  o.controller_yaml = findConfig(o.controller_yaml, "control", "--controller");
  o.ekf_yaml = findConfig(o.ekf_yaml, "estimation", "--ekf");
  const std::vector<experiments::CaseResult> results = experiments::runControlExperiments(o);
  experiments::printResultTable(results, std::cout);
  experiments::writeResultFiles(results, c.out);
  if (!c.json.empty()) experiments::writeResultJson(results, o, c.json);
  std::cout << "traces, summary.csv and plots in " << c.out << "\n";
  return kExitSuccess;
}

CommandRun defineControl(CLI::App& app) {
  auto c = std::make_shared<ControlOptions>();
  experiments::ExperimentOptions& o = c->experiment;
  app.add_option("--experiments", o.experiments, "which to run, comma-separated")
      ->delimiter(',')
      ->check(checks::oneOf({"hover", "pulses", "grasp", "attach", "servo", "bound"}));
  app.add_option("--seed", o.seed, "random seed")->check(checks::seed());
  app.add_option("--out", c->out, "the folder for traces, summary.csv and plots")->check(checks::outputFolder());
  app.add_option("--json", c->json, "write the results as JSON (FILE)")->check(checks::outputFile());
  app.add_option("--hover-seconds", o.hover_seconds, "length of each hover, s")->check(checks::positive());
  // Six pulses, 15 s apart, need 100 s.
  app.add_option("--pulse-seconds", o.pulse_seconds, "length of the force-pulse run, s")
      ->check(checks::number(100, std::numeric_limits<double>::infinity()));
  app.add_option("--pulse-durations", o.pulse_durations, "force-pulse durations, s, comma-separated")
      ->delimiter(',')
      ->check(checks::number(0, 10, true));
  app.add_option("--vehicle", o.vehicle_yaml, "vehicle: a name in configs/vehicle/ or a YAML file");
  app.add_option("--world", o.world_yaml, "world: a name in configs/worlds/ or a YAML file");
  app.add_option("--sensors", o.sensors_yaml, "sensors: a name in configs/sensors/ or a YAML file");
  app.add_option("--controller", o.controller_yaml, "flight controller: a name in configs/control/ or a YAML file");
  app.add_option("--ekf", o.ekf_yaml, "estimator: a name in configs/estimation/ or a YAML file");
  return [c] { return runExperimentControl(*c); };
}

}  // namespace

DRONEBEE_REGISTER_COMMAND(Command{
    {"experiment", "control"},
    "TMAF vs DA-style in the simulator with the EKF in the loop: hover (full and 50 % battery), "
    "15 N pulses, apple grasp (pulled off its stem; bare attach), per-axis servoing; bound: what the autopilot allows "
    "any controller",
    &defineControl});

}  // namespace dronebee::apps
