// 6. The board from the footprints of the pieces in every state (board.cpp discovers it),
// and the pieces: named in reading order of the first state, with colour, size and height.
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "pipeline/sequence.hpp"
#include "stats.hpp"

namespace onlooker::vision::pipeline {

Board find_board(const Sequence& seq, const std::vector<int>& pieces, const Permanence& perm,
                 const std::vector<int>& rep, const Vec3& normal, const Thresholds& th, const TableSides& sides,
                 const AttributeParams& p) {
  std::vector<Vec3> feet;
  for (int f : rep)
    for (int t : pieces)
      if (const Vec3& foot = perm.piece_at(seq, t, f)->foot; !sides.two_player || sides.on_board(foot))
        feet.push_back(foot);
  if (feet.empty())  // no piece ever on the board: the places are where they rest
    for (int f : rep)
      for (int t : pieces) feet.push_back(perm.piece_at(seq, t, f)->foot);
  BoardParams board_params = th.board;
  if (board_params.min_place_gap <= 0) {
    // Places are at least p.place_gap of the narrowest piece apart (pieces cannot overlap).
    double narrowest = std::numeric_limits<double>::infinity();
    for (int t : pieces) {
      std::vector<double> e;
      for (int f : rep) e.push_back(perm.piece_at(seq, t, f)->extent);
      narrowest = std::min(narrowest, median(e));
    }
    if (std::isfinite(narrowest)) board_params.min_place_gap = p.place_gap * narrowest;
  }
  board_params.fewest_places = sides.two_player;
  Board board = discover_board(feet, normal, board_params);
  board.sides = sides;
  return board;
}

std::vector<PieceInfo> piece_attributes(const Sequence& seq, const std::vector<int>& pieces, const Permanence& perm,
                                        const std::vector<int>& rep, const Board& board, const Thresholds& th) {
  std::vector<PieceInfo> pieces_out;
  // Names in reading order of the first state: by place, bottom to top.
  struct Key { int px, py; double z; int track; };
  std::vector<Key> order;
  for (int t : pieces) {
    const Object* o = perm.piece_at(seq, t, rep.front());
    const auto [px, py] = board.place(o->foot);
    order.push_back({px, py, o->bottom, t});
  }
  std::sort(order.begin(), order.end(), [](const Key& p, const Key& q) {
    return std::tie(p.py, p.px, p.z, p.track) < std::tie(q.py, q.px, q.z, q.track);
  });
  for (size_t i = 0; i < order.size(); ++i) {
    PieceInfo info;
    info.name = piece_name(static_cast<int>(i));
    info.track = order[i].track;
    info.colour = colour_names()[seq.tracks[order[i].track].colour_class];
    info.frames_seen = seq.tracks[order[i].track].frames_seen;
    // Measured where it is seen whole: in the states where no piece stands on it (a disk
    // above hides the far part of the rim below it from a low camera) and its foot is in
    // view; in every state when there are none.
    std::vector<int> whole;
    for (int f : rep) {
      const Object* o = perm.piece_at(seq, info.track, f);
      bool covered = o->foot_hidden;
      for (int p : pieces)
        if (p != info.track && rests_on(*perm.piece_at(seq, p, f), *o, th.scene)) covered = true;
      if (!covered) whole.push_back(f);
    }
    if (whole.empty()) whole = rep;
    std::vector<double> sizes, heights, rgb[3];
    for (int f : whole) {
      const Object* o = perm.piece_at(seq, info.track, f);
      const auto& bx = o->plane_box;
      // Two players: a piece beside the board stands on the table, where segmentation's
      // floor hides its foot: it is as tall as its top.
      const bool on_table = board.sides.two_player && !board.sides.on_board(o->foot);
      const double height = on_table ? o->top : o->top - o->bottom;
      // The footprint's side across the view (the plane's u, the camera's x on the table)
      // stands for both sides: the one along the view loses the far rim behind a piece on
      // it or the foot behind a piece before it, and its pixels are the table's stretched
      // ones (at 25 degrees of pitch, 2.4 times as long).
      sizes.push_back((2 * (bx[1] - bx[0]) + height) / 3.0);
      heights.push_back(height);
      for (int c = 0; c < 3; ++c) rgb[c].push_back(o->mean_rgb[c]);
    }
    info.size_mm = static_cast<int>(std::lround(1000 * median(sizes)));
    info.height_mm = static_cast<int>(std::lround(1000 * median(heights)));
    for (int c = 0; c < 3; ++c) info.mean_rgb[c] = median(rgb[c]);
    pieces_out.push_back(info);
  }
  // Measurements closer than the attribute resolution are one value (15 mm disks measured
  // 14-16 mm must not be "taller" than one another): sorted values split where a gap
  // exceeds it, each run takes its median.
  auto same_within = [&](auto member, int resolution) {
    std::vector<size_t> order(pieces_out.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(),
              [&](size_t p, size_t q) { return pieces_out[p].*member < pieces_out[q].*member; });
    for (size_t i = 0; i < order.size();) {
      size_t j = i + 1;
      while (j < order.size() &&
             pieces_out[order[j]].*member - pieces_out[order[j - 1]].*member <= resolution)
        ++j;
      const int value = pieces_out[order[i + (j - i) / 2]].*member;
      for (size_t k = i; k < j; ++k) pieces_out[order[k]].*member = value;
      i = j;
    }
  };
  same_within(&PieceInfo::size_mm, th.scene.attribute_resolution_mm);
  same_within(&PieceInfo::height_mm, th.height_resolution_mm);
  return pieces_out;
}

}  // namespace onlooker::vision::pipeline
