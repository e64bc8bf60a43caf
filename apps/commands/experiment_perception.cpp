// `dronebee experiment perception`: detector, depth-to-3-D and the fruit instance map on a
// scripted pass over the rig in the simulator, scored against its ground truth; with several
// detectors (--detector color,ffd) each runs on the same frames and they are reported side by side.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/command_registry.hpp"
#include "apps/config_lookup.hpp"
#include "apps/option_checks.hpp"
#include "experiments/perception/perception_experiment.hpp"
#include "experiments/perception/perception_report.hpp"
#include "perception/detector_factory.hpp"

namespace dronebee::apps {
namespace {

struct PerceptionOptions {
  experiments::PerceptionExperimentOptions experiment;
  std::string world = "nominal";
  std::string json;
  std::string pose = "sensor";
  bool no_depth_noise = false;
  std::vector<std::string> detectors = {"color"};
  std::string ffd_model;  // empty: the committed one
  int ffd_threads = 1;
  double ffd_min_confidence = -1.0;  // negative: the model's sidecar threshold
};

int runExperimentPerception(PerceptionOptions& p) {
  experiments::PerceptionExperimentOptions& o = p.experiment;
  o.world_yaml = findConfig(p.world, "worlds", "--world");
  o.vehicle_yaml = findConfig(o.vehicle_yaml, "vehicle", "--vehicle");
  o.sensors_yaml = findConfig(o.sensors_yaml, "sensors", "--sensors");
  o.depth_noise = !p.no_depth_noise;
  o.pose_from_sensor = p.pose == "sensor";
  o.detectors.clear();
  for (const std::string& name : p.detectors) {
    perception::DetectorChoice d;
    d.name = name;
    d.model = p.ffd_model;
    d.threads = p.ffd_threads;
    if (name == "ffd") d.min_confidence = p.ffd_min_confidence;
    o.detectors.push_back(d);  // an FFD without a model file: the committed one, found by the experiment
  }
  const std::vector<experiments::PerceptionExperimentResult> r = experiments::runPerceptionExperiments(o);
  experiments::printPerceptionReport(r, std::cout);
  if (!p.json.empty()) {
    experiments::writePerceptionJson(r, o, p.json);
    std::cout << "figures written to " << p.json << "\n";
  }
  return kExitSuccess;
}

CommandRun definePerception(CLI::App& app) {
  auto p = std::make_shared<PerceptionOptions>();
  experiments::PerceptionExperimentOptions& o = p->experiment;
  app.add_option("--world", p->world, "nominal, crowded, edges, sparse (configs/worlds/) or a YAML file");
  app.add_option("--json", p->json, "write the figures as JSON (FILE)")->check(checks::outputFile());
  app.add_option("--seed", o.seed, "random seed")->check(checks::seed());
  app.add_option("--speed", o.speed, "m/s along each row")->check(checks::number(0, 2, true));
  app.add_option("--pose", p->pose, "where the camera pose comes from: the pose sensor or the ground truth")
      ->check(checks::oneOf({"sensor", "truth"}));
  app.add_flag("--no-depth-noise", p->no_depth_noise, "depth without the D435i-like error");
  app.add_option("--occupancy-every", o.occupancy_every, "frames between depth insertions into the OctoMap (0: none)")
      ->check(checks::wholeNumber(0));
  app.add_option("--detector", p->detectors,
                 "the detectors to run on the same frames, e.g. color,ffd (each with its own centroid and map)")
      ->delimiter(',')
      ->check(checks::oneOf(perception::detectorNames()));
  app.add_option("--ffd-model", p->ffd_model,
                 std::string("the FFD detector's TorchScript file, its .json sidecar beside it (default: ") +
                     perception::kFfdCommittedModel + ")");
  app.add_option("--ffd-threads", p->ffd_threads, "the FFD detector's libtorch threads")
      ->check(checks::wholeNumber(1, 64));
  app.add_option("--ffd-min-confidence", p->ffd_min_confidence,
                 "the FFD detector's lowest score returned (AP is computed over what a detector returns; "
                 "the colour detector returns down to 0.05); -1: the model's own threshold")
      ->check(checks::number(-1, 1));
  app.add_option("--vehicle", o.vehicle_yaml, "vehicle: a name in configs/vehicle/ or a YAML file");
  app.add_option("--sensors", o.sensors_yaml, "sensors: a name in configs/sensors/ or a YAML file");
  return [p] { return runExperimentPerception(*p); };
}

}  // namespace

DRONEBEE_REGISTER_COMMAND(Command{
    {"experiment", "perception"},
    "fruit detectors (colour, FFD), depth-to-3-D and the fruit instance map on a scripted pass over the rig: "
    "precision/recall/AP by size, centroid error vs depth, map error and count, stage timings",
    &definePerception});

}  // namespace dronebee::apps
