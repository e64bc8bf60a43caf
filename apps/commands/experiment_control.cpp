// `dronebee experiment control`: the control experiments of issue 4 (hover, force pulses, grasp,
// per-axis servoing) for TMAF and the DA-style baseline, in the simulator with the EKF in the loop.
#include <exception>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "apps/command_registry.hpp"

#ifdef DRONEBEE_HAVE_CONTROL_EXPERIMENTS
#include "experiments/control_experiments.hpp"
#include "experiments/experiment_report.hpp"
#endif

namespace dronebee::apps {
namespace {

int runExperimentControl(const CliArgs& args) {
  args.declare({"seed", "out", "json", "experiments", "hover-seconds", "pulse-seconds",
                "pulse-durations", "vehicle",
                "world", "sensors", "controller", "ekf"},
               {});
  if (!args.positionals().empty()) {
    throw CliError("unexpected argument '" + args.positionals().front() + "'");
  }
#ifdef DRONEBEE_HAVE_CONTROL_EXPERIMENTS
  experiments::ExperimentOptions o;
  o.seed = static_cast<std::uint64_t>(args.integer("seed", 1));
  o.hover_seconds = args.number("hover-seconds", o.hover_seconds);
  o.pulse_seconds = args.number("pulse-seconds", o.pulse_seconds);
  o.vehicle_yaml = args.valueOr("vehicle", o.vehicle_yaml);
  o.world_yaml = args.valueOr("world", o.world_yaml);
  o.sensors_yaml = args.valueOr("sensors", o.sensors_yaml);
  o.controller_yaml = args.valueOr("controller", o.controller_yaml);
  o.ekf_yaml = args.valueOr("ekf", o.ekf_yaml);
  if (const auto list = args.value("experiments")) {
    o.experiments.clear();
    std::stringstream ss(*list);
    for (std::string name; std::getline(ss, name, ',');) {
      if (name != "hover" && name != "pulses" && name != "grasp" && name != "attach" &&
          name != "servo" && name != "bound") {
        throw CliError("--experiments: unknown experiment '" + name +
                       "' (hover, pulses, grasp, attach, servo, bound)");
      }
      o.experiments.push_back(name);
    }
  }
  if (const auto list = args.value("pulse-durations")) {
    o.pulse_durations.clear();
    std::stringstream ss(*list);
    for (std::string item; std::getline(ss, item, ',');) {
      std::size_t used = 0;
      double d = 0.0;
      try {
        d = std::stod(item, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != item.size() || !(d > 0.0 && d <= 10.0)) {
        throw CliError("--pulse-durations: '" + item + "' is not a duration in (0, 10] s");
      }
      o.pulse_durations.push_back(d);
    }
  }
  if (o.hover_seconds <= 0 || o.pulse_seconds < 100) {
    throw CliError("--hover-seconds must be > 0 and --pulse-seconds >= 100 (six pulses, 15 s apart)");
  }
  const std::string out_dir = args.valueOr("out", "out/control");
  const std::vector<experiments::CaseResult> results = experiments::runControlExperiments(o);
  experiments::printResultTable(results, std::cout);
  experiments::writeResultFiles(results, out_dir);
  if (const auto json = args.value("json")) experiments::writeResultJson(results, o, *json);
  std::cout << "traces, summary.csv and plots in " << out_dir << "\n";
  return 0;
#else
  std::cerr << args.commandName()
            << ": this build has no simulator (dronebee_experiments not built)\n";
  return 2;
#endif
}

}  // namespace

DRONEBEE_REGISTER_COMMAND(Command{
    {"experiment", "control"},
    "[--experiments hover,pulses,grasp,attach,servo,bound] [--seed N] [--out DIR] [--json FILE] "
    "[--hover-seconds S] [--pulse-seconds S] [--pulse-durations 0.25,1] [--vehicle|--world|--sensors|--controller|--ekf YAML]",
    "TMAF vs DA-style in the simulator with the EKF in the loop: hover (full and 50 % battery), "
    "15 N pulses, apple grasp (pulled off its stem; bare attach), per-axis servoing; bound: what the autopilot allows any controller",
    &runExperimentControl});

}  // namespace dronebee::apps
