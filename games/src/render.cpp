// Per-pixel ray casting of static + dynamic primitives and the sensor model.
#include "onlooker/games/render.hpp"

#include "sensor.hpp"

#include <cmath>
#include <limits>

namespace onlooker::games {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// Lambert shading under a fixed light from above and slightly in front of the board.
inline uint32_t shade(Rgb c, const Vec3& n) {
  static const Vec3 light = normalized(Vec3{0.3f, -0.5f, 1.0f});
  const float s = 0.6f + 0.4f * std::max(0.0f, dot(n, light));
  auto ch = [s](uint8_t v) { return static_cast<uint8_t>(detail::round_half_away(v * s)); };
  return pack_rgb(ch(c.r), ch(c.g), ch(c.b));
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

  detail::apply_sensor(cam_, sensor, seed, out);
}

}  // namespace onlooker::games
