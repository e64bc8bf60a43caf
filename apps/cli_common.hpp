#pragma once
// What every `dronebee` command shares besides its options: the exit codes, the usage error, and
// opening output files. Free of CLI11, so that any apps/ file may include it.
#include <fstream>
#include <stdexcept>
#include <string>

namespace dronebee::apps {

/// The exit codes of `dronebee` (listed by `dronebee --help` and in the README).
enum ExitCode : int {
  kExitSuccess = 0,
  kExitFailure = 1,     // the mission or tree ended in FAILURE (or ran out of time), or a check failed
  kExitUsage = 2,       // a usage or configuration error: bad option, file not found, tree that does not build
  kExitLostPeer = 3,    // ROS: the peer node never came or was lost (dronebee_mission, dronebee_sim)
  kExitDamagedBag = 4,  // review: the bag was damaged (unindexed, cut short); what it holds was reviewed
};

/// The exit-code table, as `dronebee --help` prints it.
std::string exitCodesHelp();

/// A usage or configuration error a command found itself: `dronebee` prints it and exits 2.
class CliError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `path` opened for writing (truncated, or appended to with `append`), or CliError("cannot write PATH").
std::ofstream openOutputFile(const std::string& path, bool append = false);

/// Writes `text` to `path` whole or not at all: into a temporary file beside it, then renamed
/// over it, so that a run cut short leaves the previous file or none, never half of one.
/// CliError("cannot write PATH: why") when it cannot.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace dronebee::apps
