// Overhead of recording a mission: the mocked harvest mission (trees/harvest.xml on
// trees/mocks/nominal.json, 20 ms ticks) flown repeatedly in this process with
//   none    - no logger,
//   queue   - MissionRecorder with no sink (events converted to messages and queued; the writer
//             thread discards them),
//   bag     - MissionRecorder writing an LZ4 bag (the default),
// reporting median ticks/s (wall clock of the tick loop only; the recorder's close is timed
// separately), the ratio to `none`, and the bag size per minute of mission clock.
// Usage: bench_ros_logging [REPETITIONS=7]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "ros/mission_recorder.hpp"
#include "tests/ros/ros_test_util.hpp"

using namespace dronebee;
using Clock = std::chrono::steady_clock;

struct Run {
  double ticks_per_s = 0;
  double close_ms = 0;
  std::uint64_t dropped = 0;
  double bag_bytes = 0;
  double mission_s = 0;
};

Run flyOnce(int mode, const std::string& bag) {
  ros::test::MockedMission m("nominal.json");
  std::unique_ptr<ros::MissionRecorder> rec;
  if (mode == 1) rec = std::make_unique<ros::MissionRecorder>(m.tree, ros::RecorderOptions{});
  if (mode == 2) rec = ros::makeBagRecorder(m.tree, bag);
  const auto t0 = Clock::now();
  m.fly();
  const auto t1 = Clock::now();
  Run r;
  if (rec) {
    rec->close();
    r.dropped = rec->stats().dropped;
  }
  const auto t2 = Clock::now();
  r.ticks_per_s = static_cast<double>(m.tree.tickCount()) / std::chrono::duration<double>(t1 - t0).count();
  r.close_ms = std::chrono::duration<double, std::milli>(t2 - t1).count();
  r.mission_s = bt::toSeconds(m.clock->now());
  if (mode == 2) r.bag_bytes = static_cast<double>(std::filesystem::file_size(bag));
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 7;
  const std::string bag = ros::test::scratchPath("bench.bag");
  const char* names[] = {"none", "queue", "bag"};
  double base = 0;
  std::printf("%-6s %14s %10s %12s %9s %14s\n", "mode", "ticks/s (med)", "ratio", "close (ms)", "dropped",
              "bag MB/min");
  for (int mode = 0; mode < 3; ++mode) {
    std::vector<double> tps, close_ms;
    Run last;
    flyOnce(mode, bag);  // warm-up
    for (int i = 0; i < reps; ++i) {
      last = flyOnce(mode, bag);
      tps.push_back(last.ticks_per_s);
      close_ms.push_back(last.close_ms);
    }
    const double med = median(tps);
    if (mode == 0) base = med;
    const double mb_per_min = last.bag_bytes / 1e6 / (last.mission_s / 60.0);
    std::printf("%-6s %14.0f %10.3f %12.2f %9llu %14.3f\n", names[mode], med, med / base, median(close_ms),
                static_cast<unsigned long long>(last.dropped), mb_per_min);
  }
  std::printf("mission: %s, %.2f s of clock per run, %d repetitions\n", "harvest.xml on nominal.json",
              flyOnce(0, bag).mission_s, reps);
  return 0;
}
