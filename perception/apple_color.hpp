#pragma once
// Which pixels look like apple skin, from colour ratios only. The camera's gamma turns a change of
// illumination into a common factor on every channel, so ratios between channels do not move
// when the light does (a brighter or darker rig needs no new thresholds). Red-to-yellow-red skin
// has little blue against its red, which also separates it from wood and stems (whose blue is
// about half their red); leaves have more green than red.
#include <cstdint>

namespace dronebee::perception {

struct AppleColorParams {
  double min_red = 28;               // DN: darker pixels carry no reliable colour
  double min_red_over_green = 1.05;  // leaves and grey fail this
  double weak_blue_contrast = 0.45;  // (R - B) / R: skin, including its yellowish top
  double strong_contrast = 0.33;     // (R - max(G, B)) / R: unmistakably red; seeds a blob
};

enum class SkinClass : std::uint8_t { kNone = 0, kWeak = 1, kStrong = 2 };

inline SkinClass classifySkin(int r, int g, int b, const AppleColorParams& p) {
  if (r < p.min_red || r < p.min_red_over_green * g) return SkinClass::kNone;
  const double rf = r;
  if ((rf - b) < p.weak_blue_contrast * rf) return SkinClass::kNone;
  const int mx = g > b ? g : b;
  return (rf - mx) >= p.strong_contrast * rf ? SkinClass::kStrong : SkinClass::kWeak;
}

}  // namespace dronebee::perception
