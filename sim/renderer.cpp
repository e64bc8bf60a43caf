#include "sim/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dronebee::sim {

namespace {

constexpr double kNear = 0.03;  // m, near clipping plane
constexpr float kAmbient = 0.42f;

struct ClipVertex {
  Eigen::Vector3d p;  // camera frame
  double u, v;
};

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, double t) {
  return {a.p + t * (b.p - a.p), a.u + t * (b.u - a.u), a.v + t * (b.v - a.v)};
}

}  // namespace

void RenderBuffers::resize(int w, int h, std::size_t apples) {
  width = w;
  height = h;
  const std::size_t n = static_cast<std::size_t>(w * h);
  color.assign(n, Eigen::Vector3f::Zero());
  depth.assign(n, std::numeric_limits<float>::infinity());
  label.assign(n, 0);
  apple_pixels.assign(apples, 0);
}

Renderer::Renderer(const World& world, std::uint64_t seed)
    : world_(world), textures_(makeTextures(seed)),
      light_dir_(Eigen::Vector3d(-0.3, 0.2, 1.0).normalized()) {
  const WorldParams& p = world.params();
  const RoomParams& r = p.room;
  const Eigen::Vector3f white(1, 1, 1);
  // Room (inward-facing, textures in metres: floor 2 m, walls 4 m per repeat).
  addQuad({r.x_min, r.y_min, 0}, {r.x_max - r.x_min, 0, 0}, {0, r.y_max - r.y_min, 0}, 0.5, 0.5,
          TextureId::kFloor, white, false, false, static_triangles_);
  addQuad({r.x_min, r.y_min, r.height}, {r.x_max - r.x_min, 0, 0}, {0, r.y_max - r.y_min, 0}, 0.5,
          0.5, TextureId::kCeiling, white, false, false, static_triangles_);
  addQuad({r.x_max, r.y_min, 0}, {0, r.y_max - r.y_min, 0}, {0, 0, r.height}, 0.25, 0.25,
          TextureId::kWall, white, false, false, static_triangles_);
  addQuad({r.x_min, r.y_max, 0}, {0, r.y_min - r.y_max, 0}, {0, 0, r.height}, 0.25, 0.25,
          TextureId::kWall, Eigen::Vector3f(0.95f, 0.97f, 1.0f), false, false, static_triangles_);
  addQuad({r.x_min, r.y_min, 0}, {r.x_max - r.x_min, 0, 0}, {0, 0, r.height}, 0.25, 0.25,
          TextureId::kWall, Eigen::Vector3f(1.0f, 0.97f, 0.93f), false, false, static_triangles_);
  addQuad({r.x_max, r.y_max, 0}, {r.x_min - r.x_max, 0, 0}, {0, 0, r.height}, 0.25, 0.25,
          TextureId::kWall, Eigen::Vector3f(0.97f, 1.0f, 0.95f), false, false, static_triangles_);
  for (const OrientedBox& b : world.boxes()) addBox(b, static_triangles_);
  for (const Leaf& l : world.leaves()) {
    const Eigen::Vector3d e1 = 2 * l.half_length * l.u, e2 = 2 * l.half_width * l.v;
    addQuad(l.center - 0.5 * e1 - 0.5 * e2, e1, e2, 1.0, 1.0, TextureId::kLeaf, l.color, false, true,
            static_triangles_);
  }
}

void Renderer::addQuad(const Eigen::Vector3d& o, const Eigen::Vector3d& e1,
                       const Eigen::Vector3d& e2, double u_scale, double v_scale, TextureId tex,
                       const Eigen::Vector3f& tint, bool cull, bool leaf,
                       std::vector<Triangle>& into) const {
  // u along e1, v along e2, in texture repeats (scale = repeats per metre; 1 = whole quad for leaves).
  const double su = leaf ? 1.0 : e1.norm() * u_scale, sv = leaf ? 1.0 : e2.norm() * v_scale;
  const Vertex v00{o, 0, 0}, v10{o + e1, su, 0}, v11{o + e1 + e2, su, sv}, v01{o + e2, 0, sv};
  const Eigen::Vector3d n = e1.cross(e2).normalized();
  into.push_back(Triangle{v00, v10, v11, tint, tex, n, cull, leaf});
  into.push_back(Triangle{v00, v11, v01, tint, tex, n, cull, leaf});
}

