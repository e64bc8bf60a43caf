#pragma once
// Where data files (configs/, trees/) are found wherever the user stands, so that a command
// started outside the repository still finds its configs: a path as given (relative to the
// working directory), then under each folder of $DRONEBEE_CONFIG_DIR, then under the source tree
// the program was built from. One search for every file a command or a mission YAML names.
#include <optional>
#include <string>
#include <vector>

namespace dronebee::runtime {

/// A folder to look in, and how to name it in an error ("$DRONEBEE_CONFIG_DIR", "the source tree").
struct SearchDir {
  std::string dir;
  std::string why;
};

/// A path looked at, and the folder it came from.
struct DataFileCandidate {
  std::string path;
  std::string why;
};

/// The folder of last resort: the source tree the program was built from. A program sets it once,
/// at start, from its DRONEBEE_SOURCE_DIR; empty (the default) searches no source tree.
void setSourceTreeDir(const std::string& dir);

/// The folders searched after the working directory: each of $DRONEBEE_CONFIG_DIR
/// (':'-separated; each laid out like the repository, with configs/ and trees/), then the
/// source tree.
std::vector<SearchDir> dataSearchDirs();

/// Every place `path` is looked for, in order and without repeats: as given (relative to the
/// working directory); under each of `first_dirs` (a caller's own folders, e.g. a mission YAML's
/// folder and its parents); under each of dataSearchDirs(). An absolute path only as given.
std::vector<DataFileCandidate> dataFileCandidates(const std::string& path,
                                                  const std::vector<SearchDir>& first_dirs = {});

/// The first candidate that exists (and is not a folder), or nullopt.
std::optional<std::string> tryFindDataFile(const std::string& path, const std::vector<SearchDir>& first_dirs = {});

/// As tryFindDataFile; throws std::runtime_error "PATH: no such file; looked in ..." listing every
/// candidate, so that the user sees where to put the file or what to set.
std::string findDataFile(const std::string& path, const std::vector<SearchDir>& first_dirs = {});

/// "looked in A (the working directory), B ($DRONEBEE_CONFIG_DIR), ...": findDataFile's detail.
std::string describeCandidates(const std::vector<DataFileCandidate>& candidates);

}  // namespace dronebee::runtime
