// Unit tests of the tracker's association rules on hand-made objects: a piece split into
// fragments stays one object and one track, a hidden piece is found again where it was put
// down, a narrow fixture never takes a piece's track, and two same-coloured neighbours are
// never merged as fragments of one another, and two same-coloured pieces both hidden at once
// keep their identities when one is put down nearer the other's spot than its own.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "onlooker/vision/segment.hpp"
#include "onlooker/vision/track.hpp"
#include "pipeline/sequence.hpp"

using namespace onlooker::vision;

namespace {

// The table: the plane z = 1 m seen from the camera at the origin (normal towards it).
Plane table() {
  Plane p;
  p.normal = {0, 0, -1};
  p.d = 1.0;
  return p;
}

// A square-topped piece of colour class `cls`, side `width`, `height` tall, centred at
// (x, y) on the table, given by the points of its top face on a 2 mm grid; x0..x1 keeps
// only part of it (the rest hidden), in metres relative to its centre.
Object piece(int cls, double x, double y, double width, double height, double x0 = -1, double x1 = 1) {
  Object o;
  o.colour_class = cls;
  const Plane p = table();
  Vec3 u, v;
  plane_axes(p, u, v);
  const double z = 1.0 - height;
  double sx = 0, sy = 0;
  int n = 0;
  o.bbox_min = {1e9, 1e9, 1e9};
  o.bbox_max = {-1e9, -1e9, -1e9};
  double u0 = 1e9, u1 = -1e9, v0 = 1e9, v1 = -1e9;
  for (double a = -width / 2; a <= width / 2 + 1e-9; a += 0.002)
    for (double b = -width / 2; b <= width / 2 + 1e-9; b += 0.002) {
      if (a < x0 * width / 2 - 1e-9 || a > x1 * width / 2 + 1e-9) continue;
      const float px = static_cast<float>(x + a), py = static_cast<float>(y + b), pz = static_cast<float>(z);
      o.xyz.insert(o.xyz.end(), {px, py, pz});
      sx += px, sy += py, ++n;
      o.bbox_min = {std::min(o.bbox_min.x, double(px)), std::min(o.bbox_min.y, double(py)), z};
      o.bbox_max = {std::max(o.bbox_max.x, double(px)), std::max(o.bbox_max.y, double(py)), z};
      const double pu = u.x * px + u.y * py + u.z * pz, pv = v.x * px + v.y * py + v.z * pz;
      u0 = std::min(u0, pu), u1 = std::max(u1, pu), v0 = std::min(v0, pv), v1 = std::max(v1, pv);
    }
  o.points = n;
  o.centroid = {sx / n, sy / n, z};
  o.plane_box = {u0, u1, v0, v1};
  o.plane_u = (u0 + u1) / 2, o.plane_v = (v0 + v1) / 2;
  o.extent = std::max(u1 - u0, v1 - v0);
  o.bottom = 0, o.top = height;
  return o;
}


void step(Tracker& t, std::vector<Object> objects) {
  std::vector<std::vector<uint64_t>> keys;
  for (const auto& o : objects) keys.push_back(voxel_keys(o.xyz, 0.01));
  t.step(objects, keys, table());
}

// The pipeline's tracking stage (tracker, stitching, splitting, untangling) over `frames`,
// every frame used.
onlooker::vision::pipeline::Sequence tracked(const std::vector<std::vector<Object>>& frames) {
  onlooker::vision::pipeline::Sequence seq;
  for (size_t f = 0; f < frames.size(); ++f) {
    onlooker::vision::pipeline::FrameResult r;
    r.plane = table();
    r.objects = frames[f];
    for (const auto& o : r.objects) r.keys.push_back(voxel_keys(o.xyz, 0.01));
    seq.results.push_back(std::move(r));
    seq.used.push_back(f);
  }
  onlooker::vision::pipeline::track_frames(seq, TrackParams{}, SceneParams{});
  return seq;
}

}  // namespace

