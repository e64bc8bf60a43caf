// `dronebee experiment harvest`: the paper's Exp-1/2/3, or a campaign of N seeded missions.
#include <fstream>
#include <iostream>
#include <thread>

#include "apps/command_registry.hpp"
#include "runtime/harvest_experiments.hpp"

namespace dronebee::apps {
namespace {

int experimentHarvest(const CliArgs& args) {
  args.declare({"config", "trials", "missions", "jobs", "json"}, {"campaign", "quiet"});
  runtime::MissionConfig base = runtime::loadMissionConfig(args.valueOr("config", "configs/missions/harvest_sim.yaml"));
  const long long jobs = args.integer("jobs", static_cast<long long>(std::max(1u, std::thread::hardware_concurrency())));
  std::vector<runtime::TrialSpec> trials;
  if (args.flag("campaign")) {
    const long long n = args.integer("missions", 100);
    if (n <= 0) throw CliError("--missions must be positive");
    trials = runtime::campaign(base, static_cast<int>(n));
  } else {
    const long long n = args.integer("trials", 5);
    if (n <= 0) throw CliError("--trials must be positive");
    trials = runtime::paperExperiments(base, static_cast<int>(n));
  }
  const bool quiet = args.flag("quiet");
  auto results = runtime::runTrials(base, trials, static_cast<int>(jobs),
                                    [quiet](const runtime::TrialResult& r, std::size_t done, std::size_t total) {
                                      if (quiet) return;
                                      std::cout << "[" << done << "/" << total << "] " << r.spec.group << " seed "
                                                << r.spec.seed << ": "
                                                << (r.error.empty() ? r.report.outcome : "error: " + r.error) << ", "
                                                << r.report.delivered << "/" << r.report.attempted << " delivered\n"
                                                << std::flush;
                                    });
  const auto groups = runtime::summarize(results);
  runtime::printSummary(groups, std::cout);
  if (auto path = args.value("json")) {
    std::ofstream out(*path);
    if (!out) throw CliError("cannot write " + *path);
    out << runtime::trialsToJson(results, groups) << "\n";
  }
  return 0;
}

DRONEBEE_REGISTER_COMMAND(Command{{"experiment", "harvest"},
                                  "[--config C] [--trials N] [--campaign --missions N] [--jobs J] [--json OUT] [--quiet]",
                                  "the paper's harvest experiments, or a seeded campaign, in the simulator",
                                  &experimentHarvest});

}  // namespace
}  // namespace dronebee::apps
