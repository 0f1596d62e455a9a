// 6a. The table's sides (two-player recordings): the board surface's footprint, the side of
// the table each move's arm reaches in from, and where pieces wait beside the board at the
// first state. A recording whose arms come from both sides of the table shows two players;
// any other (a puzzle: one person, one side) is left as it is.
#include <algorithm>
#include <cmath>
#include <limits>

#include "pipeline/sequence.hpp"
#include "stats.hpp"

namespace onlooker::vision::pipeline {

namespace {

double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

}  // namespace

int hand_side(const Sequence& seq, int a, int b, const TableSides& sides) {
  // An arm reaches in from its shoulder, outside the view: its footprint runs from the hand
  // (over the board or beside it, within reach of the pieces) to where it leaves the image,
  // farther out than any piece. So the end of the footprint farther from the board's centre
  // is the arm's root, and its side is the player's, wherever the hand is (a hand reaching
  // across the board's centre, to the far side of a chess board or a supply, does not
  // change it). Each frame's vote is weighted by the hand's points. What spans less than an
  // arm is not one (without a hand, a peg lifted into the view's edge floats at the border
  // and is taken for the hand: 1 cm wide, at either end of the board).
  const double centre = 0.5 * (sides.board_box[0] + sides.board_box[1]);
  long votes[2] = {0, 0};
  for (int f = std::max(0, a + 1); f < std::min(b, seq.frames()); ++f) {
    const FrameResult& r = seq.at(f);
    if (r.hand_points <= 0 || r.hand_u_max - r.hand_u_min < sides.arm_length) continue;
    votes[r.hand_u_max - centre > centre - r.hand_u_min ? 1 : 0] += r.hand_points;
  }
  if (votes[0] + votes[1] == 0) return -1;
  return votes[1] >= votes[0] ? 1 : 0;
}

TableSides find_sides(const Sequence& seq, const std::vector<int>& pieces, const Permanence& perm,
                      const std::vector<int>& rep, const Plane& plane, double arm_length) {
  TableSides s;
  s.arm_length = arm_length;
  plane_axes(plane, s.u_axis, s.v_axis);
  // The board's footprint: per state frame, the union of its surfaces' footprints; the
  // median of each side over the frames (a hand or a piece may hide part of it in one).
  std::vector<double> box[4];
  for (int f : rep) {
    std::array<double, 4> u{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    bool any = false;
    for (const Object& o : seq.at(f).surfaces)
      if (o.kind == Object::Kind::Surface) {
        any = true;
        u = {std::min(u[0], o.plane_box[0]), std::max(u[1], o.plane_box[1]), std::min(u[2], o.plane_box[2]),
             std::max(u[3], o.plane_box[3])};
      }
    if (any)
      for (int k = 0; k < 4; ++k) box[k].push_back(u[k]);
  }
  if (box[0].empty() || rep.size() < 2) return s;
  for (int k = 0; k < 4; ++k) s.board_box[k] = median(box[k]);
  // Two players sit on opposite sides of the table and each moves with their own arm: arms
  // from both sides between the states. One person (a puzzle) reaches in from one side,
  // however far across the board the hand goes. Whether pieces wait beside the board does
  // not matter (hexapawn's start on it, and a game without a capture never puts one aside).
  bool seen[2] = {false, false};
  for (size_t i = 1; i < rep.size(); ++i)
    if (const int side = hand_side(seq, rep[i - 1], rep[i], s); side >= 0) seen[side] = true;
  if (!(seen[0] && seen[1])) return s;
  s.two_player = true;
  // A piece stands on a supply spot when its footprint centre is closer to it than a piece
  // is wide (two pieces cannot stand closer).
  std::vector<double> widths;
  for (int t : pieces)
    if (const Object* o = perm.piece_at(seq, t, rep.front())) widths.push_back(o->extent);
  s.spot_radius = widths.empty() ? 0 : median(widths);
  for (int t : pieces)
    if (const Object* o = perm.piece_at(seq, t, rep.front()); o && !s.on_board(o->foot))
      s.supply_spots[s.side(o->foot)].emplace_back(dot(o->foot, s.u_axis), dot(o->foot, s.v_axis));
  return s;
}

namespace {

// One axis of the grid: places added between found ones where the numbers skip one
// (fill_lattice, as board discovery fills them), and beyond the first and the last one, at the
// grid's pitch, while at least three quarters of the next place's square lie over the board's
// footprint [lo, hi] (board metres). With a rim narrower than half a square round the outer
// squares (drawn grids: 1.5 cm round 6 cm squares), the footprint ends at least a quarter square
// short of that where the board has no further row, and at least a quarter square beyond it
// where it has one that no piece reached: a quarter square of slack either way for the
// footprint's edge (2nd..98th percentiles, the median over the states). The pitch is the spacing
// the place numbers stand for; consecutive numbers over uneven gaps (off the lattice by more
// than kLatticeSlack: number_places found no pitch) are left as they are.
constexpr double kSquareShare = 0.25;  // the next square's far quarter: 3/4 of it over the board
void extend_axis(std::vector<double>& centres, std::vector<int>& numbers, double lo, double hi) {
  if (centres.size() < 2 || numbers.back() == numbers.front()) return;
  const double pitch = (centres.back() - centres.front()) / (numbers.back() - numbers.front());
  if (!(pitch > 0)) return;
  for (size_t i = 1; i < centres.size(); ++i) {
    const double steps = (centres[i] - centres[i - 1]) / pitch;
    if (std::abs(steps - (numbers[i] - numbers[i - 1])) > kLatticeSlack) return;
  }
  fill_lattice(centres, numbers);
  while (centres.front() - (1 + kSquareShare) * pitch >= lo) {
    centres.insert(centres.begin(), centres.front() - pitch);
    for (int& n : numbers) ++n;
    numbers.insert(numbers.begin(), 1);
  }
  while (centres.back() + (1 + kSquareShare) * pitch <= hi) {
    centres.push_back(centres.back() + pitch);
    numbers.push_back(numbers.back() + 1);
  }
}

}  // namespace

void extend_to_footprint(Board& board) {
  const TableSides& s = board.sides;
  if (!s.two_player || board.dimensions != 2) return;
  // The footprint's corners in board coordinates (the board's x and y axes lie in the
  // table's plane, as u and v do: the plane's offset drops out).
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  const Vec3 o = board.origin;
  for (int cu = 0; cu < 2; ++cu)
    for (int cv = 0; cv < 2; ++cv) {
      const double u = s.board_box[cu], v = s.board_box[2 + cv];
      const Vec3 p{u * s.u_axis.x + v * s.v_axis.x, u * s.u_axis.y + v * s.v_axis.y,
                   u * s.u_axis.z + v * s.v_axis.z};
      const double bx = dot(p, board.x_axis) - dot(o, board.x_axis);
      const double by = dot(p, board.y_axis) - dot(o, board.y_axis);
      lo[0] = std::min(lo[0], bx), hi[0] = std::max(hi[0], bx);
      lo[1] = std::min(lo[1], by), hi[1] = std::max(hi[1], by);
    }
  extend_axis(board.x_centres, board.x_numbers, lo[0], hi[0]);
  extend_axis(board.y_centres, board.y_numbers, lo[1], hi[1]);
}

}  // namespace onlooker::vision::pipeline
