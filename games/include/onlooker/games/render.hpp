// The virtual depth sensor: ray-casts a scene per pixel into an organized cloud (camera
// frame, metres, NaN where there is no return) and applies the switchable sensor effects.
#pragma once

#include <cstdint>
#include <vector>

#include "onlooker/games/scene.hpp"

namespace onlooker::games {

/// Sensor realism. level 0 = exact (no effect at all); 1 = Kinect-like; larger = worse.
struct SensorOptions {
  double level = 1;
  bool depth_noise = true;      // Gaussian, sigma = level * 1.425e-3 * z^2 (z in metres), per 4x4 block
  bool quantise = true;         // disparity steps of 1/8 px (f = 580 px, baseline 7.5 cm)
  bool edge_dropout = true;     // missing returns where depth jumps between neighbours
  bool dark_dropout = true;     // missing returns on dark surfaces
  bool colour_noise = true;     // Gaussian per channel, sigma = 4 * level, per 2x2 block
  double min_range = 0.4, max_range = 4.0;  // metres; outside: no return
};

/// One organized frame: per pixel, row-major. x/y/z NaN for no return; rgb packed as
/// PCL does (0xAARRGGBB with A = 255); owner = piece index or a kOwner* value (the truth of
/// what the pixel sees before dropouts; for tests).
struct FrameBuffer {
  int width = 0, height = 0;
  std::vector<float> x, y, z;
  std::vector<uint32_t> rgb;
  std::vector<int16_t> owner;
  void resize(int w, int h);
};

/// Ray-casts frames for one camera over a fixed static scene. The static part is cast once
/// at construction; each frame only casts the dynamic primitives inside their screen
/// bounds. Thread-compatible: use one Renderer per thread or share a const one and call
/// render() with separate buffers (render() is const).
class Renderer {
 public:
  Renderer(const Camera& cam, std::vector<Primitive> statics);
  /// Renders `dynamics` over the static scene with sensor effects seeded by `seed` (the
  /// same seed and inputs give the same bytes, whatever the thread).
  void render(const std::vector<Primitive>& dynamics, const SensorOptions& sensor, uint64_t seed,
              FrameBuffer& out) const;
  const Camera& camera() const { return cam_; }

 private:
  Camera cam_;
  std::vector<Primitive> statics_;
  std::vector<float> static_depth_;   // t (= depth z), +inf where nothing
  std::vector<uint32_t> static_rgb_;  // shaded colour
  std::vector<int16_t> static_owner_;
  std::vector<Ray> rays_;             // per pixel
};

/// Packs an sRGB colour as PCL's rgb float bits (alpha 255).
inline uint32_t pack_rgb(uint8_t r, uint8_t g, uint8_t b) {
  return 0xFF000000u | (uint32_t(r) << 16) | (uint32_t(g) << 8) | uint32_t(b);
}

}  // namespace onlooker::games