TEST_CASE("tracking: a piece split in two by the fingers is one object and one track") {
  Tracker t{TrackParams{}};
  for (int f = 0; f < 3; ++f) step(t, {piece(0, 0.0, 0.0, 0.08, 0.015)});
  std::vector<Object> halves = {piece(0, 0.0, 0.0, 0.08, 0.015, -1, -0.25), piece(0, 0.0, 0.0, 0.08, 0.015, 0.25, 1)};
  std::vector<std::vector<uint64_t>> keys;
  for (const auto& o : halves) keys.push_back(voxel_keys(o.xyz, 0.01));
  t.step(halves, keys, table());
  REQUIRE(t.tracks().size() == 1);
  CHECK(halves.size() == 1);  // the fragment was merged into the other half
  CHECK(halves[0].extent > 0.07);
  CHECK(t.tracks()[0].obs.back() == 0);
  CHECK(t.tracks()[0].frames_seen == 4);
}

TEST_CASE("tracking: a hidden piece is found again where it was put down") {
  Tracker t{TrackParams{}};
  for (int f = 0; f < 5; ++f) step(t, {piece(2, 0.0, 0.0, 0.05, 0.015), piece(5, 0.3, 0.0, 0.05, 0.015)});
  for (int f = 0; f < 10; ++f) step(t, {piece(5, 0.3, 0.0, 0.05, 0.015)});  // the first is carried, hidden
  // Put down 14 cm away: beyond the gate for a visible track, inside the re-acquire gate.
  for (int f = 0; f < 5; ++f) step(t, {piece(2, 0.14, 0.0, 0.05, 0.015), piece(5, 0.3, 0.0, 0.05, 0.015)});
  REQUIRE(t.tracks().size() == 2);
  CHECK(t.tracks()[0].frames_seen == 10);
  CHECK(t.tracks()[0].obs.back() == 0);
}

TEST_CASE("tracking: a narrow fixture of a piece's colour does not take its track") {
  Tracker t{TrackParams{}};
  for (int f = 0; f < 5; ++f) step(t, {piece(1, 0.0, 0.0, 0.06, 0.015)});
  // The piece is lifted away (unseen); a pole of the same colour shows 10 cm away.
  for (int f = 0; f < 3; ++f) step(t, {piece(1, 0.1, 0.0, 0.008, 0.09)});
  REQUIRE(t.tracks().size() == 2);
  CHECK(t.tracks()[0].frames_seen == 5);
  CHECK(t.tracks()[1].frames_seen == 3);
}

TEST_CASE("tracking: two same-coloured neighbours are never merged as fragments") {
  Tracker t{TrackParams{}};
  // Pegs 24 mm wide, 30 mm apart (6 mm gap): each keeps its own track and object.
  for (int f = 0; f < 5; ++f) step(t, {piece(0, 0.0, 0.0, 0.024, 0.045), piece(0, 0.03, 0.0, 0.024, 0.045)});
  REQUIRE(t.tracks().size() == 2);
  CHECK(t.tracks()[0].frames_seen == 5);
  CHECK(t.tracks()[1].frames_seen == 5);
  CHECK(t.tracks()[0].obs.back() != t.tracks()[1].obs.back());
}

TEST_CASE("tracking: broken tracks are stitched, never two seen together") {
  // Frames 0-4: a red piece at x=0 (track 0) and a blue one (track 1); frames 5-9: a red
  // piece 10 cm away under a new track 2 (its identity lost while hidden), and from frame
  // 7 a second red piece (track 3) while track 2 is still seen.
  std::vector<std::vector<Object>> frames(10);
  for (int f = 0; f < 10; ++f) {
    frames[f].push_back(piece(0, f < 5 ? 0.0 : 0.1, 0.0, 0.05, 0.015));
    frames[f].push_back(piece(5, 0.3, 0.0, 0.05, 0.015));
    if (f >= 7) frames[f].push_back(piece(0, 0.2, 0.1, 0.05, 0.015));
  }
  std::vector<Track> tracks(4);
  for (int t = 0; t < 4; ++t) tracks[t].id = t, tracks[t].obs.assign(10, -1);
  tracks[0].colour_class = 0, tracks[1].colour_class = 5, tracks[2].colour_class = 0, tracks[3].colour_class = 0;
  for (int f = 0; f < 10; ++f) {
    (f < 5 ? tracks[0] : tracks[2]).obs[f] = 0;
    tracks[1].obs[f] = 1;
    if (f >= 7) tracks[3].obs[f] = 2;
  }
  for (auto& t : tracks)
    for (int o : t.obs) t.frames_seen += o >= 0;
  const auto out = stitch_tracks(tracks, [&](int f, int i) { return &frames[f][i]; }, TrackParams{});
  REQUIRE(out.size() == 3);  // 2 continues 0; 3 is seen with 2, so it stays apart
  CHECK(out[0].frames_seen == 10);
  CHECK(out[0].obs[9] == 0);
  CHECK(out[1].colour_class == 5);
  CHECK(out[2].frames_seen == 3);
  for (size_t t = 0; t < out.size(); ++t) CHECK(out[t].id == static_cast<int>(t));
}