void Renderer::addBox(const OrientedBox& b, std::vector<Triangle>& into) const {
  const TextureId tex = b.material == BoxMaterial::kWood        ? TextureId::kWood
                        : b.material == BoxMaterial::kAluminium ? TextureId::kAluminium
                                                                : TextureId::kStem;
  const Eigen::Vector3f tint(1, 1, 1);
  for (int axis = 0; axis < 3; ++axis) {
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    for (int sign : {-1, 1}) {
      const Eigen::Vector3d n = sign * b.axes.col(axis);
      Eigen::Vector3d e1 = 2 * b.half(a1) * b.axes.col(a1), e2 = 2 * b.half(a2) * b.axes.col(a2);
      if (sign < 0) std::swap(e1, e2);  // keep e1 x e2 along the outward normal
      const Eigen::Vector3d o = b.center + b.half(axis) * n - 0.5 * e1 - 0.5 * e2;
      addQuad(o, e1, e2, 4.0, 4.0, tex, tint, true, false, into);
    }
  }
}

float Renderer::shade(const Eigen::Vector3d& normal, const Eigen::Vector3d& view_dir) const {
  Eigen::Vector3d n = normal;
  if (n.dot(view_dir) > 0) n = -n;  // two-sided: face the viewer
  const double lambert = std::max(0.0, n.dot(light_dir_));
  return kAmbient + (1.0f - kAmbient) * static_cast<float>(lambert);
}

