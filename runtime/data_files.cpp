#include "runtime/data_files.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace dronebee::runtime {

namespace fs = std::filesystem;

namespace {

std::string& sourceTreeDir() {
  static std::string dir;  // function-local: set by main before anything looks up a file
  return dir;
}

bool isFile(const std::string& path) {
  std::error_code ec;
  return fs::exists(path, ec) && !fs::is_directory(path, ec);
}

}  // namespace

void setSourceTreeDir(const std::string& dir) {
  sourceTreeDir() = dir;
}

std::vector<SearchDir> dataSearchDirs() {
  std::vector<SearchDir> dirs;
  if (const char* env = std::getenv("DRONEBEE_CONFIG_DIR"); env && *env) {
    std::stringstream list(env);
    for (std::string dir; std::getline(list, dir, ':');)
      if (!dir.empty()) dirs.push_back({dir, "$DRONEBEE_CONFIG_DIR"});
  }
  if (!sourceTreeDir().empty()) dirs.push_back({sourceTreeDir(), "the source tree"});
  return dirs;
}

std::vector<DataFileCandidate> dataFileCandidates(const std::string& path, const std::vector<SearchDir>& first_dirs) {
  const fs::path p(path);
  if (p.is_absolute()) return {{path, "as given"}};
  std::vector<DataFileCandidate> out;
  std::error_code ec;
  const fs::path cwd = fs::current_path(ec);
  out.push_back({path, "the working directory" + (ec ? std::string() : ", " + cwd.string())});
  auto add = [&](const SearchDir& d) {
    const std::string candidate = (fs::path(d.dir) / p).lexically_normal().string();
    // The working directory is often one of the folders (the repository root): look there once.
    const std::string absolute = fs::absolute(candidate, ec).lexically_normal().string();
    for (const DataFileCandidate& c : out)
      if (c.path == candidate || fs::absolute(c.path, ec).lexically_normal().string() == absolute) return;
    out.push_back({candidate, d.why});
  };
  for (const SearchDir& d : first_dirs) add(d);
  for (const SearchDir& d : dataSearchDirs()) add(d);
  return out;
}

std::optional<std::string> tryFindDataFile(const std::string& path, const std::vector<SearchDir>& first_dirs) {
  if (path.empty()) return std::nullopt;
  for (const DataFileCandidate& c : dataFileCandidates(path, first_dirs))
    if (isFile(c.path)) return c.path;
  return std::nullopt;
}

std::string findDataFile(const std::string& path, const std::vector<SearchDir>& first_dirs) {
  if (auto found = tryFindDataFile(path, first_dirs)) return *found;
  if (path.empty()) throw std::runtime_error("empty file name");
  throw std::runtime_error(path + ": no such file; " + describeCandidates(dataFileCandidates(path, first_dirs)));
}

std::string describeCandidates(const std::vector<DataFileCandidate>& candidates) {
  std::string out = "looked in";
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    out += (i ? ", " : " ") + candidates[i].path;
    // Candidates from one source (a config's folder and its parents) share one note.
    if (i + 1 == candidates.size() || candidates[i + 1].why != candidates[i].why) out += " (" + candidates[i].why + ")";
  }
  const char* env = std::getenv("DRONEBEE_CONFIG_DIR");
  if (!env || !*env) out += "; DRONEBEE_CONFIG_DIR (a folder holding configs/ and trees/) is not set";
  return out;
}

}  // namespace dronebee::runtime
