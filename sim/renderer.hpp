#pragma once
// Deterministic CPU renderer: a z-buffer rasteriser of textured triangles (room, rig skeleton,
// trellis laths, leaves, stems, and optionally the vehicle's own arm and jaw) plus exact per-pixel
// ray-sphere apples, with Lambert + Blinn-Phong shading under one overhead light. Renders an
// undistorted pinhole image (colour or grey, optical-axis depth and apple instance ids); lens
// distortion is applied afterwards by the camera sensors.
//
// How (deferred shading): pass 1 culls triangles against the view frustum by bounding sphere and
// rasterises the survivors into an inverse-depth + primitive-id buffer (exact per-row spans from
// the edge functions, early z, no per-pixel shading; only leaves evaluate their alpha outline on
// pixels that pass the depth test), then apples are ray-cast into the same buffers; pass 2 shades
// every pixel once from the primitive that won it (texture fetch, tint, light). Single-threaded,
// no randomness: same scene and pose, same bytes. One Renderer renders one frame at a time (it
// keeps per-frame scratch).
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "sim/camera_model.hpp"
#include "sim/textures.hpp"
#include "sim/world.hpp"

namespace dronebee::sim {

enum class RenderMode {
  kColor,  // RenderBuffers::color (linear RGB)
  kGrey,   // RenderBuffers::luma only (0.299 R + 0.587 G + 0.114 B): what the stereo cameras need;
           // depth and label are left as they were (apple_pixels is still counted)
};

/// Pinhole render target.
struct RenderBuffers {
  int width = 0, height = 0;
  std::vector<Eigen::Vector3f> color;  // linear RGB 0..1 (kColor)
  std::vector<float> luma;             // linear luma 0..1 (kGrey)
  std::vector<float> depth;            // m along the optical axis; +inf where nothing was hit (kColor)
  std::vector<std::uint16_t> label;    // 0 or apple id + 1 (kColor)
  std::vector<int> apple_pixels;       // per apple id: pixels its sphere covers ignoring occluders
  // Pass-1 scratch: 1/z (0 = nothing) and the winning primitive (see renderer.cpp).
  std::vector<float> inv_depth;
  std::vector<std::int32_t> prim;
  void resize(int w, int h, std::size_t apples);
};

struct PinholeView {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
};

/// A box drawn with a flat colour (the vehicle's own parts), world frame.
struct PaintedBox {
  OrientedBox box;
  Eigen::Vector3f color = Eigen::Vector3f(0.1f, 0.1f, 0.1f);  // linear RGB
};

class Renderer {
 public:
  Renderer(const World& world, std::uint64_t seed);
  /// Renders the world as it is now (apples where they hang, sway or are held), plus `extra`
  /// boxes (e.g. the vehicle's arm and jaw), in colour or grey.
  void render(const CameraPose& pose, const PinholeView& view, RenderBuffers& out, RenderMode mode = RenderMode::kColor,
              const std::vector<PaintedBox>& extra = {}) const;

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
    bool leaf;               // alpha: leaf outline in uv
    Eigen::Vector3d centre;  // bounding sphere, for frustum culling
    double radius;
  };
  /// Affine function of the pixel position: value(x, y) = c + dx x + dy y.
  struct Plane {
    double c = 0, dx = 0, dy = 0;
    double at(double x, double y) const { return c + dx * x + dy * y; }
  };
  /// What pass 2 needs to shade a pixel of a drawn triangle (1/z, u/z and v/z are affine in
  /// screen space).
  struct ShadeRecord {
    Plane iz, uz, vz;
    const Texture* texture;
    Eigen::Vector3f tint_light;  // tint x light
    bool leaf;
    // The texture's sampling constants, copied here for pass 2, and the luma weights
    // (0.299, 0.587, 0.114) x tint_light for grey rendering.
    const Eigen::Vector3f* texels;
    double scale, offset;
    int mask, shift;
    Eigen::Vector3f luma_weights;
  };
  struct Frame;  // per-render camera set-up and culling planes

  void addQuad(const Eigen::Vector3d& o, const Eigen::Vector3d& e1, const Eigen::Vector3d& e2, double u_scale,
               double v_scale, TextureId tex, const Eigen::Vector3f& tint, bool cull, bool leaf,
               std::vector<Triangle>& into) const;
  void addBox(const OrientedBox& box, std::vector<Triangle>& into) const;
  void addBox(const OrientedBox& box, TextureId tex, const Eigen::Vector3f& tint, std::vector<Triangle>& into) const;
  void drawTriangle(const Triangle& t, const Frame& f, RenderBuffers& out) const;
  void drawApple(const Apple& a, const Frame& f, RenderBuffers& out) const;
  void resolve(const Frame& f, RenderMode mode, RenderBuffers& out) const;
  float shade(const Eigen::Vector3d& normal, const Eigen::Vector3d& view_dir) const;

  const World& world_;
  std::vector<Texture> textures_;
  std::vector<Triangle> static_triangles_;
  Eigen::Vector3d light_dir_;                 // towards the light
  mutable std::vector<ShadeRecord> records_;  // per-frame scratch (pass 1 -> pass 2)
  mutable std::vector<Triangle> dynamic_;     // per-frame scratch (stems, vehicle parts)
};

}  // namespace dronebee::sim
