#pragma once
// Deterministic CPU renderer: a z-buffer rasteriser of textured triangles (room, rig skeleton,
// trellis laths, leaves, stems) plus exact per-pixel ray-sphere apples, with Lambert + Blinn-Phong
// shading under one overhead light. Renders an undistorted pinhole image (colour, optical-axis
// depth and apple instance ids); lens distortion is applied afterwards by the camera sensors.
// Single-threaded, no randomness: same scene and pose, same bytes.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "sim/camera_model.hpp"
#include "sim/textures.hpp"
#include "sim/world.hpp"

namespace dronebee::sim {

/// Pinhole render target.
struct RenderBuffers {
  int width = 0, height = 0;
  std::vector<Eigen::Vector3f> color;  // linear RGB 0..1
  std::vector<float> depth;            // m along the optical axis; +inf where nothing was hit
  std::vector<std::uint16_t> label;    // 0 or apple id + 1
  std::vector<int> apple_pixels;       // per apple id: pixels its sphere covers ignoring occluders
  void resize(int w, int h, std::size_t apples);
};

struct PinholeView {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
};

class Renderer {
 public:
  Renderer(const World& world, std::uint64_t seed);
  /// Renders the world as it is now (apples where they hang, sway or are held).
  void render(const CameraPose& pose, const PinholeView& view, RenderBuffers& out) const;

 private:
  struct Vertex {
    Eigen::Vector3d p;
    double u, v;
  };
  struct Triangle {
    Vertex a, b, c;
    Eigen::Vector3f tint;  // multiplies the texture
    TextureId texture;
    Eigen::Vector3d normal;  // world, for shading (two-sided)
    bool cull;               // back-face cull (closed boxes)
    bool leaf;               // alpha: ellipse in uv
  };
  void addQuad(const Eigen::Vector3d& o, const Eigen::Vector3d& e1, const Eigen::Vector3d& e2,
               double u_scale, double v_scale, TextureId tex, const Eigen::Vector3f& tint,
               bool cull, bool leaf, std::vector<Triangle>& into) const;
  void addBox(const OrientedBox& box, std::vector<Triangle>& into) const;
  void drawTriangle(const Triangle& t, const CameraPose& pose, const PinholeView& view,
                    RenderBuffers& out) const;
  void drawApple(const Apple& a, const CameraPose& pose, const PinholeView& view,
                 RenderBuffers& out) const;
  float shade(const Eigen::Vector3d& normal, const Eigen::Vector3d& view_dir) const;

  const World& world_;
  std::vector<Texture> textures_;
  std::vector<Triangle> static_triangles_;
  Eigen::Vector3d light_dir_;  // towards the light
};

}  // namespace dronebee::sim