TEST_CASE("tracking: a piece landing next to a still one of its colour does not take its track") {
  // Pegs without a hand (issue 13's matrix, peg at 8x pace): B rests at x = 0, is lifted and
  // carried 7 cm a frame, and lands beside A at x = 0.14, where B's velocity predicts it. A
  // overlaps its own object; B's landing spot is beyond the gate from B's prediction, so B
  // goes unseen in the first assignment and finds its object in the second chance.
  Tracker t{TrackParams{}};
  for (int f = 0; f < 5; ++f) step(t, {piece(5, 0.14, 0.0, 0.024, 0.045), piece(5, 0.0, 0.0, 0.024, 0.045)});
  step(t, {piece(5, 0.14, 0.0, 0.024, 0.045), piece(5, 0.0, 0.0, 0.024, 0.09)});   // lifted
  step(t, {piece(5, 0.14, 0.0, 0.024, 0.045), piece(5, 0.07, 0.0, 0.024, 0.09)});  // carried
  std::vector<Object> landed = {piece(5, 0.07, 0.0, 0.024, 0.045), piece(5, 0.14, 0.0, 0.024, 0.045)};
  std::vector<std::vector<uint64_t>> keys;
  for (const auto& o : landed) keys.push_back(voxel_keys(o.xyz, 0.01));
  t.step(landed, keys, table());
  REQUIRE(t.tracks().size() == 2);
  CHECK(t.tracks()[0].obs.back() == 1);  // A keeps the still peg at 0.14
  CHECK(t.tracks()[1].obs.back() == 0);  // B is the one that landed at 0.07
}

TEST_CASE("tracking: a piece put down short of its prediction keeps its track, A unseen") {
  // Pegs without a hand at 8x pace (the vision matrix's peg, pace 8, noise 3): B is lifted,
  // carried 12 cm in a frame towards A, which rests at x = 0.12, and put down at x = 0 in
  // the frame the noise hides A. B's velocity (onward and up) predicts it beyond A's place,
  // farther from where it landed than A is; the landing is next to where B was last seen,
  // so B keeps it (before, A's free track took it, and the next frame gave A to B's: the two
  // swapped).
  Tracker t{TrackParams{}};
  const Object a = piece(5, 0.12, 0.0, 0.024, 0.045);
  for (int f = 0; f < 5; ++f) step(t, {a, piece(5, -0.12, 0.0, 0.024, 0.045)});
  step(t, {a, piece(5, -0.12, 0.0, 0.024, 0.11)});  // lifted
  step(t, {a, piece(5, 0.0, 0.0, 0.024, 0.11)});    // carried
  step(t, {piece(5, 0.0, 0.0, 0.024, 0.045)});      // B put down; A not seen
  REQUIRE(t.tracks().size() == 2);
  CHECK(t.tracks()[0].obs.back() == -1);
  CHECK(t.tracks()[1].obs.back() == 0);
  step(t, {piece(5, 0.0, 0.0, 0.024, 0.045), a});
  REQUIRE(t.tracks().size() == 2);
  CHECK(t.tracks()[0].obs.back() == 1);  // A again
  CHECK(t.tracks()[1].obs.back() == 0);
}

