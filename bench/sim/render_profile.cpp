// Renderer profile and image checksum tool (not a benchmark: deterministic work for callgrind).
// Renders a fixed set of views (hover at take-off, 1 m and 0.6 m from the rig, a sideways look
// at the room) from cam0, cam1 and the RGB-D camera, and prints a checksum of every frame.
//   render_profile [views_repeat] [out_dir|-] [noarm]
// (noarm: without the vehicle's own arm and jaw in the RGB-D view, as before they were drawn)
// With out_dir, writes the frames as PGM/PPM (for before/after comparisons by eye or by diff).
// Profile only the rendering (the world and textures are built outside the collected region):
//   valgrind --tool=callgrind --collect-atstart=no --toggle-collect='*renderViews*'
//       build-sim/bench/sim/render_profile 1
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sim/camera_sensors.hpp"
#include "sim/simulator.hpp"
#include "sim/world.hpp"

namespace dronebee::sim {
namespace {

std::uint64_t fnv(const std::vector<std::uint8_t>& d, std::uint64_t h = 1469598103934665603ull) {
  for (std::uint8_t b : d) h = (h ^ b) * 1099511628211ull;
  return h;
}
std::uint64_t fnv(const std::vector<float>& d, std::uint64_t h = 1469598103934665603ull) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(d.data());
  for (std::size_t i = 0; i < d.size() * sizeof(float); ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

void writePnm(const std::string& path, const services::Image& img) {
  std::ofstream f(path, std::ios::binary);
  f << (img.channels == 1 ? "P5\n" : "P6\n") << img.width << " " << img.height << "\n255\n";
  f.write(reinterpret_cast<const char*>(img.data.data()), static_cast<std::streamsize>(img.data.size()));
}

std::vector<services::Pose> views(const SimulatorConfig& c) {
  std::vector<services::Pose> v;
  auto add = [&](double x, double y, double z, double yaw) {
    services::Pose p;
    p.position = Eigen::Vector3d(x, y, z);
    p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    v.push_back(p);
  };
  const double fx = c.world.rig.front_x;
  add(0.0, 0.0, 1.15, 0.0);             // hover at take-off, 1.8 m from the rig
  add(fx - 1.0, 0.0, 1.15, 0.0);        // 1 m from the rig
  add(fx - 0.6 - 0.84, 0.2, 1.1, 0.0);  // jaw 0.6 m from the rig: servoing distance
  add(0.5, 0.5, 1.5, 1.2);              // looking sideways at the room
  return v;
}

struct Frames {
  services::Image left, right;
  sim::LabelledRgbdFrame rgbd;
};

// Kept out of line so that callgrind can collect exactly the rendering (no hashing, no I/O).
__attribute__((noinline)) Frames renderViews(CameraSensors& cams, const services::Pose& pose) {
  Frames f;
  f.left = cams.renderGrey(0, pose, 0);
  f.right = cams.renderGrey(1, pose, 0);
  f.rgbd = cams.renderRgbd(pose, 0, true);
  return f;
}

std::uint64_t run(CameraSensors& cams, const std::vector<services::Pose>& poses, int repeat, const char* out_dir) {
  std::uint64_t h = 1469598103934665603ull;
  for (int r = 0; r < repeat; ++r) {
    for (std::size_t i = 0; i < poses.size(); ++i) {
      const Frames fr = renderViews(cams, poses[i]);
      const services::Image& l = fr.left;
      const services::Image& rr = fr.right;
      const sim::LabelledRgbdFrame& f = fr.rgbd;
      h = fnv(l.data, h);
      h = fnv(rr.data, h);
      h = fnv(f.color.data, h);
      h = fnv(f.depth.data, h);
      if (r == 0) {
        std::printf("view %zu: cam0 %016llx cam1 %016llx rgb %016llx depth %016llx boxes %zu\n", i,
                    static_cast<unsigned long long>(fnv(l.data)), static_cast<unsigned long long>(fnv(rr.data)),
                    static_cast<unsigned long long>(fnv(f.color.data)),
                    static_cast<unsigned long long>(fnv(f.depth.data)), f.labels.boxes.size());
        if (out_dir) {
          const std::string base = std::string(out_dir) + "/view" + std::to_string(i);
          writePnm(base + "_cam0.pgm", l);
          writePnm(base + "_cam1.pgm", rr);
          writePnm(base + "_rgb.ppm", f.color);
          services::Image d;
          d.width = f.depth.width;
          d.height = f.depth.height;
          d.channels = 1;
          for (float z : f.depth.data)
            d.data.push_back(static_cast<std::uint8_t>(z <= 0 ? 0 : std::min(255.0f, z * 60.0f)));
          writePnm(base + "_depth.pgm", d);
        }
      }
    }
  }
  return h;
}

}  // namespace
}  // namespace dronebee::sim

int main(int argc, char** argv) {
  using namespace dronebee::sim;
  const int repeat = argc > 1 ? std::atoi(argv[1]) : 1;
  const char* out_dir = argc > 2 && std::string(argv[2]) != "-" ? argv[2] : nullptr;
  const bool arm = !(argc > 3 && std::string(argv[3]) == "noarm");
  const std::string root = DRONEBEE_SOURCE_DIR;
  SimulatorConfig c =
      SimulatorConfig::fromFiles(root + "/configs/vehicle/drone_bee.yaml", root + "/configs/worlds/nominal.yaml",
                                 root + "/configs/sensors/default.yaml");
  World world(c.world, 1);
  CameraSensors cams(c.sensors, world, 1);
  if (arm) cams.setVehicleParts(vehicleParts(c.vehicle.jaw, c.vehicle.jaw.jaw_open_radius));
  const std::uint64_t h = run(cams, views(c), repeat, out_dir);
  std::printf("all %016llx\n", static_cast<unsigned long long>(h));
  return 0;
}
