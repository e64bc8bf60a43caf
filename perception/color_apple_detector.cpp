#include "perception/color_apple_detector.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace dronebee::perception {

using services::FruitDetection;

void requireRgb(const services::Image& rgb, const char* who) {
  if (rgb.channels != 3 || rgb.width <= 0 || rgb.height <= 0 ||
      rgb.data.size() != static_cast<std::size_t>(rgb.width) * rgb.height * 3) {
    throw std::invalid_argument(std::string(who) + ": expected a non-empty RGB image (3 channels), got " +
                                std::to_string(rgb.width) + "x" + std::to_string(rgb.height) + "x" +
                                std::to_string(rgb.channels) + " with " + std::to_string(rgb.data.size()) + " bytes");
  }
}

namespace {

struct Blob {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;  // inclusive
  int area = 0;
  int strong = 0;
  bool seeded = false;      // holds enough strong red to start an apple
  double contrast_sum = 0;  // sum of (R - max(G, B)) / R over the blob
  // The first and last pixel of each of its rows: their convex hull is the blob's.
  std::vector<cv::Point> outline;
  int row = -1, row_x0 = 0, row_x1 = 0;  // the row being scanned
  void add(int x, int y) {
    if (y != row) {
      flushRow();
      row = y;
      row_x0 = x;
    }
    row_x1 = x;
  }
  void flushRow() {
    if (row < 0) return;
    outline.emplace_back(row_x0, row);
    if (row_x1 != row_x0) outline.emplace_back(row_x1, row);
  }
  int w() const { return x1 - x0 + 1; }
  int h() const { return y1 - y0 + 1; }
};

// An apple's outline from its box: the longer side is its diameter unless the box is cut by the
// image border, in which case the side along the border is (the other is truncated).
void fitCircle(const Blob& b, int width, int height, FruitDetection& d) {
  const bool cut_x = b.x0 == 0 || b.x1 == width - 1;
  const bool cut_y = b.y0 == 0 || b.y1 == height - 1;
  double r = 0.5 * std::max(b.w(), b.h());
  if (cut_x && !cut_y) r = 0.5 * b.h();
  if (cut_y && !cut_x) r = 0.5 * b.w();
  d.radius_px = r;
  d.center_x = 0.5 * (b.x0 + b.x1);
  d.center_y = 0.5 * (b.y0 + b.y1);
  if (cut_x && !cut_y) d.center_x = b.x0 == 0 ? b.x1 - r + 0.5 : b.x0 + r - 0.5;
  if (cut_y && !cut_x) d.center_y = b.y0 == 0 ? b.y1 - r + 0.5 : b.y0 + r - 0.5;
}

// The fitted disc as far as it lies inside the image: its box sides and its area in pixels.
struct VisibleDisc {
  double w, h, area;
};

VisibleDisc visibleDisc(const FruitDetection& d, int width, int height) {
  const double r = d.radius_px, cx = d.center_x + 0.5, cy = d.center_y + 0.5;  // pixel-edge coords
  VisibleDisc v;
  v.w = std::min<double>(width, cx + r) - std::max(0.0, cx - r);
  v.h = std::min<double>(height, cy + r) - std::max(0.0, cy - r);
  v.area = 0;
  const int y0 = std::max(0, static_cast<int>(std::floor(cy - r)));
  const int y1 = std::min(height - 1, static_cast<int>(std::ceil(cy + r)));
  for (int y = y0; y <= y1; ++y) {  // chord of each pixel row through its centre
    const double dy = y + 0.5 - cy, half = std::sqrt(std::max(0.0, r * r - dy * dy));
    v.area += std::max(0.0, std::min<double>(width, cx + half) - std::max(0.0, cx - half));
  }
  return v;
}

// Round on its own: a box near square, well filled by the disc it spans.
bool complete(const Blob& b) {
  const double aspect = static_cast<double>(std::min(b.w(), b.h())) / std::max(b.w(), b.h());
  const double r = 0.5 * std::max(b.w(), b.h());
  return aspect > 0.8 && b.area > 0.55 * M_PI * r * r;
}

// The union of two blobs; its outline only when asked (the join test needs the box alone).
Blob unite(const Blob& a, const Blob& b, bool with_outline = true) {
  Blob u;
  u.x0 = std::min(a.x0, b.x0);
  u.y0 = std::min(a.y0, b.y0);
  u.x1 = std::max(a.x1, b.x1);
  u.y1 = std::max(a.y1, b.y1);
  u.area = a.area + b.area;
  u.strong = a.strong + b.strong;
  u.contrast_sum = a.contrast_sum + b.contrast_sum;
  if (with_outline) {
    u.outline = a.outline;
    u.outline.insert(u.outline.end(), b.outline.begin(), b.outline.end());
  }
  return u;
}

struct CircleFit {
  double cx = 0, cy = 0, r = 0;
  bool good = false;  // the points lie on it within about a pixel (or 6 % of r)
};

// The convex hull of a blob (or blobs) without the vertices on the image border: where the
// border cuts a blob its hull follows the border, not the apple's outline (two apples cut by one
// border share that straight edge).
std::vector<cv::Point> outlineHull(const std::vector<cv::Point>& points, int width, int height) {
  std::vector<cv::Point> hull;
  cv::convexHull(points, hull);
  hull.erase(
      std::remove_if(hull.begin(), hull.end(),
                     [&](const cv::Point& p) { return p.x <= 0 || p.y <= 0 || p.x >= width - 1 || p.y >= height - 1; }),
      hull.end());
  return hull;
}

// Algebraic (Kasa) fit: x^2 + y^2 + D x + E y + F = 0 in least squares, centred for conditioning.
CircleFit fitCircleTo(const std::vector<cv::Point>& pts) {
  CircleFit c;
  if (pts.size() < 5) return c;  // too few points to tell a circle from any other outline
  double mx = 0, my = 0;
  for (const cv::Point& p : pts) mx += p.x, my += p.y;
  mx /= pts.size(), my /= pts.size();
  cv::Matx33d A = cv::Matx33d::zeros();
  cv::Vec3d rhs(0, 0, 0);
  for (const cv::Point& p : pts) {
    const double x = p.x - mx, y = p.y - my, z = x * x + y * y;
    const cv::Vec3d row(x, y, 1.0);
    A += row * row.t();
    rhs += -z * row;
  }
  cv::Vec3d sol;
  if (!cv::solve(A, rhs, sol, cv::DECOMP_CHOLESKY)) return c;
  const double ox = -0.5 * sol[0], oy = -0.5 * sol[1], r2 = ox * ox + oy * oy - sol[2];
  if (r2 <= 0) return c;
  c.cx = mx + ox, c.cy = my + oy;
  c.r = std::sqrt(r2);  // through pixel centres: about half a pixel inside the outline
  double ss = 0, worst = 0;
  for (const cv::Point& p : pts) {
    const double e = std::abs(std::hypot(p.x - c.cx, p.y - c.cy) - c.r);
    ss += e * e;
    worst = std::max(worst, e);
  }
  c.good = std::sqrt(ss / pts.size()) <= std::max(0.8, 0.06 * c.r) && worst <= std::max(1.6, 0.12 * c.r);
  return c;
}

// Fragments that lie on one circle: slivers of an apple seen on both sides of a leaf (or around
// a stem) are each a circular segment of the same disc, so the vertices of the convex hull of
// their union (the outer arcs and the corners where the leaf cuts them) all lie on the apple's
// outline, and so do those of each piece alone (a segment's chord ends on its arc). Two apples
// side by side, or an apple and a poster patch, make a hull no circle fits; two small apples
// that a larger circle happens to pass near each fit a circle of their own, much smaller.
// The box rule below misses such slivers: each is much narrower than the apple it belongs to.
bool onOneCircle(const Blob& a, const Blob& b, const Blob& u, int width, int height) {
  std::vector<cv::Point> points = a.outline;
  points.insert(points.end(), b.outline.begin(), b.outline.end());
  const std::vector<cv::Point> hull = outlineHull(points, width, height);
  if (hull.size() < 8) return false;
  const CircleFit c = fitCircleTo(hull);
  if (!c.good) return false;
  const double tol = std::max(1.6, 0.12 * c.r);
  // Both pieces inside that disc (along the border the hull above says nothing).
  for (const cv::Point& p : points) {
    if (std::hypot(p.x - c.cx, p.y - c.cy) > c.r + tol) return false;
  }
  for (const Blob* piece : {&a, &b}) {
    const CircleFit own = fitCircleTo(outlineHull(piece->outline, width, height));
    if (own.good && own.r < 0.75 * c.r) return false;  // round on its own, and smaller: an apple
  }
  // A plausible apple: the pieces span most of the disc in one direction (a disc much larger than
  // everything seen would be a guess, not a fit) and cover a fair share of it.
  const double size = std::max(u.w(), u.h());
  if (2.0 * c.r + 1.0 > 1.3 * size) return false;
  if (u.area < 0.12 * M_PI * (c.r + 0.5) * (c.r + 0.5)) return false;
  // Each piece must be a real part of that outline, not a speck that happens to touch it.
  return std::min(a.area, b.area) >= 0.03 * M_PI * c.r * c.r;
}

bool shouldJoin(const Blob& a, const Blob& b, double max_gap, int width, int height) {
  if (!a.seeded && !b.seeded) return false;      // weak skin alone starts no apple
  if (complete(a) && complete(b)) return false;  // two round blobs are two apples
  const Blob u = unite(a, b, false);
  const int size = std::max(u.w(), u.h());
  const int gap_x = std::max(0, std::max(a.x0, b.x0) - std::min(a.x1, b.x1) - 1);
  const int gap_y = std::max(0, std::max(a.y0, b.y0) - std::min(a.y1, b.y1) - 1);
  const bool near = std::max(gap_x, gap_y) <= max_gap * size;
  // A piece cut off by a leaf across it still spans the apple's diameter in at least one
  // direction, so the bigger piece's longer side bounds the union (two apples side by side fail
  // this), and the union must still look like one apple: near square and reasonably filled by
  // its disc. Failing that, slivers on both sides of a leaf join when they lie on one circle.
  const double aspect = static_cast<double>(std::min(u.w(), u.h())) / size;
  const double r = 0.5 * size;
  const int piece = std::max({a.w(), a.h(), b.w(), b.h()});
  if (near && a.seeded && b.seeded && size <= 1.15 * piece + 1 && aspect > 0.7 && u.area > 0.3 * M_PI * r * r) {
    return true;
  }
  // Slivers on one circle may lie further apart (a leaf over most of the apple): the circle test
  // bounds them, and a union box far from square spans no single disc.
  return aspect > 0.5 && onOneCircle(a, b, u, width, height);
}

}  // namespace