TEST_CASE("tracking: a piece carried out of sight is found where it lands by its own track") {
  // Connect Four at 640x480: disk B is picked from its supply and carried fast (20 cm a
  // frame) towards the board, then hidden by the hand for six frames, while the arm hides
  // disk A, resting 10 cm beyond where B lands. B's velocity, damped as it stays hidden,
  // still predicts it 36 cm past its landing; A's spot is 10 cm from it, B's last sight
  // 5 cm. Matched by its prediction, B's landing went to A's track and A, seen again at its
  // spot, to B's: two pieces changed place where one moved.
  Tracker t{TrackParams{}};
  const Object a = piece(5, 0.55, 0.0, 0.03, 0.012);
  for (int f = 0; f < 5; ++f) step(t, {a, piece(5, 0.0, 0.0, 0.03, 0.012)});
  step(t, {a, piece(5, 0.2, 0.0, 0.03, 0.012)});
  step(t, {a, piece(5, 0.4, 0.0, 0.03, 0.012)});
  for (int f = 0; f < 6; ++f) step(t, {});             // both hidden
  step(t, {piece(5, 0.45, 0.0, 0.03, 0.012)});          // B put down; A still hidden
  step(t, {piece(5, 0.45, 0.0, 0.03, 0.012), a});       // A seen again
  REQUIRE(t.tracks().size() == 2);
  CHECK(t.tracks()[0].obs.back() == 1);  // A
  CHECK(t.tracks()[1].obs.back() == 0);  // B
}

TEST_CASE("tracking: a tall piece held tilted in the hand keeps its track (seeded)") {
  // Peg solitaire at 0.7 m: a peg 24 mm wide and 45 mm tall, taken up by the hand, is seen
  // 36-40 mm wide (held tilted), over the size gate of its track (24 mm at rest); a new
  // track took it and the old one, last seen in the air, rested nowhere. A rigid piece's
  // footprint in any pose is at most its diameter, the diagonal of its width and height.
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int play = 0; play < 30; ++play) {
    const double w = 0.015 + 0.02 * unit(rng), h = w * (1.5 + unit(rng));
    const double wide = w * (1.45 + (std::hypot(1.0, h / w) * 0.95 - 1.45) * unit(rng));
    const double x0 = -0.1 + 0.2 * unit(rng), step_x = 0.02 + 0.04 * unit(rng);
    const int rest = 3 + static_cast<int>(4 * unit(rng)),
              carry = 2 + static_cast<int>(3 * unit(rng));
    Tracker t{TrackParams{}};
    int frames = 0;
    for (int f = 0; f < rest; ++f, ++frames) step(t, {piece(1, x0, 0.0, w, h)});
    for (int f = 1; f <= carry; ++f, ++frames) {
      // Lifted a few centimetres (no overlap with its rest), tilted, bordering the hand.
      Object held = piece(1, x0 + step_x * f, 0.0, wide, h + 0.03 + 0.01 * f);
      held.bottom = 0.03 + 0.01 * f;
      held.hand_gap = 1;
      step(t, {held});
    }
    const double x1 = x0 + step_x * (carry + 1);
    for (int f = 0; f < rest; ++f, ++frames) step(t, {piece(1, x1, 0.0, w, h)});
    CAPTURE(play);
    REQUIRE(t.tracks().size() == 1);
    CHECK(t.tracks()[0].frames_seen == frames);
  }
}

