#include "config/yaml_reader.hpp"

#include <fstream>

namespace dronebee::config {

YamlReader::YamlReader(const std::string& path) : path_(path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the file");
  try {
    root_ = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  if (!root_.IsMap()) throw ConfigError(path + ": expected a mapping at the top level");
}

namespace {
std::string joinKey(const std::string& where, const std::string& key) {
  return where.empty() ? key : where + "." + key;
}
}  // namespace

void YamlReader::Section::fail(const std::string& key, const std::string& what) const {
  int line = -1;
  YAML::Node n = node_[key];
  if (n.IsDefined() && n.Mark().line >= 0) {
    line = n.Mark().line;
  } else if (node_.Mark().line >= 0) {
    line = node_.Mark().line;
  }
  std::string loc = file_->path();
  if (line >= 0) loc += ":" + std::to_string(line + 1);
  throw ConfigError(loc + ": " + joinKey(where_, key) + ": " + what);
}

bool YamlReader::Section::has(const std::string& key) const {
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node YamlReader::Section::child(const std::string& key) const {
  if (!has(key)) fail(key, "missing");
  return node_[key];
}

YamlReader::Section YamlReader::Section::section(const std::string& key) const {
  YAML::Node n = child(key);
  if (!n.IsMap()) fail(key, "expected a mapping");
  return Section(file_, n, joinKey(where_, key));
}

std::vector<YamlReader::Section> YamlReader::Section::list(const std::string& key) const {
  std::vector<Section> out;
  if (!has(key)) return out;
  YAML::Node n = node_[key];
  if (!n.IsSequence()) fail(key, "expected a list");
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (!n[i].IsMap()) fail(key, "item " + std::to_string(i) + " is not a mapping");
    out.emplace_back(file_, n[i], joinKey(where_, key) + "[" + std::to_string(i) + "]");
  }
  return out;
}

double YamlReader::Section::number(const std::string& key) const {
  YAML::Node n = child(key);
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a number, got '" + (n.IsScalar() ? n.Scalar() : std::string("?")) + "'");
  }
}

double YamlReader::Section::number(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

double YamlReader::Section::number(const std::string& key, double lo, double hi) const {
  const double v = number(key);
  if (!(v >= lo && v <= hi)) {
    fail(key, "value " + std::to_string(v) + " outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

int YamlReader::Section::integer(const std::string& key, int lo, int hi) const {
  YAML::Node n = child(key);
  int v = 0;
  try {
    v = n.as<int>();
  } catch (const YAML::Exception&) {
    fail(key, "expected an integer");
  }
  if (v < lo || v > hi) {
    fail(key, "value " + std::to_string(v) + " outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return v;
}

bool YamlReader::Section::boolean(const std::string& key, bool fallback) const {
  if (!has(key)) return fallback;
  try {
    return node_[key].as<bool>();
  } catch (const YAML::Exception&) {
    fail(key, "expected true or false");
  }
}

std::string YamlReader::Section::text(const std::string& key) const {
  YAML::Node n = child(key);
  if (!n.IsScalar()) fail(key, "expected a string");
  return n.Scalar();
}

std::string YamlReader::Section::text(const std::string& key, const std::string& fallback) const {
  return has(key) ? text(key) : fallback;
}

std::vector<double> YamlReader::Section::numbers(const std::string& key) const {
  YAML::Node n = child(key);
  if (!n.IsSequence()) fail(key, "expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    try {
      out.push_back(n[i].as<double>());
    } catch (const YAML::Exception&) {
      fail(key, "item " + std::to_string(i) + " is not a number");
    }
  }
  return out;
}

std::vector<Eigen::Vector3d> YamlReader::Section::points(const std::string& key, std::size_t min_count) const {
  YAML::Node n = child(key);
  if (!n.IsSequence() || n.size() < min_count) {
    fail(key, "expected a list of at least " + std::to_string(min_count) + " [x, y, z] points");
  }
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    std::vector<double> p;
    try {
      p = n[i].as<std::vector<double>>();
    } catch (const YAML::Exception&) {
    }
    if (p.size() != 3) fail(key, "item " + std::to_string(i) + " is not [x, y, z]");
    out.emplace_back(p[0], p[1], p[2]);
  }
  return out;
}

Eigen::Vector3d YamlReader::Section::vec3(const std::string& key) const {
  const std::vector<double> v = numbers(key);
  if (v.size() != 3) fail(key, "expected 3 numbers, got " + std::to_string(v.size()));
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

Eigen::Vector3d YamlReader::Section::vec3(const std::string& key, const Eigen::Vector3d& fallback) const {
  return has(key) ? vec3(key) : fallback;
}

YAML::Node YamlReader::find(const std::string& dotted) const {
  // A chain, not `node = node[key]`: yaml-cpp's Node::operator= writes through to the tree.
  std::vector<YAML::Node> chain{root_};
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = dotted.find('.', begin);
    const std::string key = dotted.substr(begin, end == std::string::npos ? end : end - begin);
    const YAML::Node& parent = chain.back();
    if (!parent.IsMap() || !parent[key]) return YAML::Node(YAML::NodeType::Undefined);
    chain.push_back(parent[key]);
    if (end == std::string::npos) return chain.back();
    begin = end + 1;
  }
}

void YamlReader::readInRange(const std::string& dotted, double& value, double lo, double hi) const {
  read(dotted, value);
  if (!(value >= lo && value <= hi))
    fail(dotted, find(dotted),
         "value " + std::to_string(value) + " outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

void YamlReader::fail(const std::string& dotted, const YAML::Node& node, const std::string& why) const {
  const int line = node.IsDefined() ? node.Mark().line + 1 : 0;
  throw ConfigError(path_ + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + dotted + ": " + why);
}

}  // namespace dronebee::config
