#include "experiments/report/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <stdexcept>

namespace dronebee::experiments {
namespace {

constexpr double kWidth = 900, kPanelHeight = 220, kLeft = 70, kRight = 160, kTop = 40, kGap = 40;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

}  // namespace

void writeSvgPlot(const std::string& path, const std::string& title, const std::string& x_label,
                  const std::vector<Panel>& panels) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  const double height = kTop + panels.size() * (kPanelHeight + kGap) + 20;
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << kWidth << "' height='" << height
      << "' font-family='sans-serif' font-size='12'>\n<rect width='100%' height='100%' "
         "fill='white'/>\n<text x='"
      << kWidth / 2 << "' y='22' text-anchor='middle' font-size='15'>" << title << "</text>\n";
  const double plot_w = kWidth - kLeft - kRight;
  for (std::size_t p = 0; p < panels.size(); ++p) {
    const double top = kTop + p * (kPanelHeight + kGap);
    double x0 = std::numeric_limits<double>::max(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const Series& s : panels[p].series) {
      for (double v : s.x) x0 = std::min(x0, v), x1 = std::max(x1, v);
      for (double v : s.y) y0 = std::min(y0, v), y1 = std::max(y1, v);
    }
    if (!(x1 > x0)) x0 = 0, x1 = 1;
    if (!(y1 > y0)) y0 -= 0.5, y1 += 0.5;
    const double pad = 0.05 * (y1 - y0);
    y0 -= pad, y1 += pad;
    const auto px = [&](double x) { return kLeft + (x - x0) / (x1 - x0) * plot_w; };
    const auto py = [&](double y) { return top + (y1 - y) / (y1 - y0) * kPanelHeight; };
    out << "<rect x='" << kLeft << "' y='" << top << "' width='" << plot_w << "' height='" << kPanelHeight
        << "' fill='none' stroke='#888'/>\n";
    for (int i = 0; i <= 4; ++i) {
      const double yv = y0 + (y1 - y0) * i / 4.0, xv = x0 + (x1 - x0) * i / 4.0;
      out << "<line x1='" << kLeft << "' x2='" << kLeft + plot_w << "' y1='" << py(yv) << "' y2='" << py(yv)
          << "' stroke='#eee'/><text x='" << kLeft - 6 << "' y='" << py(yv) + 4 << "' text-anchor='end'>" << fmt(yv)
          << "</text>\n<text x='" << px(xv) << "' y='" << top + kPanelHeight + 15 << "' text-anchor='middle'>"
          << fmt(xv) << "</text>\n";
    }
    out << "<text x='18' y='" << top + kPanelHeight / 2 << "' transform='rotate(-90 18 " << top + kPanelHeight / 2
        << ")' text-anchor='middle'>" << panels[p].y_label << "</text>\n";
    for (std::size_t k = 0; k < panels[p].series.size(); ++k) {
      const Series& s = panels[p].series[k];
      // Thin the polyline to about two points per pixel: files stay small, shape stays exact.
      const std::size_t stride = std::max<std::size_t>(1, s.x.size() / (2 * plot_w));
      out << "<polyline fill='none' stroke='" << s.color << "' stroke-width='1.2' points='";
      for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); i += stride) {
        out << px(s.x[i]) << "," << py(s.y[i]) << " ";
      }
      out << "'/>\n<text x='" << kLeft + plot_w + 10 << "' y='" << top + 16 + 16 * k << "' fill='" << s.color << "'>"
          << s.label << "</text>\n";
    }
  }
  out << "<text x='" << kLeft + plot_w / 2 << "' y='" << height - 5 << "' text-anchor='middle'>" << x_label
      << "</text>\n</svg>\n";
}

}  // namespace dronebee::experiments
