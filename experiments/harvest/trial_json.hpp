#pragma once
// One trial of the harvest experiments as JSON, both ways. The writer is what trialToJson() and
// `experiment harvest --jsonl` emit; the reader is its exact inverse, so that a campaign flown
// in parts (campaign_shards.hpp) summarises to the same bytes as the run it was cut from.
// Internal to dronebee_experiments: the public entry points are in harvest_experiments.hpp and
// campaign_shards.hpp.
//
// Lossless on purpose: numbers are written in the shortest form that reads back to the same
// double (std::to_chars), not at the 6 significant digits of an ostream, so that a trial read
// back is the trial written and whatever summarize() computes from merged parts (means of attempt
// times today) is what it computes in the run. Non-finite numbers are written as null (JSON has
// no NaN) and read back as NaN.
#include <string>

#include "experiments/harvest/harvest_experiments.hpp"

namespace dronebee::experiments::detail {

/// The trial as one line of JSON: spec, error, and the whole report (every MissionReport field,
/// attempts included, in MissionReport::toJson()'s order and names).
std::string trialJson(const TrialResult& result);
/// The spec alone as a JSON object ({"group":...,"world":...,"apples":...,"seed":...,
/// "battery":...,"wind":...}), the same text for the same spec: a trial's identity.
std::string specJson(const TrialSpec& spec);
/// Parses what trialJson() writes; every field must be present with its JSON type (unknown
/// fields are ignored). Throws std::runtime_error naming the field ("report.attempts[2].start_s").
TrialResult parseTrialJson(const std::string& text);

}  // namespace dronebee::experiments::detail
