// 8. Measurement: every group of components becomes an object with its attributes
// (centroid, boxes, colour, height percentiles above the plane, footprint, hidden foot);
// the hand is counted, objects outside the work area are left out, wide low ones are
// board surfaces.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "onlooker/vision/scale.hpp"
#include "segment/stages.hpp"
#include "stats.hpp"

namespace onlooker::vision::segment_stages {

namespace {

// z of the 98th percentile of a normal distribution (MeasureParams::box_hi).
constexpr double kBoxPercentileZ = 2.054;
// sigma(z) above which a point is clear of a surface's depth noise (0.13% of the surface's
// points are that high, one-sided), as AboveParams::noise_sigmas is of the table's.
constexpr double kClearSigmas = 3;

// What the depth noise adds to the span of points px along the plane's u and v: a point
// moves along its ray by sigma(z), so its u by sigma(z) times |u| / z (the ray's slope on
// that axis) and likewise its v; the span's ends lie `sigmas` of that out either side. Along
// the view (v) this is most of sigma, across it (u) little. z: the points' median depth
// (median_depth); without along_u only v's is computed (u's is 0).
std::pair<double, double> noise_spread(const FrameWork& w, const std::vector<int>& px, double z,
                                       double sigmas, const MeasureParams& p, bool along_u = true) {
  if (!(p.noise_k > 0) || px.empty()) return {0, 0};
  std::vector<double> slope_u, slope_v;
  if (along_u) slope_u.reserve(px.size());
  slope_v.reserve(px.size());
  for (int i : px) {
    const float* q = &w.xyz[3 * i];
    if (along_u) slope_u.push_back(std::abs(w.pu(q)) / q[2]);
    slope_v.push_back(std::abs(w.pv(q)) / q[2]);
  }
  const double spread = 2 * sigmas * p.noise_k * z * z;
  // Moved in: median takes its sample by value, and these are not read again.
  return {along_u ? spread * median(std::move(slope_u)) : 0.0, spread * median(std::move(slope_v))};
}

// The median camera z of the points px (not empty).
double median_depth(const FrameWork& w, const std::vector<int>& px) {
  std::vector<float> zs;
  zs.reserve(px.size());
  for (int i : px) zs.push_back(w.xyz[3 * i + 2]);
  return median(std::move(zs));
}

// The fewest points an object of the pixels px must have: --min-points, or, where it follows
// the camera scale (min_points_area), the points that area shows at the object's median
// depth when it lies farther than the table (each pixel there is (z / f)^2), at least
// kMinPiecePoints: a piece at the far end of a table seen at a low pitch is as large as one
// at its middle, and its points fall with the square of its depth.
int least_points(const FrameWork& w, const std::vector<int>& px, const MeasureParams& p) {
  const int n = static_cast<int>(px.size());
  if (n >= w.min_points || n < kMinPiecePoints || !(p.min_points_area > 0) || !(p.focal_px > 0))
    return w.min_points;
  const double pixel = median_depth(w, px) / p.focal_px;
  const auto points = static_cast<int>(std::lround(p.min_points_area / (pixel * pixel)));
  return std::clamp(points, kMinPiecePoints, w.min_points);
}

// Edges the sensor dropped: a structured-light sensor returns no depth at many pixels where
// the depth jumps (an occluding edge; the recorder drops them all from noise 2), so a part a
// few pixels wide seen against what lies far behind it loses its outer pixel on either side
// of each row. The sides (0-2) of the pixels px (row-major) where, in at least half of their
// rows, the pixel beyond the row's outermost one returns no depth: each adds a pixel (z / f)
// back to the width across the view. A chess knight 0.77 m away at 160x120 and noise 2
// spans 3 pixels, 9 mm between their centres, of its 20 mm, and was a fixture narrower than
// --min-piece-width; a bishop's head over its foot was cut off as a pole's tip. Without
// dropouts (a valid neighbour) nothing changes.
int dropped_sides(const FrameWork& w, const std::vector<int>& px) {
  const int W = w.W;
  const float* xyz = w.xyz;
  auto none = [&](int j) { return !std::isfinite(xyz[3 * j + 2]); };
  int rows = 0, left = 0, right = 0;
  for (size_t a = 0; a < px.size();) {
    const int r = px[a] / W;
    size_t e = a + 1;
    while (e < px.size() && px[e] / W == r) ++e;
    const int first = px[a], last = px[e - 1];
    ++rows;
    left += first % W > 0 && none(first - 1);
    right += last % W < W - 1 && none(last + 1);
    a = e;
  }
  return rows > 0 ? (2 * left >= rows) + (2 * right >= rows) : 0;
}

// Cuts off what rises narrow above an object's wide part: the tip of a pole above a disk
// threaded on it, when pole and disk fall in one colour class (a wooden pole and an orange
// disk), would make the disk as tall as the pole. The points are sliced by height (each
// slice as thick as the height noise and a pixel at the object's depth allow, at least
// fixture_min_slice); the object's top is the highest slice at least `fixture_max_width`
// wide. Only a narrow part at least --min-height tall over a wide part at least as tall is
// cut: the cap of a sphere narrows over a millimetre or two, a lone pole has no wide part.
// A slice's width along each in-plane axis is its points' span less what the depth noise
// adds to it (noise_spread, its extremes fixture_slice_sigmas out either side). Seen 1 m away at
// twice a Kinect's noise, a 10 mm pole spans 20 mm along the view and was as wide as the disk under
// it.
void cut_narrow_top(std::vector<int>& px, const FrameWork& w, const MeasureParams& p) {
  if (px.size() < p.fixture_min_points) return;
  const float* heights = w.heights;
  const float* xyz = w.xyz;
  std::vector<float> zs;
  zs.reserve(px.size());
  float h_lo = std::numeric_limits<float>::infinity(), h_hi = -h_lo;
  for (int i : px) {
    zs.push_back(xyz[3 * i + 2]);
    h_lo = std::min(h_lo, heights[i]);
    h_hi = std::max(h_hi, heights[i]);
  }
  const double z = median(std::move(zs));
  const double slice = std::max(
      {p.fixture_min_slice, p.focal_px > 0 ? z / p.focal_px : 0.0, p.fixture_slice_sigmas * p.noise_k * z * z});
  const int bins = static_cast<int>((h_hi - h_lo) / slice) + 1;
  if (bins < p.fixture_min_slices) return;
  std::vector<std::array<double, 4>> box(bins, {1e9, -1e9, 1e9, -1e9});
  std::vector<int> count(bins, 0);
  auto bin_of = [&](int i) { return std::min(bins - 1, static_cast<int>((heights[i] - h_lo) / slice)); };
  for (int i : px) {
    const int b = bin_of(i);
    const float* q = &xyz[3 * i];
    const double u = w.pu(q), v = w.pv(q);
    auto& bx = box[b];
    bx = {std::min(bx[0], u), std::max(bx[1], u), std::min(bx[2], v), std::max(bx[3], v)};
    ++count[b];
  }
  // Each slice's pixels, row-major as px is, for the sides the sensor dropped.
  std::vector<std::vector<int>> slice_px(bins);
  for (int i : px) slice_px[bin_of(i)].push_back(i);
  const auto [noise_u, noise_v] = noise_spread(w, px, z, p.fixture_slice_sigmas, p);
  auto width = [&](int b) {
    const auto& bx = box[b];
    const int regained = p.focal_px > 0 ? dropped_sides(w, slice_px[b]) : 0;
    return std::max(bx[1] - bx[0] + regained * z / p.focal_px - noise_u, bx[3] - bx[2] - noise_v);
  };
  int top = -1;  // the highest wide slice
  for (int b = bins - 1; b >= 0 && top < 0; --b)
    if (count[b] >= p.fixture_slice_points && width(b) >= p.fixture_max_width) top = b;
  if (top < 0) return;
  const double wide_height = (top + 1) * slice, narrow_height = (bins - 1 - top) * slice;
  if (narrow_height < p.min_height || wide_height < p.min_height) return;
  px.erase(std::remove_if(px.begin(), px.end(), [&](int i) { return bin_of(i) > top; }), px.end());
}

// Foot hidden: in most columns, the first valid pixel below the object's lowest one is more
// than foot_step nearer the camera (another piece or the arm in front of it).
bool foot_hidden(const FrameWork& w, const Object& o, const std::vector<int>& px, const MeasureParams& p) {
  const int W = w.W, H = w.H;
  const float* xyz = w.xyz;
  const int c0 = o.pixel_box[0], cols = o.pixel_box[2] - c0 + 1;
  std::vector<int> low(cols, -1);
  for (int i : px) low[i % W - c0] = std::max(low[i % W - c0], i / W);
  int checked = 0, hidden = 0;
  auto range = [&](int i) {
    const float* q = &xyz[3 * i];
    return std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
  };
  for (int k = 0; k < cols; ++k) {
    if (low[k] < 0) continue;
    const int own = low[k] * W + c0 + k;
    for (int rr = low[k] + 1; rr <= std::min(H - 1, low[k] + p.foot_rows); ++rr) {
      const int j = rr * W + c0 + k;
      if (!std::isfinite(xyz[3 * j + 2])) continue;
      ++checked;
      hidden += range(j) < range(own) - p.foot_step;
      break;
    }
  }
  return checked >= p.foot_min_columns && static_cast<double>(hidden) >= p.foot_hidden_share * checked;
}

// Every object's hand_gap: the chessboard distance in the image from its nearest pixel to a
// pixel of the hand's groups, up to kHandGapLooked (-1 beyond, or without a hand).
void hand_gaps(const FrameWork& w, std::vector<Object>& found,
               const std::vector<std::vector<int>>& pixels, const std::vector<char>& hand) {
  const int W = w.W, H = w.H, R = kHandGapLooked;
  std::vector<uint8_t> at_hand;
  std::array<int, 4> hand_box{W, H, -1, -1};
  for (int k : w.big) {
    if (!w.hand_group[w.root_of[k]]) continue;
    if (at_hand.empty()) at_hand.assign(static_cast<size_t>(W) * H, 0);
    for (int i : w.comps[k].pixels) {
      at_hand[i] = 1;
      const int r = i / W, c = i % W;
      hand_box = {std::min(hand_box[0], c), std::min(hand_box[1], r), std::max(hand_box[2], c),
                  std::max(hand_box[3], r)};
    }
  }
  if (at_hand.empty()) return;
  for (size_t n = 0; n < found.size(); ++n) {
    Object& o = found[n];
    if (hand[n]) continue;
    const auto& b = o.pixel_box;
    if (b[0] > hand_box[2] + R || b[2] < hand_box[0] - R || b[1] > hand_box[3] + R ||
        b[3] < hand_box[1] - R)
      continue;
    int best = R + 1;
    for (int i : pixels[n]) {
      const int r = i / W, c = i % W;
      // The window of the best gap found so far (less one) round the pixel.
      const int d = best - 1;
      for (int rr = std::max(0, r - d); rr <= std::min(H - 1, r + d); ++rr)
        for (int cc = std::max(0, c - d); cc <= std::min(W - 1, c + d); ++cc)
          if (at_hand[static_cast<size_t>(rr) * W + cc])
            best = std::min(best, std::max(std::abs(rr - r), std::abs(cc - c)));
      if (best == 1) break;
    }
    if (best <= R) o.hand_gap = best;
  }
}

}  // namespace

MeasureParams measure_params(const SegmentParams& params) {
  MeasureParams p;
  p.fixture_max_width = params.fixture_max_width;
  p.min_height = params.min_height;
  p.focal_px = params.focal_px;
  p.noise_k = params.noise_k;
  p.min_points_area = params.min_points_area;
  p.surface_min_extent = params.surface_min_extent;
  p.surface_max_height = params.surface_max_height;
  p.max_objects = params.max_objects;
  return p;
}

namespace {

// A board's side face is no object: the shaded strip of its front edge (another colour
// class than its top, 48 mm wide, as tall as the board) borders the board's surface along
// its top edge and rises no higher. layer_surfaces takes what rises more than --min-height
// above a surface's level for something standing on it; what borders a surface and stays
// within --min-height of its top is part of it. A piece beside the board or on it rises
// above it (a 15 mm disk, a 20 mm peg); a chessboard's front face, split at every other
// square into grey strips of 50-70 points, was tracked as pieces that flicker between the
// strips (seed 2026's m031: 9 pieces of 5).
void drop_surface_sides(FrameWork& w, const MeasureParams& p, std::vector<Object>& objects,
                        const std::vector<int>& roots) {
  std::unordered_map<int, int> of_group;  // group_borders' roots -> index into objects
  for (size_t i = 0; i < objects.size(); ++i)
    for (int k : w.big)
      if (w.merge.find(k) == roots[i]) of_group[w.root_of[k]] = static_cast<int>(i);
  std::vector<char> side(objects.size(), 0);
  for (const auto& [key, count] : w.border) {
    if (count < p.side_min_border) continue;
    const auto a = of_group.find(static_cast<int>(key >> 32));
    const auto b = of_group.find(static_cast<int>(key & 0xffffffffu));
    if (a == of_group.end() || b == of_group.end() || a->second == b->second) continue;
    for (const auto& [s, o] : {std::pair{a->second, b->second}, std::pair{b->second, a->second}}) {
      const Object &surface = objects[s], &part = objects[o];
      if (surface.kind == Object::Kind::Surface && part.kind != Object::Kind::Surface &&
          part.top <= surface.top + p.min_height)
        side[o] = 1;
    }
  }
  size_t kept = 0;
  for (size_t i = 0; i < objects.size(); ++i)
    if (!side[i]) {
      if (kept != i) objects[kept] = std::move(objects[i]);
      ++kept;
    }
  objects.resize(kept);
}

}  // namespace

void measure_objects(FrameWork& w, const MeasureParams& p, Segmentation& out) {
  const auto& comps = w.comps;
  const int W = w.W, H = w.H;
  const float* xyz = w.xyz;
  const Vec3 u = w.u, v = w.v, nrm = w.plane.normal;
  std::vector<std::vector<int>> groups(comps.size());
  for (int k : w.big) groups[w.merge.find(k)].push_back(k);
  std::vector<Object> found;
  std::vector<std::vector<int>> found_pixels;
  std::vector<char> hand;
  std::vector<int> found_root;  // each found object's group (w.merge's root)
  for (int root : w.big) {
    if (groups[root].empty()) continue;
    // The group's pixels in row-major order. A component's usually are (they follow
    // `above`), so merging them in turn sorts the whole; the check covers any that are not.
    std::vector<int> px;
    for (int k : groups[root]) {
      const auto mid = static_cast<std::ptrdiff_t>(px.size());
      px.insert(px.end(), comps[k].pixels.begin(), comps[k].pixels.end());
      std::inplace_merge(px.begin(), px.begin() + mid, px.end());
    }
    if (!std::is_sorted(px.begin(), px.end())) std::sort(px.begin(), px.end());
    if (static_cast<int>(px.size()) < least_points(w, px, p)) continue;
    if (p.fixture_max_width > 0) cut_narrow_top(px, w, p);  // keeps the order
    Object o;
    int largest = groups[root].front();
    for (int k : groups[root])
      if (comps[k].pixels.size() > comps[largest].pixels.size()) largest = k;
    o.colour_class = comps[largest].cls;
    // Shading only darkens a surface: an achromatic object with a white fragment (a lit top
    // over its shaded walls, merge.cpp) is white, however many points its grey walls hold.
    if (o.colour_class >= kWhite)
      for (int k : groups[root])
        if (comps[k].cls == kWhite) o.colour_class = kWhite;
    o.points = static_cast<int>(px.size());
    o.pixel_box = {W, H, -1, -1};
    double sx = 0, sy = 0, sz = 0, sr = 0, sg = 0, sb = 0;
    o.bbox_min = {1e9, 1e9, 1e9};
    o.bbox_max = {-1e9, -1e9, -1e9};
    std::vector<float> hs, us, vs;
    hs.reserve(px.size());
    o.xyz.reserve(3 * px.size());
    for (int i : px) {
      const float* q = &xyz[3 * i];
      sx += q[0], sy += q[1], sz += q[2];
      sr += w.frame.rgb[3 * i], sg += w.frame.rgb[3 * i + 1], sb += w.frame.rgb[3 * i + 2];
      o.bbox_min = {std::min(o.bbox_min.x, double(q[0])), std::min(o.bbox_min.y, double(q[1])),
                    std::min(o.bbox_min.z, double(q[2]))};
      o.bbox_max = {std::max(o.bbox_max.x, double(q[0])), std::max(o.bbox_max.y, double(q[1])),
                    std::max(o.bbox_max.z, double(q[2]))};
      hs.push_back(w.heights[i]);
      us.push_back(static_cast<float>(w.pu(q)));
      vs.push_back(static_cast<float>(w.pv(q)));
      o.xyz.insert(o.xyz.end(), q, q + 3);
      const int r = i / W, c = i % W;
      o.pixel_box = {std::min(o.pixel_box[0], c), std::min(o.pixel_box[1], r), std::max(o.pixel_box[2], c),
                     std::max(o.pixel_box[3], r)};
    }
    const double m = static_cast<double>(px.size());
    o.centroid = {sx / m, sy / m, sz / m};
    o.mean_rgb = {sr / m, sg / m, sb / m};
    o.mean_hsv = rgb_to_hsv(o.mean_rgb[0], o.mean_rgb[1], o.mean_rgb[2]);
    o.colour = colour_names()[colour_class(o.mean_hsv[0], o.mean_hsv[1], o.mean_hsv[2], w.params)];
    std::tie(o.bottom, o.top) = percentiles(hs, p.box_lo, p.box_hi);
    o.middle = median(hs);
    // Cut off a surface of its colour (6b), it stands on that surface: its lowest
    // --min-height went with the surface, and its bottom is the surface's level (else a
    // knight on a square of its colour measures 8 mm short of one on another square).
    if (w.layer[px.front()] == 1) o.bottom = std::min<double>(o.bottom, w.layer_base[px.front()]);
    // Its footprint from its own points. Where the depth noise's sigma exceeds --min-height,
    // the surface's own points rise above its level + --min-height too (16% of them at one
    // sigma) and those round the piece's foot went into its layer with it: an orange knight on
    // the brown squares of a chessboard 1.7 m away at noise 2 (sigma 8 mm) moved its
    // footprint's centre by a median 28 mm from frame to frame at rest, above the still
    // distance (21 mm), and no state was still. A point kClearSigmas sigma(z) above the
    // surface's level is clear of its noise (as a point above the table is of the table's)
    // and so the piece's; where there are enough of them, they give the footprint (its
    // centre, box and extent; the heights keep every point).
    if (w.layer[px.front()] == 1 && p.noise_k > 0) {
      std::vector<float> clear_u, clear_v;
      for (size_t k = 0; k < px.size(); ++k) {
        const double z = xyz[3 * px[k] + 2];
        if (w.heights[px[k]] - w.layer_base[px[k]] >= kClearSigmas * p.noise_k * z * z)
          clear_u.push_back(us[k]), clear_v.push_back(vs[k]);
      }
      if (static_cast<int>(clear_u.size()) >= kMinPiecePoints) us.swap(clear_u), vs.swap(clear_v);
    }
    const auto [u0, u1] = percentiles(us, p.box_lo, p.box_hi);
    const auto [v0, v1] = percentiles(vs, p.box_lo, p.box_hi);
    o.plane_u = 0.5 * (u0 + u1);
    o.plane_v = 0.5 * (v0 + v1);
    // The extent: the footprint's side along the view less what the depth noise adds to its
    // percentiles (a 10 mm pole seen through twice a Kinect's noise 1.4 m away spans 25 mm
    // along the view, as wide as a piece), the side across it as it is (its noise is small
    // beside the pixel: taken off too, 24 mm pegs 2 m away were narrower than a piece); the
    // box keeps the points' own span.
    const double z_median =
        (p.noise_k > 0 || p.focal_px > 0) && !px.empty() ? median_depth(w, px) : 0.0;
    const double noise_v =
        p.noise_k > 0 && !px.empty()
            ? noise_spread(w, px, z_median, kBoxPercentileZ, p, false).second
            : 0.0;
    const double regained =
        p.focal_px > 0 && !px.empty() ? dropped_sides(w, px) * z_median / p.focal_px : 0.0;
    o.extent = std::max(u1 - u0 + regained, v1 - v0 - noise_v);
    o.plane_box = {u0, u1, v0, v1};
    o.foot_hidden = foot_hidden(w, o, px, p);
    const double d = w.plane.d;
    o.foot = {o.plane_u * u.x + o.plane_v * v.x - d * nrm.x, o.plane_u * u.y + o.plane_v * v.y - d * nrm.y,
              o.plane_u * u.z + o.plane_v * v.z - d * nrm.z};
    hand.push_back(w.hand_group[w.root_of[root]]);
    found_root.push_back(root);
    found.push_back(std::move(o));
    found_pixels.push_back(std::move(px));
  }
  hand_gaps(w, found, found_pixels, hand);
  const auto& fp = w.footprint;
  std::vector<int> kept_root;  // the group of each object of out.objects
  for (size_t i = 0; i < found.size(); ++i) {
    Object& o = found[i];
    if (hand[i]) {
      ++out.hand_clusters;
      out.hand_u = (out.hand_u * out.hand_points + o.plane_u * o.points) / (out.hand_points + o.points);
      out.hand_u_min =
          out.hand_clusters == 1 ? o.plane_box[0] : std::min(out.hand_u_min, o.plane_box[0]);
      out.hand_u_max =
          out.hand_clusters == 1 ? o.plane_box[1] : std::max(out.hand_u_max, o.plane_box[1]);
      out.hand_points += o.points;
      continue;
    }
    // The work area applies to whole clusters, so an object over the table's edge stays
    // whole and an arm reaching over it still touches the image border above.
    if (o.plane_u < fp[0] || o.plane_u > fp[1] || o.plane_v < fp[2] || o.plane_v > fp[3]) continue;
    if (o.extent > p.surface_min_extent && o.top < p.surface_max_height) o.kind = Object::Kind::Surface;
    kept_root.push_back(found_root[i]);
    out.objects.push_back(std::move(o));
  }
  drop_surface_sides(w, p, out.objects, kept_root);
  const auto pieces = std::count_if(out.objects.begin(), out.objects.end(),
                                    [](const Object& o) { return o.kind == Object::Kind::Piece; });
  if (pieces > p.max_objects)
    throw UnusableFrame(FrameProblem::TooManyObjects,
                        w.frame.name + ": " + std::to_string(pieces) +
                            " objects on the table, more than --max-objects " +
                            std::to_string(p.max_objects));
}

}  // namespace onlooker::vision::segment_stages
