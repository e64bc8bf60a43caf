#pragma once
// The one YAML reader of the project: typed, located access to a configuration file, so that
// every loader (vehicle and sensor descriptions, worlds, controller, estimator, missions) reports
// errors the same way ("file:line: key: what is wrong", as ConfigError). Two ways in: sections
// with required keys and bounds (root().section("rotors").number("mass", 0, 10)), or dotted keys
// that overwrite a default when present (read("tmaf.alpha", alpha)). Only .cpp files that load
// configs include this (it pulls in yaml-cpp).
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "config/config_error.hpp"

namespace dronebee::config {

class YamlReader {
 public:
  /// Opens and parses `path`; throws ConfigError if it is missing or not valid YAML.
  explicit YamlReader(const std::string& path);

  /// A view of one mapping inside the file; `where` is the dotted key path for messages.
  class Section {
   public:
    Section(const YamlReader* file, const YAML::Node& node, std::string where)
        : file_(file), node_(node), where_(std::move(where)) {}
    bool has(const std::string& key) const;
    Section section(const std::string& key) const;            // required mapping
    std::vector<Section> list(const std::string& key) const;  // optional sequence of mappings
    double number(const std::string& key) const;
    double number(const std::string& key, double fallback) const;
    /// A number with bounds checked (inclusive).
    double number(const std::string& key, double lo, double hi) const;
    int integer(const std::string& key, int lo, int hi) const;
    bool boolean(const std::string& key, bool fallback) const;
    std::string text(const std::string& key) const;
    std::string text(const std::string& key, const std::string& fallback) const;
    Eigen::Vector3d vec3(const std::string& key) const;
    Eigen::Vector3d vec3(const std::string& key, const Eigen::Vector3d& fallback) const;
    std::vector<double> numbers(const std::string& key) const;
    /// A list of [x, y, z] points with at least `min_count` entries.
    std::vector<Eigen::Vector3d> points(const std::string& key, std::size_t min_count) const;
    /// Throws ConfigError located at this section's key (or its child `key`).
    [[noreturn]] void fail(const std::string& key, const std::string& what) const;

   private:
    YAML::Node child(const std::string& key) const;  // required
    const YamlReader* file_;
    YAML::Node node_;
    std::string where_;
  };

  Section root() const { return Section(this, root_, ""); }
  const std::string& path() const { return path_; }

  // ---- dotted keys ("tmaf.alpha"): optional values over defaults ----------------------------
  /// The node at a dotted key, or an undefined node when absent.
  YAML::Node find(const std::string& dotted) const;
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
  void readInRange(const std::string& dotted, double& value, double lo, double hi) const;
  /// Throws ConfigError located at `node` (or the file when it is undefined).
  [[noreturn]] void fail(const std::string& dotted, const YAML::Node& node, const std::string& why) const;

 private:
  std::string path_;
  YAML::Node root_;
};

}  // namespace dronebee::config
