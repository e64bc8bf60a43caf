#pragma once
// Two kinds of error a user meets: a tree that cannot be built (file and line known), and a node
// that failed while ticking (its full path known).
#include <stdexcept>
#include <string>

namespace dronebee::bt {

/// A mistake in a tree, found while loading or building it. what() is "file:line: error: msg".
class BuildError : public std::runtime_error {
 public:
  BuildError(std::string file, int line, const std::string& message)
      : std::runtime_error(format(file, line, message)), file_(std::move(file)), line_(line), message_(message) {}
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

  static std::string format(const std::string& file, int line, const std::string& message) {
    std::string out = file.empty() ? std::string("<text>") : file;
    if (line > 0) out += ":" + std::to_string(line);
    return out + ": error: " + message;
  }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

/// An exception thrown while a node was ticking, wrapped once with the path of that node.
class NodeError : public std::runtime_error {
 public:
  NodeError(std::string path, const std::string& message)
      : std::runtime_error(path + ": " + message), path_(std::move(path)), message_(message) {}
  const std::string& path() const { return path_; }
  const std::string& message() const { return message_; }

 private:
  std::string path_;
  std::string message_;
};

/// A script or port error at tick time (unknown variable, type change, bad conversion).
class RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace dronebee::bt
