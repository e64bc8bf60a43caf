#include "experiments/harvest/campaign_shards.hpp"

#include <charconv>
#include <fstream>
#include <functional>
#include <map>
#include <stdexcept>

#include "experiments/harvest/trial_json.hpp"

namespace dronebee::experiments {
namespace {

/// A whole number written with digits only (no sign, no spaces), or -1.
int wholeNumber(const std::string& text) {
  int v = -1;
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return -1;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  return ec == std::errc() && end == text.data() + text.size() ? v : -1;
}

/// Calls `on_line(text, line_number, cut_off)` for each non-blank line of `path`; `cut_off`: the
/// last line, with no newline after it. Returns false when the file cannot be opened.
bool forEachLine(const std::string& path, const std::function<void(const std::string&, int, bool)>& on_line) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    on_line(line, number, in.eof());
  }
  if (in.bad()) throw std::runtime_error(path + ": read error");
  return true;
}

std::runtime_error badLine(const std::string& path, int line, const std::string& why, bool cut_off) {
  std::string message = path + ":" + std::to_string(line) + ": not a trial: " + why;
  if (cut_off)
    message += " (the last line, cut off while it was written: delete it; --resume flies that mission again)";
  return std::runtime_error(message);
}

}  // namespace

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  const int i = slash == std::string::npos ? -1 : wholeNumber(text.substr(0, slash));
  const int n = slash == std::string::npos ? -1 : wholeNumber(text.substr(slash + 1));
  if (i < 1 || n < 1 || i > n)
    throw std::invalid_argument("shard '" + text +
                                "': expected I/N, part I of N with 1 <= I <= N, whole numbers (e.g. 1/4 ... 4/4)");
  return Shard{i - 1, n};
}

std::vector<TrialSpec> shardOf(const std::vector<TrialSpec>& trials, const Shard& shard) {
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count)
    throw std::invalid_argument("shard index " + std::to_string(shard.index) + " of " + std::to_string(shard.count) +
                                ": expected 0 <= index < count");
  std::vector<TrialSpec> out;
  for (std::size_t i = static_cast<std::size_t>(shard.index); i < trials.size();
       i += static_cast<std::size_t>(shard.count))
    out.push_back(trials[i]);
  return out;
}

std::string trialKey(const TrialSpec& spec) {
  return detail::specJson(spec);
}

std::set<std::string> finishedTrialKeys(const std::string& jsonl_path) {
  std::set<std::string> keys;
  forEachLine(jsonl_path, [&](const std::string& line, int number, bool cut_off) {
    try {
      keys.insert(trialKey(detail::parseTrialJson(line).spec));
    } catch (const std::runtime_error& e) {
      if (!cut_off) throw badLine(jsonl_path, number, e.what(), false);
      // The run was stopped mid-write: that mission is not finished.
    }
  });
  return keys;
}

std::vector<TrialResult> readTrialsJsonl(const std::vector<std::string>& paths) {
  std::vector<TrialResult> out;
  for (const std::string& path : paths) {
    const bool opened = forEachLine(path, [&](const std::string& line, int number, bool cut_off) {
      try {
        out.push_back(detail::parseTrialJson(line));
      } catch (const std::runtime_error& e) {
        throw badLine(path, number, e.what(), cut_off);
      }
    });
    if (!opened) throw std::runtime_error(path + ": cannot open");
  }
  return out;
}

std::vector<TrialResult> inTrialOrder(const std::vector<TrialResult>& merged, const std::vector<TrialSpec>& order) {
  std::map<std::string, std::size_t> first;  // key -> its first result in `merged`
  std::vector<std::string> keys;
  keys.reserve(merged.size());
  for (std::size_t i = 0; i < merged.size(); ++i) {
    keys.push_back(trialKey(merged[i].spec));
    first.emplace(keys.back(), i);
  }
  std::vector<bool> taken(merged.size(), false);
  std::vector<TrialResult> out;
  out.reserve(first.size());
  for (const TrialSpec& spec : order) {
    const auto it = first.find(trialKey(spec));
    if (it == first.end() || taken[it->second]) continue;
    taken[it->second] = true;
    out.push_back(merged[it->second]);
  }
  for (std::size_t i = 0; i < merged.size(); ++i) {
    if (taken[i] || first.at(keys[i]) != i) continue;
    taken[i] = true;
    out.push_back(merged[i]);
  }
  return out;
}

}  // namespace dronebee::experiments