void Renderer::drawTriangle(const Triangle& t, const CameraPose& pose, const PinholeView& view,
                            RenderBuffers& out) const {
  ClipVertex in[3] = {{pose.toCamera(t.a.p), t.a.u, t.a.v},
                      {pose.toCamera(t.b.p), t.b.u, t.b.v},
                      {pose.toCamera(t.c.p), t.c.u, t.c.v}};
  const Eigen::Vector3d n_cam = pose.rotation.transpose() * t.normal;
  if (t.cull && n_cam.dot(in[0].p) >= 0) return;  // back face
  // Clip against the near plane (Sutherland-Hodgman, one plane).
  ClipVertex poly[4];
  int count = 0;
  for (int i = 0; i < 3; ++i) {
    const ClipVertex& a = in[i];
    const ClipVertex& b = in[(i + 1) % 3];
    const bool ia = a.p.z() >= kNear, ib = b.p.z() >= kNear;
    if (ia) poly[count++] = a;
    if (ia != ib) poly[count++] = lerp(a, b, (kNear - a.p.z()) / (b.p.z() - a.p.z()));
  }
  if (count < 3) return;
  const Eigen::Vector3d view_dir = (t.a.p - pose.position).normalized();
  const float light = shade(t.normal, view_dir);
  const Texture& tex = textures_[static_cast<std::size_t>(t.texture)];
  for (int k = 1; k + 1 < count; ++k) {
    const ClipVertex* v[3] = {&poly[0], &poly[k], &poly[k + 1]};
    double sx[3], sy[3], iz[3], uz[3], vz[3];
    for (int i = 0; i < 3; ++i) {
      iz[i] = 1.0 / v[i]->p.z();
      sx[i] = view.fx * v[i]->p.x() * iz[i] + view.cx;
      sy[i] = view.fy * v[i]->p.y() * iz[i] + view.cy;
      uz[i] = v[i]->u * iz[i];
      vz[i] = v[i]->v * iz[i];
    }
    const double area = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
    if (std::abs(area) < 1e-12) continue;
    const int x0 = std::max(0, static_cast<int>(std::ceil(std::min({sx[0], sx[1], sx[2]}))));
    const int x1 = std::min(view.width - 1, static_cast<int>(std::floor(std::max({sx[0], sx[1], sx[2]}))));
    const int y0 = std::max(0, static_cast<int>(std::ceil(std::min({sy[0], sy[1], sy[2]}))));
    const int y1 = std::min(view.height - 1, static_cast<int>(std::floor(std::max({sy[0], sy[1], sy[2]}))));
    if (x0 > x1 || y0 > y1) continue;
    const double inv_area = 1.0 / area;
    // Edge functions, stepped incrementally along x.
    const double a0 = (sy[1] - sy[2]) * inv_area;
    const double a1 = (sy[2] - sy[0]) * inv_area;
    for (int y = y0; y <= y1; ++y) {
      // Scanline span of the triangle on this row (+-1 px; the edge tests below stay exact), so
      // long thin laths do not cost their whole bounding box.
      double lo = 1e18, hi = -1e18;
      for (int e = 0; e < 3; ++e) {
        const int f = (e + 1) % 3;
        if ((sy[e] <= y && sy[f] >= y) || (sy[f] <= y && sy[e] >= y)) {
          const double dy = sy[f] - sy[e];
          const double xe = std::abs(dy) < 1e-12 ? std::min(sx[e], sx[f]) : sx[e] + (y - sy[e]) * (sx[f] - sx[e]) / dy;
          const double xf = std::abs(dy) < 1e-12 ? std::max(sx[e], sx[f]) : xe;
          lo = std::min(lo, xe);
          hi = std::max(hi, xf);
        }
      }
      const int xs = std::max(x0, static_cast<int>(std::floor(lo)) - 1);
      const int xe = std::min(x1, static_cast<int>(std::ceil(hi)) + 1);
      if (xs > xe) continue;
      double w0 = ((sx[1] - xs) * (sy[2] - y) - (sx[2] - xs) * (sy[1] - y)) * inv_area;
      double w1 = ((sx[2] - xs) * (sy[0] - y) - (sx[0] - xs) * (sy[2] - y)) * inv_area;
      const std::size_t row = static_cast<std::size_t>(y * view.width);
      for (int x = xs; x <= xe; ++x, w0 += a0, w1 += a1) {
        const double w2 = 1.0 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        const double izp = w0 * iz[0] + w1 * iz[1] + w2 * iz[2];
        const float z = static_cast<float>(1.0 / izp);
        const std::size_t idx = row + static_cast<std::size_t>(x);
        if (z >= out.depth[idx]) continue;
        const double u = (w0 * uz[0] + w1 * uz[1] + w2 * uz[2]) / izp;
        const double vv = (w0 * vz[0] + w1 * vz[1] + w2 * vz[2]) / izp;
        if (t.leaf) {
          // Pointed leaf outline: |v - 1/2| < 1/2 sqrt(4 u (1 - u)) (1.15 - 0.3 u), tip at u = 1.
          const double half = 0.5 * std::sqrt(std::max(0.0, 4 * u * (1 - u))) * (1.15 - 0.3 * u);
          if (std::abs(vv - 0.5) > half) continue;
        }
        out.depth[idx] = z;
        out.color[idx] = tex.at(u, vv).cwiseProduct(t.tint) * light;
        out.label[idx] = 0;
      }
    }
  }
}

