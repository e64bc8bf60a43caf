#include "config/yaml_reader.hpp"

#include <fstream>

#include "config/suggest.hpp"

namespace dronebee::config {

namespace {

std::string lineOf(const YAML::Node& node) {
  return node.Mark().line >= 0 ? std::to_string(node.Mark().line + 1) : std::string("?");
}

/// Every mapping of the tree without two equal keys: yaml-cpp keeps both pairs and finds the first.
void rejectDuplicateKeys(const YAML::Node& node, const std::string& path, const std::string& where) {
  if (node.IsMap()) {
    std::map<std::string, YAML::Node> seen;
    for (const auto& kv : node) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
      const std::string dotted = where.empty() ? key : where + "." + key;
      if (kv.first.IsScalar()) {
        const auto [first, fresh] = seen.emplace(key, kv.first);
        if (!fresh)
          throw ConfigError(path + ":" + lineOf(kv.first) + ": " + dotted + ": duplicate key (first at line " +
                            lineOf(first->second) + "; only one may be given)");
      }
      rejectDuplicateKeys(kv.second, path, dotted);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i)
      rejectDuplicateKeys(node[i], path, where + "[" + std::to_string(i) + "]");
  }
}

}  // namespace

YamlReader::YamlReader(const std::string& path) : path_(path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the file");
  try {
    root_ = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ":" + std::to_string(e.mark.line + 1) + ": invalid YAML: " + e.msg);
  }
  if (!root_.IsDefined() || root_.IsNull())
    throw ConfigError(path + ": the file is empty (expected a mapping of keys)");
  if (!root_.IsMap()) {
    const char* what = root_.IsSequence() ? "a list" : "a single value";
    throw ConfigError(path + ":" + lineOf(root_) + ": expected a mapping of keys at the top level, got " + what);
  }
  rejectDuplicateKeys(root_, path_, "");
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

YamlReader::Section::Section(const YamlReader* file, const YAML::Node& node, std::string where)
    : file_(file), node_(node), where_(std::move(where)) {
  file_->noteSection(where_);
}

bool YamlReader::Section::has(const std::string& key) const {
  file_->noteAsked(where_, key);
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YAML::Node YamlReader::Section::child(const std::string& key) const {
  if (!has(key)) {
    // A misspelt key is the likeliest cause: name it.
    std::string hint;
    if (node_.IsMap())
      for (const auto& kv : node_)
        if (kv.first.IsScalar() && kv.first.Scalar() != key && nearestName(kv.first.Scalar(), {key}))
          hint = " (is '" + kv.first.Scalar() + "' at line " + lineOf(kv.first) + " a misspelling of it?)";
    fail(key, "missing" + hint);
  }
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
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail(key, "expected a number, got '" + (n.IsScalar() ? n.Scalar() : std::string("?")) + "'");
  }
  if (!Bound::finite().admits(v)) fail(key, "expected a finite number, got '" + n.Scalar() + "'");
  return v;
}

double YamlReader::Section::number(const std::string& key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

double YamlReader::Section::number(const std::string& key, double lo, double hi) const {
  return number(key, Bound::closed(lo, hi));
}

double YamlReader::Section::number(const std::string& key, const Bound& bound) const {
  const double v = number(key);
  if (!bound.admits(v)) fail(key, bound.check(v));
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
  const Bound bound = Bound::wholeIn(lo, hi);
  if (!bound.admits(v)) fail(key, bound.check(v));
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
    if (!Bound::finite().admits(out.back())) fail(key, "item " + std::to_string(i) + " is not a finite number");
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
    for (double x : p)
      if (!Bound::finite().admits(x)) fail(key, "item " + std::to_string(i) + " is not [x, y, z] of finite numbers");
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

Eigen::Vector3d YamlReader::Section::vec3(const std::string& key, const Bound& bound) const {
  Eigen::Vector3d v = vec3(key);
  for (int i = 0; i < 3; ++i)
    if (!bound.admits(v[i])) fail(key, "each of the 3 numbers " + bound.check(v[i]));
  return v;
}

YAML::Node YamlReader::find(const std::string& dotted) const {
  // A chain, not `node = node[key]`: yaml-cpp's Node::operator= writes through to the tree.
  std::vector<YAML::Node> chain{root_};
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = dotted.find('.', begin);
    const std::string key = dotted.substr(begin, end == std::string::npos ? end : end - begin);
    const YAML::Node& parent = chain.back();
    noteAsked(begin == 0 ? std::string() : dotted.substr(0, begin - 1), key);
    if (!parent.IsMap() || !parent[key]) return YAML::Node(YAML::NodeType::Undefined);
    chain.push_back(parent[key]);
    if (end == std::string::npos) return chain.back();
    begin = end + 1;
  }
}

void YamlReader::require(const std::string& dotted) const {
  const YAML::Node node = find(dotted);
  if (node.IsDefined() && !node.IsNull()) return;
  const auto dot = dotted.rfind('.');
  // Located at the mapping it belongs in (a top-level key: the file, no line).
  const YAML::Node parent =
      dot == std::string::npos ? YAML::Node(YAML::NodeType::Undefined) : find(dotted.substr(0, dot));
  fail(dotted, parent, "missing (a required key)");
}

void YamlReader::readInRange(const std::string& dotted, double& value, double lo, double hi) const {
  readInRange(dotted, value, Bound::closed(lo, hi));
}

void YamlReader::readInRange(const std::string& dotted, double& value, const Bound& bound) const {
  read(dotted, value);
  if (!bound.admits(value)) fail(dotted, find(dotted), bound.check(value));
}

void YamlReader::fail(const std::string& dotted, const YAML::Node& node, const std::string& why) const {
  const int line = node.IsDefined() ? node.Mark().line + 1 : 0;
  throw ConfigError(path_ + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + dotted + ": " + why);
}

void YamlReader::noteAsked(const std::string& where, const std::string& key) const {
  asked_[where].insert(key);
}

void YamlReader::noteSection(const std::string& where) const {
  asked_[where];
}

void YamlReader::finish() const {
  checkUnknown(root_, "");
}

void YamlReader::checkUnknown(const YAML::Node& node, const std::string& where) const {
  const auto asked = asked_.find(where);
  if (asked == asked_.end()) return;  // read as a whole (or not at all): nothing to check inside
  if (node.IsSequence()) return;
  if (!node.IsMap()) return;
  const std::vector<std::string> known(asked->second.begin(), asked->second.end());
  for (const auto& kv : node) {
    const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("?");
    const std::string dotted = joinKey(where, key);
    if (asked->second.count(key) == 0) {
      std::string what = "unknown key";
      if (auto near = nearestName(key, known)) {
        what += "; did you mean '" + *near + "'?";
      } else if (!known.empty()) {
        std::string list;
        for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
        what += " (known " + (where.empty() ? std::string("at the top level") : "in " + where) + ": " + list + ")";
      }
      throw ConfigError(path_ + ":" + lineOf(kv.first) + ": " + dotted + ": " + what);
    }
    if (kv.second.IsMap()) {
      checkUnknown(kv.second, dotted);
    } else if (kv.second.IsSequence()) {
      for (std::size_t i = 0; i < kv.second.size(); ++i)
        checkUnknown(kv.second[i], dotted + "[" + std::to_string(i) + "]");
    }
  }
}

}  // namespace dronebee::config
