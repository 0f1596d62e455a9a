// Ray casting against analytic primitives: plane, oriented box (yaw about z), vertical
// capped cylinder (disks, pegs, poles), sphere and capsule (hand and arm). Rays need not be
// unit length: the renderer uses camera rays whose parameter t is the depth along the
// optical axis. Each intersect_* takes the current nearest distance in `t` and, on a nearer
// hit (t > kRayEpsilon), replaces it and writes the outward unit normal to `n`.
#pragma once

#include <algorithm>
#include <cmath>

namespace onlooker::games {

/// A small float 3-vector.
struct Vec3 {
  float x = 0, y = 0, z = 0;
  constexpr Vec3() = default;
  constexpr Vec3(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}
  constexpr Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  constexpr Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  constexpr Vec3 operator*(float s) const { return {x * s, y * s, z * s}; }
  constexpr Vec3 operator-() const { return {-x, -y, -z}; }
};
/// Dot product.
constexpr float dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
/// Cross product.
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
/// Euclidean length.
inline float length(const Vec3& a) { return std::sqrt(dot(a, a)); }
/// `a` scaled to unit length (a must not be zero).
inline Vec3 normalized(const Vec3& a) { return a * (1.0f / length(a)); }

/// A ray o + t d, t > 0.
struct Ray {
  Vec3 o, d;
};

/// Hits nearer than this are ignored (self-intersection guard), in units of t.
inline constexpr float kRayEpsilon = 1e-5f;

/// Plane {p : dot(nrm, p) = dist} (nrm unit length).
inline bool intersect_plane(const Ray& r, const Vec3& nrm, float dist, float& t, Vec3& n) {
  const float den = dot(nrm, r.d);
  if (std::fabs(den) < 1e-12f) return false;
  const float th = (dist - dot(nrm, r.o)) / den;
  if (th <= kRayEpsilon || th >= t) return false;
  t = th;
  n = den < 0 ? nrm : -nrm;
  return true;
}

/// Sphere with centre c and radius rad.
inline bool intersect_sphere(const Ray& r, const Vec3& c, float rad, float& t, Vec3& n) {
  const Vec3 oc = r.o - c;
  const float a = dot(r.d, r.d);
  const float b = dot(r.d, oc);
  const float cc = dot(oc, oc) - rad * rad;
  const float h = b * b - a * cc;
  if (h < 0) return false;
  const float sq = std::sqrt(h);
  float th = (-b - sq) / a;
  if (th <= kRayEpsilon) th = (-b + sq) / a;  // origin inside: the exit point
  if (th <= kRayEpsilon || th >= t) return false;
  t = th;
  n = (oc + r.d * th) * (1.0f / rad);
  return true;
}

/// Box with centre c, half extents half, rotated by yaw about the z axis (given as its
/// cosine and sine).
inline bool intersect_box(const Ray& r, const Vec3& c, const Vec3& half, float cos_yaw,
                          float sin_yaw, float& t, Vec3& n) {
  const Vec3 p = r.o - c;
  // World -> box frame: rotate by -yaw.
  const float o[3] = {cos_yaw * p.x + sin_yaw * p.y, -sin_yaw * p.x + cos_yaw * p.y, p.z};
  const float d[3] = {cos_yaw * r.d.x + sin_yaw * r.d.y, -sin_yaw * r.d.x + cos_yaw * r.d.y,
                      r.d.z};
  const float h[3] = {half.x, half.y, half.z};
  float tnear = -1e30f, tfar = 1e30f;
  int axis = 0;
  float sign = 1;
  for (int i = 0; i < 3; ++i) {
    if (std::fabs(d[i]) < 1e-12f) {
      if (std::fabs(o[i]) > h[i]) return false;
      continue;
    }
    const float inv = 1.0f / d[i];
    float t1 = (-h[i] - o[i]) * inv, t2 = (h[i] - o[i]) * inv;
    float s = -1;  // entering through the -h face
    if (t1 > t2) {
      std::swap(t1, t2);
      s = 1;
    }
    if (t1 > tnear) {
      tnear = t1;
      axis = i;
      sign = s;
    }
    tfar = std::min(tfar, t2);
    if (tnear > tfar) return false;
  }
  if (tnear <= kRayEpsilon || tnear >= t) return false;  // behind, inside, or farther
  t = tnear;
  float ln[3] = {0, 0, 0};
  ln[axis] = sign;
  n = {cos_yaw * ln[0] - sin_yaw * ln[1], sin_yaw * ln[0] + cos_yaw * ln[1], ln[2]};
  return true;
}

/// Cylinder with vertical axis: bottom-cap centre base, radius rad, height h (caps closed).
inline bool intersect_cylinder(const Ray& r, const Vec3& base, float rad, float h, float& t,
                               Vec3& n) {
  const float px = r.o.x - base.x, py = r.o.y - base.y;
  bool hit = false;
  const float a = r.d.x * r.d.x + r.d.y * r.d.y;
  if (a > 1e-14f) {
    const float b = r.d.x * px + r.d.y * py;
    const float c = px * px + py * py - rad * rad;
    const float disc = b * b - a * c;
    if (disc < 0) return false;  // the infinite cylinder is missed, so are the caps
    const float th = (-b - std::sqrt(disc)) / a;
    if (th > kRayEpsilon && th < t) {
      const float z = r.o.z + th * r.d.z - base.z;
      if (z >= 0 && z <= h) {
        t = th;
        n = {(px + th * r.d.x) / rad, (py + th * r.d.y) / rad, 0};
        hit = true;
      }
    }
  }
  if (std::fabs(r.d.z) > 1e-12f) {
    for (int cap = 0; cap < 2; ++cap) {
      const float zc = base.z + (cap ? h : 0.0f);
      const float th = (zc - r.o.z) / r.d.z;
      if (th <= kRayEpsilon || th >= t) continue;
      const float qx = px + th * r.d.x, qy = py + th * r.d.y;
      if (qx * qx + qy * qy > rad * rad) continue;
      t = th;
      n = {0, 0, cap ? 1.0f : -1.0f};
      hit = true;
    }
  }
  return hit;
}

/// Capsule: the points within rad of segment [a, b].
inline bool intersect_capsule(const Ray& r, const Vec3& a, const Vec3& b, float rad, float& t,
                              Vec3& n) {
  const Vec3 ba = b - a, oa = r.o - a;
  const float baba = dot(ba, ba), bard = dot(ba, r.d), baoa = dot(ba, oa);
  const float rdoa = dot(r.d, oa), oaoa = dot(oa, oa), rdrd = dot(r.d, r.d);
  const float qa = baba * rdrd - bard * bard;
  const float qb = baba * rdoa - baoa * bard;
  const float qc = baba * oaoa - baoa * baoa - rad * rad * baba;
  const float h = qb * qb - qa * qc;
  if (h < 0) return false;
  if (qa > 1e-14f) {
    const float th = (-qb - std::sqrt(h)) / qa;
    const float y = baoa + th * bard;
    if (y > 0 && y < baba) {  // the body
      if (th <= kRayEpsilon || th >= t) return false;
      t = th;
      n = (oa + r.d * th - ba * (y / baba)) * (1.0f / rad);
      return true;
    }
  }
  // One of the end spheres: the one on the side the body test pointed to; try both.
  bool hit = intersect_sphere(r, a, rad, t, n);
  hit = intersect_sphere(r, b, rad, t, n) || hit;
  return hit;
}

}  // namespace onlooker::games
