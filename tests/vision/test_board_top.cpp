// Which objects of a frame are pieces (pipeline/frames.cpp): the board's top and what does not
// rise above it by a piece's height are fixtures only over a board surface's footprint; a
// counter waiting on the table beside the board (a player's supply) is lower than the
// board's top and still a piece, though the segmentation's floor hides most of its height.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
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

// What a structured-light sensor does at an occluding edge (the recorder's dropout from
// noise 2, games/src/render.cpp): no depth where a 4-neighbour's lies more than 3 % of the
// depth away.
void drop_edges(Frame& fr) {
  const int W = static_cast<int>(fr.width), H = static_cast<int>(fr.height);
  std::vector<char> drop(static_cast<size_t>(W) * H, 0);
  auto z = [&](int r, int c) { return fr.xyz[3 * (static_cast<size_t>(r) * W + c) + 2]; };
  for (int r = 0; r < H; ++r)
    for (int c = 0; c < W; ++c) {
      const float here = z(r, c);
      if (!std::isfinite(here)) continue;
      const int nr[4] = {r - 1, r + 1, r, r}, nc[4] = {c, c, c - 1, c + 1};
      for (int k = 0; k < 4; ++k) {
        if (nr[k] < 0 || nr[k] >= H || nc[k] < 0 || nc[k] >= W) continue;
        const float there = z(nr[k], nc[k]);
        if (std::abs((std::isfinite(there) ? there : 1e3f) - here) > 0.03f * here)
          drop[r * W + c] = 1;
      }
    }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (size_t i = 0; i < drop.size(); ++i)
    if (drop[i]) fr.xyz[3 * i] = fr.xyz[3 * i + 1] = fr.xyz[3 * i + 2] = nan;
}

// Three frames of `scene` written as a recording, then the pipeline's thresholds and
// per-frame step (segmentation and the fixture rule) over them; seen by `cam`, with the
// sensor's edge dropout when `dropout`.
Segmented segment_scene(const synthetic::Scene& scene, const std::string& tag,
                        const synthetic::Camera& cam = {}, bool dropout = false) {
  const fs::path dir = fs::temp_directory_path() / ("onlooker_vision_test_" + tag + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (int i = 0; i < 3; ++i) {
    const std::string name = "frame_00000" + std::to_string(i) + ".pcd";
    Frame fr = synthetic::render(scene, cam, name, 89);
    if (dropout) drop_edges(fr);
    REQUIRE(write_frame(fr, (dir / name).string()).empty());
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

TEST_CASE("a flat top afloat over the board, away from the hand, is a piece's top, not a mark") {
  // Seen from above, a piece may show its top alone: a knight on a square of its colour (its
  // sides fall in with the board's surface of that colour), a bishop whose head hides its
  // body. What is left spans 3-5 mm, 40 mm or more over the board's top. Here a violet 5 mm
  // head 24 mm wide over a 16 mm wooden body that it hides from a camera 0.7 m above, almost
  // straight down. Before, its few millimetres of span over the board made it a mark (a
  // fixture). It is an object, and the board's top is what it would stand on (extract lets it
  // stand there where a hand moves the pieces).
  synthetic::Scene s;
  const double board = 0.02;
  const synthetic::Rgb wood{185, 140, 90};
  s.boxes.push_back({{-0.12, -0.07, 0}, {0.12, 0.17, board}, wood});
  s.cylinders.push_back({0.0, 0.05, 0.008, board, board + 0.042, wood});
  s.cylinders.push_back({0.0, 0.05, 0.012, board + 0.042, board + 0.047, {130, 50, 180}});
  synthetic::Camera cam;
  cam.eye = {0, 0.0, 0.7};
  const auto [th, results] = segment_scene(s, "afloat", cam);
  for (const FrameResult& r : results) {
    REQUIRE(r.read_error.empty());
    REQUIRE(r.objects.size() == 1);
    const Object& head = r.objects[0];
    CHECK(head.colour == "purple");
    CHECK(head.top - head.bottom < th.scene.min_piece_height);  // flat as seen
    CHECK(head.bottom > board + th.scene.min_piece_height);     // afloat
    CHECK(head.top_face_base == doctest::Approx(board).epsilon(0.2));
  }
}

TEST_CASE(
    "a piece a few pixels wide whose edge pixels the sensor drops is a piece, not a fixture") {
  // A 22 mm cylinder 60 mm tall seen from 0.85 m at a pitch of 19 degrees (320x240, f 262:
  // 3.2 mm pixels) is about 7 pixels wide; the sensor drops the pixel at its outline on either
  // side of each row (the table behind it is far), and the points left spanned under 15 mm
  // (--min-piece-width): a fixture. The sides the sensor dropped are given back, so its extent
  // is within a pixel of what it is without the dropout.
  synthetic::Scene s;
  s.cylinders.push_back({0.0, 0.05, 0.011, 0, 0.06, {30, 60, 220}});
  synthetic::Camera cam;
  cam.eye = {0, -0.8, 0.3};
  double whole = 0;
  for (const bool dropout : {false, true}) {
    CAPTURE(dropout);
    const auto [th, results] = segment_scene(s, dropout ? "dropout" : "no_dropout", cam, dropout);
    for (const FrameResult& r : results) {
      REQUIRE(r.read_error.empty());
      REQUIRE(r.objects.size() == 1);
      const Object& o = r.objects[0];
      CHECK(o.colour == "blue");
      CHECK(o.extent >= th.scene.min_piece_width);
      if (!dropout) whole = o.extent;
      CHECK(std::abs(o.extent - whole) < 0.0033);
    }
  }
}

TEST_CASE("a piece at the table's far end needs the smallest cluster's area in points there") {
  // A low camera over a long table (320x240, f 262): the smallest cluster is the points of
  // 5.8 cm^2 at the table's median depth, 0.56 m away: 40 points (the cap). A 24 mm piece at
  // the far end, 1.2 m away, shows 35; before, it was dropped as noise, though at its own depth
  // that area is 12 points (and a piece's least is 20: kMinPiecePoints). The near piece is
  // kept as before.
  synthetic::Scene s;
  s.table_y1 = 1.0;
  s.cylinders.push_back({0.0, 0.85, 0.012, 0, 0.04, {30, 60, 220}});
  s.cylinders.push_back({0.0, 0.10, 0.012, 0, 0.04, {210, 30, 30}});
  synthetic::Camera cam;
  cam.eye = {0, -0.35, 0.3};
  cam.target = {0, 0.35, 0};
  const auto [th, results] = segment_scene(s, "far_end", cam);
  REQUIRE(th.segment.min_points == 40);
  for (const FrameResult& r : results) {
    REQUIRE(r.read_error.empty());
    std::vector<std::string> pieces;
    for (const Object& o : r.objects) {
      pieces.push_back(o.colour);
      if (o.colour == "blue") CHECK(o.points < th.segment.min_points);
    }
    std::sort(pieces.begin(), pieces.end());
    CHECK(pieces == std::vector<std::string>{"blue", "red"});
  }
}
