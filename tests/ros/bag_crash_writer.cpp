// Test helper: records the nominal mocked mission into argv[1] with small chunks, waits until the
// writer thread has written everything, says "ready" and then waits to be killed (never closing
// the bag), so the test can check that `rosbag reindex` recovers it.
#include <unistd.h>

#include <cstdio>

#include "ros/mission_recorder.hpp"
#include "tests/ros/ros_test_util.hpp"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  dronebee::ros::test::MockedMission m("nominal.json");
  dronebee::ros::RecorderOptions o;
  o.bag_chunk_bytes = 4096;
  o.compression = dronebee::ros::RecorderOptions::Compression::None;
  auto* rec = dronebee::ros::makeBagRecorder(m.tree, argv[1], o).release();  // never closed
  m.fly();
  if (!rec->drain(std::chrono::seconds(30))) return 3;
  std::printf("ready %llu\n", static_cast<unsigned long long>(rec->stats().written));
  std::fflush(stdout);
  for (;;) pause();
}
