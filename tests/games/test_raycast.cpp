// Ray-primitive intersections against analytic answers, and the camera model.
#include <doctest/doctest.h>

#include <cmath>

#include "onlooker/games/raycast.hpp"
#include "onlooker/games/scene.hpp"

using namespace onlooker::games;

namespace {
constexpr float kFar = 1e30f;
bool near3(const Vec3& a, const Vec3& b, float eps = 1e-4f) {
  return std::fabs(a.x - b.x) < eps && std::fabs(a.y - b.y) < eps && std::fabs(a.z - b.z) < eps;
}
}  // namespace

TEST_CASE("plane: distance and facing normal") {
  const Ray r{{0, 0, 2}, {0, 0, -1}};
  float t = kFar;
  Vec3 n;
  REQUIRE(intersect_plane(r, {0, 0, 1}, 0.5f, t, n));
  CHECK(t == doctest::Approx(1.5));
  CHECK(near3(n, {0, 0, 1}));
  // Parallel ray and plane behind the ray: no hit.
  t = kFar;
  CHECK_FALSE(intersect_plane({{0, 0, 2}, {1, 0, 0}}, {0, 0, 1}, 0.5f, t, n));
  CHECK_FALSE(intersect_plane({{0, 0, 2}, {0, 0, 1}}, {0, 0, 1}, 0.5f, t, n));
  // A nearer hit already known wins.
  t = 1.0f;
  CHECK_FALSE(intersect_plane(r, {0, 0, 1}, 0.5f, t, n));
  CHECK(t == 1.0f);
}

TEST_CASE("sphere: entry point, tangent ray, miss, unnormalised direction") {
  float t = kFar;
  Vec3 n;
  REQUIRE(intersect_sphere({{0, 0, -5}, {0, 0, 1}}, {0, 0, 0}, 1, t, n));
  CHECK(t == doctest::Approx(4));
  CHECK(near3(n, {0, 0, -1}));
  // Off-axis: x = 0.6 hits at z = -0.8 (3-4-5 triangle).
  t = kFar;
  REQUIRE(intersect_sphere({{0.6f, 0, -5}, {0, 0, 1}}, {0, 0, 0}, 1, t, n));
  CHECK(t == doctest::Approx(4.2));
  CHECK(near3(n, {0.6f, 0, -0.8f}));
  t = kFar;
  CHECK_FALSE(intersect_sphere({{1.01f, 0, -5}, {0, 0, 1}}, {0, 0, 0}, 1, t, n));
  // Direction of length 2: t halves.
  t = kFar;
  REQUIRE(intersect_sphere({{0, 0, -5}, {0, 0, 2}}, {0, 0, 0}, 1, t, n));
  CHECK(t == doctest::Approx(2));
}

TEST_CASE("box: faces, yaw, and misses") {
  float t = kFar;
  Vec3 n;
  const Vec3 half{1, 2, 0.5f};
  REQUIRE(intersect_box({{0, 0, 5}, {0, 0, -1}}, {0, 0, 0}, half, 1, 0, t, n));
  CHECK(t == doctest::Approx(4.5));
  CHECK(near3(n, {0, 0, 1}));
  t = kFar;
  REQUIRE(intersect_box({{-5, 1.5f, 0}, {1, 0, 0}}, {0, 0, 0}, half, 1, 0, t, n));
  CHECK(t == doctest::Approx(4));
  CHECK(near3(n, {-1, 0, 0}));
  t = kFar;
  CHECK_FALSE(intersect_box({{-5, 2.5f, 0}, {1, 0, 0}}, {0, 0, 0}, half, 1, 0, t, n));
  // Rotated by 90 degrees: the long side now lies along x, so y = 1.5 misses and x = 1.5 hits.
  const float c = std::cos(static_cast<float>(M_PI / 2)), s = std::sin(static_cast<float>(M_PI / 2));
  t = kFar;
  CHECK_FALSE(intersect_box({{-5, 1.5f, 0}, {1, 0, 0}}, {0, 0, 0}, half, c, s, t, n));
  t = kFar;
  REQUIRE(intersect_box({{1.5f, -5, 0}, {0, 1, 0}}, {0, 0, 0}, half, c, s, t, n));
  CHECK(t == doctest::Approx(4));
  CHECK(near3(n, {0, -1, 0}));
  // 45 degrees: a unit cube's corner points along -x at distance sqrt(2)/2 * 2.
  const float c4 = std::cos(static_cast<float>(M_PI / 4)), s4 = std::sin(static_cast<float>(M_PI / 4));
  t = kFar;
  REQUIRE(intersect_box({{-5, 0, 0}, {1, 0, 0}}, {0, 0, 0}, {1, 1, 1}, c4, s4, t, n));
  CHECK(t == doctest::Approx(5 - std::sqrt(2.0)));
}