void Renderer::drawApple(const Apple& a, const CameraPose& pose, const PinholeView& view,
                         RenderBuffers& out) const {
  const Eigen::Vector3d c = pose.toCamera(a.center);
  const double r = a.radius;
  if (c.z() - r < kNear) return;
  // Screen bounds: the projected corners of the sphere's bounding cube (all in front of the camera).
  double bx0 = 1e18, bx1 = -1e18, by0 = 1e18, by1 = -1e18;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d q = c + r * Eigen::Vector3d(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
    const double qx = view.fx * q.x() / q.z() + view.cx, qy = view.fy * q.y() / q.z() + view.cy;
    bx0 = std::min(bx0, qx);
    bx1 = std::max(bx1, qx);
    by0 = std::min(by0, qy);
    by1 = std::max(by1, qy);
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(bx0)));
  const int x1 = std::min(view.width - 1, static_cast<int>(std::ceil(bx1)));
  const int y0 = std::max(0, static_cast<int>(std::floor(by0)));
  const int y1 = std::min(view.height - 1, static_cast<int>(std::ceil(by1)));
  const Eigen::Vector3d light_cam = pose.rotation.transpose() * light_dir_;
  const Eigen::Vector3d up_cam = pose.rotation.transpose() * Eigen::Vector3d::UnitZ();
  const double cc = c.squaredNorm() - r * r;
  const std::uint16_t id = static_cast<std::uint16_t>(a.id + 1);
  const Texture& speck = textures_[static_cast<std::size_t>(TextureId::kLeaf)];
  int covered = 0;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const Eigen::Vector3d d((x - view.cx) / view.fx, (y - view.cy) / view.fy, 1.0);
      // |t d - c|^2 = r^2 -> (d.d) t^2 - 2 (d.c) t + (c.c - r^2) = 0; nearest root.
      const double qa = d.squaredNorm(), qb = d.dot(c);
      const double disc = qb * qb - qa * cc;
      if (disc < 0) continue;
      const double t = (qb - std::sqrt(disc)) / qa;
      ++covered;
      const std::size_t idx = static_cast<std::size_t>(y * view.width + x);
      const float z = static_cast<float>(t);  // d.z = 1, so t is the optical-axis depth
      if (z >= out.depth[idx]) continue;
      const Eigen::Vector3d n = (t * d - c) / r;
      const double lambert = std::max(0.0, n.dot(light_cam));
      const Eigen::Vector3d h = (light_cam - d.normalized()).normalized();
      const double spec = std::pow(std::max(0.0, n.dot(h)), 40.0);
      // Skin: yellow-green towards the top, lenticel speckle from the surface direction.
      const double top = 0.5 + 0.5 * n.dot(up_cam);
      const Eigen::Vector3f skin = a.color + Eigen::Vector3f(0.05f, 0.22f, 0.02f) * static_cast<float>(top * top);
      const float sp = speck.at(0.5 + 0.5 * n.x() + 0.3 * a.id, 0.5 + 0.5 * n.y()).x();
      const float lit = kAmbient + (1.0f - kAmbient) * static_cast<float>(lambert);
      out.depth[idx] = z;
      out.color[idx] = (skin * lit * (0.85f + 0.15f * sp) +
                        Eigen::Vector3f::Constant(static_cast<float>(0.5 * spec)))
                           .cwiseMin(1.0f);
      out.label[idx] = id;
    }
  }
  if (static_cast<std::size_t>(a.id) < out.apple_pixels.size()) out.apple_pixels[static_cast<std::size_t>(a.id)] = covered;
}

void Renderer::render(const CameraPose& pose, const PinholeView& view, RenderBuffers& out) const {
  out.resize(view.width, view.height, world_.apples().size());
  for (const Triangle& t : static_triangles_) drawTriangle(t, pose, view, out);
  std::vector<Triangle> stems;
  for (const Apple& a : world_.apples()) {
    if (a.status == services::AppleStatus::kOnStem || a.status == services::AppleStatus::kGripped) {
      addBox(world_.stemBox(a), stems);
    }
  }
  for (const Triangle& t : stems) drawTriangle(t, pose, view, out);
  // Apples last: labels are only overwritten by things drawn later, and nothing is.
  for (const Apple& a : world_.apples()) drawApple(a, pose, view, out);
}

}  // namespace dronebee::sim
