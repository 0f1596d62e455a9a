// 4. Colour classes: HSV of every point, a hue range or white/grey/black, and the points
// above the table that the later stages visit.
#include <algorithm>
#include <cmath>

#include "segment/stages.hpp"

namespace onlooker::vision {

const std::vector<std::string>& colour_names() {
  static const std::vector<std::string> names = {"red",    "orange", "yellow", "green",
                                                 "cyan",   "blue",   "purple", "magenta",
                                                 "white",  "grey",   "black"};
  return names;
}

std::array<double, 3> rgb_to_hsv(double r, double g, double b) {
  r /= 255.0, g /= 255.0, b /= 255.0;
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b});
  const double delta = mx - mn;
  double h = 0;
  if (delta > 1e-12) {
    if (mx == r) h = 60.0 * std::fmod((g - b) / delta, 6.0);
    else if (mx == g) h = 60.0 * ((b - r) / delta + 2.0);
    else h = 60.0 * ((r - g) / delta + 4.0);
    if (h < 0) h += 360.0;
  }
  const double s = mx > 1e-12 ? delta / mx : 0.0;
  return {h, s, mx};
}

int colour_class(double hue, double sat, double val, const SegmentParams& params) {
  if (val < params.min_value) return kBlack;
  if (sat < params.min_saturation)
    return val > params.white_min_value ? kWhite : (val > params.grey_min_value ? kGrey : kBlack);
  // Non-overlapping hue ranges (degrees), boundaries between the usual named colours.
  static const double upper[kWhite] = {15, 42, 70, 165, 195, 255, 290, 345};
  for (int k = 0; k < kWhite; ++k)
    if (hue < upper[k]) return k;
  return 0;  // 345..360 is red again
}

namespace segment_stages {

AboveParams above_params(const SegmentParams& params) {
  AboveParams p;
  p.min_height = params.min_height;
  p.max_height = params.max_height;
  return p;
}

void classify_above(FrameWork& w, const AboveParams& p) {
  const double noise = p.noise_sigmas * w.params.noise_k;
  for (size_t i = 0; i < w.n; ++i) {
    if (!w.mask[i]) continue;
    const float* q = &w.xyz[3 * i];
    const double h = w.plane.height(q[0], q[1], q[2]);
    if (h < p.min_height || h > p.max_height) continue;
    if (noise > 0 && h < noise * q[2] * q[2]) continue;
    const auto hsv = rgb_to_hsv(w.frame.rgb[3 * i], w.frame.rgb[3 * i + 1], w.frame.rgb[3 * i + 2]);
    w.cls[i] = static_cast<int8_t>(colour_class(hsv[0], hsv[1], hsv[2], w.params));
    w.heights[i] = static_cast<float>(h);
    w.above.push_back(static_cast<int>(i));
  }
}

}  // namespace segment_stages
}  // namespace onlooker::vision
