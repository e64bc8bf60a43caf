#include "estimation/fruit_map_io.hpp"

#include <fstream>
#include <iomanip>
#include <limits>
#include <sstream>

namespace dronebee::estimation {

using services::FruitInstance;

namespace {

constexpr const char* kHeader = "# dronebee fruit map v1";
constexpr const char* kColumns =
    "# id state confirmed observations first_seen_ns last_seen_ns radius x y z cxx cxy cxz cyy cyz czz";

}  // namespace

void writeFruitMapText(const std::vector<FruitInstance>& instances, std::ostream& out) {
  out << kHeader << "\n" << kColumns << "\n";
  out << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (const FruitInstance& i : instances) {
    const Eigen::Matrix3d& c = i.covariance;
    out << i.id << ' ' << services::toString(i.state) << ' ' << (i.confirmed ? 1 : 0) << ' ' << i.observations << ' '
        << i.first_seen << ' ' << i.last_seen << ' ' << i.radius << ' ' << i.position.x() << ' ' << i.position.y()
        << ' ' << i.position.z() << ' ' << c(0, 0) << ' ' << c(0, 1) << ' ' << c(0, 2) << ' ' << c(1, 1) << ' '
        << c(1, 2) << ' ' << c(2, 2) << "\n";
  }
}

std::vector<FruitInstance> readFruitMapText(std::istream& in, const std::string& source) {
  std::vector<FruitInstance> out;
  std::string line;
  int line_no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = source + ":" + std::to_string(line_no) + ": ";
    if (line_no == 1) {
      if (line != kHeader) throw FruitMapFormatError(where + "not a fruit map (expected '" + kHeader + "')");
      header = true;
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ss(line);
    FruitInstance i;
    std::string state;
    int confirmed = 0;
    double c[6];
    ss >> i.id >> state >> confirmed >> i.observations >> i.first_seen >> i.last_seen >> i.radius >> i.position.x() >>
        i.position.y() >> i.position.z();
    for (double& v : c) ss >> v;
    std::string extra;
    if (ss.fail() || (ss >> extra))
      throw FruitMapFormatError(where + "expected 16 fields: " + std::string(kColumns + 2));
    if (!services::fruitStateFromString(state, i.state)) {
      throw FruitMapFormatError(where + "unknown state '" + state + "'");
    }
    for (const FruitInstance& prev : out) {
      if (prev.id == i.id) throw FruitMapFormatError(where + "duplicate id " + std::to_string(i.id));
    }
    i.confirmed = confirmed != 0;
    i.covariance << c[0], c[1], c[2], c[1], c[3], c[4], c[2], c[4], c[5];
    out.push_back(i);
  }
  if (!header) throw FruitMapFormatError(source + ": empty file, not a fruit map");
  return out;
}

void saveFruitMap(const std::vector<FruitInstance>& instances, const std::string& path) {
  std::ofstream f(path);
  if (!f) throw FruitMapFormatError("cannot write fruit map '" + path + "'");
  writeFruitMapText(instances, f);
  if (!f) throw FruitMapFormatError("error writing fruit map '" + path + "'");
}

std::vector<FruitInstance> loadFruitMap(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw FruitMapFormatError("cannot open fruit map '" + path + "'");
  return readFruitMapText(f, path);
}

void writeFruitMapJson(const std::vector<FruitInstance>& instances, std::ostream& out) {
  std::ostringstream s;
  s << std::setprecision(9);
  s << "{\"instances\": [";
  for (std::size_t k = 0; k < instances.size(); ++k) {
    const FruitInstance& i = instances[k];
    const Eigen::Matrix3d& c = i.covariance;
    s << (k ? ",\n  " : "\n  ") << "{\"id\": " << i.id << ", \"state\": \"" << services::toString(i.state)
      << "\", \"confirmed\": " << (i.confirmed ? "true" : "false") << ", \"observations\": " << i.observations
      << ", \"first_seen_ns\": " << i.first_seen << ", \"last_seen_ns\": " << i.last_seen
      << ", \"radius\": " << i.radius << ", \"position\": [" << i.position.x() << ", " << i.position.y() << ", "
      << i.position.z() << "], \"covariance\": [[" << c(0, 0) << ", " << c(0, 1) << ", " << c(0, 2) << "], [" << c(1, 0)
      << ", " << c(1, 1) << ", " << c(1, 2) << "], [" << c(2, 0) << ", " << c(2, 1) << ", " << c(2, 2) << "]]}";
  }
  s << (instances.empty() ? "" : "\n") << "]}\n";
  out << s.str();
}

}  // namespace dronebee::estimation
