// `dronebee experiment merge PARTS.jsonl... --json OUT`: the --jsonl parts of a campaign flown
// in shards (or resumed) put back in the order one unsharded run flies them, and summarised as
// that run summarises them.
#include <algorithm>
#include <iostream>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/command_registry.hpp"
#include "apps/harvest_trials.hpp"
#include "apps/option_checks.hpp"
#include "experiments/harvest/campaign_shards.hpp"
#include "experiments/harvest/harvest_experiments.hpp"

namespace dronebee::apps {
namespace {

struct MergeOptions {
  std::vector<std::string> parts;
  TrialListOptions list;
  std::string json;
};

/// The parts in the order of the trials the command line names, with a word on what is
/// missing or foreign: a look at a campaign still flying is a fair use, but its summary is not
/// the campaign's.
std::vector<experiments::TrialResult> inNamedOrder(const std::vector<experiments::TrialResult>& merged,
                                                   const TrialListOptions& list) {
  const runtime::MissionConfig base = loadTrialBase(list);
  const std::vector<experiments::TrialSpec> order = trialList(list, base);
  std::vector<experiments::TrialResult> results = experiments::inTrialOrder(merged, order);
  std::set<std::string> planned;
  for (const auto& s : order) planned.insert(experiments::trialKey(s));
  std::size_t foreign = 0;
  for (const auto& r : results) foreign += planned.count(experiments::trialKey(r.spec)) == 0;
  const std::size_t found = results.size() - foreign;
  if (found < order.size())
    std::cerr << "warning: " << order.size() - found << " of the " << order.size()
              << " trials have no result in the parts (not flown yet?)\n";
  if (foreign > 0)
    std::cerr << "warning: " << foreign << " results are not trials of this run (other --config, --campaign, "
              << "--missions or --seed-base than the parts were flown with?); listed after the others\n";
  return results;
}

/// The parts in the order of their seeds, one result per mission: the order one unsharded run
/// flies them, for campaign mission i flies seed-base + i and the paper's groups come in
/// increasing seeds (100 n + t + 1, then 900 + t + 1).
std::vector<experiments::TrialResult> inSeedOrder(const std::vector<experiments::TrialResult>& merged) {
  std::vector<experiments::TrialResult> results = experiments::inTrialOrder(merged, {});  // one per key
  std::stable_sort(
      results.begin(), results.end(),
      [](const experiments::TrialResult& a, const experiments::TrialResult& b) { return a.spec.seed < b.spec.seed; });
  return results;
}

int merge(const MergeOptions& m) {
  const std::vector<experiments::TrialResult> merged = experiments::readTrialsJsonl(m.parts);
  const std::vector<experiments::TrialResult> results =
      m.list.named() ? inNamedOrder(merged, m.list) : inSeedOrder(merged);
  const auto groups = experiments::summarize(results);
  experiments::printSummary(groups, std::cout);
  if (!m.json.empty()) openOutputFile(m.json) << experiments::trialsToJson(results, groups) << "\n";
  return kExitSuccess;
}

CommandRun defineMerge(CLI::App& app) {
  auto m = std::make_shared<MergeOptions>();
  app.add_option("PARTS", m->parts, "the --jsonl files of the shards (PARTS.jsonl...)")->default_str("")->required();
  app.add_option("--json", m->json, "write the results and group summaries as `experiment harvest --json` does (OUT)")
      ->check(checks::outputFile());
  addTrialListOptions(app, m->list, "trials per paper experiment, as in the run (default 5)");
  app.footer(
      "Without --campaign or --trials the missions are put in the order of their seeds, the order one\n"
      "unsharded run flies them. With the run's --campaign, --missions, --seed-base (or --trials) and\n"
      "--config, in that run's order exactly, with a warning for missions missing from the parts.\n");
  return [m] { return merge(*m); };
}

DRONEBEE_REGISTER_COMMAND(Command{{"experiment", "merge"},
                                  "the --jsonl parts of a sharded or resumed `experiment harvest` as one run: its "
                                  "order, its summary, its --json",
                                  &defineMerge});

}  // namespace
}  // namespace dronebee::apps
