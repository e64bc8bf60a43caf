#include "apps/option_checks.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <utility>

namespace dronebee::apps::checks {
namespace {

std::string show(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

bool parseWhole(const std::string& s, long long& out) {
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(s.c_str(), &end, 10);
  return !s.empty() && end != s.c_str() && *end == '\0' && errno == 0;
}

bool parseNumber(const std::string& s, double& out) {
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s.c_str(), &end);
  return !s.empty() && end != s.c_str() && *end == '\0' && errno == 0 && std::isfinite(out);
}

std::string wholeBounds(long long lo, long long hi) {
  if (hi == LLONG_MAX) return ">= " + std::to_string(lo);
  return "in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

std::string numberBounds(double lo, double hi, bool lo_open, bool hi_open) {
  const double inf = std::numeric_limits<double>::infinity();
  if (hi == inf) return (lo_open ? "> " : ">= ") + show(lo);
  if (lo == -inf) return (hi_open ? "< " : "<= ") + show(hi);
  return std::string("in ") + (lo_open ? "(" : "[") + show(lo) + ", " + show(hi) + (hi_open ? ")" : "]");
}

}  // namespace

CLI::Validator wholeNumber(long long lo, long long hi) {
  const std::string bounds = wholeBounds(lo, hi);
  return CLI::Validator(
      [lo, hi, bounds](std::string& s) -> std::string {
        long long n = 0;
        if (!parseWhole(s, n)) return "must be a whole number " + bounds + ", got '" + s + "'";
        if (n < lo || n > hi) return "must be " + bounds + ", got " + s;
        return {};
      },
      bounds);
}

CLI::Validator count() {
  return wholeNumber(1);
}

CLI::Validator seed() {
  return bounded(config::Bound::wholeIn(0));
}

CLI::Validator number(double lo, double hi, bool lo_open, bool hi_open) {
  const std::string bounds = numberBounds(lo, hi, lo_open, hi_open);
  return CLI::Validator(
      [=](std::string& s) -> std::string {
        double x = 0;
        if (!parseNumber(s, x)) return "must be a number " + bounds + ", got '" + s + "'";
        if (x < lo || x > hi || (lo_open && x == lo) || (hi_open && x == hi)) return "must be " + bounds + ", got " + s;
        return {};
      },
      bounds);
}

CLI::Validator positive() {
  return number(0, std::numeric_limits<double>::infinity(), true);
}

CLI::Validator nonNegative() {
  return number(0, std::numeric_limits<double>::infinity());
}

CLI::Validator fraction() {
  return number(0, 1);
}

CLI::Validator bounded(const config::Bound& bound) {
  const std::string bounds = bound.describe();
  // --help shows the type beside it (UINT:>= 0), which says "whole" already.
  const std::string whole = "a whole number ";
  const std::string help = bounds.rfind(whole, 0) == 0 ? bounds.substr(whole.size()) : bounds;
  return CLI::Validator(
      [bound, bounds](std::string& s) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double x = std::strtod(s.c_str(), &end);
        // nan and inf parse as numbers but are never inside a Bound: said as for any other word.
        if (s.empty() || end == s.c_str() || *end != '\0' || errno != 0 || !std::isfinite(x))
          return "must be " + (bound.whole ? bounds : "a number " + bounds) + ", got '" + s + "'";
        if (!bound.admits(x)) return "must be " + bounds + ", got " + s;
        return {};
      },
      help);
}

namespace {

namespace fs = std::filesystem;

bool writableFolder(const fs::path& dir) {
  std::error_code ec;
  return fs::is_directory(dir, ec) && ::access(dir.c_str(), W_OK | X_OK) == 0;
}

/// Why `path` cannot be written as a file, or "".
std::string whyNotWritable(const std::string& path) {
  if (path.empty()) return "an empty path";
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_directory(p, ec)) return "it is a folder";
  if (fs::exists(p, ec)) return ::access(p.c_str(), W_OK) == 0 ? "" : "the file is not writable";
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  if (!fs::exists(dir, ec)) return "no folder " + dir.string();
  if (!fs::is_directory(dir, ec)) return dir.string() + " is not a folder";
  if (!writableFolder(dir)) return "the folder " + dir.string() + " is not writable";
  return "";
}

/// Why `path` cannot be used (or made) as a folder to write into, or "".
std::string whyNotFolder(const std::string& path) {
  if (path.empty()) return "an empty path";
  std::error_code ec;
  fs::path p = fs::absolute(path, ec);
  if (fs::exists(p, ec)) {
    if (!fs::is_directory(p, ec)) return "it is a file, not a folder";
    return writableFolder(p) ? "" : "the folder is not writable";
  }
  // Made if missing: the nearest existing folder above it must be writable.
  for (p = p.parent_path(); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec)) {
      if (!fs::is_directory(p, ec)) return p.string() + " is a file, not a folder";
      return writableFolder(p) ? "" : "cannot make it: " + p.string() + " is not writable";
    }
    if (p == p.root_path()) break;
  }
  return "cannot make it";
}

}  // namespace

CLI::Validator outputFile() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        const std::string why = whyNotWritable(s);
        return why.empty() ? std::string() : "cannot write " + s + ": " + why;
      },
      "");
}

CLI::Validator outputFolder() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        const std::string why = whyNotFolder(s);
        return why.empty() ? std::string() : "cannot write into the folder " + s + ": " + why;
      },
      "");
}

CLI::Validator inputFolder() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        std::error_code ec;
        if (!fs::exists(s, ec)) return "no folder " + s;
        if (!fs::is_directory(s, ec)) return s + " is a file, not a folder";
        if (::access(s.c_str(), R_OK | X_OK) != 0) return "the folder " + s + " is not readable";
        return {};
      },
      "");
}

CLI::Validator inputFile() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        std::error_code ec;
        if (!fs::exists(s, ec)) return "no such file " + s;
        if (fs::is_directory(s, ec)) return s + " is a folder, not a file";
        if (::access(s.c_str(), R_OK) != 0) return "the file " + s + " is not readable";
        return {};
      },
      "");
}

CLI::Validator oneOf(std::vector<std::string> names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : "|") + n;
  return CLI::Validator(
      [names = std::move(names), list](std::string& s) -> std::string {
        for (const std::string& n : names)
          if (s == n) return {};
        return "must be one of " + list + ", got '" + s + "'";
      },
      list);
}

CLI::Validator shard() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        const auto slash = s.find('/');
        long long i = 0, n = 0;
        if (slash == std::string::npos || !parseWhole(s.substr(0, slash), i) || !parseWhole(s.substr(slash + 1), n) ||
            n < 1 || i < 1 || i > n)
          return "must be I/N with 1 <= I <= N (part I of N), got '" + s + "'";
        return {};
      },
      "I/N");
}

}  // namespace dronebee::apps::checks
