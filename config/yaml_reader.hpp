#pragma once
// The one YAML reader of the project: typed, located access to a configuration file, so that
// every loader (vehicle and sensor descriptions, worlds, controller, estimator, missions) reports
// errors the same way ("file:line: key: what is wrong", as ConfigError). Two ways in: sections
// with required keys and bounds (root().section("rotors").number("mass", 0, 10)), or dotted keys
// that overwrite a default when present (read("tmaf.alpha", alpha)). Only .cpp files that load
// configs include this (it pulls in yaml-cpp).
//
// What a file may hold is what its loader asks for: the reader remembers every key asked for in
// each mapping (present or not), and finish(), the last step of every loader, rejects a key the
// loader never asked for ("seeed: unknown key; did you mean 'seed'?"). The file itself must be a
// non-empty mapping without duplicate keys (checked when it is opened: yaml-cpp keeps the first
// of two equal keys without a word). Numbers are finite: NaN and infinities are never accepted.
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "config/bounds.hpp"
#include "config/config_error.hpp"

namespace dronebee::config {

class YamlReader {
 public:
  /// Opens and parses `path`; throws ConfigError if it is missing, not valid YAML, empty, not a
  /// mapping, or holds a key twice in one mapping.
  explicit YamlReader(const std::string& path);

  /// A view of one mapping inside the file; `where` is the dotted key path for messages.
  class Section {
   public:
    Section(const YamlReader* file, const YAML::Node& node, std::string where);
    bool has(const std::string& key) const;
    Section section(const std::string& key) const;            // required mapping
    std::vector<Section> list(const std::string& key) const;  // optional sequence of mappings
    double number(const std::string& key) const;
    double number(const std::string& key, double fallback) const;
    /// A number with bounds checked (inclusive).
    double number(const std::string& key, double lo, double hi) const;
    /// A number within `bound`.
    double number(const std::string& key, const Bound& bound) const;
    int integer(const std::string& key, int lo, int hi) const;
    bool boolean(const std::string& key, bool fallback) const;
    std::string text(const std::string& key) const;
    std::string text(const std::string& key, const std::string& fallback) const;
    Eigen::Vector3d vec3(const std::string& key) const;
    Eigen::Vector3d vec3(const std::string& key, const Eigen::Vector3d& fallback) const;
    /// Three numbers, each within `bound` ("inertia: each must be > 0").
    Eigen::Vector3d vec3(const std::string& key, const Bound& bound) const;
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
  /// Throws "KEY: missing" unless the dotted key is present (a required section or value).
  void require(const std::string& dotted) const;
  /// Overwrites `value` with the key's value when present; a wrong type (or a number that is not
  /// finite) is an error.
  template <typename T>
  void read(const std::string& dotted, T& value) const {
    const YAML::Node node = find(dotted);
    if (!node.IsDefined()) return;
    if constexpr (std::is_unsigned_v<T>) {
      // yaml-cpp reads "-1" as an unsigned number modulo 2^N.
      if (node.IsScalar() && !node.Scalar().empty() && node.Scalar().front() == '-')
        fail(dotted, node, "expected a whole number >= 0, got " + node.Scalar());
    }
    try {
      value = node.as<T>();
    } catch (const YAML::Exception&) {
      fail(dotted, node, "cannot read the value as the expected type");
    }
    if constexpr (std::is_floating_point_v<T>) {
      if (!Bound::finite().admits(value)) fail(dotted, node, "must be a finite number, got " + node.Scalar());
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
      for (double x : value)
        if (!Bound::finite().admits(x)) fail(dotted, node, "every item must be a finite number");
    }
  }
  /// Like read(), and then the value must satisfy `lo <= value <= hi`.
  void readInRange(const std::string& dotted, double& value, double lo, double hi) const;
  /// Like read(), and then the value (the file's or, when absent, the default) must be in `bound`.
  void readInRange(const std::string& dotted, double& value, const Bound& bound) const;
  /// Throws ConfigError located at `node` (or the file when it is undefined).
  [[noreturn]] void fail(const std::string& dotted, const YAML::Node& node, const std::string& why) const;

  /// The last step of every loader: throws ConfigError for the first key (in file order) that
  /// the loader never asked for, with its line and the nearest key it accepts there.
  void finish() const;

 private:
  /// Remembers that `key` was asked for in the mapping at `where` (and that the mapping was
  /// looked into).
  void noteAsked(const std::string& where, const std::string& key) const;
  void noteSection(const std::string& where) const;
  void checkUnknown(const YAML::Node& node, const std::string& where) const;

  std::string path_;
  YAML::Node root_;
  mutable std::map<std::string, std::set<std::string>> asked_;  // mapping's dotted path -> keys
};

}  // namespace dronebee::config
