#include "apps/harvest_trials.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "apps/cli_common.hpp"
#include "apps/option_checks.hpp"
#include "experiments/harvest/campaign_shards.hpp"
#include "runtime/data_files.hpp"

namespace dronebee::apps {

void addTrialListOptions(CLI::App& app, TrialListOptions& o, const std::string& trials_help) {
  app.add_option("--config", o.config, "the mission YAML every trial starts from");
  o.trials_given = app.add_option("--trials", o.trials, trials_help)->default_str("")->check(checks::count());
  CLI::Option* campaign = app.add_flag("--campaign", o.campaign,
                                       "a seeded campaign over worlds, battery levels and wind, "
                                       "instead of the paper's experiments");
  o.missions_given = app.add_option("--missions", o.missions, "missions in the campaign")->check(checks::count());
  o.seed_base_given =
      app.add_option("--seed-base", o.seed_base, "the campaign's first seed (mission i flies seed-base + i)")
          ->check(checks::seed())
          ->needs(campaign);
}

bool TrialListOptions::named() const {
  return campaign || *trials_given || *missions_given || *seed_base_given;
}

runtime::MissionConfig loadTrialBase(const TrialListOptions& o) {
  return runtime::loadMissionConfig(runtime::findDataFile(o.config));
}

std::vector<experiments::TrialSpec> trialList(const TrialListOptions& o, const runtime::MissionConfig& base) {
  if (o.campaign) return experiments::campaign(base, o.missions, o.seed_base);
  return experiments::paperExperiments(base, o.trials);
}

void prepareJsonlForAppend(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) return;
  std::string text;
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CliError("cannot read " + path);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  if (text.empty() || text.back() == '\n') return;
  bool last_line_complete = true;
  try {
    experiments::readTrialsJsonl({path});  // only the last line can fail here: finishedTrialKeys() read the rest
  } catch (const std::runtime_error&) {
    last_line_complete = false;
  }
  if (last_line_complete) {
    openOutputFile(path, true) << "\n";
    return;
  }
  const auto keep = text.rfind('\n');
  fs::resize_file(path, keep == std::string::npos ? 0 : keep + 1, ec);
  if (ec) throw CliError(path + ": cannot cut off its unfinished last line: " + ec.message());
}

}  // namespace dronebee::apps
