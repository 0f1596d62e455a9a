// Per-pixel ray casting of static + dynamic primitives and the sensor model.
#include "onlooker/games/render.hpp"

#include <cmath>
#include <limits>

namespace onlooker::games {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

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

// round_half_away for 0 <= x < 2^31, as an integer.
inline uint32_t round_nonnegative(float x) {
  const int32_t t = static_cast<int32_t>(x);
  return static_cast<uint32_t>(t + (x - static_cast<float>(t) >= 0.5f));
}

// Lambert shading under a fixed light from above and slightly in front of the board.
inline uint32_t shade(Rgb c, const Vec3& n) {
  static const Vec3 light = normalized(Vec3{0.3f, -0.5f, 1.0f});
  const float s = 0.6f + 0.4f * std::max(0.0f, dot(n, light));
  auto ch = [s](uint8_t v) { return static_cast<uint8_t>(round_half_away(v * s)); };
  return pack_rgb(ch(c.r), ch(c.g), ch(c.b));
}

// Irwin-Hall approximation of a standard normal from 64 random bits (4 x 16-bit uniforms).
inline float gauss4(uint64_t h) {
  const float s = float(h & 0xFFFF) + float((h >> 16) & 0xFFFF) + float((h >> 32) & 0xFFFF) +
                  float(h >> 48);
  return (s * (1.0f / 65536.0f) - 2.0f) * 1.7320508f;
}

// Triangular approximation of a standard normal from 20 random bits.
inline float gauss2(uint64_t bits) {
  const float s = float(bits & 0x3FF) + float((bits >> 10) & 0x3FF);
  return (s * (1.0f / 1024.0f) - 1.0f) * 2.4494897f;
}

inline uint32_t clamp_u8(float v) {
  return round_nonnegative(std::min(255.0f, std::max(0.0f, v)));
}

}  // namespace

void FrameBuffer::resize(int w, int h) {
  width = w;
  height = h;
  const size_t n = static_cast<size_t>(w) * h;
  x.resize(n);
  y.resize(n);
  z.resize(n);
  rgb.resize(n);
  owner.resize(n);
}

Renderer::Renderer(const Camera& cam, std::vector<Primitive> statics)
    : cam_(cam), statics_(std::move(statics)) {
  const size_t n = static_cast<size_t>(cam.width) * cam.height;
  rays_.resize(n);
  static_depth_.assign(n, kInf);
  static_rgb_.assign(n, pack_rgb(0, 0, 0));
  static_owner_.assign(n, kOwnerNone);
  for (int v = 0; v < cam.height; ++v)
    for (int u = 0; u < cam.width; ++u) {
      const size_t i = static_cast<size_t>(v) * cam.width + u;
      rays_[i] = cam.pixel_ray(static_cast<float>(u), static_cast<float>(v));
      float t = kInf;
      Vec3 nrm;
      for (const Primitive& p : statics_)
        if (p.intersect(rays_[i], t, nrm)) {
          static_rgb_[i] = shade(p.colour_at(rays_[i].o + rays_[i].d * t), nrm);
          static_owner_[i] = p.owner;
        }
      static_depth_[i] = t;
    }
}

