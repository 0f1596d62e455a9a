// The camera scale (scale.hpp): intrinsics fitted to an organized frame's points, the
// table's distance and the depth noise measured on it, the thresholds that follow, and a
// pole's tip cut off the disk threaded on it.
#include <doctest/doctest.h>

#include <cmath>
#include <random>

#include "onlooker/vision/scale.hpp"
#include "onlooker/vision/segment.hpp"
#include "synthetic_scene.hpp"

using namespace onlooker::vision;

namespace {

// Adds Gaussian depth noise sigma(z) = k z^2 along each point's ray (seeded).
void add_depth_noise(Frame& f, double k, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (size_t i = 0; i < f.size(); ++i) {
    float* p = &f.xyz[3 * i];
    if (!std::isfinite(p[2])) continue;
    const double z = p[2], scale = (z + gauss(rng) * k * z * z) / z;
    for (int a = 0; a < 3; ++a) p[a] = static_cast<float>(p[a] * scale);
  }
}

}  // namespace

TEST_CASE("intrinsics fitted to an organized frame's points are the camera's") {
  synthetic::Camera cam;
  cam.f = 400;
  const Frame f = synthetic::render(synthetic::Scene{}, cam, "table.pcd");
  const auto k = fit_intrinsics(f);
  REQUIRE(k);
  // The test's ray caster puts pixel c's ray through c - width/2.
  CHECK(k->fx == doctest::Approx(400).epsilon(1e-3));
  CHECK(k->fy == doctest::Approx(400).epsilon(1e-3));
  CHECK(k->cx == doctest::Approx(160).epsilon(1e-3));
  CHECK(k->cy == doctest::Approx(120).epsilon(1e-3));
  Frame empty = f;
  std::fill(empty.xyz.begin(), empty.xyz.end(), std::nanf(""));
  CHECK_FALSE(fit_intrinsics(empty));
}

// A raised board (15-21 mm, as coloured Hanoi's) filling most of a near camera's view, the
// table beyond it, noise 2-3 times a Kinect's: RANSAC's plane within the default 12 mm
// tilts across the board's top and the table, and the height noise from its residuals is
// 3-4 times the sensor's. The noise measured without a plane is the sensor's; the tilt is
// seen (residuals over sqrt(2) times it), the plane refitted within 3.29 sigma, and the
// height noise is the sensor's along the plane's normal (a refitted plane may still tilt
// within its narrower band, so its residuals are not used).
TEST_CASE("the depth noise without a plane, and a plane tilted across a raised board refitted") {
  std::mt19937 rng(2027);
  std::uniform_real_distribution<double> uni(0, 1);
  for (int trial = 0; trial < 6; ++trial) {
    CAPTURE(trial);
    synthetic::Scene scene;
    scene.table_y1 = 0.6;
    const double rise = 0.015 + 0.006 * uni(rng);
    scene.boxes.push_back({{-0.3, -0.3, 0}, {0.3, 0.02 + 0.06 * uni(rng), rise}, {200, 180, 140}});
    synthetic::Camera cam;
    cam.eye = {0, -0.45 - 0.05 * uni(rng), 0.4 + 0.05 * uni(rng)};
    cam.target = {0, 0.05 + 0.05 * uni(rng), 0};
    Frame f = synthetic::render(scene, cam, "board.pcd");
    const double k = (2 + uni(rng)) * kKinectDepthNoise;
    add_depth_noise(f, k, 100 + trial);
    // 1/z's second differences along the rows: k itself, within a tenth.
    CHECK(depth_noise_k(f) == doctest::Approx(k).epsilon(0.1).scale(0));
    SegmentParams p;
    const CameraScale s = measure_scale(f, p, std::nullopt, 0);
    CHECK(s.ray_k > std::sqrt(2.0) * s.sensor_k);  // the first plane tilts
    CHECK(s.plane_distance > 0);                   // and is refitted, within less than 12 mm
    CHECK(s.plane_distance < p.plane_distance);
    // Every frame keeps it (or 3 sigma of the height noise at the far end, if more).
    CHECK(scaled(p, s, 0).plane_distance ==
          doctest::Approx(std::max(s.plane_distance, 3 * s.sigma(1.2 * s.table_depth))));
    // The height noise from the plane's residuals is the sensor's (times the incidence, as
    // in the next test case), not a tilted plane's misfit.
    CHECK(s.noise_k == doctest::Approx(k * s.incidence).epsilon(0.25).scale(0));
  }
  // Without depth noise (under the depth's resolution) nothing is measured: 0, and a plane
  // that holds is not refitted.
  synthetic::Scene scene;
  const Frame clean = synthetic::render(scene, synthetic::Camera{}, "clean.pcd");
  CHECK(depth_noise_k(clean) == 0);
  Frame noisy = clean;
  add_depth_noise(noisy, 2 * kKinectDepthNoise, 5);
  const CameraScale held = measure_scale(noisy, SegmentParams{}, std::nullopt, 0);
  CHECK(held.ray_k == doctest::Approx(held.sensor_k).epsilon(0.2).scale(0));
  CHECK(held.plane_distance == 0);
}

