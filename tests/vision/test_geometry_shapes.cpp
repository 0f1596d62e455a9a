// Geometric segmentation (--segment geometry) of shapes whose insides are concave or whose
// contacts are hard to see, ray-cast here with a Kinect's depth noise: two boxes stacked,
// a can against a box, a bowl with a shaded inside, a mug-like open cylinder. Each object is
// labelled with its own multiple of ten, so a segment holding two objects scores as merged.
#include <doctest/doctest.h>

#include "onlooker/vision/scale.hpp"
#include "onlooker/vision/segment_score.hpp"
#include "synthetic_vessels.hpp"

using namespace onlooker::vision;
using synthetic::Rgb;

namespace {

// A Kinect-like camera (640 x 480, f = 525 px) 1 m from the table's centre, off to the left
// and looking down about 50 degrees, as test_geometry.cpp's.
const synthetic::Camera kKinect{640, 480, 525, {-0.25, -0.6, 0.75}, {0, 0.05, 0}};

// Every labelled object's score, segmented by geometry with the camera scale measured as
// `vision extract` does (no hand: --keep-hand).
std::vector<ObjectScore> segment_and_score(const synthetic::Scene& scene, const synthetic::Vessels& vessels,
                                           unsigned seed) {
  const auto& cam = kKinect;
  Frame f = synthetic::render(scene, cam, "shapes.pcd");
  std::vector<uint32_t> labels = synthetic::scene_labels(f, scene);
  synthetic::add_vessels(f, labels, vessels, cam, seed);
  SegmentParams p;
  p.segment_by = SegmentBy::Geometry;
  p.remove_hand = false;
  p = scaled(p, measure_scale(f, p, std::nullopt, 0), 0);
  const Segmentation seg = segment_frame(f, p);
  ScoreRule rule;
  rule.min_points = p.min_points > 0 ? p.min_points : 40;
  return score_segments(labels, segment_of_pixels(f, seg), above_plane(f, seg.plane, p), 20, rule);
}

void check_each_one(const std::vector<ObjectScore>& scores, size_t objects) {
  REQUIRE(scores.size() == objects);
  for (const auto& s : scores) {
    INFO("label " << s.label << ": " << std::string(found_name(s.found)) << ", " << s.points << " points");
    CHECK(s.found == Found::One);
  }
}

const Rgb kCardboard{150, 100, 50}, kCardboard2{151, 101, 51}, kPorcelain{235, 235, 230}, kGlaze{200, 40, 40};

}  // namespace

TEST_CASE("geometry: a box stacked on a box of its colour is two objects") {
  // The upper box is set back 1 cm from the lower one's left side and 4 cm from its front:
  // a concave crease along the front, and down the left a step of 1 cm, too narrow for
  // the crease test's 2 cm neighbourhood to tell from a flat side.
  synthetic::Scene scene;
  scene.boxes.push_back({{-0.06, -0.05, 0}, {0.06, 0.06, 0.07}, kCardboard});
  scene.boxes.push_back({{-0.05, -0.01, 0.07}, {0.03, 0.05, 0.13}, kCardboard2});
  check_each_one(segment_and_score(scene, {}, 1), 2);
}

TEST_CASE("geometry: a can standing against a box is two objects") {
  synthetic::Scene scene;
  scene.boxes.push_back({{-0.08, 0.02, 0}, {0.08, 0.1, 0.14}, kCardboard});
  scene.cylinders.push_back({0.0, -0.015, 0.035, 0, 0.1, kCardboard2});  // touching the box's front
  check_each_one(segment_and_score(scene, {}, 2), 2);
}

TEST_CASE("geometry: a bowl with a shaded inside is one object") {
  synthetic::Vessels vessels;
  vessels.bowls.push_back({0.0, 0.03, 0.08, 0.004, 0.06, kPorcelain, kPorcelain});
  check_each_one(segment_and_score({}, vessels, 3), 1);
}

TEST_CASE("geometry: a mug-like open cylinder is one object, its inside with its outside") {
  synthetic::Vessels vessels;
  vessels.cups.push_back({0.0, 0.03, 0.04, 0.004, 0.008, 0.1, kGlaze, kPorcelain});
  check_each_one(segment_and_score({}, vessels, 4), 1);
}

TEST_CASE("geometry: a cup beside a box and a bowl, each one object") {
  synthetic::Scene scene;
  scene.boxes.push_back({{-0.2, 0.0, 0}, {-0.1, 0.08, 0.12}, kCardboard});
  synthetic::Vessels vessels;
  vessels.cups.push_back({-0.05, 0.04, 0.035, 0.004, 0.008, 0.09, kGlaze, kPorcelain});  // against the box
  vessels.bowls.push_back({0.1, 0.0, 0.07, 0.004, 0.055, kPorcelain, kPorcelain});
  check_each_one(segment_and_score(scene, vessels, 5), 3);
}