TEST_CASE("tracking: a hidden resting piece keeps its identity when one of its colour lands near") {
  // Hexapawn's capture as the camera sees it: white pawns A (x = 0.06) and B (x = 0) rest;
  // B is lifted and carried off (hidden in the hand); the arm then hides A too, and B is put
  // down at x = 0.15, 9 cm from A's spot and 15 cm from its own; A is seen again where it
  // rested. Matching by distance alone gives B's landing A's track (the nearer) and A's
  // spot B's: two pieces would change place where one did.
  std::vector<std::vector<Object>> frames;
  for (int f = 0; f < 20; ++f) {
    std::vector<Object> objects;
    if (f < 5 || f >= 14) objects.push_back(piece(0, 0.06, 0.0, 0.03, 0.012));  // A
    if (f < 5) objects.push_back(piece(0, 0.0, 0.0, 0.03, 0.012));              // B at home
    if (f >= 13) objects.push_back(piece(0, 0.15, 0.0, 0.03, 0.012));           // B put down
    frames.push_back(std::move(objects));
  }
  const onlooker::vision::pipeline::Sequence seq = tracked(frames);
  REQUIRE(seq.tracks.size() == 2);
  for (const Track& t : seq.tracks) {
    const Object* first = seq.obj(t.id, 0);
    const Object* last = seq.obj(t.id, 19);
    REQUIRE(first != nullptr);
    REQUIRE(last != nullptr);
    if (std::abs(first->centroid.x - 0.06) < 0.005) {
      CHECK(std::abs(last->centroid.x - 0.06) < 0.005);  // A stayed where it rested
      CHECK(t.frames_seen == 11);
    } else {
      CHECK(std::abs(last->centroid.x - 0.15) < 0.005);  // B is the one carried
      CHECK(t.frames_seen == 12);
    }
  }
}

TEST_CASE(
    "tracking: table noise at rest, a new blob every frame, is not one track; a carried piece is") {
  // A far camera at noise 2 (the vision matrix's Hanoi 3 at 2 m): the table's noise shows an
  // orange blob of a disk's size somewhere every frame, 0.1-0.5 m from the last, each resting;
  // the second chance (within the re-acquire gate) chained them into one track seen in every
  // frame, resting at places far apart: a false piece. A red piece the hand carries stays one
  // track: it borders the hand's silhouette where it jumps (its foot hidden by the fingers,
  // it is seen standing).
  const double noise_x[12] = {0.25, -0.05, 0.30,  0.0,  -0.30, -0.10,
                              0.25, 0.05,  -0.25, 0.15, -0.20, 0.10};
  std::vector<std::vector<Object>> frames;
  for (int f = 0; f < 12; ++f) {
    Object blob = piece(1, noise_x[f], 0.2, 0.03, 0.012);
    const double x = f < 5 ? 0.0 : f < 8 ? 0.12 * (f - 4) : 0.36;  // carried in frames 5-7
    Object red = piece(0, x, -0.1, 0.03, 0.015);
    if (f >= 4 && f <= 8) red.hand_gap = 1;
    frames.push_back({red, blob});
  }
  const onlooker::vision::pipeline::Sequence seq = tracked(frames);
  int red_tracks = 0;
  for (const Track& t : seq.tracks) {
    if (t.colour_class == 1) CHECK(t.frames_seen == 1);  // every blob its own track
    if (t.colour_class != 0) continue;
    ++red_tracks;
    CHECK(t.frames_seen == 12);
  }
  CHECK(red_tracks == 1);
}

TEST_CASE(
    "tracking: a one-frame glitch where a piece is put down does not take the piece's track") {
  // Hanoi 7 without a hand at 160x120 (the vision matrix): the empty pole's tip shows as an
  // object of the smallest disk's colour for a frame; the disk, lifted and carried there,
  // lands 13 cm below where it was seen in the air (beyond the gate), and the glitch's hidden
  // track, taken up again within the re-acquire gate, took it from the disk's own: the disk
  // fell into several tracks, none seen in half the frames.
  auto lifted = [](double x, double y) {
    Object o = piece(2, x, y, 0.03, 0.15);  // its top 15 cm up, its bottom 13.5 cm
    o.bottom = 0.135;
    return o;
  };
  std::vector<std::vector<Object>> frames;
  for (int f = 0; f < 12; ++f) {
    std::vector<Object> objects;
    if (f < 6) objects.push_back(piece(2, 0.0, 0.0, 0.03, 0.015));  // the disk rests
    if (f == 6) objects.push_back(lifted(0.0, 0.0));
    if (f == 7) objects.push_back(lifted(0.14, 0.0));                  // carried over the pole
    if (f >= 8) objects.push_back(piece(2, 0.14, 0.0, 0.03, 0.015));   // put down there
    if (f == 2) objects.push_back(piece(2, 0.14, 0.0, 0.025, 0.015));  // the glitch
    frames.push_back(std::move(objects));
  }
  const onlooker::vision::pipeline::Sequence seq = tracked(frames);
  int disk = -1;  // the track of the disk at rest in frame 0
  for (const Track& t : seq.tracks)
    if (seq.obj(t.id, 0)) disk = t.id;
  REQUIRE(disk >= 0);
  CHECK(seq.tracks[disk].frames_seen == 12);  // every frame, the landing too
}

