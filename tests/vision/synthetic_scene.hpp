// Test helper: a tiny ray caster that renders organized frames of a table with coloured
// cylinders and boxes seen by a pinhole camera above and in front of it, so every stage of
// vision/ can be checked against a scene whose truth is known.
#pragma once

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "onlooker/vision/frame.hpp"

namespace synthetic {

struct V {
  double x, y, z;
};
inline V operator+(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V operator-(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V operator*(double s, V a) { return {s * a.x, s * a.y, s * a.z}; }
inline double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V cross(V a, V b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
inline V unit(V a) { return (1.0 / std::sqrt(dot(a, a))) * a; }

struct Rgb {
  uint8_t r, g, b;
};

/// Upright cylinder standing on z0 (world z is up; the table is z = 0).
struct Cylinder {
  double cx, cy, radius, z0, z1;
  Rgb colour;
};
/// Axis-aligned box.
struct Box {
  V lo, hi;
  Rgb colour;
};

struct Scene {
  std::vector<Cylinder> cylinders;
  std::vector<Box> boxes;
  double table_x = 0.45, table_y0 = -0.3, table_y1 = 0.35;  // table extent (world)
  Rgb table{150, 150, 150};
};

struct Camera {
  int width = 320, height = 240;
  double f = 262;
  V eye{0, -0.55, 0.65};
  V target{0, 0.05, 0};
};

/// Renders `scene`; misses are NaN. `nan_every` > 0 drops every n-th pixel (missing returns).
inline onlooker::vision::Frame render(const Scene& scene, const Camera& cam, const std::string& name,
                                      int nan_every = 0) {
  onlooker::vision::Frame fr;
  fr.name = name;
  fr.width = cam.width;
  fr.height = cam.height;
  fr.xyz.assign(3 * fr.size(), std::numeric_limits<float>::quiet_NaN());
  fr.rgb.assign(3 * fr.size(), 0);
  const V fwd = unit(cam.target - cam.eye);
  const V right = unit(cross(fwd, {0, 0, 1}));
  const V down = cross(fwd, right);
  for (int r = 0; r < cam.height; ++r)
    for (int c = 0; c < cam.width; ++c) {
      const size_t i = static_cast<size_t>(r) * cam.width + c;
      if (nan_every > 0 && i % nan_every == 0) continue;
      const V d = fwd + ((c - cam.width / 2.0) / cam.f) * right + ((r - cam.height / 2.0) / cam.f) * down;
      const V o = cam.eye;
      double best = std::numeric_limits<double>::infinity();
      Rgb col{0, 0, 0};
      auto hit = [&](double t, Rgb cc) {
        if (t > 1e-6 && t < best) best = t, col = cc;
      };
      if (d.z < 0) {
        const double t = -o.z / d.z;
        const V p = o + t * d;
        if (std::abs(p.x) <= scene.table_x && p.y >= scene.table_y0 && p.y <= scene.table_y1) hit(t, scene.table);
      }
      for (const auto& cy : scene.cylinders) {
        const double ox = o.x - cy.cx, oy = o.y - cy.cy;
        const double A = d.x * d.x + d.y * d.y, B = 2 * (ox * d.x + oy * d.y),
                     C = ox * ox + oy * oy - cy.radius * cy.radius;
        const double disc = B * B - 4 * A * C;
        if (disc >= 0 && A > 0) {
          for (double t : {(-B - std::sqrt(disc)) / (2 * A), (-B + std::sqrt(disc)) / (2 * A)}) {
            const double z = o.z + t * d.z;
            if (z >= cy.z0 && z <= cy.z1) hit(t, cy.colour);
          }
        }
        if (d.z != 0) {
          const double t = (cy.z1 - o.z) / d.z;
          const V p = o + t * d;
          if ((p.x - cy.cx) * (p.x - cy.cx) + (p.y - cy.cy) * (p.y - cy.cy) <= cy.radius * cy.radius)
            hit(t, cy.colour);
        }
      }
      for (const auto& b : scene.boxes) {
        double t0 = -1e18, t1 = 1e18;
        const double os[3] = {o.x, o.y, o.z}, ds[3] = {d.x, d.y, d.z};
        const double lo[3] = {b.lo.x, b.lo.y, b.lo.z}, hi[3] = {b.hi.x, b.hi.y, b.hi.z};
        bool ok = true;
        for (int a = 0; a < 3 && ok; ++a) {
          if (std::abs(ds[a]) < 1e-12) {
            if (os[a] < lo[a] || os[a] > hi[a]) ok = false;
            continue;
          }
          double ta = (lo[a] - os[a]) / ds[a], tb = (hi[a] - os[a]) / ds[a];
          if (ta > tb) std::swap(ta, tb);
          t0 = std::max(t0, ta), t1 = std::min(t1, tb);
          if (t0 > t1) ok = false;
        }
        if (ok) hit(t0, b.colour);
      }
      if (!std::isfinite(best)) continue;
      const V p = o + best * d - cam.eye;
      fr.xyz[3 * i] = static_cast<float>(dot(p, right));
      fr.xyz[3 * i + 1] = static_cast<float>(dot(p, down));
      fr.xyz[3 * i + 2] = static_cast<float>(dot(p, fwd));
      fr.rgb[3 * i] = col.r, fr.rgb[3 * i + 1] = col.g, fr.rgb[3 * i + 2] = col.b;
    }
  return fr;
}

/// The camera-frame normal of the table (world +z), for checking plane fits.
inline V table_normal_in_camera(const Camera& cam) {
  const V fwd = unit(cam.target - cam.eye);
  const V right = unit(cross(fwd, {0, 0, 1}));
  const V down = cross(fwd, right);
  const V up{0, 0, 1};
  return {dot(up, right), dot(up, down), dot(up, fwd)};
}

}  // namespace synthetic
