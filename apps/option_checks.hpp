#pragma once
// The checks on option values, declared with each option (`->check(checks::positive())`), so
// that --help shows the bounds and every command words its errors alike ("--missions: must be a
// whole number >= 1, got '0'"). A stricter check (a range, a choice) is added here, once.
// Included by apps/ .cpp files only: it brings in CLI11.
#include <climits>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "config/bounds.hpp"

namespace dronebee::apps::checks {

/// A whole number in [lo, hi].
CLI::Validator wholeNumber(long long lo, long long hi = LLONG_MAX);
/// A whole number >= 1: counts (missions, trials, jobs, ticks, views).
CLI::Validator count();
/// A whole number >= 0: random seeds.
CLI::Validator seed();

/// A number in the interval from lo to hi; `lo_open` / `hi_open` leave the bound out.
CLI::Validator number(double lo, double hi, bool lo_open = false, bool hi_open = false);
/// A number > 0: durations, periods, speeds.
CLI::Validator positive();
/// A number >= 0.
CLI::Validator nonNegative();
/// A number in [0, 1]: a battery charge.
CLI::Validator fraction();

/// A number within `bound`: the range a config key declares (runtime/mission_config.hpp's
/// mission_bounds, ...), for the option that overrides the key, so both check alike.
CLI::Validator bounded(const config::Bound& bound);

/// A file the command will write: its folder exists and is writable, and it is not a folder
/// itself ("cannot write /x/y.bag: no folder /x"). Checked when the line is parsed, before
/// anything runs, so that a bad path never costs a flight.
CLI::Validator outputFile();
/// A folder the command will write into, made if missing: it is a folder (or can be made: the
/// nearest existing folder above it is writable).
CLI::Validator outputFolder();

/// A folder the command reads: it exists and is a folder.
CLI::Validator inputFolder();
/// A file the command reads: it exists, is not a folder, and is readable.
CLI::Validator inputFile();

/// One of `names`.
CLI::Validator oneOf(std::vector<std::string> names);

/// "I/N": part I (1-based) of N.
CLI::Validator shard();

}  // namespace dronebee::apps::checks
