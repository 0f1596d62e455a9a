// 4. Colour classes: HSV of every point, a hue range or white/grey/black, and the points
// above the table that the later stages visit.
#include <algorithm>
#include <cmath>

#include "segment/stages.hpp"
#include "segment/xyz4.hpp"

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
    // (g - b) / delta lies in [-1, 1] when r is the largest: its remainder mod 6 is itself.
    if (mx == r)
      h = 60.0 * ((g - b) / delta);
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
  // Hysteresis on the height: a point at least 3 sigma(z) above the plane is above the table
  // (a table point is that high in 0.13% of cases); one between 1 and 3 sigma only where a
  // chain of such points of its hue class joins it to one of those. Table and board noise is
  // that high in 16% of their points, scattered, and of their own colour (the achromatic
  // classes, which boards are, never grow); a piece's noisy points lie together, round the
  // points of it that stand clear. Without a noise model, or where 3 sigma is under
  // --min-height, there is no band and nothing changes.
  const double noise = p.noise_sigmas * w.params.noise_k, grow = p.grow_sigmas * w.params.noise_k;
  std::vector<int> band, queue;
  // Locals: the stores below (int8_t, which may alias anything) would otherwise make every
  // iteration reload the plane, the thresholds and the arrays' addresses.
  const uint8_t* mask = w.mask.data();
  const float* xyz = w.xyz;
  const uint8_t* rgb = w.frame.rgb.data();
  int8_t* cls = w.cls.data();
  float* heights = w.heights;
  const Plane plane = w.plane;
  const double min_height = p.min_height, max_height = p.max_height;
  const size_t n = w.n;
  auto visit = [&](size_t i) {
    if (!mask[i]) return;
    const float* q = &xyz[3 * i];
    const double h = plane.height(q[0], q[1], q[2]);
    if (h < min_height || h > max_height) return;
    const double z2 = static_cast<double>(q[2]) * q[2];
    const bool clear = !(noise > 0 && h < noise * z2);
    if (!clear && !(grow > 0 && h >= grow * z2)) return;
    const auto hsv = rgb_to_hsv(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]);
    const int c = colour_class(hsv[0], hsv[1], hsv[2], w.params);
    heights[i] = static_cast<float>(h);
    if (clear) {
      cls[i] = static_cast<int8_t>(c);
      w.above.push_back(static_cast<int>(i));
      if (c < kWhite) queue.push_back(static_cast<int>(i));
    } else if (c < kWhite) {
      cls[i] = static_cast<int8_t>(-2 - c);  // in the band, not (yet) above
      band.push_back(static_cast<int>(i));
    }
  };
  size_t next = 0;
#if defined(__SSE2__)
  // Four points at a time (xyz4.hpp), their heights as the scalar code computes them (in
  // double, the same operations in the same order): only a point within the height range
  // goes on to visit, which checks everything again.
  const __m128d nx = _mm_set1_pd(plane.normal.x), ny = _mm_set1_pd(plane.normal.y);
  const __m128d nz = _mm_set1_pd(plane.normal.z), nd = _mm_set1_pd(plane.d);
  const __m128d lo = _mm_set1_pd(min_height), hi = _mm_set1_pd(max_height);
  auto in_range = [&](__m128 x, __m128 y, __m128 z) {
    const __m128d xd = _mm_cvtps_pd(x), yd = _mm_cvtps_pd(y), zd = _mm_cvtps_pd(z);
    const __m128d h = _mm_add_pd(
        _mm_add_pd(_mm_add_pd(_mm_mul_pd(nx, xd), _mm_mul_pd(ny, yd)), _mm_mul_pd(nz, zd)), nd);
    return _mm_movemask_pd(
        _mm_and_pd(_mm_cmpnlt_pd(h, lo), _mm_cmpngt_pd(h, hi)));  // !(h < lo || h > hi)
  };
  for (; next + 4 <= n; next += 4) {
    __m128 x, y, z;
    segment_stages::load_xyz4(xyz + 3 * next, x, y, z);
    const int bits = in_range(x, y, z) |
                     in_range(_mm_movehl_ps(x, x), _mm_movehl_ps(y, y), _mm_movehl_ps(z, z)) << 2;
    if (bits == 0) continue;
    for (int k = 0; k < 4; ++k)
      if (bits >> k & 1) visit(next + k);
  }
#endif
  for (; next < n; ++next) visit(next);
  if (band.empty()) return;
  const int W = w.W, H = w.H;
  while (!queue.empty()) {
    const int i = queue.back();
    queue.pop_back();
    const int r = i / W, c = i - r * W;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int rr = r + dr, cc = c + dc;
        if ((dr == 0 && dc == 0) || rr < 0 || rr >= H || cc < 0 || cc >= W) continue;
        const int j = rr * W + cc;
        if (w.cls[j] != -2 - w.cls[i]) continue;
        if (dist2(&w.xyz[3 * i], &w.xyz[3 * j]) >= w.tol.squared(&w.xyz[3 * i], &w.xyz[3 * j])) continue;
        w.cls[j] = static_cast<int8_t>(-2 - w.cls[j]);
        w.above.push_back(j);
        queue.push_back(j);
      }
  }
  for (int i : band)
    if (w.cls[i] < -1) w.cls[i] = -1;  // never joined: the table's noise
  std::sort(w.above.begin(), w.above.end());  // row-major, as the later stages read it
}

}  // namespace segment_stages
}  // namespace onlooker::vision
