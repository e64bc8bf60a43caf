// Test helper: records the nominal mocked mission into argv[1], flying it until argv[2] seconds of
// its clock (0: to the end), waits until the writer thread has written everything, says
// "ready WRITTEN" and then waits to be killed (never closing the bag), so the tests can check what
// a SIGKILL leaves. argv[3] "small-chunks": uncompressed 4 KiB chunks (the byte threshold);
// "period": LZ4, chunks of any size closed by the 1 s period of the records' clock alone (no
// wall-time close: what survives depends on the mission only).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "ros/mission_recorder.hpp"
#include "tests/ros/ros_test_util.hpp"

int main(int argc, char** argv) {
  if (argc != 4) return 2;
  const double until_s = std::atof(argv[2]);
  const std::string mode = argv[3];
  dronebee::ros::test::MockedMission m("nominal.json");
  dronebee::ros::RecorderOptions o;
  if (mode == "small-chunks") {
    o.bag_chunk_bytes = 4096;
    o.compression = dronebee::ros::RecorderOptions::Compression::None;
  } else if (mode == "period") {
    o.bag_chunk_bytes = 1u << 30;
    o.bag_chunk_period = dronebee::bt::kNanosPerSecond;
    o.bag_chunk_idle = std::chrono::milliseconds(0);
  } else {
    return 2;
  }
  auto* rec = dronebee::ros::makeBagRecorder(m.tree, argv[1], o).release();  // never closed
  const auto until = dronebee::bt::fromSeconds(until_s);
  m.fly({}, until_s > 0 ? static_cast<int>(until / dronebee::ros::test::kTickPeriod) + 1 : 20000);
  if (!rec->drain(std::chrono::seconds(30))) return 3;
  std::printf("ready %llu\n", static_cast<unsigned long long>(rec->stats().written));
  std::fflush(stdout);
  for (;;) pause();
}
