// Internal: the sensor model applied to a ray-cast frame (render.cpp). Four pixels at a time
// with SSE2 where the processor has it, and the scalar code that the four-pixel code equals
// bit for bit (tests/games/test_raycast.cpp compares them on random frames).
#pragma once

#include <cmath>
#include <cstdint>

#include "onlooker/games/render.hpp"

namespace onlooker::games::detail {

inline uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// std::round without a libm call (baseline x86-64 has no rounding instruction, so the
// compiler cannot inline std::round; it was a tenth of the frame). Exact, ties away from
// zero: t = trunc(x) and x - t (the fractional part of a float) are both representable.
// Branch-free (the comparisons become 0/1 masks): on noisy colours and depths a branch on
// the fraction is taken at random and mispredicted half the time.
inline float round_half_away(float x) {
  if (!(std::fabs(x) < 8388608.0f)) return x;  // integral already (or NaN / inf)
  const float t = static_cast<float>(static_cast<int32_t>(x));
  const float f = x - t;
  return t + static_cast<float>(f >= 0.5f) - static_cast<float>(f <= -0.5f);
}

/// Applies `sensor` to a ray-cast frame: on entry out.z holds the clean depth of each pixel
/// (+inf where the ray meets nothing) and out.rgb its shaded colour; on return x, y, z are
/// the sensed points in the camera frame (NaN for no return) and rgb the sensed colours.
/// The result depends only on the inputs and `seed`. `vector` = false runs the scalar code
/// alone (the reference the four-pixel code is tested against).
void apply_sensor(const Camera& cam, const SensorOptions& sensor, uint64_t seed, FrameBuffer& out,
                  bool vector = true);

}  // namespace onlooker::games::detail
