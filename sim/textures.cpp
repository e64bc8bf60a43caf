#include "sim/textures.hpp"

#include <algorithm>
#include <cmath>

#include "sim/random.hpp"

namespace dronebee::sim {

namespace {

double hashUnit(int x, int y, std::uint64_t seed) {
  const std::uint64_t h =
      mixSeed(seed ^ (static_cast<std::uint64_t>(static_cast<std::uint32_t>(x)) << 32) ^ static_cast<std::uint32_t>(y));
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}

double smooth(double t) {
  return t * t * (3 - 2 * t);
}

double latticeNoise(double x, double y, int period, std::uint64_t seed) {
  const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
  const double fx = smooth(x - x0), fy = smooth(y - y0);
  auto h = [&](int i, int j) {
    return hashUnit(((i % period) + period) % period, ((j % period) + period) % period, seed);
  };
  const double a = h(x0, y0), b = h(x0 + 1, y0), c = h(x0, y0 + 1), d = h(x0 + 1, y0 + 1);
  return (a + (b - a) * fx) * (1 - fy) + (c + (d - c) * fx) * fy;
}

Texture blank(int n) {
  Texture t;
  t.setSize(n);
  t.texels.assign(static_cast<std::size_t>(n * n), Eigen::Vector3f::Zero());
  return t;
}

template <typename F>
Texture paint(int n, F f) {
  Texture t = blank(n);
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      t.texels[static_cast<std::size_t>(y * n + x)] = f(static_cast<double>(x) / n, static_cast<double>(y) / n);
    }
  }
  return t;
}

Eigen::Vector3f clamp01(const Eigen::Vector3f& c) {
  return c.cwiseMax(0.0f).cwiseMin(1.0f);
}

}  // namespace

double valueNoise(double x, double y, int period, std::uint64_t seed) {
  double sum = 0, amp = 0.5, norm = 0;
  int p = period;
  for (int octave = 0; octave < 4; ++octave) {
    sum += amp * latticeNoise(x * (p / static_cast<double>(period)), y * (p / static_cast<double>(period)), p,
                              seed + static_cast<std::uint64_t>(octave));
    norm += amp;
    amp *= 0.5;
    p *= 2;
  }
  return sum / norm;
}

