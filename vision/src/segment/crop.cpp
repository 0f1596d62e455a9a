// 1. Crop: the pass-through mask (finite points in the depth range and the manual box).
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "onlooker/vision/segment.hpp"
#include "segment/xyz4.hpp"

namespace onlooker::vision {

size_t pass_through(const Frame& frame, const SegmentParams& params, std::vector<uint8_t>& mask) {
  const size_t n = frame.size();
  const float* xyz = frame.xyz.data();
  // Farther off the optical axis than this no camera sees: coordinates such as 1e30 are
  // sensor garbage, not points.
  const double lateral = params.max_lateral_depths * params.max_depth;
  mask.resize(n);
  size_t valid = 0;
  // Without a manual box, branch-free: every comparison with NaN or infinity is false, so
  // the range tests also drop non-finite coordinates. The bounds as the nearest floats
  // inside them compare a float exactly as the double bounds do.
  auto at_least = [](double t) {
    float f = static_cast<float>(t);
    return static_cast<double>(f) < t ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
  };
  auto at_most = [](double t) {
    float f = static_cast<float>(t);
    return static_cast<double>(f) > t ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
  };
  const float z0 = at_least(params.min_depth), z1 = at_most(params.max_depth), side = at_most(lateral);
  const bool box = params.crop_x || params.crop_y || params.crop_z;
  uint8_t* out = mask.data();  // a local pointer: stores through it cannot move the frame's data
  if (!box) {
    size_t i = 0;
#if defined(__SSE2__)
    // Four points at a time (xyz4.hpp); the comparisons are the scalar loop's (ordered:
    // false for NaN).
    const __m128 vz0 = _mm_set1_ps(z0), vz1 = _mm_set1_ps(z1), vside = _mm_set1_ps(side);
    const __m128 sign = _mm_set1_ps(-0.0f);
    static constexpr auto kBytes = [] {
      std::array<uint32_t, 16> t{};
      for (int b = 0; b < 16; ++b)
        for (int k = 0; k < 4; ++k)
          if (b >> k & 1) t[b] |= uint32_t{1} << (8 * k);  // little-endian: point k at byte k
      return t;
    }();
    static constexpr uint8_t kCount[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};
    for (; i + 4 <= n; i += 4) {
      __m128 x, y, z;
      segment_stages::load_xyz4(xyz + 3 * i, x, y, z);
      const __m128 ok = _mm_and_ps(_mm_and_ps(_mm_cmpge_ps(z, vz0), _mm_cmple_ps(z, vz1)),
                                   _mm_and_ps(_mm_cmple_ps(_mm_andnot_ps(sign, x), vside),
                                              _mm_cmple_ps(_mm_andnot_ps(sign, y), vside)));
      // The four results as four mask bytes (one store) and their count, by table.
      const int bits = _mm_movemask_ps(ok);
      std::memcpy(out + i, &kBytes[bits], 4);
      valid += kCount[bits];
    }
#endif
    for (; i < n; ++i) {
      const float x = xyz[3 * i], y = xyz[3 * i + 1], z = xyz[3 * i + 2];
      const bool ok = (z >= z0) & (z <= z1) & (std::abs(x) <= side) & (std::abs(y) <= side);
      out[i] = ok;
      valid += ok;
    }
  } else {
    for (size_t i = 0; i < n; ++i) {
      const float x = xyz[3 * i], y = xyz[3 * i + 1], z = xyz[3 * i + 2];
      bool ok = (z >= z0) & (z <= z1) & (std::abs(x) <= side) & (std::abs(y) <= side);
      if (ok) {
        if (params.crop_x && (x < (*params.crop_x)[0] || x > (*params.crop_x)[1])) ok = false;
        if (params.crop_y && (y < (*params.crop_y)[0] || y > (*params.crop_y)[1])) ok = false;
        if (params.crop_z && (z < (*params.crop_z)[0] || z > (*params.crop_z)[1])) ok = false;
      }
      out[i] = ok;
      valid += ok;
    }
  }
  if (valid == 0) {
    size_t finite = 0;
    for (size_t i = 0; i < n; ++i)
      finite += std::isfinite(xyz[3 * i]) && std::isfinite(xyz[3 * i + 1]) &&
                std::isfinite(xyz[3 * i + 2]);
    throw UnusableFrame(
        FrameProblem::NoValidPoints,
        frame.name + ": no valid points (" +
            (finite == 0
                 ? "all " + std::to_string(n) + " are NaN"
                 : std::to_string(finite) + " finite, none at a depth of " +
                       std::to_string(params.min_depth) + ".." + std::to_string(params.max_depth) +
                       " m within " + std::to_string(params.max_lateral_depths) +
                       " times that off the axis and the crop") +
            ")");
  }
  return valid;
}

}  // namespace onlooker::vision
