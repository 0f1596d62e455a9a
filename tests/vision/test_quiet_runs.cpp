// Quiet frames and states (states/quiet_runs.cpp) on hand-made sequences: pieces that move by
// themselves, as without a hand at a fast pace, rest between two moves for as few frames as
// a state needs; a piece lost for a frame as it lands must not cost that state; a piece in
// the hand, out of sight, rests nowhere.
#include <doctest/doctest.h>

#include <random>
#include <string>
#include <vector>

#include "pipeline/sequence.hpp"

using namespace onlooker::vision;
using namespace onlooker::vision::pipeline;

namespace {

// One observation of a track per frame: where it is on the plane (u, metres) and whether it
// rests; `seen` false leaves the frame without it.
struct Sighting {
  bool seen = true;
  double u = 0;
  bool rests = true;
  bool by_hand = false;  // its silhouette borders the hand's
};

// A sequence of F frames with one track per entry of `tracks` (each F sightings).
Sequence make_sequence(const std::vector<std::vector<Sighting>>& tracks) {
  const int F = static_cast<int>(tracks.front().size());
  Sequence seq;
  seq.results.resize(F);
  seq.support.resize(F);
  for (int f = 0; f < F; ++f) seq.used.push_back(f);
  for (size_t t = 0; t < tracks.size(); ++t) {
    Track tr;
    tr.id = static_cast<int>(t);
    tr.colour_class = kWhite;
    tr.obs.assign(F, -1);
    for (int f = 0; f < F; ++f) {
      const Sighting& s = tracks[t][f];
      if (!s.seen) continue;
      Object o;
      o.colour_class = kWhite;
      o.points = 60;
      o.plane_u = s.u;
      o.top = 0.045;
      o.hand_gap = s.by_hand ? 1 : -1;
      tr.obs[f] = static_cast<int>(seq.results[f].objects.size());
      seq.results[f].objects.push_back(o);
      seq.support[f].push_back(s.rests);
      ++tr.frames_seen;
    }
    seq.tracks.push_back(tr);
  }
  return seq;
}

SceneParams scene() {
  SceneParams s;
  s.stable_frames = 2;
  s.still_distance = 0.006;
  s.move_distance = 0.03;
  return s;
}

StateRuns states_of(const Sequence& seq) {
  const std::vector<int> pieces = {0, 1};
  const Permanence perm = object_permanence(seq, pieces, scene());
  return state_runs(seq, pieces, perm, quiet_frames(seq, pieces, perm, scene()), scene());
}

constexpr Sighting kLost{false, 0, false};
Sighting rest(double u) {
  return {true, u, true};
}
Sighting moving(double u) {
  return {true, u, false};
}

}  // namespace

TEST_CASE("states: a piece lost for a frame as it lands does not cost the rest after it") {
  // Two pegs without a hand at 8x pace (the vision matrix's peg, pace 8, noise 3): A is
  // lifted and carried 5 cm a frame, lost in the frame it lands (noise), rests two frames,
  // then B moves the same way. Each rest between the moves is two frames seen still.
  const std::vector<Sighting> a = {rest(0),   rest(0),   rest(0),   moving(0.05), moving(0.1),
                                   kLost,     rest(0.1), rest(0.1), rest(0.1),    rest(0.1),
                                   rest(0.1), rest(0.1), rest(0.1), rest(0.1)};
  const std::vector<Sighting> b = {rest(0.2), rest(0.2), rest(0.2), rest(0.2),    rest(0.2),
                                   rest(0.2), rest(0.2), rest(0.2), moving(0.25), moving(0.3),
                                   kLost,     rest(0.3), rest(0.3), rest(0.3)};
  const StateRuns runs = states_of(make_sequence({a, b}));
  // Before, the frame after each loss was not quiet (nothing to compare it with), its one
  // quiet frame made no state, and the moves of A and B were one "2 pieces changed place at
  // once".
  REQUIRE(runs.states.size() == 3);
  CHECK(runs.states[0].first == 0);
  CHECK(runs.states[1].first == 6);
  CHECK(runs.states[1].last == 7);
  CHECK(runs.states[2].first == 11);
}

TEST_CASE("states: a lone quiet frame, or one seen moving since the frame before, is no state") {
  // A lands at 0.1 and rests there one frame only before B moves: one quiet frame is not
  // --stable-frames of them, whether A was seen (moving) or lost in the frame before.
  for (const bool lost : {false, true}) {
    const Sighting landing = lost ? kLost : moving(0.1);
    const std::vector<Sighting> a = {rest(0),   rest(0),   rest(0),   moving(0.05), landing,
                                     rest(0.1), rest(0.1), rest(0.1), rest(0.1),    rest(0.1)};
    const std::vector<Sighting> b = {rest(0.2), rest(0.2),    rest(0.2), rest(0.2), rest(0.2),
                                     rest(0.2), moving(0.25), rest(0.3), rest(0.3), rest(0.3)};
    const StateRuns runs = states_of(make_sequence({a, b}));
    REQUIRE(runs.states.size() == 2);
    CHECK(runs.states[1].first == 8);
  }
}

