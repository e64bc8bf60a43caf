#include "sim/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

namespace dronebee::sim {

namespace {

constexpr double kNear = 0.03;  // m, near clipping plane
constexpr float kAmbient = 0.42f;
constexpr std::int32_t kEmpty = -1;      // prim: nothing drawn
constexpr std::int32_t kAppleBase = -2;  // prim: kAppleBase - apple id
constexpr double kSpanSlack = 1e-9;      // px: spans err on the side of covering shared edges

struct ClipVertex {
  Eigen::Vector3d p;  // camera frame
  double u, v;
};

ClipVertex lerp(const ClipVertex& a, const ClipVertex& b, double t) {
  return {a.p + t * (b.p - a.p), a.u + t * (b.u - a.u), a.v + t * (b.v - a.v)};
}

/// x^40 by repeated squaring (the apples' Blinn-Phong exponent).
double pow40(double x) {
  const double x2 = x * x, x4 = x2 * x2, x5 = x4 * x, x10 = x5 * x5, x20 = x10 * x10;
  return x20 * x20;
}

float luma(const Eigen::Vector3f& c) {
  return 0.299f * c.x() + 0.587f * c.y() + 0.114f * c.z();
}

}  // namespace

void RenderBuffers::resize(int w, int h, std::size_t apples) {
  width = w;
  height = h;
  const std::size_t n = static_cast<std::size_t>(w * h);
  color.assign(n, Eigen::Vector3f::Zero());
  luma.assign(n, 0.0f);
  depth.assign(n, std::numeric_limits<float>::infinity());
  label.assign(n, 0);
  apple_pixels.assign(apples, 0);
  inv_depth.assign(n, 0.0f);
  prim.assign(n, kEmpty);
}

struct Renderer::Frame {
  PinholeView view;
  Eigen::Matrix3d rt;         // world -> camera rotation
  Eigen::Vector3d position;   // camera, world
  Eigen::Vector3d planes[4];  // side planes of the view frustum (camera frame, unit, inside >= 0)