void Renderer::render(const std::vector<Primitive>& dynamics, const SensorOptions& sensor,
                      uint64_t seed, FrameBuffer& out) const {
  const int W = cam_.width, H = cam_.height;
  out.resize(W, H);
  std::vector<float>& depth = out.z;  // clean depth first; converted to points at the end
  depth = static_depth_;
  out.rgb = static_rgb_;
  out.owner = static_owner_;

  for (const Primitive& p : dynamics) {
    // Screen rectangle of the primitive's bounding box (whole image if it reaches behind
    // the camera).
    Vec3 lo, hi;
    p.bounds(lo, hi);
    int u0 = 0, u1 = W - 1, v0 = 0, v1 = H - 1;
    bool full = false;
    float umin = 1e30f, umax = -1e30f, vmin = 1e30f, vmax = -1e30f;
    for (int c = 0; c < 8 && !full; ++c) {
      const Vec3 w{(c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z};
      const Vec3 q = cam_.to_camera(w);
      if (q.z < 0.05f) {
        full = true;
        break;
      }
      const float u = static_cast<float>(cam_.fx * q.x / q.z + cam_.cx);
      const float v = static_cast<float>(cam_.fy * q.y / q.z + cam_.cy);
      umin = std::min(umin, u);
      umax = std::max(umax, u);
      vmin = std::min(vmin, v);
      vmax = std::max(vmax, v);
    }
    if (!full) {
      if (umax < -1 || vmax < -1 || umin > W || vmin > H) continue;  // off screen
      u0 = std::max(0, static_cast<int>(std::floor(umin)) - 1);
      u1 = std::min(W - 1, static_cast<int>(std::ceil(umax)) + 1);
      v0 = std::max(0, static_cast<int>(std::floor(vmin)) - 1);
      v1 = std::min(H - 1, static_cast<int>(std::ceil(vmax)) + 1);
    }
    for (int v = v0; v <= v1; ++v) {
      size_t i = static_cast<size_t>(v) * W + u0;
      for (int u = u0; u <= u1; ++u, ++i) {
        float t = depth[i];
        Vec3 nrm;
        if (p.intersect(rays_[i], t, nrm)) {
          depth[i] = t;
          out.rgb[i] = shade(p.colour_at(rays_[i].o + rays_[i].d * t), nrm);
          out.owner[i] = p.owner;
        }
      }
    }
  }

  const bool effects = sensor.level > 0;
  const float level = static_cast<float>(sensor.level);
  const float fb = 580.0f * 0.075f;
  const float p_edge = std::min(1.0f, 0.5f * level);
  const float p_dark = std::min(1.0f, 0.7f * level);
  const uint64_t base = mix64(seed ^ 0xA0761D6478BD642Full);
  // Dropout decisions need the clean depth of the neighbours, so they are made in a first
  // pass into a mask held in out.x (overwritten by the point x afterwards).
  std::vector<float>& drop = out.x;
  if (effects && (sensor.edge_dropout || sensor.dark_dropout)) {
    for (int v = 0; v < H; ++v)
      for (int u = 0; u < W; ++u) {
        const size_t i = static_cast<size_t>(v) * W + u;
        const float z = depth[i];
        float pd = 0;
        if (!std::isfinite(z)) {
          drop[i] = 0;
          continue;
        }
        if (sensor.edge_dropout) {
          float jump = 0;
          if (u + 1 < W) jump = std::max(jump, std::fabs(std::min(depth[i + 1], 1e3f) - z));
          if (u > 0) jump = std::max(jump, std::fabs(std::min(depth[i - 1], 1e3f) - z));
          if (v + 1 < H) jump = std::max(jump, std::fabs(std::min(depth[i + W], 1e3f) - z));
          if (v > 0) jump = std::max(jump, std::fabs(std::min(depth[i - W], 1e3f) - z));
          if (jump > 0.03f * z) pd = p_edge;
        }
        if (sensor.dark_dropout) {
          const uint32_t c = out.rgb[i];
          const float lum =
              0.299f * ((c >> 16) & 0xFF) + 0.587f * ((c >> 8) & 0xFF) + 0.114f * (c & 0xFF);
          if (lum < 50) pd = std::max(pd, p_dark * (1 - lum / 50));
        }
        drop[i] = 0;
        if (pd > 0) {
          const uint64_t h = mix64(base + i * 0x9E3779B97F4A7C15ull + 3);
          if ((h >> 40) * (1.0f / 16777216.0f) < pd) drop[i] = 1;
        }
      }
  } else {
    std::fill(drop.begin(), drop.end(), 0.0f);
  }

  const float inv_fx = static_cast<float>(1.0 / cam_.fx), inv_fy = static_cast<float>(1.0 / cam_.fy);
  const float cx = static_cast<float>(cam_.cx), cy = static_cast<float>(cam_.cy);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  // The noise draws are per 4x4 block (depth) and per 2x2 block (colour), so each block's
  // draw is made once per block row, not once per pixel.
  std::vector<float> depth_draw(effects && sensor.depth_noise ? (W + 3) / 4 : 0);
  std::vector<uint64_t> colour_bits(effects && sensor.colour_noise ? (W + 1) / 2 : 0);
  for (int v = 0; v < H; ++v) {
    if (v % 4 == 0)
      for (size_t b = 0; b < depth_draw.size(); ++b) {
        const uint64_t block4 = static_cast<uint64_t>(v / 4) * 4096 + b;
        depth_draw[b] = gauss4(mix64(base + block4 * 0x9E3779B97F4A7C15ull + 1));
      }
    if (v % 2 == 0)
      for (size_t b = 0; b < colour_bits.size(); ++b) {
        const uint64_t block2 = static_cast<uint64_t>(v / 2) * 4096 + b;
        colour_bits[b] = mix64(base + block2 * 0x9E3779B97F4A7C15ull + 2);
      }
    for (int u = 0; u < W; ++u) {
      const size_t i = static_cast<size_t>(v) * W + u;
      float z = depth[i];
      if (!(z >= sensor.min_range && z <= sensor.max_range) || drop[i] != 0) {
        out.x[i] = out.y[i] = out.z[i] = nan;
        out.rgb[i] = pack_rgb(0, 0, 0);
        continue;
      }
      if (effects) {
        // Depth noise is correlated over 4x4 pixel blocks (a structured-light sensor
        // matches correlation windows, so neighbours err together) and colour noise over
        // 2x2 blocks (Bayer demosaicing); this also keeps the PCD files compressible.
        if (sensor.depth_noise) z += depth_draw[u / 4] * level * 1.425e-3f * z * z;
        if (sensor.quantise) z = fb / (round_half_away(8 * fb / z) / 8);
        if (sensor.colour_noise) {
          const uint64_t h2 = colour_bits[u / 2];
          const uint32_t c = out.rgb[i];
          const float sd = 4 * level;
          out.rgb[i] = pack_rgb(clamp_u8(((c >> 16) & 0xFF) + sd * gauss2(h2)),
                                clamp_u8(((c >> 8) & 0xFF) + sd * gauss2(h2 >> 20)),
                                clamp_u8((c & 0xFF) + sd * gauss2(h2 >> 40)));
        }
      }
      z = round_half_away(z * 1000.0f) * 0.001f;  // depth to the millimetre
      out.z[i] = z;
      out.x[i] = (static_cast<float>(u) - cx) * z * inv_fx;
      out.y[i] = (static_cast<float>(v) - cy) * z * inv_fy;
    }
  }
}

}  // namespace onlooker::games