TEST_CASE(
    "tracking: a piece carried without a hand, seen resting in the air, is one track (seeded)") {
  // Hanoi 3 without a hand 1.8 m away at noise 3 (the vision matrix): the carried disk's
  // bottom came within the on-tolerance (54 mm there) of the tower and the pole's tip below
  // it, so it "rested" in the air, and a step of 96 mm between two such frames cut its track
  // as a jump between two resting objects: the new track lost the disk's first state. A
  // piece that moves by itself gathers speed a step at a time; table noise, a new blob every
  // frame far from the last, is still cut into one track a blob.
  std::mt19937 rng(1222);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double pi = std::acos(-1.0);
  for (int play = 0; play < 30; ++play) {
    const double angle = 2 * pi * unit(rng);
    const double dx = std::cos(angle), dy = std::sin(angle);
    const double top_speed = 0.09 + 0.06 * unit(rng);  // metres a frame, over the gate
    const double gain = 0.03 + 0.04 * unit(rng);       // speed gained (and lost) a frame
    const double x0 = -0.2 + 0.1 * unit(rng), y0 = -0.1 + 0.2 * unit(rng);
    const int cruise = 1 + static_cast<int>(3 * unit(rng));
    std::vector<double> speeds;
    for (double v = gain; v < top_speed; v += gain) speeds.push_back(v);
    const size_t up = speeds.size();
    for (int c = 0; c < cruise; ++c) speeds.push_back(top_speed);
    for (size_t k = up; k-- > 0;) speeds.push_back(speeds[k]);
    std::vector<std::vector<Object>> frames;
    double along = 0;
    for (int f = 0; f < 4; ++f) frames.push_back({piece(0, x0, y0, 0.03, 0.015)});
    for (double v : speeds) {
      along += v;
      // In the air, but its bottom within the on-tolerance of something: seen resting.
      frames.push_back({piece(0, x0 + along * dx, y0 + along * dy, 0.03, 0.015)});
    }
    for (int f = 0; f < 4; ++f)
      frames.push_back({piece(0, x0 + along * dx, y0 + along * dy, 0.03, 0.015)});
    // Table noise of another colour: a blob every frame, 0.1-0.4 m from the last.
    double bx = 0, by = 0.3;
    for (auto& objects : frames) {
      // Away from the last blob, turned back towards the middle where it would leave the table.
      const double a = 2 * pi * unit(rng), r = 0.1 + 0.3 * unit(rng);
      const double sx = bx + r * std::cos(a) > 0.5 || bx + r * std::cos(a) < -0.5 ? -1 : 1;
      const double sy = by + r * std::sin(a) > 0.8 || by + r * std::sin(a) < 0.2 ? -1 : 1;
      bx += sx * r * std::cos(a), by += sy * r * std::sin(a);
      objects.push_back(piece(1, bx, by, 0.03, 0.012));
    }
    const onlooker::vision::pipeline::Sequence seq = tracked(frames);
    CAPTURE(play);
    int carried = 0;
    for (const Track& t : seq.tracks) {
      if (t.colour_class == 0) {
        ++carried;
        CHECK(t.frames_seen == static_cast<int>(frames.size()));
      } else {
        CHECK(t.frames_seen == 1);
      }
    }
    CHECK(carried == 1);
  }
}