TEST_CASE("states: a piece hidden in the hand after a view against it rests nowhere") {
  // Connect Four at 640x480: disk A is carried low over the board; in frame 3 a sliver of it
  // shows against the hand with its foot within the on-tolerance of a disk below (a rest);
  // the hand then hides it for four frames and puts it down at 0.3. Those four frames kept
  // A where the sliver was, every piece still: a state with A at 0.1, where it never was.
  Sighting sliver = rest(0.1);
  sliver.by_hand = true;
  const std::vector<Sighting> a = {rest(0), rest(0), rest(0),   sliver,    kLost,     kLost,
                                   kLost,   kLost,   rest(0.3), rest(0.3), rest(0.3), rest(0.3)};
  const std::vector<Sighting> b(a.size(), rest(0.5));
  const StateRuns runs = states_of(make_sequence({a, b}));
  REQUIRE(runs.states.size() == 2);
  CHECK(runs.states[0].last == 2);
  CHECK(runs.states[1].first == 8);
  // A touched by the hand and seen again where it was rested all along.
  std::vector<Sighting> touched = a;
  for (size_t f = 3; f < touched.size(); ++f)
    if (touched[f].seen) touched[f].u = 0;
  touched[3].u = 0;
  const StateRuns still = states_of(make_sequence({touched, b}));
  REQUIRE(still.states.size() == 1);
  CHECK(still.states[0].last == 11);
}

TEST_CASE("states: a stack is ordered by its pieces' median heights, not their bottoms") {
  // Two 15 mm disks at one place, b standing on a. Far away in depth noise the mixed pixels of
  // b's rim (half b, half the table or a behind it) reach below a's bottom percentile (seed 1's
  // m042: 2 m away at noise 2, a red disk's bottom 8 mm under the green disk's it stood on);
  // the median height of b's points is a disk's height above a's.
  for (unsigned seed = 1; seed <= 5; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> mm(-0.002, 0.002);
    const double h = 0.015;
    Sequence seq;
    seq.results.resize(1);
    seq.support.resize(1);
    seq.used.push_back(0);
    Permanence perm;
    Extraction x;
    x.frame_names = {"frame_000000.pcd"};
    x.board.x_centres = {0.0};
    x.board.x_numbers = {1};
    for (int k = 0; k < 2; ++k) {
      Object o;
      o.colour_class = kWhite;
      o.points = 100;
      o.foot = {0, 0, 1};
      o.middle = (k + 0.5) * h + mm(rng);
      o.top = (k + 1) * h + mm(rng);
      // a's bottom on the table; b's dragged below it by its rim's mixed pixels.
      o.bottom = k == 0 ? mm(rng) * 0.5 + 0.002 : -0.002 + mm(rng) * 0.5;
      seq.results[0].objects.push_back(o);
      seq.results[0].keys.emplace_back();
      seq.support[0].push_back(true);
      Track t;
      t.id = k;
      t.colour_class = kWhite;
      t.obs = {k};
      t.frames_seen = 1;
      seq.tracks.push_back(t);
      perm.seen_at.push_back({0});
      PieceInfo p;
      p.name = k == 0 ? "a" : "b";
      p.track = k;
      x.pieces.push_back(p);
    }
    StateRuns runs;
    runs.states = {Run{0, 0}};
    runs.rep = {0};
    CAPTURE(seed);
    make_states(x, seq, {0, 1}, perm, runs, 0, SceneParams{});
    REQUIRE(x.states.size() == 1);
    REQUIRE(x.states[0].stacks.size() == 1);
    CHECK(x.states[0].stacks[0].second == std::vector<std::string>{"a", "b"});
  }
}

TEST_CASE("states: a resting piece seen elsewhere for one frame keeps its states (seeded)") {
  // Chess without a hand at 1.7 m: a resting piece's track takes, for one frame, a blob of
  // its colour 8-12 cm off (the piece merged with board squares), then sees it again where it
  // rested. Random plays of two pieces: each rest lasts three frames (two idle frames and the
  // landing, 7x pace), and in some rests the piece not moved next shows one such view, in a
  // frame where it rests at its spot in the frames before and after. Every rest is a state.
  const SceneParams sp = scene();
  const double spot = PermanenceParams{}.same_spot * sp.move_distance;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> far(1.5 * spot, 0.15),
        jitter(-0.3 * sp.still_distance, 0.3 * sp.still_distance);
    std::vector<std::vector<Sighting>> t(2);
    double at[2] = {0, 0.5};
    const int moves = 6;
    for (int m = 0; m <= moves; ++m) {
      for (int k = 0; k < 3; ++k)
        for (int p = 0; p < 2; ++p) t[p].push_back(rest(at[p] + jitter(rng)));
      if (m == moves) break;
      const int mover = static_cast<int>(rng() % 2);
      const double to = at[mover] + (rng() % 2 ? 0.1 : -0.1);
      for (const double u : {at[mover], to})  // lifted, then carried over where it lands
        for (int p = 0; p < 2; ++p)
          t[p].push_back(p == mover ? moving(u) : rest(at[p] + jitter(rng)));
      at[mover] = to;
    }
    // The glitches: in the middle frame of some rests, the piece that rests in all three.
    int glitches = 0;
    for (int m = 0; m <= moves; ++m) {
      if (rng() % 3 == 0) continue;
      const int f = 5 * m + 1, p = static_cast<int>(rng() % 2);
      t[p][f].u += rng() % 2 ? far(rng) : -far(rng);
      ++glitches;
    }
    CAPTURE(seed);
    CAPTURE(glitches);
    const StateRuns runs = states_of(make_sequence(t));
    CHECK(runs.states.size() == static_cast<size_t>(moves + 1));
  }
}