TEST_CASE("the scale: table distance, incidence and the depth noise from the plane's residuals") {
  const synthetic::Camera cam;  // eye 0.85 m from the target, looking 50 degrees down
  Frame f = synthetic::render(synthetic::Scene{}, cam, "table.pcd");
  const double k = 3 * kKinectDepthNoise;
  add_depth_noise(f, k, 7);
  SegmentParams p;
  const CameraScale s = measure_scale(f, p, std::nullopt, 0);
  CHECK(s.focal == doctest::Approx(262).epsilon(0.01));
  const double distance = std::sqrt(0.6 * 0.6 + 0.65 * 0.65);
  CHECK(s.table_depth == doctest::Approx(distance).epsilon(0.1));
  // The view meets the table about 50 degrees off the horizontal: |cos| to the normal ~ sin 50.
  CHECK(s.incidence == doctest::Approx(std::sin(50 * M_PI / 180)).epsilon(0.1));
  // Noise along the ray shows as height noise times the incidence; the estimate is of the
  // height noise: k times the cosine (which varies over the table), within a quarter.
  CHECK(s.noise_k == doctest::Approx(k * s.incidence).epsilon(0.25).scale(0));
  // Given, it is taken as it is.
  CHECK(measure_scale(f, p, std::nullopt, 2e-3).noise_k == 2e-3);

  // Thresholds: never below the defaults, growing with the noise and the pixel.
  const SegmentParams q = scaled(p, s, 0.015);
  CHECK(q.focal_px == s.focal);
  CHECK(q.noise_k == s.noise_k);
  CHECK(q.plane_distance >= p.plane_distance);
  CHECK(q.min_points >= kMinPiecePoints);
  CHECK(q.min_points <= 40);
  CHECK(q.fixture_max_width == 0.015);
  // 40 points at 262.5 px a metre away: a camera 1.5 times as far sees the area in 1 / 2.25 as
  // many, down to the refusal bound.
  CameraScale far = s;
  far.focal = 262.5, far.table_depth = 1.0;
  CHECK(scaled(p, far, 0.015).min_points == 40);
  far.table_depth = 1.5;
  CHECK(scaled(p, far, 0.015).min_points == kMinPiecePoints);  // 40 / 2.25 = 17.8: the bound
  far.focal = 1000;
  CHECK(scaled(p, far, 0.015).min_points == 40);
  // --min-points given: as given.
  SegmentParams given = p;
  given.min_points = 77;
  CHECK(scaled(given, s, 0.015).min_points == 77);
}