ColorAppleDetector::ColorAppleDetector(ColorDetectorParams params) : params_(params) {}

std::vector<FruitDetection> ColorAppleDetector::detect(const services::Image& rgb) {
  requireRgb(rgb, "ColorAppleDetector::detect");
  const int w = rgb.width, h = rgb.height;
  cv::Mat weak(h, w, CV_8U), contrast(h, w, CV_32F);
  std::vector<std::uint8_t> strong(static_cast<std::size_t>(w) * h);
  const std::uint8_t* px = rgb.data.data();
  for (int y = 0; y < h; ++y) {
    auto* wrow = weak.ptr<std::uint8_t>(y);
    auto* crow = contrast.ptr<float>(y);
    for (int x = 0; x < w; ++x, px += 3) {
      const SkinClass c = classifySkin(px[0], px[1], px[2], params_.color);
      wrow[x] = c == SkinClass::kNone ? 0 : 255;
      strong[static_cast<std::size_t>(y * w + x)] = c == SkinClass::kStrong;
      crow[x] = c == SkinClass::kNone ? 0.0f : static_cast<float>(px[0] - std::max(px[1], px[2])) / px[0];
    }
  }
  // Blob cores: skin pixels that are part of a solid patch (an opening drops the speckle a red,
  // brown or yellow wall poster makes near the skin thresholds, and with it the bridges through
  // such a poster that joined an apple to it or to the next apple) plus strong pixels among at
  // least three strong neighbours (a thin red sliver of an occluded apple stays, isolated strong
  // speckle does not); pin-holes (specular highlights, lenticels) closed so an apple is one blob,
  // not a ring. Skin pixels next to a core that the opening took off its rim are given back to
  // it (they connect nothing), so the box still reaches the apple's outline.
  cv::Mat core;
  const cv::Mat k3 = cv::getStructuringElement(cv::MORPH_RECT, {3, 3});
  cv::morphologyEx(weak, core, cv::MORPH_OPEN, k3);
  {
    cv::Mat sm = cv::Mat(h, w, CV_8U, strong.data()).clone(), cnt;
    cv::boxFilter(sm, cnt, CV_8U, {3, 3}, {-1, -1}, false);
    core |= (sm != 0) & (cnt >= 4);
  }
  cv::morphologyEx(core, core, cv::MORPH_CLOSE, k3);
  cv::morphologyEx(weak, weak, cv::MORPH_CLOSE, k3);
  cv::Mat labels;
  const int n = cv::connectedComponents(core, labels, 8, CV_32S);
  std::vector<Blob> blobs(static_cast<std::size_t>(n));
  for (Blob& b : blobs) b.x0 = w, b.y0 = h, b.x1 = -1, b.y1 = -1;
  for (int y = 0; y < h; ++y) {
    int* lrow = labels.ptr<int>(y);
    const std::uint8_t* wrow = weak.ptr<std::uint8_t>(y);
    const float* crow = contrast.ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      int l = lrow[x];
      if (l == 0 && wrow[x] != 0) {
        // A rim pixel joins a core 8-adjacent to it; rim pixels never pass membership on.
        for (int dy = -1; dy <= 1 && l == 0; ++dy) {
          const int yy = y + dy;
          if (yy < 0 || yy >= h) continue;
          const int* nrow = labels.ptr<int>(yy);
          const std::uint8_t* crow2 = core.ptr<std::uint8_t>(yy);
          for (int dx = -1; dx <= 1 && l == 0; ++dx) {
            const int xx = x + dx;
            if (xx >= 0 && xx < w && crow2[xx] != 0) l = nrow[xx];
          }
        }
      }
      if (l == 0) continue;
      Blob& b = blobs[static_cast<std::size_t>(l)];
      b.x0 = std::min(b.x0, x);
      b.y0 = std::min(b.y0, y);
      b.x1 = std::max(b.x1, x);
      b.y1 = std::max(b.y1, y);
      ++b.area;
      b.add(x, y);
      b.strong += strong[static_cast<std::size_t>(y * w + x)];
      b.contrast_sum += crow[x];
    }
  }
  // Hysteresis: only blobs seeded by strong red survive, and pieces of weak skin that join one
  // (the yellow top of a bicoloured apple cut off from its red side by a leaf or the arm). Such a
  // piece joins only by lying on one circle with a seeded blob, never by the box rule, so a
  // yellow or brown poster does not grow an apple's box.
  std::vector<Blob> kept;
  for (int i = 1; i < n; ++i) {
    Blob& b = blobs[static_cast<std::size_t>(i)];
    b.flushRow();
    b.seeded = b.strong >= params_.min_strong_pixels;
    if (b.seeded || b.area >= params_.min_area) kept.push_back(std::move(b));
  }
  // Rejoin fragments of one apple (a leaf or stem across it), biggest first, until stable.
  std::sort(kept.begin(), kept.end(), [](const Blob& a, const Blob& b) { return a.area > b.area; });
  for (bool joined = true; joined;) {
    joined = false;
    for (std::size_t a = 0; a < kept.size() && !joined; ++a) {
      for (std::size_t b = a + 1; b < kept.size() && !joined; ++b) {
        if (shouldJoin(kept[a], kept[b], params_.merge_gap, w, h)) {
          const bool seeded = kept[a].seeded || kept[b].seeded;
          kept[a] = unite(kept[a], kept[b]);
          kept[a].seeded = seeded;
          kept.erase(kept.begin() + static_cast<std::ptrdiff_t>(b));
          joined = true;
        }
      }
    }
  }
  std::vector<FruitDetection> out;
  for (const Blob& b : kept) {
    if (!b.seeded || b.area < params_.min_area) continue;
    FruitDetection d;
    d.x_min = b.x0;
    d.y_min = b.y0;
    d.x_max = b.x1;
    d.y_max = b.y1;
    fitCircle(b, w, h, d);
    // Roundness is judged on the part of the fitted disc inside the image: an apple cut by the
    // border is as round as any other where it can be seen.
    const VisibleDisc vis = visibleDisc(d, w, h);
    const double aspect = std::min<double>(b.w(), vis.w) / std::max<double>(b.w(), vis.w) *
                          std::min<double>(b.h(), vis.h) / std::max<double>(b.h(), vis.h);
    if (aspect < params_.min_aspect) continue;
    // Confidence: colour (mean red contrast), roundness (fill of the fitted disc) and size, each
    // in 0..1; a product, so one bad cue is enough to doubt a blob.
    const double colour = std::clamp((b.contrast_sum / b.area - 0.15) / 0.35, 0.0, 1.0);
    const double fill = std::clamp(b.area / std::max(vis.area, 1.0) / 0.7, 0.0, 1.0);
    const double size = 1.0 - std::exp(-b.area / 40.0);
    d.confidence = colour * (0.3 + 0.7 * fill) * (0.4 + 0.6 * aspect) * size;
    if (d.confidence >= params_.min_confidence) out.push_back(d);
  }
  std::sort(out.begin(), out.end(),
            [](const FruitDetection& a, const FruitDetection& b) { return a.confidence > b.confidence; });
  return out;
}

}  // namespace dronebee::perception
