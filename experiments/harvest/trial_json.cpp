#include "experiments/harvest/trial_json.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "bt_core/loggers/jsonl_trace_logger.hpp"

namespace dronebee::experiments::detail {
namespace {

// ---- the fields, listed once for the writer and the reader -----------------------------------
// Object is const for writing, mutable for reading; `f(name, member)` visits each member. The
// report's names and order are MissionReport::toJson()'s (a test compares the two key sets).

template <class Spec, class F>
void specFields(Spec& s, F& f) {
  f("group", s.group);
  f("world", s.world);
  f("apples", s.apples);
  f("seed", s.seed);
  f("battery", s.battery);
  f("wind", s.wind);
}

template <class Attempt, class F>
void attemptFields(Attempt& a, F& f) {
  f("target", a.target);
  f("apple", a.apple);
  f("start_s", a.start_s);
  f("end_s", a.end_s);
  f("grasp", a.grasp);
  f("delivered", a.delivered);
  f("tree_delivered", a.tree_delivered);
  f("failure", a.failure);
  f("miss", a.miss);
}

template <class Search, class F>
void searchFields(Search& s, F& f) {
  f("started", s.started);
  f("coverage", s.coverage);
  f("coverage_goal", s.coverage_goal);
  f("views", s.views);
  f("max_views", s.max_views);
  f("ended", s.ended);
}

template <class Report, class F>
void reportFields(Report& r, F& f) {
  f("outcome", r.outcome);
  f("tree_status", r.tree_status);
  f("sim_time_s", r.sim_time_s);
  f("wall_time_s", r.wall_time_s);
  f("flight_time_s", r.flight_time_s);
  f("energy_wh", r.energy_wh);
  f("battery_start", r.battery_start);
  f("battery_end", r.battery_end);
  f("apples_in_world", r.apples_in_world);
  f("fruit_detected", r.fruit_detected);
  f("attempted", r.attempted);
  f("grasped_full", r.grasped_full);
  f("grasped_partial", r.grasped_partial);
  f("grasped_trellis", r.grasped_trellis);
  f("delivered", r.delivered);
  f("dropped", r.dropped);
  f("time_per_fruit_s", r.time_per_fruit_s);
  f("ticks", r.ticks);
  f("has_truth", r.has_truth);
  f("fruit_detected_real", r.fruit_detected_real);
  f("tree_delivered", r.tree_delivered);
  f("mission_time_per_fruit_s", r.mission_time_per_fruit_s);
  f("rig", r.rig);
  f("apples_left_seen", r.apples_left_seen);
  f("apples_left_unseen", r.apples_left_unseen);
  f("search", r.search);
  f("search_flight_s", r.search_flight_s);
  f("notes", r.notes);
  f("attempts", r.attempts);
}

template <class Trial, class F>
void trialFields(Trial& t, F& f) {
  specFields(t.spec, f);
  f("error", t.error);
  f("report", t.report);
}

// ---- writer ------------------------------------------------------------------------------------

class Writer {
 public:
  template <class T, class Fields>
  void object(const T& value, Fields fields) {
    out_ += '{';
    first_ = true;
    fields(value, *this);
    out_ += '}';
    first_ = false;
  }

  void operator()(const char* key, const std::string& v) { name(key), out_ += bt::jsonQuote(v); }
  void operator()(const char* key, bool v) { name(key), out_ += v ? "true" : "false"; }
  void operator()(const char* key, int v) { name(key), out_ += std::to_string(v); }
  void operator()(const char* key, std::uint64_t v) { name(key), out_ += std::to_string(v); }
  void operator()(const char* key, double v) { name(key), number(v); }
  void operator()(const char* key, const std::vector<std::string>& v) {
    name(key);
    out_ += '[';
    for (std::size_t i = 0; i < v.size(); ++i) out_ += (i ? "," : "") + bt::jsonQuote(v[i]);
    out_ += ']';
  }
  void operator()(const char* key, const std::vector<runtime::AttemptRecord>& v) {
    name(key);
    out_ += '[';
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (i) out_ += ',';
      object(v[i], [](const auto& a, Writer& w) { attemptFields(a, w); });
    }
    out_ += ']';
  }
  void operator()(const char* key, const services::SearchStatus& s) {
    name(key);
    object(s, [](const auto& x, Writer& w) { searchFields(x, w); });
  }
  void operator()(const char* key, const runtime::MissionReport& r) {
    name(key);
    object(r, [](const auto& x, Writer& w) { reportFields(x, w); });
  }

