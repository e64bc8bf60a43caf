#include "bt_core/mocks.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bt_core/errors.hpp"

namespace dronebee::bt {

bool globMatch(std::string_view pattern, std::string_view text) {
  // Iterative matcher with one backtrack point: linear in practice, never exponential.
  std::size_t p = 0, t = 0, star = std::string_view::npos, mark = 0;
  while (t < text.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == text[t])) {
      ++p;
      ++t;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      mark = t;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      t = ++mark;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

const MockRule* MockSet::match(const std::string& registration_id, const std::string& path) const {
  for (const auto& r : rules_) {
    if (!r.id_glob.empty() && globMatch(r.id_glob, registration_id)) return &r;
    if (!r.path_glob.empty() && globMatch(r.path_glob, path)) return &r;
  }
  return nullptr;
}

namespace {
// Clock times a mock waits, in ms: up to 1e10 ms (about 116 days) they convert to nanoseconds
// exactly enough and far from the int64 limit.
constexpr double kMaxMockMillis = 1e10;

Nanoseconds parseMillis(const std::string& key, const nlohmann::json& j, const std::string& where) {
  if (!j.is_number()) throw BuildError(where, 0, "\"" + key + "\" must be a number of milliseconds, got " + j.dump());
  const double ms = j.get<double>();
  if (!(ms >= 0 && ms <= kMaxMockMillis))
    throw BuildError(where, 0,
                     "\"" + key + "\": " + j.dump() + " is out of range: give 0 to " +
                         nlohmann::json(kMaxMockMillis).dump() + " ms");
  return fromMillis(ms);
}

int parseTicks(const nlohmann::json& j, const std::string& where) {
  if (!j.is_number_integer() || j.get<std::int64_t>() < 0 || j.get<std::int64_t>() > 1'000'000'000)
    throw BuildError(where, 0,
                     "\"running_ticks\": " + j.dump() + " is out of range: give a whole number 0 to 1000000000");
  return static_cast<int>(j.get<std::int64_t>());
}

NodeStatus parseStatus(const nlohmann::json& j, const std::string& where) {
  if (!j.is_string()) throw BuildError(where, 0, "a status must be a string such as \"SUCCESS\"");
  auto s = statusFromString(j.get<std::string>());
  if (!s || *s == NodeStatus::IDLE)
    throw BuildError(where, 0, "'" + j.get<std::string>() + "' is not RUNNING, SUCCESS, FAILURE or SKIPPED");
  return *s;
}
}  // namespace

MockSet MockSet::fromJson(const std::string& text, const std::string& origin) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw BuildError(origin, 0, std::string("malformed JSON: ") + e.what());
  }
  if (!doc.is_object() || !doc.contains("mocks") || !doc["mocks"].is_array())
    throw BuildError(origin, 0, "a mock file is an object with a \"mocks\" array");
  MockSet set;
  std::map<std::string, std::size_t> first_with;  // "id X" / "path X" -> index of its first rule
  const auto& rules = doc["mocks"];
  for (std::size_t i = 0; i < rules.size(); ++i) {
    const auto& r = rules[i];
    const std::string where = origin + ": mocks[" + std::to_string(i) + "]";
    if (!r.is_object()) throw BuildError(where, 0, "each mock is an object");
    MockRule rule;
    rule.origin = where;
    for (const auto& [key, value] : r.items()) {
      if (key == "id" && value.is_string())
        rule.id_glob = value.get<std::string>();
      else if (key == "path" && value.is_string())
        rule.path_glob = value.get<std::string>();
      else if (key == "status")
        rule.behaviour.status = parseStatus(value, where);
      else if (key == "sequence" && value.is_array()) {
        for (const auto& s : value) rule.behaviour.sequence.push_back(parseStatus(s, where));
        if (rule.behaviour.sequence.empty()) throw BuildError(where, 0, "\"sequence\" is empty");
      } else if (key == "running_ticks") {
        rule.behaviour.running_ticks = parseTicks(value, where);
      } else if (key == "running_ms") {
        rule.behaviour.running_time = parseMillis(key, value, where);
      } else if (key == "outputs" && value.is_object()) {
        for (const auto& [port, v] : value.items())
          rule.behaviour.outputs[port] = v.is_string() ? v.get<std::string>() : v.dump();
      } else if (key == "script" && value.is_string()) {
        rule.behaviour.script = value.get<std::string>();
      } else if (key == "after_ms") {
        rule.behaviour.switch_after = parseMillis(key, value, where);
      } else if (key == "then") {
        rule.behaviour.then = parseStatus(value, where);
      } else if (key == "comment") {
      } else {
        throw BuildError(where, 0, "unknown or ill-typed field \"" + key + "\"");
      }
    }
    if (rule.id_glob.empty() == rule.path_glob.empty())
      throw BuildError(where, 0, "give exactly one of \"id\" or \"path\"");
    if (rule.behaviour.status == NodeStatus::RUNNING && rule.behaviour.sequence.empty())
      throw BuildError(where, 0, "\"status\" is the final result: SUCCESS, FAILURE or SKIPPED");
    // the first rule that matches wins, so a second one for the same id or path never plays
    const std::string selector = rule.id_glob.empty() ? "path '" + rule.path_glob + "'" : "id '" + rule.id_glob + "'";
    if (auto [it, fresh] = first_with.emplace(selector, i); !fresh)
      throw BuildError(where, 0,
                       "a second mock for " + selector + " (the first is mocks[" + std::to_string(it->second) +
                           "], which wins): merge them");
    set.add(std::move(rule));
  }
  return set;
}

MockSet MockSet::fromFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw BuildError(path, 0, "cannot open mock file");
  std::stringstream ss;
  ss << in.rdbuf();
  return fromJson(ss.str(), path);
}

}  // namespace dronebee::bt
