#pragma once
// Campaigns that outgrow one machine: the trials of a campaign (or of the paper's experiments)
// cut into N shards that N machines fly independently, each appending its missions to its own
// --jsonl file; a shard cut short is resumed from what its file already holds; the parts are
// merged back into the summary one unsharded run gives, byte for byte (trialToJson() is
// lossless and the missions are deterministic, so only the wall-clock times differ).
//
//   machine k of N:  shardOf(campaign(base, M), parseShard("k/N")), minus finishedTrialKeys(part_k)
//   afterwards:      inTrialOrder(readTrialsJsonl({part_1, ..., part_N}), campaign(base, M))
//                    -> summarize() -> trialsToJson()
#include <set>
#include <string>
#include <vector>

#include "experiments/harvest/harvest_experiments.hpp"

namespace dronebee::experiments {

/// One part of N: `index` is 0-based (shard 1/N on the command line is index 0).
struct Shard {
  int index = 0;
  int count = 1;
};

/// "I/N" as users write it, 1 <= I <= N, whole numbers only (Slurm's $SLURM_ARRAY_TASK_ID/N with
/// --array=1-N). Throws std::invalid_argument with a message that says what was expected.
Shard parseShard(const std::string& text);

/// The trials of `shard`: every count-th trial starting at index, in their order. Round robin
/// rather than contiguous blocks, so that each shard gets its share of every world, battery level
/// and wind of the campaign's cycle (and about the same flying time). The shards of one count are
/// disjoint and together hold every trial. Throws std::invalid_argument for a shard outside
/// 0 <= index < count.
std::vector<TrialSpec> shardOf(const std::vector<TrialSpec>& trials, const Shard& shard);

/// A trial's identity within a campaign: its group, world, apples, seed, battery and wind, as
/// text (the spec's JSON object). Equal for the spec and for that spec read back from a --jsonl
/// file. The world is the resolved path, so resume and merge a campaign with the same --config
/// from the same directory.
std::string trialKey(const TrialSpec& spec);

/// Keys of the trials already in a --jsonl file, for --resume: fly only the others and append.
/// A missing file holds none. A last line cut off mid-write (no newline at its end, not JSON: the
/// run was stopped while writing it) does not count, so that mission is flown again; before
/// appending, end the file with a newline if it lacks one. A trial that ended in an error counts
/// as finished (its mission could not run; flying it again gives the same error). Any other bad
/// line throws std::runtime_error naming file:line.
std::set<std::string> finishedTrialKeys(const std::string& jsonl_path);

/// Every trial in the --jsonl files, file by file, line by line (blank lines skipped). Throws
/// std::runtime_error naming file:line and the field for a line that is not a trial, and naming
/// the file when it cannot be read.
std::vector<TrialResult> readTrialsJsonl(const std::vector<std::string>& paths);

/// The merged parts in the order of `order` (the unsharded campaign's trials), as one run gives
/// them: summarize() lists groups in the order it meets them, so the order is part of the
/// summary. One result per key (the first met, should a part hold a mission twice); trials of
/// `order` with no result are left out (compare the sizes to find a campaign not yet complete);
/// results whose key is not in `order` follow, in the order met.
std::vector<TrialResult> inTrialOrder(const std::vector<TrialResult>& merged, const std::vector<TrialSpec>& order);

}  // namespace dronebee::experiments