  Frame(const CameraPose& pose, const PinholeView& v)
      : view(v), rt(pose.rotation.transpose()), position(pose.position) {
    // Two pixels of margin around the image.
    planes[0] = Eigen::Vector3d(v.fx, 0, v.cx + 2).normalized();
    planes[1] = Eigen::Vector3d(-v.fx, 0, v.width + 1 - v.cx).normalized();
    planes[2] = Eigen::Vector3d(0, v.fy, v.cy + 2).normalized();
    planes[3] = Eigen::Vector3d(0, -v.fy, v.height + 1 - v.cy).normalized();
  }
  Eigen::Vector3d toCamera(const Eigen::Vector3d& p) const { return rt * (p - position); }
  /// False when a sphere (camera frame) lies wholly outside the view frustum or before the near plane.
  bool visible(const Eigen::Vector3d& c, double r) const {
    if (c.z() + r < kNear) return false;
    for (const Eigen::Vector3d& n : planes) {
      if (n.dot(c) < -r) return false;
    }
    return true;
  }
};

Renderer::Renderer(const World& world, std::uint64_t seed)
    : world_(world), textures_(makeTextures(seed)), light_dir_(Eigen::Vector3d(-0.3, 0.2, 1.0).normalized()) {
  const WorldParams& p = world.params();
  const RoomParams& r = p.room;
  const Eigen::Vector3f white(1, 1, 1);
  // Room (inward-facing, textures in metres: floor 2 m, walls 4 m per repeat).
  addQuad({r.x_min, r.y_min, 0}, {r.x_max - r.x_min, 0, 0}, {0, r.y_max - r.y_min, 0}, 0.5, 0.5, TextureId::kFloor,
          white, false, false, static_triangles_);
  addQuad({r.x_min, r.y_min, r.height}, {r.x_max - r.x_min, 0, 0}, {0, r.y_max - r.y_min, 0}, 0.5, 0.5,
          TextureId::kCeiling, white, false, false, static_triangles_);
  addQuad({r.x_max, r.y_min, 0}, {0, r.y_max - r.y_min, 0}, {0, 0, r.height}, 0.25, 0.25, TextureId::kWall, white,
          false, false, static_triangles_);
  addQuad({r.x_min, r.y_max, 0}, {0, r.y_min - r.y_max, 0}, {0, 0, r.height}, 0.25, 0.25, TextureId::kWall,
          Eigen::Vector3f(0.95f, 0.97f, 1.0f), false, false, static_triangles_);
  addQuad({r.x_min, r.y_min, 0}, {r.x_max - r.x_min, 0, 0}, {0, 0, r.height}, 0.25, 0.25, TextureId::kWall,
          Eigen::Vector3f(1.0f, 0.97f, 0.93f), false, false, static_triangles_);
  addQuad({r.x_max, r.y_max, 0}, {r.x_min - r.x_max, 0, 0}, {0, 0, r.height}, 0.25, 0.25, TextureId::kWall,
          Eigen::Vector3f(0.97f, 1.0f, 0.95f), false, false, static_triangles_);
  for (const OrientedBox& b : world.boxes()) addBox(b, static_triangles_);
  for (const Leaf& l : world.leaves()) {
    const Eigen::Vector3d e1 = 2 * l.half_length * l.u, e2 = 2 * l.half_width * l.v;
    addQuad(l.center - 0.5 * e1 - 0.5 * e2, e1, e2, 1.0, 1.0, TextureId::kLeaf, l.color, false, true,
            static_triangles_);
  }
}

void Renderer::addQuad(const Eigen::Vector3d& o, const Eigen::Vector3d& e1, const Eigen::Vector3d& e2, double u_scale,
                       double v_scale, TextureId tex, const Eigen::Vector3f& tint, bool cull, bool leaf,
                       std::vector<Triangle>& into) const {
  // u along e1, v along e2, in texture repeats (scale = repeats per metre; 1 = whole quad for leaves).
  const double su = leaf ? 1.0 : e1.norm() * u_scale, sv = leaf ? 1.0 : e2.norm() * v_scale;
  const Vertex v00{o, 0, 0}, v10{o + e1, su, 0}, v11{o + e1 + e2, su, sv}, v01{o + e2, 0, sv};
  const Eigen::Vector3d n = e1.cross(e2).normalized();
  const Eigen::Vector3d centre = o + 0.5 * (e1 + e2);
  const double radius = 0.5 * std::max((e1 + e2).norm(), (e1 - e2).norm());
  into.push_back(Triangle{v00, v10, v11, tint, tex, n, cull, leaf, centre, radius});
  into.push_back(Triangle{v00, v11, v01, tint, tex, n, cull, leaf, centre, radius});
}

void Renderer::addBox(const OrientedBox& b, std::vector<Triangle>& into) const {
  const TextureId tex = b.material == BoxMaterial::kWood        ? TextureId::kWood
                        : b.material == BoxMaterial::kAluminium ? TextureId::kAluminium
                                                                : TextureId::kStem;
  addBox(b, tex, Eigen::Vector3f(1, 1, 1), into);
}

void Renderer::addBox(const OrientedBox& b, TextureId tex, const Eigen::Vector3f& tint,
                      std::vector<Triangle>& into) const {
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

void Renderer::drawTriangle(const Triangle& t, const Frame& f, RenderBuffers& out) const {
  if (!f.visible(f.toCamera(t.centre), t.radius)) return;  // frustum cull
  ClipVertex in[3] = {
      {f.toCamera(t.a.p), t.a.u, t.a.v}, {f.toCamera(t.b.p), t.b.u, t.b.v}, {f.toCamera(t.c.p), t.c.u, t.c.v}};
  if (t.cull && (f.rt * t.normal).dot(in[0].p) >= 0) return;  // back face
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
  const PinholeView& view = f.view;
  std::int32_t id = -1;  // shade record, made with the first sub-triangle that covers pixels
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
    // Barycentrics as affine functions of the pixel: w_e(x, y) = ea[e] x + eb[e] y + ec[e].
    const double ea[3] = {(sy[1] - sy[2]) * inv_area, (sy[2] - sy[0]) * inv_area, 0};
    const double eb[3] = {(sx[2] - sx[1]) * inv_area, (sx[0] - sx[2]) * inv_area, 0};
    const double ec[3] = {(sx[1] * sy[2] - sx[2] * sy[1]) * inv_area, (sx[2] * sy[0] - sx[0] * sy[2]) * inv_area, 0};
    const double ea2 = -ea[0] - ea[1], eb2 = -eb[0] - eb[1], ec2 = 1.0 - ec[0] - ec[1];
    const double A[3] = {ea[0], ea[1], ea2}, B[3] = {eb[0], eb[1], eb2}, C[3] = {ec[0], ec[1], ec2};
    if (id < 0) {
      auto plane = [&](const double* q) {
        return Plane{q[2] + (q[0] - q[2]) * C[0] + (q[1] - q[2]) * C[1], (q[0] - q[2]) * A[0] + (q[1] - q[2]) * A[1],
                     (q[0] - q[2]) * B[0] + (q[1] - q[2]) * B[1]};
      };
      const Eigen::Vector3d view_dir = (t.a.p - f.position).normalized();
      id = static_cast<std::int32_t>(records_.size());
      const Texture& tex = textures_[static_cast<std::size_t>(t.texture)];
      const Eigen::Vector3f tint_light = t.tint * shade(t.normal, view_dir);
      records_.push_back(ShadeRecord{plane(iz), plane(uz), plane(vz), &tex, tint_light, t.leaf, tex.texels.data(),
                                     tex.scale, tex.offset, tex.size - 1, tex.shift,
                                     tint_light.cwiseProduct(Eigen::Vector3f(0.299f, 0.587f, 0.114f))});
    }
    const ShadeRecord& rec = records_[static_cast<std::size_t>(id)];
    const float dz = static_cast<float>(rec.iz.dx);
    const float du = static_cast<float>(rec.uz.dx), dv = static_cast<float>(rec.vz.dx);
    // Row spans: edge e bounds x by -(B y + C) / A, a linear function of y (lower if A > 0).
    double bp[3], bq[3];
    bool lower[3], flat[3];
    for (int e = 0; e < 3; ++e) {
      flat[e] = A[e] == 0;
      lower[e] = A[e] > 0;
      if (!flat[e]) {
        bp[e] = -B[e] / A[e];
        bq[e] = -C[e] / A[e];
      }
    }
    for (int y = y0; y <= y1; ++y) {
      // Exact span of this row: every barycentric >= 0.
      double lo = x0 - kSpanSlack, hi = x1 + kSpanSlack;
      bool empty = false;
      for (int e = 0; e < 3; ++e) {
        if (flat[e]) {
          empty = empty || B[e] * y + C[e] < 0;
        } else if (lower[e]) {
          lo = std::max(lo, bp[e] * y + bq[e] - kSpanSlack);
        } else {
          hi = std::min(hi, bp[e] * y + bq[e] + kSpanSlack);
        }
      }
      if (empty || lo > hi) continue;
      // lo, hi >= -kSpanSlack: truncation is floor here (a pixel within the slack of 0 counts).
      int xs = static_cast<int>(lo);
      xs += static_cast<double>(xs) < lo ? 1 : 0;
      const int xe = static_cast<int>(hi);
      if (xs > xe) continue;
      const std::size_t row0 = static_cast<std::size_t>(y * view.width + xs);
      float* ib = out.inv_depth.data() + row0;
      std::int32_t* pb = out.prim.data() + row0;
      const int n = xe - xs + 1;
      const float z0 = static_cast<float>(rec.iz.at(xs, y));
      if (!rec.leaf) {
        // Early z only: no shading here (branch-free so that the compiler can vectorise it).
        for (int i = 0; i < n; ++i) {
          const float z = z0 + dz * static_cast<float>(i);
          const float old = ib[i];
          const bool win = z > old;
          ib[i] = win ? z : old;
          pb[i] = win ? id : pb[i];
        }
      } else {
        const float u0 = static_cast<float>(rec.uz.at(xs, y)), v0 = static_cast<float>(rec.vz.at(xs, y));
        for (int i = 0; i < n; ++i) {
          const float z = z0 + dz * static_cast<float>(i);
          if (z <= ib[i]) continue;
          const float fi = static_cast<float>(i);
          const float u = (u0 + du * fi) / z, vv = (v0 + dv * fi) / z;
          // Pointed leaf outline: |v - 1/2| < 1/2 sqrt(4 u (1 - u)) (1.15 - 0.3 u), tip at u = 1.
          const float half = 0.5f * std::sqrt(std::max(0.0f, 4 * u * (1 - u))) * (1.15f - 0.3f * u);
          if (std::abs(vv - 0.5f) > half) continue;
          ib[i] = z;
          pb[i] = id;
        }
      }
    }
  }
}

void Renderer::drawApple(const Apple& a, const Frame& f, RenderBuffers& out) const {
  const PinholeView& view = f.view;
  const Eigen::Vector3d c = f.toCamera(a.center);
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
  const int x0 = std::max(0, static_cast<int>(std::floor(std::max(bx0, -1.0))));
  const int x1 = std::min(view.width - 1, static_cast<int>(std::ceil(std::min(bx1, 1e6))));
  const int y0 = std::max(0, static_cast<int>(std::floor(std::max(by0, -1.0))));
  const int y1 = std::min(view.height - 1, static_cast<int>(std::ceil(std::min(by1, 1e6))));
  const double cc = c.squaredNorm() - r * r;
  const std::int32_t id = kAppleBase - a.id;
  int covered = 0;
  for (int y = y0; y <= y1; ++y) {
    const double dy = (y - view.cy) / view.fy;
    const double qa_y = dy * dy + 1.0, qb_y = dy * c.y() + c.z();
    float* ib = out.inv_depth.data() + static_cast<std::size_t>(y * view.width);
    std::int32_t* pb = out.prim.data() + static_cast<std::size_t>(y * view.width);
    for (int x = x0; x <= x1; ++x) {
      const double dx = (x - view.cx) / view.fx;
      // |t d - c|^2 = r^2 -> (d.d) t^2 - 2 (d.c) t + (c.c - r^2) = 0; nearest root.
      const double qa = dx * dx + qa_y, qb = dx * c.x() + qb_y;
      const double disc = qb * qb - qa * cc;
      if (disc < 0) continue;
      ++covered;
      const double t = (qb - std::sqrt(disc)) / qa;  // d.z = 1: t is the optical-axis depth
      const float z = static_cast<float>(1.0 / t);
      if (z <= ib[x]) continue;
      ib[x] = z;
      pb[x] = id;
    }
  }
  if (static_cast<std::size_t>(a.id) < out.apple_pixels.size())
    out.apple_pixels[static_cast<std::size_t>(a.id)] = covered;
}

void Renderer::resolve(const Frame& f, RenderMode mode, RenderBuffers& out) const {
  const PinholeView& view = f.view;
  const std::size_t n = static_cast<std::size_t>(view.width * view.height);
  if (mode == RenderMode::kColor) {
    out.color.resize(n);
  } else {
    out.luma.resize(n);
  }
  // Apples in the camera frame.
  const std::vector<Apple>& apples = world_.apples();
  struct AppleView {
    Eigen::Vector3d c;
    double r, cc;
  };
  std::vector<AppleView> av(apples.size());
  for (std::size_t k = 0; k < apples.size(); ++k) {
    const Eigen::Vector3d c = f.toCamera(apples[k].center);
    av[k] = AppleView{c, apples[k].radius, c.squaredNorm() - apples[k].radius * apples[k].radius};
  }
  const Eigen::Vector3d light_cam = f.rt * light_dir_;
  const Eigen::Vector3d up_cam = f.rt * Eigen::Vector3d::UnitZ();
  const Texture& speck = textures_[static_cast<std::size_t>(TextureId::kLeaf)];
  auto appleColor = [&](std::size_t k, int x, int y, double& t) {
    const Apple& a = apples[k];
    const AppleView& s = av[k];
    const Eigen::Vector3d d((x - view.cx) / view.fx, (y - view.cy) / view.fy, 1.0);
    const double qa = d.squaredNorm(), qb = d.dot(s.c);
    t = (qb - std::sqrt(std::max(0.0, qb * qb - qa * s.cc))) / qa;
    const Eigen::Vector3d nrm = (t * d - s.c) / s.r;
    const double lambert = std::max(0.0, nrm.dot(light_cam));
    const Eigen::Vector3d h = (light_cam - d.normalized()).normalized();
    const double spec = pow40(std::max(0.0, nrm.dot(h)));
    // Skin: yellow-green towards the top, lenticel speckle from the surface direction.
    const double top = 0.5 + 0.5 * nrm.dot(up_cam);
    const Eigen::Vector3f skin = a.color + Eigen::Vector3f(0.05f, 0.22f, 0.02f) * static_cast<float>(top * top);
    const float sp = speck.at(0.5 + 0.5 * nrm.x() + 0.3 * a.id, 0.5 + 0.5 * nrm.y()).x();
    const float lit = kAmbient + (1.0f - kAmbient) * static_cast<float>(lambert);
    return Eigen::Vector3f(
        (skin * lit * (0.85f + 0.15f * sp) + Eigen::Vector3f::Constant(static_cast<float>(0.5 * spec))).cwiseMin(1.0f));
  };
  const float inf = std::numeric_limits<float>::infinity();
  const ShadeRecord* records = records_.data();
  const std::int32_t* prim = out.prim.data();
  float* depth = out.depth.data();
  std::uint16_t* label = out.label.data();
  auto pass = [&](auto grey_mode) {
    constexpr bool kGreyMode = decltype(grey_mode)::value;
    Eigen::Vector3f* color = out.color.data();
    float* grey = out.luma.data();
    for (int y = 0; y < view.height; ++y) {
      const std::size_t row = static_cast<std::size_t>(y * view.width);
      std::int32_t run_p = kEmpty;
      int run_x = -2;
      double run_iz = 0, run_uz = 0, run_vz = 0;
      for (int x = 0; x < view.width; ++x) {
        const std::size_t i = row + static_cast<std::size_t>(x);
        const std::int32_t p = prim[i];
        if (p >= 0) {
          const ShadeRecord& rec = records[p];
          // Consecutive pixels of one triangle step its planes instead of re-evaluating them.
          if (p == run_p && x == run_x + 1) {
            run_iz += rec.iz.dx;
            run_uz += rec.uz.dx;
            run_vz += rec.vz.dx;
          } else {
            run_iz = rec.iz.at(x, y);
            run_uz = rec.uz.at(x, y);
            run_vz = rec.vz.at(x, y);
            run_p = p;
          }
          run_x = x;
          const double inv = 1.0 / run_iz;
          // = Texture::at(u, v), with the constants from the record.
          const int tx = static_cast<int>(run_uz * inv * rec.scale + rec.offset) & rec.mask;
          const int ty = static_cast<int>(run_vz * inv * rec.scale + rec.offset) & rec.mask;
          const Eigen::Vector3f& texel = rec.texels[(ty << rec.shift) + tx];
          if constexpr (kGreyMode) {
            grey[i] =
                texel.x() * rec.luma_weights.x() + texel.y() * rec.luma_weights.y() + texel.z() * rec.luma_weights.z();
          } else {
            color[i] = texel.cwiseProduct(rec.tint_light);
          }
          if constexpr (!kGreyMode) {
            depth[i] = static_cast<float>(inv);
            label[i] = 0;
          }
          continue;
        }
        Eigen::Vector3f c;
        float z = inf;
        std::uint16_t id = 0;
        if (p == kEmpty) {
          c.setZero();
        } else {
          const std::size_t k = static_cast<std::size_t>(kAppleBase - p);
          double t = 0;
          c = appleColor(k, x, y, t);
          z = static_cast<float>(t);
          id = static_cast<std::uint16_t>(apples[k].id + 1);
        }
        if constexpr (kGreyMode) {
          grey[i] = luma(c);
        } else {
          color[i] = c;
          depth[i] = z;
          label[i] = id;
        }
      }
    }
  };
  if (mode == RenderMode::kGrey) {
    pass(std::true_type{});
  } else {
    pass(std::false_type{});
  }
}

void Renderer::render(const CameraPose& pose, const PinholeView& view, RenderBuffers& out, RenderMode mode,
                      const std::vector<PaintedBox>& extra) const {
  const std::size_t n = static_cast<std::size_t>(view.width * view.height);
  out.width = view.width;
  out.height = view.height;
  // Pass 1 reads only inv_depth and prim; pass 2 writes every pixel of the rest.
  out.inv_depth.assign(n, 0.0f);
  out.prim.assign(n, kEmpty);
  if (mode == RenderMode::kColor) {
    out.depth.resize(n);
    out.label.resize(n);
  }
  out.apple_pixels.assign(world_.apples().size(), 0);
  const Frame f(pose, view);
  records_.clear();
  for (const Triangle& t : static_triangles_) drawTriangle(t, f, out);
  dynamic_.clear();
  for (const Apple& a : world_.apples()) {
    if (a.status == services::AppleStatus::kOnStem || a.status == services::AppleStatus::kGripped) {
      addBox(world_.stemBox(a), dynamic_);
    }
  }
  for (const PaintedBox& b : extra) addBox(b.box, TextureId::kPlain, b.color, dynamic_);
  for (const Triangle& t : dynamic_) drawTriangle(t, f, out);
  for (const Apple& a : world_.apples()) drawApple(a, f, out);
  resolve(f, mode, out);
}

}  // namespace dronebee::sim
