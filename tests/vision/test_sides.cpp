// The table's sides (board/sides.cpp): the side an arm reaches in from is its root's, the end
// of its footprint farther from the board's centre, wherever the hand is; arms from both sides
// are two players, whether or not any piece ever rests beside the board; what is shorter
// than an arm is none.
#include <doctest/doctest.h>

#include "pipeline/sequence.hpp"

using namespace onlooker::vision;
using namespace onlooker::vision::pipeline;

namespace {

// The board's surface: 24 cm square round the plane's origin (u, v in -0.12..0.12).
Object board_surface() {
  Object o;
  o.kind = Object::Kind::Surface;
  o.plane_box = {-0.12, 0.12, -0.12, 0.12};
  return o;
}

// One arm in view: its footprint spans u0..u1 in the plane, its centre at u.
struct Arm {
  double u0, u1, u;
};

// Frames of a recording: a state (no hand), then each move's arm for 3 frames, then a state
// again; `rep` gets the state frames.
Sequence recording(const std::vector<Arm>& moves, std::vector<int>& rep) {
  Sequence seq;
  auto frame = [&](const Arm* arm) {
    FrameResult r;
    r.plane.normal = {0, 0, -1};
    r.plane.d = 1.0;
    r.surfaces.push_back(board_surface());
    if (arm) {
      r.hand_clusters = 1;
      r.hand_points = 900;
      r.hand_u = arm->u, r.hand_u_min = arm->u0, r.hand_u_max = arm->u1;
    }
    seq.used.push_back(seq.results.size());
    seq.results.push_back(std::move(r));
  };
  rep.clear();
  rep.push_back(0);
  frame(nullptr);
  for (const Arm& a : moves) {
    for (int i = 0; i < 3; ++i) frame(&a);
    rep.push_back(static_cast<int>(seq.results.size()));
    frame(nullptr);
  }
  return seq;
}

// The view ends 55 cm either side of the board's centre, where an arm comes in.
const Arm kRightNear{0.03, 0.55, 0.30};   // from the right, its hand at the board's right half
const Arm kRightFar{-0.10, 0.55, -0.02};  // from the right, the hand over the far left squares
                                          // (a large hand: its centre left of the board's)
const Arm kLeft{-0.55, -0.03, -0.30};

}  // namespace

TEST_CASE("sides: a puzzle's arm reaching across the board is still one side, one player") {
  std::vector<int> rep;
  const Sequence seq = recording({kRightNear, kRightFar, kRightNear, kRightFar}, rep);
  const Permanence perm;
  const TableSides s = find_sides(seq, {}, perm, rep, seq.at(0).plane);
  CHECK_FALSE(s.two_player);
  for (size_t i = 1; i < rep.size(); ++i) CHECK(hand_side(seq, rep[i - 1], rep[i], s) == 1);
}

TEST_CASE(
    "sides: arms from both sides are two players, though no piece ever rests beside the board") {
  // Hexapawn without a capture: the pawns start on the board and stay on it.
  std::vector<int> rep;
  const Sequence seq = recording({kLeft, kRightFar, kLeft}, rep);
  const Permanence perm;
  const TableSides s = find_sides(seq, {}, perm, rep, seq.at(0).plane);
  CHECK(s.two_player);
  CHECK(hand_side(seq, rep[0], rep[1], s) == 0);
  CHECK(hand_side(seq, rep[1], rep[2], s) == 1);
  CHECK(hand_side(seq, rep[2], rep[3], s) == 0);
}

TEST_CASE("sides: a piece lifted into the view's edge is no arm") {
  // Without a hand, a peg lifted out of the view's left or right edge floats at the border
  // and is taken for the hand: 1 cm wide, on either side. No arm is that short.
  std::vector<int> rep;
  const Arm peg_left{-0.178, -0.168, -0.173}, peg_right{0.168, 0.178, 0.173};
  const Sequence seq = recording({peg_left, peg_right, peg_left}, rep);
  const Permanence perm;
  const TableSides s = find_sides(seq, {}, perm, rep, seq.at(0).plane, 0.15);
  CHECK_FALSE(s.two_player);
  CHECK(hand_side(seq, rep[0], rep[1], s) == -1);
}
