#pragma once
// Reading configuration YAML with errors a user can act on: file, key and line. Header-only and
// meant for the .cpp files that load configs (it pulls in yaml-cpp; keep it out of other headers).
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace dronebee::services {

class YamlConfig {
 public:
  /// Throws std::runtime_error("<path>: ...") when the file is missing or not YAML.
  explicit YamlConfig(std::string path) : path_(std::move(path)) {
    try {
      root_ = YAML::LoadFile(path_);
    } catch (const YAML::BadFile&) {
      throw std::runtime_error(path_ + ": cannot open the file");
    } catch (const YAML::Exception& e) {
      throw std::runtime_error(path_ + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
    }
  }

  const std::string& path() const { return path_; }

  /// The node at a dotted key ("tmaf.alpha"), or an undefined node when absent.
  YAML::Node find(const std::string& dotted) const {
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

  /// Overwrites `value` with the key's value when present; a wrong type is an error.
  template <typename T>
  void read(const std::string& dotted, T& value) const {
    const YAML::Node node = find(dotted);
    if (!node.IsDefined()) return;
    try {
      value = node.as<T>();
    } catch (const YAML::Exception&) {
      fail(dotted, node, "cannot read the value as the expected type");
    }
  }

  /// Like read(), and then the value must satisfy `lo <= value <= hi`.
  void readInRange(const std::string& dotted, double& value, double lo, double hi) const {
    read(dotted, value);
    if (!(value >= lo && value <= hi)) {
      fail(dotted, find(dotted),
           "value " + std::to_string(value) + " outside [" + std::to_string(lo) + ", " +
               std::to_string(hi) + "]");
    }
  }

  [[noreturn]] void fail(const std::string& dotted, const YAML::Node& node,
                         const std::string& why) const {
    const int line = node.IsDefined() ? node.Mark().line + 1 : 0;
    throw std::runtime_error(path_ + (line > 0 ? ":" + std::to_string(line) : std::string()) +
                             ": " + dotted + ": " + why);
  }

 private:
  std::string path_;
  YAML::Node root_;
};

}  // namespace dronebee::services
