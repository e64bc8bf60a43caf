#pragma once
// Shared by the ROS tests and the logging benchmark: trees/harvest.xml flown on mocks, on a
// simulated clock, with an in-process TransitionRecorder as the reference trace.
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "bt_core/factory.hpp"
#include "bt_core/loggers/transition_recorder.hpp"

namespace dronebee::ros::test {

constexpr bt::Nanoseconds kTickPeriod = 20 * bt::kNanosPerMilli;

struct MockedMission {
  explicit MockedMission(const std::string& mocks) {
    factory.setClock(clock);
    factory.setMocks(std::make_shared<bt::MockSet>(
        bt::MockSet::fromFile(std::string(DRONEBEE_SOURCE_DIR) + "/trees/mocks/" + mocks)));
    factory.registerBehaviorTreeFromFile(std::string(DRONEBEE_SOURCE_DIR) + "/trees/harvest.xml");
    tree = factory.createMainTree();
    tree.addObserver(trace);
  }
  /// Ticks until the root completes; `each_tick` runs after every tick (samples, service calls).
  bt::NodeStatus fly(const std::function<void()>& each_tick = {}, int max_ticks = 20000) {
    bt::NodeStatus s = bt::NodeStatus::RUNNING;
    for (int i = 0; i < max_ticks && s == bt::NodeStatus::RUNNING; ++i) {
      if (i) clock->advance(kTickPeriod);
      s = tree.tickOnce();
      if (each_tick) each_tick();
    }
    return s;
  }
  std::shared_ptr<bt::SimClock> clock = std::make_shared<bt::SimClock>();
  bt::BehaviorTreeFactory factory;
  bt::Tree tree;
  bt::TransitionRecorder trace;
};

/// A scratch file under the build dir (bags never go to the source tree). CTest runs the tests of
/// one binary as parallel processes: every test uses names of its own.
inline std::string scratchPath(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(DRONEBEE_ROS_TEST_DIR);
  std::filesystem::create_directories(dir);
  std::filesystem::remove_all(dir / name);
  return (dir / name).string();
}

/// The command-line ROS tools need Debian's python first on PATH and a writable ROS_HOME.
inline void prepareRosToolEnvironment() {
  const std::string home = std::string(DRONEBEE_ROS_TEST_DIR) + "/ros_home";
  std::filesystem::create_directories(home + "/log");
  const char* path = std::getenv("PATH");
  setenv("PATH", ("/usr/bin:" + std::string(path ? path : "")).c_str(), 1);
  setenv("ROS_HOME", home.c_str(), 1);
  setenv("ROS_LOG_DIR", (home + "/log").c_str(), 1);
}

/// Runs a shell command, returns its stdout; `status` gets the exit status.
inline std::string capture(const std::string& command, int* status = nullptr) {
  std::string out;
  FILE* p = popen(command.c_str(), "r");
  if (!p) return out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
  const int rc = pclose(p);
  if (status) *status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return out;
}

}  // namespace dronebee::ros::test