TEST_CASE(
    "tracking: a piece put down over a hidden glitch of its colour keeps its track (seeded)") {
  // Hanoi 7 without a hand at 160x120, and Hanoi 5 at noise 3 (the vision matrix): a blob of
  // a disk's colour at a pole's tip, seen for two frames (a track, though never in as many
  // frames in a row as make one) and hidden since, overlaps the disk put down there; the disk
  // falls more than the gate in its last frame, and the hidden track took it by overlap though
  // it is several times the blob's size. The disk's own track, last seen in the air, rested
  // nowhere (21 and 12 states missed).
  std::mt19937 rng(1223);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int play = 0; play < 30; ++play) {
    const double w = 0.03 + 0.05 * unit(rng), blob = w * (0.25 + 0.45 * unit(rng));
    const double x0 = -0.2 + 0.1 * unit(rng), x1 = 0.1 + 0.1 * unit(rng),
                 y = -0.1 + 0.2 * unit(rng);
    const double lift = 0.09 + 0.1 * unit(rng);  // the fall in the last frame, over the gate
    const int blob_frame = 1 + static_cast<int>(3 * unit(rng));
    auto lifted = [&](double x) {
      Object o = piece(2, x, y, w, lift + 0.015);
      o.bottom = lift;
      return o;
    };
    std::vector<std::vector<Object>> frames;
    for (int f = 0; f < 6; ++f) frames.push_back({piece(2, x0, y, w, 0.015)});
    for (int f : {blob_frame, blob_frame + 1})
      frames[f].push_back(piece(2, x1 + 0.3 * (blob - w) * unit(rng), y, blob, 0.015));
    frames.push_back({lifted(x0)});
    // Carried over in steps within the gate, then put down over the blob's spot.
    const int steps = static_cast<int>(std::ceil((x1 - x0) / 0.07));
    for (int k = 1; k <= steps; ++k) frames.push_back({lifted(x0 + (x1 - x0) * k / steps)});
    for (int f = 0; f < 4; ++f) frames.push_back({piece(2, x1, y, w, 0.015)});
    const onlooker::vision::pipeline::Sequence seq = tracked(frames);
    CAPTURE(play);
    int disk = -1;  // the track of the disk at rest in frame 0
    for (const Track& t : seq.tracks)
      if (seq.obj(t.id, 0)) disk = t.id;
    REQUIRE(disk >= 0);
    CHECK(seq.tracks[disk].frames_seen == static_cast<int>(frames.size()));
  }
}

TEST_CASE("tracking: a piece seen long enough, hidden, keeps a larger object by overlap (seeded)") {
  // The other side of the case above: Hanoi and Chess of the vision matrix (seed 2026 m033,
  // two small disks merged; m010, a piece merged with a square of its colour). A piece at
  // rest, seen in as many frames in a row as make a track (SceneParams::min_track_frames) or
  // more, is hidden for a frame or three (the arm over it) and seen again merged with
  // something of its colour, wider than its size gate. Its last voxels overlap the merged
  // object, and that overlap matches them; by size and distance alone no track would, and a
  // new one would take the piece's place.
  const int noise = SceneParams{}.min_track_frames;
  std::mt19937 rng(1222);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int play = 0; play < 30; ++play) {
    const double w = 0.03 + 0.05 * unit(rng);
    const double x = -0.2 + 0.4 * unit(rng), y = -0.1 + 0.2 * unit(rng);
    const int seen = noise + static_cast<int>(4 * unit(rng));  // about a quarter at the limit
    const int hidden = 1 + static_cast<int>(3 * unit(rng));
    // The merged object: 1.5-2.5 times as wide (over the gate, TrackParams::fragment_growth),
    // the piece's spot inside it.
    const double merged = w * (1.5 + unit(rng));
    const double shift = (merged - w) / 2 * (2 * unit(rng) - 1);
    std::vector<std::vector<Object>> frames;
    for (int f = 0; f < seen; ++f) frames.push_back({piece(2, x, y, w, 0.015)});
    for (int f = 0; f < hidden; ++f) frames.push_back({});
    for (int f = 0; f < 4; ++f) frames.push_back({piece(2, x + shift, y, merged, 0.015)});
    const onlooker::vision::pipeline::Sequence seq = tracked(frames);
    CAPTURE(play);
    CAPTURE(seen);
    CAPTURE(hidden);
    CAPTURE(merged / w);
    int disk = -1;  // the track of the piece at rest in frame 0
    for (const Track& t : seq.tracks)
      if (seq.obj(t.id, 0)) disk = t.id;
    REQUIRE(disk >= 0);
    CHECK(seq.tracks.size() == 1);
    CHECK(seq.tracks[disk].frames_seen == seen + 4);
  }
}