TEST_CASE("a pole's tip above a disk of its colour class is cut off the disk") {
  synthetic::Scene scene;
  const synthetic::Rgb orange{240, 125, 20}, wood{200, 120, 40};  // one colour class (orange)
  scene.cylinders.push_back({0.0, 0.05, 0.03, 0.0, 0.015, orange});   // a disk, 15 mm tall
  scene.cylinders.push_back({0.0, 0.05, 0.005, 0.0, 0.075, wood});    // a pole through it, 75 mm
  synthetic::Camera cam;
  cam.width = 640, cam.height = 480, cam.f = 525;
  const Frame f = synthetic::render(scene, cam, "pole.pcd");
  SegmentParams p;
  auto tallest = [](const Segmentation& seg) {
    double top = 0;
    for (const auto& o : seg.objects) top = std::max(top, o.top);
    return top;
  };
  // As one object the disk is as tall as the pole; with the fixture width the tip is cut.
  CHECK(tallest(segment_frame(f, p)) > 0.06);
  p.fixture_max_width = 0.015;
  const Segmentation cut = segment_frame(f, p);
  REQUIRE(cut.objects.size() == 1);
  CHECK(cut.objects[0].top == doctest::Approx(0.015).epsilon(0.2));
  CHECK(cut.objects[0].extent == doctest::Approx(0.06).epsilon(0.15));
  // A lone pole has no wide part: it stays whole (a fixture, by its width, in extract).
  synthetic::Scene pole_only;
  pole_only.cylinders.push_back({0.0, 0.05, 0.005, 0.0, 0.075, wood});
  const Segmentation lone = segment_frame(synthetic::render(pole_only, cam, "lone.pcd"), p);
  REQUIRE(lone.objects.size() == 1);
  CHECK(lone.objects[0].top > 0.06);
}

TEST_CASE("a 15 mm disk under depth noise whose 3 sigma exceeds its height is found whole") {
  synthetic::Scene scene;  // a grey table
  scene.cylinders.push_back({0.0, 0.05, 0.03, 0.0, 0.015, {215, 30, 35}});  // a red disk, 15 mm tall
  const synthetic::Camera cam;  // 320x240, 262 px, 0.85 m
  const Frame clean = synthetic::render(scene, cam, "disk.pcd");
  SegmentParams p;
  p.focal_px = 262;
  const Segmentation exact = segment_frame(clean, p);
  REQUIRE(exact.objects.size() == 1);
  // Noise along the ray of sigma(z) = k z^2 with 3 sigma 18 mm at the disk (0.85 m away):
  // higher than the disk, so only a quarter of its top face stands clear of 3 sigma, in
  // scattered points; the rest lies between 1 and 3 sigma, next to them.
  const double k = 0.006 / (0.85 * 0.85);
  Frame noisy = clean;
  add_depth_noise(noisy, k, 11);
  p.noise_k = k;
  const Segmentation seg = segment_frame(noisy, p);
  REQUIRE(seg.objects.size() == 1);
  CHECK(seg.objects[0].colour_class == 0);  // red
  CHECK(seg.objects[0].points > 0.6 * exact.objects[0].points);
  CHECK(seg.objects[0].extent == doctest::Approx(exact.objects[0].extent).epsilon(0.2));
}

TEST_CASE("a knight on a board of its colour class keeps its footprint under depth noise") {
  // A brown board 20 mm thick (one colour class with the orange knight, as a chessboard's
  // dark squares are) and a knight 26 mm wide, 45 mm tall, standing on it; the noise along
  // the ray has sigma(z) = k z^2 of 9 mm at 0.85 m, above --min-height (8 mm): 19% of the
  // board's points rise more than that above its level and go with the knight into its layer.
  synthetic::Scene scene;
  scene.boxes.push_back({{-0.15, -0.1, 0.0}, {0.15, 0.2, 0.02}, {125, 90, 60}});
  scene.boxes.push_back({{-0.013, 0.037, 0.02}, {0.013, 0.063, 0.065}, {240, 125, 20}});
  const synthetic::Camera cam;  // 320x240, 262 px, 0.85 m
  const Frame clean = synthetic::render(scene, cam, "knight.pcd");
  SegmentParams p;
  p.focal_px = 262;
  auto knight = [](const Segmentation& seg) -> const Object* {
    const Object* best = nullptr;
    for (const auto& o : seg.objects)
      if (o.kind == Object::Kind::Piece && o.top > 0.05 && (!best || o.points > best->points))
        best = &o;
    return best;
  };
  const Segmentation exact = segment_frame(clean, p);
  const Object* truth = knight(exact);
  REQUIRE(truth != nullptr);
  const double u = truth->plane_u, v = truth->plane_v;
  const double k = 0.009 / (0.85 * 0.85);
  p.noise_k = k;
  // Seeded draws: where the board's noise joined the knight, its footprint's centre moved by
  // up to 6 cm from draw to draw (7 of these 12 off by more than half its width: a piece at
  // rest never still). Its own points, clear of the board's noise, keep the centre over the
  // knight, within half its width of where it stands (7 mm at most here).
  for (unsigned seed = 1; seed <= 12; ++seed) {
    Frame noisy = clean;
    add_depth_noise(noisy, k, seed);
    const Segmentation seg = segment_frame(noisy, p);
    const Object* o = knight(seg);
    INFO("seed ", seed);
    REQUIRE(o != nullptr);
    CHECK(std::hypot(o->plane_u - u, o->plane_v - v) < 0.5 * 0.026);
  }
}

