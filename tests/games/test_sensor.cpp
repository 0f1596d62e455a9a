// The sensor model's four-pixel (SSE2) code against its scalar code, byte for byte, on
// random frames: depths at and beside the range bounds, infinite depths, depth edges, dark
// and saturated colours, every combination of effects, levels from 0 to 5, and widths that
// are not multiples of four.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "../../games/src/sensor.hpp"
#include "onlooker/games/play.hpp"
#include "onlooker/games/scene.hpp"

using namespace onlooker::games;

namespace {

FrameBuffer random_frame(SplitMix64& rng, int w, int h, const SensorOptions& s) {
  FrameBuffer f;
  f.resize(w, h);
  const float lo = static_cast<float>(s.min_range), hi = static_cast<float>(s.max_range);
  const float inf = std::numeric_limits<float>::infinity();
  float depth = 1;
  for (size_t i = 0; i < f.z.size(); ++i) {
    // Mostly smooth surfaces with jumps, so edges are neither everywhere nor nowhere.
    switch (rng.below(40)) {
      case 0:
        depth = inf;
        break;
      case 1:
        depth = lo;
        break;
      case 2:
        depth = std::nextafter(lo, 0.0f);
        break;
      case 3:
        depth = hi;
        break;
      case 4:
        depth = std::nextafter(hi, inf);
        break;
      case 5:
        depth = 0.2f + static_cast<float>(rng.below(1 << 20)) * 5e-6f;
        break;
      case 6:
      case 7:  // a step of about the 3 % that makes an edge
        depth *= 1.0295f + static_cast<float>(rng.below(100)) * 1e-5f;
        break;
      default:
        if (!std::isfinite(depth)) depth = 1;
        depth += static_cast<float>(rng.below(200)) * 1e-5f - 1e-3f;
    }
    f.z[i] = depth;
    const uint32_t grey = static_cast<uint32_t>(rng.below(256));
    f.rgb[i] = rng.below(4) == 0 ? pack_rgb(grey, grey, grey)
                                 : 0xFF000000u | static_cast<uint32_t>(rng.next() & 0xFFFFFF);
    f.owner[i] = kOwnerBoard;
    f.x[i] = f.y[i] = -7;  // whatever an earlier frame left there
  }
  return f;
}

bool same_bytes(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

}  // namespace

TEST_CASE("sensor: the four-pixel code gives the scalar code's bytes") {
  SplitMix64 rng(12);
  const double levels[] = {0, 0.3, 1, 2.5, 5};
  for (int trial = 0; trial < 60; ++trial) {
    const int w = 32 + static_cast<int>(rng.below(70));
    const int h = 24 + static_cast<int>(rng.below(30));
    const Camera cam =
        make_camera(w, h, 400 + static_cast<double>(rng.below(300)), 1, 50, {0, 0, 0});
    SensorOptions s;
    s.level = levels[rng.below(5)];
    s.depth_noise = rng.below(4) != 0;
    s.quantise = rng.below(4) != 0;
    s.edge_dropout = rng.below(4) != 0;
    s.dark_dropout = rng.below(4) != 0;
    s.colour_noise = rng.below(4) != 0;
    if (rng.below(3) == 0) {
      s.min_range = 0.3 + static_cast<double>(rng.below(1000)) * 1e-4;
      s.max_range = 2 + static_cast<double>(rng.below(1000)) * 1e-3;
    }
    const FrameBuffer in = random_frame(rng, w, h, s);
    const uint64_t seed = rng.next();
    FrameBuffer scalar = in, vector = in;
    detail::apply_sensor(cam, s, seed, scalar, false);
    detail::apply_sensor(cam, s, seed, vector, true);
    INFO("trial " << trial << ", " << w << "x" << h << ", level " << s.level);
    CHECK(same_bytes(scalar.x, vector.x));
    CHECK(same_bytes(scalar.y, vector.y));
    CHECK(same_bytes(scalar.z, vector.z));
    CHECK(scalar.rgb == vector.rgb);
    // Not vacuous: the effects happened (some returns lost, some kept).
    size_t lost = 0;
    for (float z : scalar.z) lost += std::isnan(z);
    CHECK(lost > 0);
    CHECK(lost < scalar.z.size());
  }
}
