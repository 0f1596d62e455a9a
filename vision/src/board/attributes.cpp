// 6. The board from the footprints of the pieces in every state (board.cpp discovers it),
// and the pieces: named in reading order of the first state, with colour, size and height.
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "pipeline/sequence.hpp"
#include "stats.hpp"

namespace onlooker::vision::pipeline {

namespace {

// Two measurements closer than this many standard errors of their difference are one value:
// two pieces of one size are told apart by chance in 0.27% of the pairs (a normal error).
constexpr double kEqualSigmas = 3;
// The standard deviation of a uniform error of one unit's width (a pixel's rounding).
const double kUniformSd = 1 / std::sqrt(12.0);
// A median's standard error per standard deviation over the root of the count (normal data).
constexpr double kMedianEfficiency = 1.2533;
// sigma of a normal distribution per median absolute deviation.
constexpr double kMadToSigma = 1.4826;
// z of the 98th percentile of a normal distribution (MeasureParams::box_hi).
constexpr double kTopPercentileZ = 2.054;

// One measurement of an attribute (metres) and the standard deviation the camera model
// gives it.
struct Observed {
  double value = 0, model_sd = 0;
};

// An attribute over a piece's observations: their median and its standard error, from the
// larger of the camera model's deviation and the observations' own spread.
struct Measured {
  double value = 0, error = 0;
};

Measured summarise(const std::vector<Observed>& obs) {
  std::vector<double> values, model;
  for (const auto& o : obs) values.push_back(o.value), model.push_back(o.model_sd);
  Measured m;
  m.value = median(values);
  std::vector<double> dev;
  for (double v : values) dev.push_back(std::abs(v - m.value));
  // The spread is only known from three observations on.
  const double spread = values.size() >= 3 ? kMadToSigma * median(dev) : 0;
  m.error = kMedianEfficiency * std::max(median(model), spread) /
            std::sqrt(static_cast<double>(values.size()));
  return m;
}

// A piece's size: its footprint's side across the view (the plane's u, the camera's x on the
// table), for a disk its diameter (as the truth's largest horizontal extent). The side along
// the view loses the far rim behind a piece on it or the foot behind a piece before it, and
// its pixels are the table's stretched ones (at 25 degrees of pitch, 2.4 times as long); the
// height is no part of it (mixed in, it shrank 8 mm between two disks to 5).
// Its error: either end of the span is the outline's, rounded to a pixel at the piece's depth,
// and moved across the view by the depth noise times the ray's slope there, averaged over the
// rows the outline spans.
Observed size_of(const Object& o, const CameraScale& scale) {
  const auto& bx = o.plane_box;
  Observed s{bx[1] - bx[0], 0};
  const double z = o.centroid.z;
  if (scale.focal > 0 && z > 0) {
    const double end_slope = (std::abs(o.centroid.x) + 0.5 * s.value) / z;
    const int rows = std::max(1, o.pixel_box[3] - o.pixel_box[1] + 1);
    const double shift = scale.sigma(z) * end_slope / std::sqrt(static_cast<double>(rows));
    const double end = std::hypot(kUniformSd * scale.pixel(z), shift);
    s.model_sd = std::sqrt(2.0) * end;
  }
  return s;
}

// The level a resting piece stands on in state f: the highest top among the other pieces and
// the board's surfaces under its footprint that lies at least a piece's least height below its
// own top (the piece under a disk, the board under a piece), else the plane. The tops are
// 98th percentiles and carry the depth noise upwards alike, so a top minus the one below it is
// the piece's height free of it; the plane is exact, so over it the noise's part of the top's
// percentile (the depth model's sigma at the piece, 2.05 of them) is taken off instead. The
// piece's own bottom percentile is not used: at a high noise its lowest points are the edge's
// mixed pixels down to the table below it.
double level_below(const Sequence& seq, const std::vector<int>& pieces, const Permanence& perm,
                   int f, int track, const Thresholds& th) {
  const Object* o = perm.piece_at(seq, track, f);
  auto under = [&](const Object& q) {
    const auto &a = o->plane_box, &b = q.plane_box;
    return a[0] <= b[1] && b[0] <= a[1] && a[2] <= b[3] && b[2] <= a[3] &&
           q.top <= o->top - th.scene.min_piece_height;
  };
  double level = -std::numeric_limits<double>::infinity();
  for (int p : pieces)
    if (p != track)
      if (const Object* q = perm.piece_at(seq, p, f); q && under(*q))
        level = std::max(level, q->top);
  for (const Object& s : seq.at(f).surfaces)
    if (under(s)) level = std::max(level, s.top);
  if (std::isfinite(level)) return level;
  return kTopPercentileZ * th.scale.sigma(o->centroid.z);
}

Observed height_of(const Object& o, double level) {
  return {o.top - level, 0};
}

// Merges values of `member` that `same` says are one: sorted, they split where two
// neighbours are not; each run takes its median.
template <class Same>
void same_value(std::vector<PieceInfo>& pieces, int PieceInfo::*member, Same same) {
  std::vector<size_t> order(pieces.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](size_t p, size_t q) { return pieces[p].*member < pieces[q].*member; });
  for (size_t i = 0; i < order.size();) {
    size_t j = i + 1;
    while (j < order.size() && same(order[j - 1], order[j])) ++j;
    const int value = pieces[order[i + (j - i) / 2]].*member;
    for (size_t k = i; k < j; ++k) pieces[order[k]].*member = value;
    i = j;
  }
}

}  // namespace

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
  // Names in reading order of the first state: by place, bottom to top (by the median height
  // of their points, as the states' stacks are: states.cpp).
  struct Key { int px, py; double z; int track; };
  std::vector<Key> order;
  for (int t : pieces) {
    const Object* o = perm.piece_at(seq, t, rep.front());
    const auto [px, py] = board.place(o->foot);
    order.push_back({px, py, o->middle, t});
  }
  std::sort(order.begin(), order.end(), [](const Key& p, const Key& q) {
    return std::tie(p.py, p.px, p.z, p.track) < std::tie(q.py, q.px, q.z, q.track);
  });
  // Each piece's size and height with the bound on its error (see Measured), in the order of
  // pieces_out.
  std::vector<Measured> sizes_of, heights_of;
  for (size_t i = 0; i < order.size(); ++i) {
    PieceInfo info;
    info.name = piece_name(static_cast<int>(i));
    info.track = order[i].track;
    info.colour = colour_names()[seq.tracks[order[i].track].colour_class];
    info.frames_seen = seq.tracks[order[i].track].frames_seen;
    // Measured where it is seen whole: in the states where no piece stands on it (a disk
    // above hides the middle of the disk below it, and the far part of its rim from a low
    // camera) and its foot is in view; in every state when there are none. A piece stands
    // on it when it is at its place and higher (the median height of its points), as in the
    // states' stacks: whether its bottom meets the top below (rests_on) is lost in the depth
    // noise (2 m away at noise 2, a red disk's bottom 11 mm under the top of the green disk
    // it stood on, which was measured from its visible ring).
    std::vector<int> whole;
    for (int f : rep) {
      const Object* o = perm.piece_at(seq, info.track, f);
      const auto place = board.place(o->foot);
      const double mid = o->middle;
      bool covered = o->foot_hidden;
      for (int p : pieces)
        if (const Object* q = perm.piece_at(seq, p, f);
            p != info.track && board.place(q->foot) == place && q->middle > mid)
          covered = true;
      if (!covered) whole.push_back(f);
    }
    if (whole.empty()) whole = rep;
    // One value per observation: a piece that stays put through several states is one
    // measurement, not several (its noise does not average out).
    std::vector<Observed> size_obs, height_obs;
    std::vector<double> rgb[3];
    std::vector<int> seen;
    for (int f : whole) {
      const int at = perm.seen_at[info.track][f];
      if (std::find(seen.begin(), seen.end(), at) != seen.end()) continue;
      seen.push_back(at);
      const Object* o = perm.piece_at(seq, info.track, f);
      size_obs.push_back(size_of(*o, th.scale));
      for (int c = 0; c < 3; ++c) rgb[c].push_back(o->mean_rgb[c]);
    }
    // Heights where it rests (a piece carried in the hand has nothing under it), each state
    // once.
    seen.clear();
    for (int f : rep) {
      const int at = perm.seen_at[info.track][f];
      if (std::find(seen.begin(), seen.end(), at) != seen.end() || !seq.rests(info.track, at))
        continue;
      seen.push_back(at);
      height_obs.push_back(height_of(*perm.piece_at(seq, info.track, f),
                                     level_below(seq, pieces, perm, f, info.track, th)));
    }
    if (height_obs.empty()) {
      const Object* o = perm.piece_at(seq, info.track, whole.front());
      height_obs.push_back({o->top - o->bottom, 0});
    }
    sizes_of.push_back(summarise(size_obs));
    heights_of.push_back(summarise(height_obs));
    info.size_mm = static_cast<int>(std::lround(1000 * sizes_of.back().value));
    info.height_mm = static_cast<int>(std::lround(1000 * heights_of.back().value));
    for (int c = 0; c < 3; ++c) info.mean_rgb[c] = median(rgb[c]);
    pieces_out.push_back(info);
  }
  // Which sizes are one value: sorted, they split where two neighbours differ by more than
  // kEqualSigmas standard errors of their difference (without a camera scale, more than
  // --attribute-resolution); each run takes its median. Heights, whose noise is the depth
  // sensor's and larger, keep the resolution of the thresholds (pipeline/thresholds.cpp).
  const bool scaled = th.scale.focal > 0 && th.scale.table_depth > 0;
  same_value(pieces_out, &PieceInfo::size_mm, [&](size_t a, size_t b) {
    const double gap = std::abs(pieces_out[a].size_mm - pieces_out[b].size_mm);
    if (!scaled) return gap <= th.scene.attribute_resolution_mm;
    return gap <= 1000 * kEqualSigmas * std::hypot(sizes_of[a].error, sizes_of[b].error);
  });
  same_value(pieces_out, &PieceInfo::height_mm, [&](size_t a, size_t b) {
    return std::abs(pieces_out[a].height_mm - pieces_out[b].height_mm) <= th.height_resolution_mm;
  });
  return pieces_out;
}

}  // namespace onlooker::vision::pipeline