TEST_CASE("two disks of one colour side by side under depth noise are two objects") {
  // The depth noise moves a point along its ray, so the fragment gap's 4 sigma does not
  // bring two disks with the table seen between them closer across the view: seeded random
  // radii and gaps (the table between the rims wider than the tolerance across the view,
  // 1.5 x 12 mm, narrower than the 3-D one with the noise's 4 sigma, 1.5 x 32 mm).
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> radius(0.025, 0.04), gap(0.024, 0.042);
  const synthetic::Camera cam;             // 320x240, 262 px, 0.85 m
  const double k = 0.006 / (0.85 * 0.85);  // sigma 6 mm at the disks
  for (int trial = 0; trial < 6; ++trial) {
    CAPTURE(trial);
    const double r1 = radius(rng), r2 = radius(rng), g = gap(rng);
    CAPTURE(g);
    synthetic::Scene scene;  // a grey table
    const double x1 = -(r1 + g / 2), x2 = r2 + g / 2;
    scene.cylinders.push_back({x1, 0.05, r1, 0.0, 0.015, {30, 165, 60}});
    scene.cylinders.push_back({x2, 0.05, r2, 0.0, 0.015, {30, 165, 60}});
    Frame f = synthetic::render(scene, cam, "disks.pcd");
    add_depth_noise(f, k, 300 + trial);
    SegmentParams p;
    p.focal_px = 262;
    p.noise_k = k;
    const Segmentation seg = segment_frame(f, p);
    int green = 0;
    for (const auto& o : seg.objects)
      if (o.colour_class == 3 && o.points >= 20) ++green;
    CHECK(green == 2);
  }
}

TEST_CASE("a board's shaded front face is no object; a piece beside the board is") {
  // A chessboard's front face is shaded grey below its white top, split into strips at
  // every other square: each borders the board's surface and rises no higher than its top.
  // Seeded random strip widths and offsets; a red disk on the board and a grey box 30 mm
  // tall against its front face are objects.
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> width(0.04, 0.06), offset(0.0, 0.02);
  synthetic::Camera cam;
  cam.f = 400;
  for (int trial = 0; trial < 4; ++trial) {
    CAPTURE(trial);
    synthetic::Scene scene;
    const double y0 = -0.04, top = 0.02;
    scene.boxes.push_back({{-0.2, y0, 0.0}, {0.2, 0.2, top}, {212, 203, 175}});  // the board
    for (double x = -0.2 + offset(rng); x + 0.04 < 0.2; x += 0.1) {
      const double w = width(rng);
      scene.boxes.push_back(
          {{x, y0 - 0.002, 0.0}, {std::min(0.2, x + w), y0, top}, {172, 167, 144}});
    }
    scene.cylinders.push_back({0.05, 0.08, 0.03, top, top + 0.015, {215, 30, 35}});
    scene.boxes.push_back({{-0.17, y0 - 0.042, 0.0}, {-0.13, y0 - 0.002, 0.03}, {150, 150, 150}});
    const Frame f = synthetic::render(scene, cam, "board.pcd");
    SegmentParams p;
    p.focal_px = cam.f;
    const Segmentation seg = segment_frame(f, p);
    int red = 0, achromatic = 0;
    for (const auto& o : seg.objects) {
      if (o.kind != Object::Kind::Piece) continue;
      red += o.colour_class == 0;
      achromatic += o.colour_class >= 8;
    }
    CHECK(red == 1);
    CHECK(achromatic == 1);  // the box, not the strips
  }
}
