// The table's sides (board/sides.cpp): the side an arm reaches in from is its root's, the end
// of its footprint farther from the board's centre, wherever the hand is; arms from both sides
// are two players, whether or not any piece ever rests beside the board; what is shorter
// than an arm is none. A two-player grid extends over the board's footprint.
#include <algorithm>
#include <cstdint>
#include <vector>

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

namespace {

// A board of `columns` x `rows` squares of side `pitch` with a rim of `rim` round them, lying
// in the plane's (u, v) axes round the origin; its footprint measured `error` too wide at
// every edge (negative: too narrow). The grid found holds the columns first_col..last_col
// and the rows first_row..last_row (1-based), numbered from 1 as number_places numbers them.
Board found_board(int columns, int rows, double pitch, double rim, double error, int first_col,
                  int last_col, int first_row, int last_row) {
  Board b;
  b.dimensions = 2;
  b.origin = {0, 0, 1};
  b.x_axis = {1, 0, 0}, b.y_axis = {0, 1, 0}, b.z_axis = {0, 0, -1};
  b.sides.two_player = true;
  b.sides.u_axis = {1, 0, 0}, b.sides.v_axis = {0, 1, 0};
  const double hx = 0.5 * columns * pitch + rim + error, hy = 0.5 * rows * pitch + rim + error;
  b.sides.board_box = {-hx, hx, -hy, hy};
  for (int c = first_col; c <= last_col; ++c) {
    b.x_centres.push_back((c - (columns + 1) / 2.0) * pitch);
    b.x_numbers.push_back(c - first_col + 1);
  }
  for (int r = first_row; r <= last_row; ++r) {
    b.y_centres.push_back((r - (rows + 1) / 2.0) * pitch);
    b.y_numbers.push_back(r - first_row + 1);
  }
  return b;
}

}  // namespace

TEST_CASE("sides: a two-player grid extends over the board's footprint to rows no piece reached") {
  // Connect Four 5x4 in 6 cm squares with a 1.5 cm rim, the top row never reached.
  Board b = found_board(5, 4, 0.06, 0.015, 0, 1, 5, 1, 3);
  extend_to_footprint(b);
  CHECK(b.x_centres.size() == 5);
  REQUIRE(b.y_centres.size() == 4);
  CHECK(b.y_centres.back() == doctest::Approx(0.09));
  CHECK(b.y_numbers == std::vector<int>{1, 2, 3, 4});
  // A first column never reached: added before, and the numbers move up.
  b = found_board(5, 4, 0.06, 0.015, 0, 2, 5, 1, 4);
  extend_to_footprint(b);
  REQUIRE(b.x_centres.size() == 5);
  CHECK(b.x_centres.front() == doctest::Approx(-0.12));
  CHECK(b.x_numbers == std::vector<int>{1, 2, 3, 4, 5});
  // Connect Four 7x6 with column 5 never reached: spaced numbers 1-4, 6, 7; 5 is added.
  b = found_board(7, 6, 0.06, 0.015, 0, 1, 7, 1, 6);
  b.x_centres.erase(b.x_centres.begin() + 4);
  b.x_numbers = {1, 2, 3, 4, 6, 7};
  extend_to_footprint(b);
  REQUIRE(b.x_centres.size() == 7);
  CHECK(b.x_centres[4] == doctest::Approx(0.06));
  CHECK(b.x_numbers == std::vector<int>{1, 2, 3, 4, 5, 6, 7});
  // A puzzle (one player) keeps the places its pieces visited.
  b = found_board(5, 4, 0.06, 0.015, 0, 1, 5, 1, 3);
  b.sides.two_player = false;
  extend_to_footprint(b);
  CHECK(b.y_centres.size() == 3);
}

TEST_CASE("sides: the grid's extension over seeded boards, rims and footprint errors") {
  // Any rim narrower than half a square and a footprint off by less than a quarter square at
  // each edge: the grid comes out as the board's, whichever outer rows were missed.
  uint64_t state = 2026;
  auto uniform = [&state]() {  // SplitMix64, in [0, 1)
    uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) / 9007199254740992.0;
  };
  for (int trial = 0; trial < 500; ++trial) {
    const int columns = 3 + static_cast<int>(uniform() * 7),
              rows = 3 + static_cast<int>(uniform() * 6);
    const double pitch = 0.03 + 0.05 * uniform();
    const double rim = 0.49 * pitch * uniform();
    const double error = (uniform() - 0.5) * 0.49 * pitch;
    // Up to one outer row or column missed at each end; at least two places found (a pitch).
    const int c0 = 1 + static_cast<int>(uniform() * 2),
              c1 = std::max(c0 + 1, columns - static_cast<int>(uniform() * 2));
    const int r0 = 1 + static_cast<int>(uniform() * 2),
              r1 = std::max(r0 + 1, rows - static_cast<int>(uniform() * 2));
    Board b = found_board(columns, rows, pitch, rim, error, c0, c1, r0, r1);
    extend_to_footprint(b);
    INFO("trial ", trial, ": ", columns, "x", rows, " pitch ", pitch, " rim ", rim, " error ",
         error);
    REQUIRE(b.x_centres.size() == static_cast<size_t>(columns));
    REQUIRE(b.y_centres.size() == static_cast<size_t>(rows));
    for (int c = 0; c < columns; ++c) {
      CHECK(b.x_numbers[c] == c + 1);
      CHECK(b.x_centres[c] == doctest::Approx((c + 1 - (columns + 1) / 2.0) * pitch));
    }
    for (int r = 0; r < rows; ++r) CHECK(b.y_numbers[r] == r + 1);
  }
}
