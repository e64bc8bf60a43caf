#include "apps/cli_args.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>

namespace dronebee::apps {

std::ofstream openOutputFile(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw CliError("cannot write " + path);
  return out;
}

CliArgs::CliArgs(std::vector<std::string> args, std::string command_name)
    : raw_(std::move(args)), command_name_(std::move(command_name)) {}

void CliArgs::declare(const std::vector<std::string>& options_with_value,
                      const std::vector<std::string>& flags) const {
  positionals_.clear();
  values_.clear();
  flags_.clear();
  auto has = [](const std::vector<std::string>& v, const std::string& s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  for (std::size_t i = 0; i < raw_.size(); ++i) {
    const std::string& a = raw_[i];
    if (a.rfind("--", 0) != 0 || a == "--") {
      positionals_.push_back(a);
      continue;
    }
    std::string name = a.substr(2);
    std::optional<std::string> inline_value;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (has(flags, name)) {
      if (inline_value) throw CliError("option --" + name + " takes no value");
      flags_[name] = true;
    } else if (has(options_with_value, name)) {
      if (inline_value) {
        values_[name] = *inline_value;
      } else {
        if (i + 1 >= raw_.size()) throw CliError("option --" + name + " needs a value");
        values_[name] = raw_[++i];
      }
    } else {
      throw CliError("unknown option --" + name + " for '" + command_name_ + "'");
    }
  }
}

bool CliArgs::flag(const std::string& name) const { return flags_.count(name) != 0; }

std::optional<std::string> CliArgs::value(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string CliArgs::valueOr(const std::string& name, const std::string& fallback) const {
  return value(name).value_or(fallback);
}

double CliArgs::number(const std::string& name, double fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  char* end = nullptr;
  errno = 0;
  const double d = std::strtod(v->c_str(), &end);
  if (end == v->c_str() || *end != '\0' || errno != 0)
    throw CliError("option --" + name + ": '" + *v + "' is not a number");
  return d;
}

long long CliArgs::integer(const std::string& name, long long fallback) const {
  auto v = value(name);
  if (!v) return fallback;
  char* end = nullptr;
  errno = 0;
  const long long n = std::strtoll(v->c_str(), &end, 10);
  if (end == v->c_str() || *end != '\0' || errno != 0)
    throw CliError("option --" + name + ": '" + *v + "' is not an integer");
  return n;
}

}  // namespace dronebee::apps
