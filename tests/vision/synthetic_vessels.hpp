// Test helper: open vessels (a cup: an open cylinder with a floor inside; a bowl: a spherical
// shell cut at its rim) ray-cast into a frame rendered by synthetic_scene.hpp, every pixel
// labelled with the object it shows, and a Kinect's depth noise along each pixel's ray.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "onlooker/vision/scale.hpp"
#include "synthetic_scene.hpp"

namespace synthetic {

/// An upright open cylinder on the table: outer wall `radius` from 0 to `height`, inner wall
/// `wall` thinner from `floor` to `height`, the floor inside at `floor`, the rim on top.
struct Cup {
  double cx, cy, radius, wall, floor, height;
  Rgb outside, inside;
};

/// A hemispherical shell whose rim lies at `rim` above the table (the part below the table
/// is cut away: a flat foot), outer radius `radius`, `wall` thick. The inside is shaded: its
/// colour darkens and turns blue away from a light above and to the left (as mOSD's white
/// bowl).
struct Bowl {
  double cx, cy, radius, wall, rim;
  Rgb outside, inside;
};

struct Vessels {
  std::vector<Cup> cups;
  std::vector<Bowl> bowls;
};

/// The label of every pixel of a frame rendered from `scene`: 1 the table, 20, 30, ... its
/// boxes in order then its cylinders (each object its own multiple of ten, as mOSD's), 0
/// nothing; found from the colours, which must differ between objects and from the table.
inline std::vector<uint32_t> scene_labels(const onlooker::vision::Frame& f, const Scene& scene) {
  std::vector<Rgb> colours;
  for (const auto& b : scene.boxes) colours.push_back(b.colour);
  for (const auto& c : scene.cylinders) colours.push_back(c.colour);
  std::vector<uint32_t> out(f.size(), 0);
  for (size_t i = 0; i < f.size(); ++i) {
    if (!std::isfinite(f.xyz[3 * i + 2])) continue;
    const uint8_t* px = &f.rgb[3 * i];
    out[i] = 1;
    for (size_t k = 0; k < colours.size(); ++k)
      if (px[0] == colours[k].r && px[1] == colours[k].g && px[2] == colours[k].b) out[i] = static_cast<uint32_t>(20 + 10 * k);
  }
  return out;
}

/// Adds `vessels` to `frame` (rendered from a scene by `cam`) where they are nearer than what
/// it shows, labels them after the scene's objects (`labels`, from scene_labels, the next
/// multiples of ten: cups, then bowls; a vessel's inside and outside one label), then moves
/// every point along its ray by sigma(z) = k z^2 of Gaussian noise (seeded).
inline void add_vessels(onlooker::vision::Frame& frame, std::vector<uint32_t>& labels, const Vessels& vessels,
                        const Camera& cam, unsigned seed) {
  uint32_t next = 20;
  for (uint32_t l : labels) next = std::max(next, l / 10 * 10 + 10);
  const V fwd = unit(cam.target - cam.eye);
  const V right = unit(cross(fwd, {0, 0, 1}));
  const V down = cross(fwd, right);
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0, 1);
  for (int r = 0; r < cam.height; ++r)
    for (int c = 0; c < cam.width; ++c) {
      const size_t i = static_cast<size_t>(r) * cam.width + c;
      // Along the ray d (unit depth per unit t), what the frame shows lies at t = its depth.
      const V d = fwd + ((c - cam.width / 2.0) / cam.f) * right + ((r - cam.height / 2.0) / cam.f) * down;
      const V o = cam.eye;
      double best = std::isfinite(frame.xyz[3 * i + 2]) ? frame.xyz[3 * i + 2] : INFINITY;
      Rgb colour{};
      uint32_t label = 0;
      auto hit = [&](double t, Rgb rgb, uint32_t l) {
        if (t > 1e-6 && t < best) best = t, colour = rgb, label = l;
      };
      // Where the ray meets the vertical cylinder of radius rho about (x, y), both roots.
      auto wall = [&](double x, double y, double rho, double z0, double z1, Rgb rgb, uint32_t l) {
        const double ox = o.x - x, oy = o.y - y, a = d.x * d.x + d.y * d.y, b = 2 * (ox * d.x + oy * d.y),
                     q = ox * ox + oy * oy - rho * rho, disc = b * b - 4 * a * q;
        if (disc < 0 || a <= 0) return;
        for (double t : {(-b - std::sqrt(disc)) / (2 * a), (-b + std::sqrt(disc)) / (2 * a)})
          if (const double z = o.z + t * d.z; z >= z0 && z <= z1) hit(t, rgb, l);
      };
      // Where it meets the horizontal ring rho0 <= rho <= rho1 at height z.
      auto ring = [&](double x, double y, double rho0, double rho1, double z, Rgb rgb, uint32_t l) {
        if (d.z == 0) return;
        const double t = (z - o.z) / d.z;
        const V p = o + t * d;
        const double rho = std::hypot(p.x - x, p.y - y);
        if (rho >= rho0 && rho <= rho1) hit(t, rgb, l);
      };
      uint32_t l = next;
      for (const auto& cup : vessels.cups) {
        wall(cup.cx, cup.cy, cup.radius, 0, cup.height, cup.outside, l);
        wall(cup.cx, cup.cy, cup.radius - cup.wall, cup.floor, cup.height, cup.inside, l);
        ring(cup.cx, cup.cy, 0, cup.radius - cup.wall, cup.floor, cup.inside, l);
        ring(cup.cx, cup.cy, cup.radius - cup.wall, cup.radius, cup.height, cup.outside, l);
        l += 10;
      }
      for (const auto& bowl : vessels.bowls) {
        const V centre{bowl.cx, bowl.cy, bowl.rim};
        for (const double rho : {bowl.radius, bowl.radius - bowl.wall}) {
          const V oc = o - centre;
          const double a = dot(d, d), b = 2 * dot(oc, d), q = dot(oc, oc) - rho * rho, disc = b * b - 4 * a * q;
          if (disc < 0) continue;
          for (double t : {(-b - std::sqrt(disc)) / (2 * a), (-b + std::sqrt(disc)) / (2 * a)}) {
            const V p = o + t * d;
            if (p.z < 0 || p.z > bowl.rim) continue;
            if (rho == bowl.radius) {
              hit(t, bowl.outside, l);
              continue;
            }
            // The inside's shade: lit from above-left, bluer and darker where turned away.
            const V n = unit(centre - p);
            const double lit = std::max(0.0, dot(n, unit(V{0.6, 0, 1})));
            hit(t, {static_cast<uint8_t>(bowl.inside.r * (0.3 + 0.7 * lit)), static_cast<uint8_t>(bowl.inside.g * (0.4 + 0.6 * lit)),
                    static_cast<uint8_t>(std::min(255.0, bowl.inside.b * (0.8 + 0.2 * lit) + 40 * (1 - lit)))},
                l);
          }
        }
        ring(bowl.cx, bowl.cy, bowl.radius - bowl.wall, bowl.radius, bowl.rim, bowl.outside, l);
        l += 10;
      }
      if (label) {
        const V p = o + best * d - cam.eye;
        frame.xyz[3 * i] = static_cast<float>(dot(p, right));
        frame.xyz[3 * i + 1] = static_cast<float>(dot(p, down));
        frame.xyz[3 * i + 2] = static_cast<float>(dot(p, fwd));
        frame.rgb[3 * i] = colour.r, frame.rgb[3 * i + 1] = colour.g, frame.rgb[3 * i + 2] = colour.b;
        labels[i] = label;
      }
      if (!std::isfinite(frame.xyz[3 * i + 2])) continue;
      const double z = frame.xyz[3 * i + 2];
      const float scale = static_cast<float>(1 + onlooker::vision::kKinectDepthNoise * z * gauss(rng));
      for (int a = 0; a < 3; ++a) frame.xyz[3 * i + a] *= scale;
    }
}

}  // namespace synthetic