TEST_CASE("cylinder: side, caps, the hole above a disk, misses") {
  float t = kFar;
  Vec3 n;
  const Vec3 base{0, 0, 0};
  // Side: from -x at mid height.
  REQUIRE(intersect_cylinder({{-5, 0, 0.5f}, {1, 0, 0}}, base, 1, 1, t, n));
  CHECK(t == doctest::Approx(4));
  CHECK(near3(n, {-1, 0, 0}));
  // Top cap from above, off-centre.
  t = kFar;
  REQUIRE(intersect_cylinder({{0.5f, 0.5f, 3}, {0, 0, -1}}, base, 1, 1, t, n));
  CHECK(t == doctest::Approx(2));
  CHECK(near3(n, {0, 0, 1}));
  // Bottom cap from below.
  t = kFar;
  REQUIRE(intersect_cylinder({{0, 0, -2}, {0, 0, 1}}, base, 1, 1, t, n));
  CHECK(t == doctest::Approx(2));
  CHECK(near3(n, {0, 0, -1}));
  // Above the top: misses the side, and the cap is outside the radius.
  t = kFar;
  CHECK_FALSE(intersect_cylinder({{-5, 0, 1.5f}, {1, 0, 0}}, base, 1, 1, t, n));
  t = kFar;
  CHECK_FALSE(intersect_cylinder({{1.5f, 0, 3}, {0, 0, -1}}, base, 1, 1, t, n));
  // Oblique ray through the top rim: enters the cap at (0.8, 0, 1), 45 degrees down.
  t = kFar;
  REQUIRE(intersect_cylinder({{-1.2f, 0, 3}, {1, 0, -1}}, base, 1, 1, t, n));
  CHECK(t == doctest::Approx(2));
  CHECK(near3(n, {0, 0, 1}));
}

TEST_CASE("capsule: body, end caps, and a miss beyond the ends") {
  float t = kFar;
  Vec3 n;
  const Vec3 a{0, 0, 0}, b{0, 0, 2};
  REQUIRE(intersect_capsule({{-5, 0, 1}, {1, 0, 0}}, a, b, 0.5f, t, n));
  CHECK(t == doctest::Approx(4.5));
  CHECK(near3(n, {-1, 0, 0}));
  t = kFar;
  REQUIRE(intersect_capsule({{0, 0, 5}, {0, 0, -1}}, a, b, 0.5f, t, n));
  CHECK(t == doctest::Approx(2.5));
  CHECK(near3(n, {0, 0, 1}));
  t = kFar;
  REQUIRE(intersect_capsule({{0, 0, -5}, {0, 0, 1}}, a, b, 0.5f, t, n));
  CHECK(t == doctest::Approx(4.5));
  t = kFar;
  CHECK_FALSE(intersect_capsule({{-5, 0, 2.6f}, {1, 0, 0}}, a, b, 0.5f, t, n));
  // Through the rounded end off-axis: the end sphere at b, ray at z = 2.3 hits x = -0.4.
  t = kFar;
  REQUIRE(intersect_capsule({{-5, 0, 2.3f}, {1, 0, 0}}, a, b, 0.5f, t, n));
  CHECK(t == doctest::Approx(4.6));
}

TEST_CASE("camera: pixel rays, the optical frame, and projection round trip") {
  const Camera cam = make_camera(640, 480, 525, 1.0, 50, {0, 0, 0});
  // The principal ray points at the target.
  const Ray r = cam.pixel_ray(static_cast<float>(cam.cx), static_cast<float>(cam.cy));
  float t = kFar;
  Vec3 n;
  REQUIRE(intersect_plane(r, {0, 0, 1}, 0, t, n));
  CHECK(near3(r.o + r.d * t, {0, 0, 0}, 1e-5f));
  CHECK(t == doctest::Approx(1.0));  // t is depth along the optical axis
  const Vec3 c = cam.to_camera({0, 0, 0});
  CHECK(near3(c, {0, 0, 1}, 1e-5f));
  // World +x is image right; a point nearer the camera on the table is lower in the image.
  const Vec3 right = cam.to_camera({0.1f, 0, 0});
  CHECK(right.x > 0);
  const Vec3 nearer = cam.to_camera({0, -0.1f, 0});
  CHECK(nearer.y > 0);
  const Vec3 w{0.12f, -0.05f, 0.03f};
  CHECK(near3(cam.to_world(cam.to_camera(w)), w, 1e-5f));
  // A pixel's ray at depth z passes through the point that projects back onto that pixel.
  const Ray q = cam.pixel_ray(100, 50);
  const Vec3 p = cam.to_camera(q.o + q.d * 0.8f);
  CHECK(p.z == doctest::Approx(0.8));
  CHECK(cam.fx * p.x / p.z + cam.cx == doctest::Approx(100));
  CHECK(cam.fy * p.y / p.z + cam.cy == doctest::Approx(50));
}