  std::string take() { return std::move(out_); }

 private:
  void name(const char* key) {
    if (!first_) out_ += ',';
    first_ = false;
    out_ += '"';
    out_ += key;
    out_ += "\":";
  }
  void number(double v) {
    if (!std::isfinite(v)) {
      out_ += "null";
      return;
    }
    // "-0" would read back as the integer 0; "-0.0" keeps the sign.
    if (v == 0 && std::signbit(v)) {
      out_ += "-0.0";
      return;
    }
    char buf[32];
    const auto end = std::to_chars(buf, buf + sizeof buf, v).ptr;  // shortest round-trip form
    out_.append(buf, end);
  }

  std::string out_;
  bool first_ = true;
};

// ---- reader ------------------------------------------------------------------------------------

class Reader {
 public:
  Reader(const nlohmann::json& object, std::string where) : j_(object), where_(std::move(where)) {
    if (!j_.is_object()) fail("", "an object");
  }

  void operator()(const char* key, std::string& v) {
    const auto& x = at(key);
    if (!x.is_string()) fail(key, "a string");
    v = x.get<std::string>();
  }
  void operator()(const char* key, bool& v) {
    const auto& x = at(key);
    if (!x.is_boolean()) fail(key, "true or false");
    v = x.get<bool>();
  }
  void operator()(const char* key, int& v) {
    const auto& x = at(key);
    const bool fits = x.is_number_unsigned()  ? x.get<std::uint64_t>() <= std::numeric_limits<int>::max()
                      : x.is_number_integer() ? x.get<std::int64_t>() >= std::numeric_limits<int>::min()
                                              : false;
    if (!fits) fail(key, "a whole number that fits an int");
    v = x.get<int>();
  }
  void operator()(const char* key, std::uint64_t& v) {
    const auto& x = at(key);
    if (!x.is_number_unsigned()) fail(key, "a whole number >= 0");
    v = x.get<std::uint64_t>();
  }
  void operator()(const char* key, double& v) {
    const auto& x = at(key);
    if (x.is_null()) {
      v = std::numeric_limits<double>::quiet_NaN();  // what the writer makes of a non-finite number
      return;
    }
    if (!x.is_number()) fail(key, "a number or null");
    v = x.get<double>();
  }
  void operator()(const char* key, std::vector<std::string>& v) {
    const auto& x = at(key);
    if (!x.is_array()) fail(key, "an array of strings");
    v.clear();
    for (std::size_t i = 0; i < x.size(); ++i) {
      if (!x[i].is_string()) fail(key + ("[" + std::to_string(i) + "]"), "a string");
      v.push_back(x[i].get<std::string>());
    }
  }
  void operator()(const char* key, std::vector<runtime::AttemptRecord>& v) {
    const auto& x = at(key);
    if (!x.is_array()) fail(key, "an array of attempts");
    v.assign(x.size(), runtime::AttemptRecord{});
    for (std::size_t i = 0; i < x.size(); ++i) {
      Reader sub(x[i], where_ + key + "[" + std::to_string(i) + "].");
      attemptFields(v[i], sub);
    }
  }
  void operator()(const char* key, services::SearchStatus& s) {
    Reader sub(at(key), where_ + key + ".");
    searchFields(s, sub);
  }
  void operator()(const char* key, runtime::MissionReport& r) {
    Reader sub(at(key), where_ + key + ".");
    reportFields(r, sub);
  }

 private:
  const nlohmann::json& at(const char* key) const {
    const auto it = j_.find(key);
    if (it == j_.end()) throw std::runtime_error("\"" + where_ + key + "\" is missing");
    return *it;
  }
  [[noreturn]] void fail(const std::string& key, const char* expected) const {
    const std::string field = where_ + key;
    throw std::runtime_error((field.empty() ? std::string("the trial") : "\"" + field + "\"") + " is not " + expected);
  }

  const nlohmann::json& j_;
  std::string where_;
};

}  // namespace

std::string trialJson(const TrialResult& result) {
  Writer w;
  w.object(result, [](const auto& t, Writer& f) { trialFields(t, f); });
  return w.take();
}

std::string specJson(const TrialSpec& spec) {
  Writer w;
  w.object(spec, [](const auto& s, Writer& f) { specFields(s, f); });
  return w.take();
}

TrialResult parseTrialJson(const std::string& text) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error(std::string("not JSON: ") + e.what());
  }
  TrialResult r;
  Reader in(j, "");
  trialFields(r, in);
  return r;
}

}  // namespace dronebee::experiments::detail