std::vector<Texture> makeTextures(std::uint64_t seed) {
  std::vector<Texture> t(static_cast<std::size_t>(TextureId::kCount));
  const std::uint64_t s = streamSeed(seed, "textures");
  // Floor: speckled rubber mat tiles (one texture = 2 x 2 m), grout lines and scattered flecks.
  t[static_cast<std::size_t>(TextureId::kFloor)] = paint(1024, [&](double u, double v) {
    const double n = valueNoise(u * 32, v * 32, 32, s + 1);
    const double fleck = valueNoise(u * 256, v * 256, 256, s + 2) > 0.72 ? 0.25 : 0.0;
    const double gu = std::fmod(u * 4, 1.0), gv = std::fmod(v * 4, 1.0);
    const bool grout = gu < 0.012 || gv < 0.012;
    const double tile = hashUnit(static_cast<int>(u * 4), static_cast<int>(v * 4), s + 3);
    const float g = static_cast<float>(grout ? 0.12 : 0.30 + 0.25 * n + 0.12 * tile + fleck);
    return clamp01(Eigen::Vector3f(g * 1.02f, g, g * 0.95f));
  });
  // Walls: painted blocks with posters of random colours (one texture = 4 x 4 m).
  Rng poster_rng(s, "posters");
  struct Rect {
    double u0, v0, u1, v1;
    Eigen::Vector3f c;
  };
  std::vector<Rect> posters;
  for (int i = 0; i < 14; ++i) {
    const double w = poster_rng.uniform(0.05, 0.18), h = poster_rng.uniform(0.05, 0.2);
    const double u0 = poster_rng.uniform(0, 1 - w), v0 = poster_rng.uniform(0.1, 0.9 - h);
    posters.push_back({u0, v0, u0 + w, v0 + h,
                       Eigen::Vector3f(static_cast<float>(poster_rng.uniform(0.1, 0.9)),
                                       static_cast<float>(poster_rng.uniform(0.1, 0.9)),
                                       static_cast<float>(poster_rng.uniform(0.1, 0.9)))});
  }
  t[static_cast<std::size_t>(TextureId::kWall)] = paint(1024, [&](double u, double v) {
    const double n = valueNoise(u * 64, v * 64, 64, s + 4);
    const int row = static_cast<int>(v * 20);
    const double bu = std::fmod(u * 10 + (row % 2) * 0.5, 1.0), bv = std::fmod(v * 20, 1.0);
    const bool mortar = bu < 0.02 || bv < 0.04;
    Eigen::Vector3f c = mortar ? Eigen::Vector3f(0.45f, 0.45f, 0.43f)
                               : Eigen::Vector3f(0.72f, 0.70f, 0.64f) * static_cast<float>(0.8 + 0.3 * n);
    for (const Rect& r : posters) {
      if (u >= r.u0 && u <= r.u1 && v >= r.v0 && v <= r.v1) {
        const double pn = valueNoise(u * 128, v * 128, 128, s + 5);
        const bool stripe = std::fmod((u - r.u0) * 60, 1.0) < 0.3;
        c = r.c * static_cast<float>(0.6 + 0.5 * pn) * (stripe ? 0.7f : 1.0f);
      }
    }
    return clamp01(c);
  });
  t[static_cast<std::size_t>(TextureId::kCeiling)] = paint(256, [&](double u, double v) {
    const bool panel = std::fmod(u * 4, 1.0) > 0.1 && std::fmod(v * 4, 1.0) > 0.1;
    const float g = static_cast<float>((panel ? 0.85 : 0.5) + 0.08 * valueNoise(u * 16, v * 16, 16, s + 6));
    return clamp01(Eigen::Vector3f(g, g, g));
  });
  // Wood: grain along u (the lath's length), knots from noise.
  t[static_cast<std::size_t>(TextureId::kWood)] = paint(512, [&](double u, double v) {
    const double warp = valueNoise(u * 4, v * 8, 8, s + 7);
    const double grain = 0.5 + 0.5 * std::sin((v * 40 + 6 * warp) * 2 * M_PI);
    const float k = static_cast<float>(0.75 + 0.25 * grain);
    return clamp01(Eigen::Vector3f(0.62f, 0.45f, 0.28f) * k);
  });
  t[static_cast<std::size_t>(TextureId::kAluminium)] = paint(256, [&](double u, double v) {
    const float g = static_cast<float>(0.65 + 0.15 * valueNoise(u * 64, v * 4, 64, s + 8));
    return clamp01(Eigen::Vector3f(g, g, g * 1.03f));
  });
  // Leaf detail (multiplied with each leaf's colour): veins and mottling; u along the midrib.
  t[static_cast<std::size_t>(TextureId::kLeaf)] = paint(256, [&](double u, double v) {
    const double vv = std::abs(v - 0.5);
    const bool midrib = vv < 0.02;
    const bool vein = std::abs(std::fmod(u * 8 + vv * 6, 1.0)) < 0.06;
    const float m = static_cast<float>(0.85 + 0.3 * valueNoise(u * 16, v * 16, 16, s + 9));
    const float k = midrib ? 1.35f : (vein ? 1.15f : 1.0f);
    return Eigen::Vector3f(m * k, m * k, m * k);
  });
  t[static_cast<std::size_t>(TextureId::kStem)] = paint(64, [&](double u, double v) {
    (void)u;
    (void)v;
    return Eigen::Vector3f(0.35f, 0.28f, 0.12f);
  });
  // Plain white (flat-coloured parts: the tint is the colour).
  t[static_cast<std::size_t>(TextureId::kPlain)] =
      paint(1, [](double, double) { return Eigen::Vector3f(1.0f, 1.0f, 1.0f); });
  return t;
}

}  // namespace dronebee::sim
