// Which objects of a frame are pieces (pipeline/frames.cpp): the board's top and what does not
// rise above it by a piece's height are fixtures only over a board surface's footprint; a
// counter waiting on the table beside the board (a player's supply) is lower than the
// board's top and still a piece, though the segmentation's floor hides most of its height.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <unistd.h>

#include "onlooker/vision/frame_source.hpp"
#include "pipeline/sequence.hpp"
#include "synthetic_scene.hpp"

using namespace onlooker::vision;
using namespace onlooker::vision::pipeline;
namespace fs = std::filesystem;

namespace {

// A 2 cm board (24 cm square) in the middle of the table, a red 12 mm piece on its top, and
// a blue 12 mm counter on the table 6 cm beside the board's right edge.
synthetic::Scene board_and_counter() {
  synthetic::Scene s;
  const double board = 0.02, piece = 0.012;
  s.boxes.push_back({{-0.12, -0.07, 0}, {0.12, 0.17, board}, {185, 140, 90}});
  s.cylinders.push_back({0.0, 0.05, 0.016, board, board + piece, {210, 30, 30}});
  s.cylinders.push_back({0.20, 0.05, 0.016, 0, piece, {30, 60, 220}});
  return s;
}

struct Segmented {
  Thresholds th;
  std::vector<FrameResult> frames;
};

// Three frames of `scene` written as a recording, then the pipeline's thresholds and
// per-frame step (segmentation and the fixture rule) over them.
Segmented segment_scene(const synthetic::Scene& scene, const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("onlooker_vision_test_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const synthetic::Camera cam;
  for (int i = 0; i < 3; ++i) {
    const std::string name = "frame_00000" + std::to_string(i) + ".pcd";
    REQUIRE(write_frame(synthetic::render(scene, cam, name, 89), (dir / name).string()).empty());
  }
  ExtractOptions opt;
  const auto source = open_source(dir.string(), opt.source);
  Segmented out;
  out.th = derive_thresholds(*source, 0, source->size(), opt);
  out.frames = segment_frames(*source, 0, source->size(), out.th, opt);
  fs::remove_all(dir);
  return out;
}

}  // namespace

TEST_CASE("a counter on the table beside the board is a piece; the board is a fixture") {
  const auto [th, results] = segment_scene(board_and_counter(), "board_top");
  // The counter's foot lies below the seen floor: segmentation keeps its top few millimetres.
  REQUIRE(th.scene.seen_floor > 0);
  REQUIRE(0.012 - th.scene.seen_floor < th.scene.min_piece_height);
  for (const FrameResult& r : results) {
    REQUIRE(r.read_error.empty());
    std::vector<std::string> pieces;
    for (const Object& o : r.objects) pieces.push_back(o.colour);
    std::sort(pieces.begin(), pieces.end());
    CHECK(pieces == std::vector<std::string>{"blue", "red"});
    // The board is a surface, kept as a fixture (a piece rests on it).
    CHECK(std::any_of(r.surfaces.begin(), r.surfaces.end(),
                      [](const Object& o) { return o.kind == Object::Kind::Surface; }));
    for (const Object& o : r.objects) {
      // The counter stands as tall as its top (its foot is at the table), the piece as its span.
      CHECK(standing_height(o, th.scene) >= th.scene.min_piece_height);
      if (o.colour == "blue") CHECK(o.top < 0.02);
    }
  }
}

TEST_CASE("a low mark at the board's top whose centre lies off the board surface's footprint is a fixture") {
  // Where the hand hides part of the board, the board surfaces' footprints shrink and a mark
  // on the board's top can lie outside them: its lowest points, at the board's top and not at
  // the seen floor, still say it is on the board. Here a flat 4 mm green tile juts over the
  // board's right edge, so its centre lies beyond the board surface's footprint.
  synthetic::Scene s;
  const double board = 0.02;
  s.boxes.push_back({{-0.12, -0.07, 0}, {0.12, 0.17, board}, {185, 140, 90}});
  s.boxes.push_back({{0.10, 0.03, board}, {0.15, 0.08, board + 0.004}, {40, 170, 60}});
  s.cylinders.push_back({0.0, 0.05, 0.016, board, board + 0.012, {210, 30, 30}});
  for (const FrameResult& r : segment_scene(s, "board_mark").frames) {
    REQUIRE(r.read_error.empty());
    std::vector<std::string> pieces;
    for (const Object& o : r.objects) pieces.push_back(o.colour);
    CHECK(pieces == std::vector<std::string>{"red"});
  }
}

TEST_CASE(
    "beside the board, a low object the hand's silhouette borders is the board's; a counter away "
    "from the hand is a piece") {
  // The hand hides part of the board and cuts the board's rim (side face and the edge of its
  // top) out of its surfaces; where that rim lies past the board's edge it is low, beside the
  // board, and borders the hand in the image. Here a green box as tall as the board's top
  // (26 mm: under the board's top plus a piece's height) stands beside the board's right edge
  // under a skin-coloured arm reaching in from the right; a blue 12 mm counter waits on the
  // table beside the board's left edge, far from the arm. Before, either both were pieces (the
  // board-top rule over a board's footprint only) or, with a hand in view, neither (everything
  // low beside the board was the board's).
  synthetic::Scene s;
  const double board = 0.02;
  s.boxes.push_back({{-0.12, -0.07, 0}, {0.12, 0.17, board}, {185, 140, 90}});
  s.boxes.push_back({{0.13, 0.00, 0}, {0.21, 0.04, 0.026}, {40, 170, 60}});
  s.boxes.push_back({{0.12, -0.01, 0.04}, {0.45, 0.06, 0.085}, {225, 180, 150}});
  s.cylinders.push_back({0.0, 0.05, 0.016, board, board + 0.012, {210, 30, 30}});
  s.cylinders.push_back({-0.20, 0.05, 0.016, 0, 0.012, {30, 60, 220}});
  for (const FrameResult& r : segment_scene(s, "hand_cut").frames) {
    REQUIRE(r.read_error.empty());
    REQUIRE(r.hand_points > 0);
    std::vector<std::string> pieces;
    for (const Object& o : r.objects) pieces.push_back(o.colour);
    std::sort(pieces.begin(), pieces.end());
    CHECK(pieces == std::vector<std::string>{"blue", "red"});
    // The green box was seen, next to the hand's pixels, and kept as a fixture.
    const auto green = std::find_if(r.surfaces.begin(), r.surfaces.end(),
                                    [](const Object& o) { return o.colour == "green"; });
    REQUIRE(green != r.surfaces.end());
    CHECK(green->hand_gap >= 1);
    CHECK(green->hand_gap <= kHandGapLooked);
    for (const Object& o : r.objects) CHECK(o.hand_gap == -1);
  }
}
