// Overhead of `dronebee run --bag` on a simulated mission: the one-apple harvest
// (configs/missions/harvest_sim.yaml, apples 1, seed 1) flown in this process with
//   none - no recorder (telemetry callback off),
//   bag  - MissionRecorder writing an LZ4 bag + TelemetryLog (exactly what `run --bag` records),
// after a warm-up run, REPS times each in ABBA order. Reports the medians of mission.run()'s wall time and of the
// process's CPU time over run() + close (all threads: the recorder's writer is included; on a
// shared machine the CPU figure is the steadier one), the ratios bag/none, the recorder's close
// time and the bag size per minute of flight.
// Usage: bench_ros_mission [REPS=3]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <vector>

#include "ros/mission_recorder.hpp"
#include "ros/telemetry_log.hpp"
#include "runtime/sim/sim_mission.hpp"

using namespace dronebee;
using Clock = std::chrono::steady_clock;

double cpuSeconds() {  // this process, all threads (the recorder's writer included)
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Run {
  double wall_s = 0, cpu_s = 0, close_ms = 0, flight_s = 0, bag_bytes = 0;
  std::uint64_t records = 0, dropped = 0;
};

Run flyOnce(bool bag, const std::string& path) {
  runtime::MissionConfig c =
      runtime::loadMissionConfig(std::string(DRONEBEE_SOURCE_DIR) + "/configs/missions/harvest_sim.yaml");
  c.apple_count = 1;
  std::unique_ptr<ros::TelemetryLog> log;
  runtime::RunOptions o;
  if (bag) o.on_telemetry = [&log](const runtime::MissionTelemetry& t) { log->onTelemetry(t); };
  runtime::SimMission mission(c, o);
  std::unique_ptr<ros::MissionRecorder> rec;
  if (bag) {
    rec = ros::makeBagRecorder(mission.tree(), path);
    mission.setServiceCallLogger(rec.get());
    log = std::make_unique<ros::TelemetryLog>(*rec, mission);
  }
  const double c0 = cpuSeconds();
  const auto t0 = Clock::now();
  const runtime::MissionReport r = mission.run();
  const auto t1 = Clock::now();
  Run out;
  if (rec) {
    log->onReport(r);
    mission.setServiceCallLogger(nullptr);
    rec->close();
    out.records = rec->stats().written;
    out.dropped = rec->stats().dropped;
    out.bag_bytes = static_cast<double>(std::filesystem::file_size(path));
  }
  out.close_ms = std::chrono::duration<double, std::milli>(Clock::now() - t1).count();
  out.cpu_s = cpuSeconds() - c0;
  out.wall_s = std::chrono::duration<double>(t1 - t0).count();
  out.flight_s = r.flight_time_s;
  return out;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const std::filesystem::path dir(DRONEBEE_ROS_TEST_DIR);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "bench_mission.bag").string();
  std::vector<double> wall[2], cpu[2], close_ms;
  Run last;
  flyOnce(false, path);  // warm-up: first-run costs (page faults, caches) go to neither mode
  for (int i = 0; i < reps; ++i)
    for (int k = 0; k < 2; ++k) {
      const int mode = (i % 2) ? 1 - k : k;  // none-bag, bag-none, ...: drifts in load cancel
      const Run r = flyOnce(mode == 1, path);
      wall[mode].push_back(r.wall_s);
      cpu[mode].push_back(r.cpu_s);
      if (mode == 1) {
        close_ms.push_back(r.close_ms);
        last = r;
      }
    }
  const double none = median(wall[0]), bag = median(wall[1]);
  const double cnone = median(cpu[0]), cbag = median(cpu[1]);
  std::printf("%-5s %16s %8s %15s %8s %11s %9s %9s %12s\n", "mode", "run() wall (med)", "ratio", "CPU, all threads",
              "ratio", "close (ms)", "records", "dropped", "bag MB/min");
  std::printf("%-5s %14.2f s %8.3f %13.2f s %8.3f %11s %9s %9s %12s\n", "none", none, 1.0, cnone, 1.0, "-", "-", "-",
              "-");
  std::printf("%-5s %14.2f s %8.3f %13.2f s %8.3f %11.1f %9llu %9llu %12.3f\n", "bag", bag, bag / none, cbag,
              cbag / cnone, median(close_ms), static_cast<unsigned long long>(last.records),
              static_cast<unsigned long long>(last.dropped), last.bag_bytes / 1e6 / (last.flight_s / 60.0));
  std::printf(
      "mission: harvest_sim.yaml, 1 apple, seed 1, %.1f s of flight per run, %d repetitions each (ABBA order after a "
      "warm-up)\n",
      last.flight_s, reps);
  return 0;
}
