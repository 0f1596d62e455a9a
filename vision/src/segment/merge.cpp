// 6. Merging: fragments of one colour (and layer) that occlusion split in the image but
// that touch in 3-D, the borders between the groups so found, and, after hand removal,
// groups of several colours that are one textured object.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "segment/stages.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace onlooker::vision::segment_stages {

namespace {

// About `samples` points of a point set (every size / samples-th), coordinates one array
// each, so that the distance loop below reads them four at a time.
struct Samples {
  std::vector<float> x, y, z;
  std::vector<int> pixel;
};

Samples sample_points(const Frame& f, const std::vector<int>& a, size_t samples) {
  const size_t step = std::max<size_t>(1, a.size() / samples);
  Samples s;
  for (size_t i = 0; i < a.size(); i += step) {
    const float* q = &f.xyz[3 * a[i]];
    s.x.push_back(q[0]);
    s.y.push_back(q[1]);
    s.z.push_back(q[2]);
    s.pixel.push_back(a[i]);
  }
  return s;
}

// Smallest 3-D distance between two sampled point sets: dist2's arithmetic (the same
// operations in the same order, so the same floats), its minimum in any order.
double min_distance(const Samples& a, const Samples& b) {
  float best = std::numeric_limits<float>::infinity();
  const size_t m = b.x.size();
  for (size_t i = 0; i < a.x.size(); ++i) {
    const float ax = a.x[i], ay = a.y[i], az = a.z[i];
    size_t j = 0;
#if defined(__SSE2__)
    const __m128 vx = _mm_set1_ps(ax), vy = _mm_set1_ps(ay), vz = _mm_set1_ps(az);
    __m128 vbest = _mm_set1_ps(best);
    for (; j + 4 <= m; j += 4) {
      const __m128 dx = _mm_sub_ps(vx, _mm_loadu_ps(&b.x[j]));
      const __m128 dy = _mm_sub_ps(vy, _mm_loadu_ps(&b.y[j]));
      const __m128 dz = _mm_sub_ps(vz, _mm_loadu_ps(&b.z[j]));
      const __m128 d =
          _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
      vbest = _mm_min_ps(vbest, d);
    }
    alignas(16) float lanes[4];
    _mm_store_ps(lanes, vbest);
    for (float v : lanes) best = std::min(best, v);
#endif
    for (; j < m; ++j) {
      const float dx = ax - b.x[j], dy = ay - b.y[j], dz = az - b.z[j];
      best = std::min(best, dx * dx + dy * dy + dz * dz);
    }
  }
  return std::sqrt(best);
}

// The nearest pair of two sampled point sets (indices into each).
std::pair<size_t, size_t> nearest_pair(const Samples& a, const Samples& b) {
  float best = std::numeric_limits<float>::infinity();
  std::pair<size_t, size_t> out{0, 0};
  for (size_t i = 0; i < a.x.size(); ++i)
    for (size_t j = 0; j < b.x.size(); ++j) {
      const float dx = a.x[i] - b.x[j], dy = a.y[i] - b.y[j], dz = a.z[i] - b.z[j];
      const float d = dx * dx + dy * dy + dz * dz;
      if (d < best) best = d, out = {i, j};
    }
  return out;
}

// The lowest height above the plane of a sampled point set.
float lowest(const FrameWork& w, const Samples& a) {
  float low = std::numeric_limits<float>::infinity();
  for (size_t i = 0; i < a.x.size(); ++i)
    low = std::min(low, static_cast<float>(w.plane.height(a.x[i], a.y[i], a.z[i])));
  return low;
}

// Whether the image line between pixels p and q (of colour class `cls`) shows the ground
// the two stand on: more than half of the pixels between them that return a depth are of
// another colour class, not in front of the nearer end and no higher than `floor` (the
// lower one's bottom), each by more than 3 sigma of the depth noise. Between two disks side
// by side the camera sees the board or the table there; between the fragments of one piece
// it sees what split them (a pole in front, the fingers beside a carried piece, above its
// bottom), no return, or the piece itself where the noise took its points under the height
// threshold (its own colour). The majority keeps a fragment of a ring whose chord to the
// rest clips a board pixel at the rim joined.
bool ground_between(const FrameWork& w, int p, int q, int cls, float floor) {
  const int W = w.W, r0 = p / W, c0 = p % W, r1 = q / W, c1 = q % W;
  const int steps = std::max(std::abs(r1 - r0), std::abs(c1 - c0));
  const float near = std::min(w.xyz[3 * p + 2], w.xyz[3 * q + 2]);
  int seen = 0, ground = 0;
  for (int s = 1; s < steps; ++s) {
    const int r = r0 + static_cast<int>(std::lround(double(s) * (r1 - r0) / steps));
    const int c = c0 + static_cast<int>(std::lround(double(s) * (c1 - c0) / steps));
    const float* x = &w.xyz[3 * (r * W + c)];
    if (!std::isfinite(x[2])) continue;
    ++seen;
    const uint8_t* rgb = &w.frame.rgb[3 * (r * W + c)];
    const auto hsv = rgb_to_hsv(rgb[0], rgb[1], rgb[2]);
    if (colour_class(hsv[0], hsv[1], hsv[2], w.params) == cls) continue;
    const double noise = 3 * w.params.noise_k * x[2] * x[2];
    if (x[2] < near - noise || w.plane.height(x[0], x[1], x[2]) > floor + noise) continue;
    ++ground;
  }
  return 2 * ground > seen;
}

// A group's footprint on the table plane: its points' box in the in-plane frame (u0, v0,
// u1, v1) and their centroid.
struct Footprint {
  double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
  Vec3 centre;
};

Footprint footprint_of(const FrameWork& w, int group) {
  Footprint f;
  size_t n = 0;
  for (int k : w.big) {
    if (w.root_of[k] != group) continue;
    for (int i : w.comps[k].pixels) {
      const float* q = &w.xyz[3 * i];
      const double u = w.pu(q), v = w.pv(q);
      f.u0 = std::min(f.u0, u), f.u1 = std::max(f.u1, u);
      f.v0 = std::min(f.v0, v), f.v1 = std::max(f.v1, v);
      f.centre.x += q[0], f.centre.y += q[1], f.centre.z += q[2];
      ++n;
    }
  }
  if (n > 0) f.centre = {f.centre.x / n, f.centre.y / n, f.centre.z / n};
  return f;
}

// Whether the walls' footprint on the table lies within the lit top's, grown by how far a
// face's own walls reach past its points. Vertical walls project onto the face's rim; the
// face's outermost points lie up to a pixel inside it, and a pixel at range r covers r / f
// across the view and r / (f cos theta) along it on a face theta off the view (the top is
// parallel to the table, as is the board beside a wall's foot). Depth noise moves a point
// along its ray, in the plane by at most as much: 3 sigma(r). A neighbour's walls or a
// board's front edge that the grey group holds too (joined to the walls as fragments of one
// colour) lie beside the top, a piece's width or the gap to the board's edge outside it:
// 9.5-30 mm past a hexapawn pawn's top where the tolerance is 8 mm (320x240, 1 m), while a
// chess knight's own walls reach at most 0.75 of it (seed 2026's m038). Without the camera's
// focal length, the neighbour tolerance at the top's depth.
bool walls_under_top(const FrameWork& w, const Footprint& top, const Footprint& walls) {
  const Vec3& c = top.centre;
  const double r = std::sqrt(c.x * c.x + c.y * c.y + c.z * c.z);
  const Vec3& n = w.plane.normal;
  const double cos_view = std::abs(n.x * c.x + n.y * c.y + n.z * c.z) / std::max(r, 1e-9);
  const double pixel = r / (w.params.focal_px * std::max(cos_view, 1e-3));  // along the view
  const double tol = w.params.focal_px > 0 ? pixel + 3 * w.params.noise_k * r * r
                                           : w.tol.at(static_cast<float>(c.z));
  return walls.u0 >= top.u0 - tol && walls.u1 <= top.u1 + tol && walls.v0 >= top.v0 - tol &&
         walls.v1 <= top.v1 + tol;
}

}  // namespace

FragmentParams fragment_params(const SegmentParams& params) {
  FragmentParams p;
  p.max_objects = params.max_objects;
  return p;
}

void merge_fragments(FrameWork& w, const FragmentParams& p) {
  const int min_fragment = std::max(p.min_fragment, static_cast<int>(p.min_share * w.min_points));
  const auto& comps = w.comps;
  w.big.clear();
  for (int k = 0; k < static_cast<int>(comps.size()); ++k)
    if (static_cast<int>(comps[k].pixels.size()) >= min_fragment) w.big.push_back(k);
  if (w.big.size() > static_cast<size_t>(p.clusters_per_object) * static_cast<size_t>(p.max_objects) +
                         static_cast<size_t>(p.extra_clusters))
    throw UnusableFrame(FrameProblem::TooManyClusters,
                        w.frame.name + ": " + std::to_string(w.big.size()) +
                            " clusters above the table, more than makes sense for a game "
                            "(see --max-objects, --min-points, --cluster-tolerance)");
  w.box.assign(comps.size(), {});
  for (int k : w.big) {
    std::array<float, 6> b{1e9f, 1e9f, 1e9f, -1e9f, -1e9f, -1e9f};
    for (int i : comps[k].pixels)
      for (int a = 0; a < 3; ++a) {
        b[a] = std::min(b[a], w.xyz[3 * i + a]);
        b[3 + a] = std::max(b[3 + a], w.xyz[3 * i + a]);
      }
    w.box[k] = b;
  }
  w.merge = UnionFind(comps.size());
  const auto& box = w.box;
  std::vector<Samples> samples(comps.size());  // of the big components, when first needed
  std::vector<char> sampled(comps.size(), 0);
  auto samples_of = [&](int k) -> const Samples& {
    if (!sampled[k])
      samples[k] = sample_points(w.frame, comps[k].pixels, p.distance_samples), sampled[k] = 1;
    return samples[k];
  };
  for (size_t x = 0; x < w.big.size(); ++x)
    for (size_t y = x + 1; y < w.big.size(); ++y) {
      const int a = w.big[x], b = w.big[y];
      if (comps[a].cls != comps[b].cls) continue;
      if (w.layer[comps[a].pixels.front()] != w.layer[comps[b].pixels.front()]) continue;
      // The tolerance at the nearer fragment's far side.
      const float tol = w.tol.at(std::min(box[a][5], box[b][5]));
      bool overlap = true;
      for (int d = 0; d < 3; ++d)
        if (box[a][d] > box[b][3 + d] + tol || box[b][d] > box[a][3 + d] + tol) overlap = false;
      if (!overlap) continue;
      const Samples &sa = samples_of(a), &sb = samples_of(b);
      if (!(min_distance(sa, sb) < p.gap_tolerances * tol)) continue;
      // The tolerance's 4 sigma of depth noise lets two pieces of one colour side by side
      // touch across the board seen between them: a chromatic pair is apart where the
      // camera sees the ground they stand on between their nearest points. (The achromatic classes
      // are the table's and the boards' fragments, split by shading and by their noise's
      // holes into white and grey: as before.)
      if (comps[a].cls < kWhite) {
        const auto [i, j] = nearest_pair(sa, sb);
        if (ground_between(w, sa.pixel[i], sb.pixel[j], comps[a].cls,
                           std::min(lowest(w, sa), lowest(w, sb))))
          continue;
      }
      w.merge.unite(a, b);
    }
}

// Border lengths between the groups found so far: the grid neighbours (closer than the
// tolerance) of different colours across each pair. A textured object splits into
// interleaved groups of several colours with long borders; pieces of different colours
// touch along a short edge only. The same counts tell which clusters touch the hand.
void group_borders(FrameWork& w) {
  const size_t m = w.comps.size();
  w.root_of.assign(m, -1);
  w.group_size.assign(m, 0);
  w.group_box.assign(m, {1e9f, 1e9f, 1e9f, -1e9f, -1e9f, -1e9f});
  for (int k : w.big) {
    const int g = w.root_of[k] = w.merge.find(k);
    w.group_size[g] += w.comps[k].pixels.size();
    for (int d = 0; d < 3; ++d) {
      w.group_box[g][d] = std::min(w.group_box[g][d], w.box[k][d]);
      w.group_box[g][3 + d] = std::max(w.group_box[g][3 + d], w.box[k][3 + d]);
    }
  }
  w.border.clear();
  const int W = w.W, H = w.H;
  for (int i : w.above) {
    const int r = i / W, c = i - r * W;
    const int ra = w.root_of[w.comp_index[i]];
    if (ra < 0) continue;
    for (int k = 0; k < 2; ++k) {
      const int cc = c + (k == 0), rr = r + (k == 1);
      if (cc >= W || rr >= H) continue;
      const int j = rr * W + cc;
      if (w.cls[j] < 0 || w.cls[j] == w.cls[i]) continue;
      const int rb = w.root_of[w.comp_index[j]];
      if (rb < 0 || rb == ra || dist2(&w.xyz[3 * i], &w.xyz[3 * j]) >= w.tol.squared(&w.xyz[3 * i], &w.xyz[3 * j]))
        continue;
      ++w.border[(uint64_t(std::min(ra, rb)) << 32) | uint64_t(std::max(ra, rb))];
    }
  }
}

TextureParams texture_params(const SegmentParams& params) {
  TextureParams p;
  p.min_border = params.mixed_colour_border;
  p.max_extent = 1.5 * params.surface_min_extent;
  return p;
}

void merge_textured(FrameWork& w, const TextureParams& p) {
  if (!(p.min_border > 0)) return;
  const auto& comps = w.comps;
  // Height span of every group: texture mixes colours at the same heights, a stack puts one
  // colour above the other.
  std::vector<std::array<float, 2>> span(comps.size(), {0.f, 0.f});
  {
    std::vector<std::vector<float>> hs(comps.size());
    for (int k : w.big)
      for (size_t q = 0; q < comps[k].pixels.size(); q += p.sample_every)
        hs[w.root_of[k]].push_back(w.heights[comps[k].pixels[q]]);
    for (size_t g = 0; g < comps.size(); ++g)
      if (!hs[g].empty()) {
        const auto [lo, hi] = percentiles(hs[g], p.span_lo, p.span_hi);
        span[g] = {static_cast<float>(lo), static_cast<float>(hi)};
      }
  }
  for (const auto& [key, count] : w.border) {
    const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
    if (w.hand_group[a] || w.hand_group[b]) continue;
    const size_t fewer = std::min(w.group_size[a], w.group_size[b]);
    const float shared = std::min(span[a][1], span[b][1]) - std::max(span[a][0], span[b][0]);
    const float smaller = std::max(p.min_span, std::min(span[a][1] - span[a][0], span[b][1] - span[b][0]));
    // A white group at the top of a grey one's height span (within 3 sigma of the depth noise
    // there) is one achromatic piece: shading scales a surface's value by the cosine of its
    // angle to the light, and the lit top face shows white above the walls turned from it,
    // grey (a white object's own walls on a grey one would be grey too: white over grey is
    // never told apart as a stack). The face borders its walls along its near edge only, not
    // all over as texture does: at least half a side of the face, sqrt(points) pixels long.
    // Walls rise: a grey group flat within that noise is the same surface as the white, its
    // value at the classes' boundary (a board's top between the pieces), and merges as texture.
    // The face lies over its walls: their footprint on the table within the face's (see
    // walls_under_top); a neighbour's walls, or a board's edge, that the grey group holds too
    // stand beside it.
    const int lit = comps[a].cls == kWhite ? a : b, dim = lit == a ? b : a;
    const double top_noise = 3 * w.params.noise_k * w.group_box[lit][5] * w.group_box[lit][5];
    const bool lit_top = comps[lit].cls == kWhite && comps[dim].cls == kGrey &&
                         span[lit][0] >= span[dim][1] - top_noise &&
                         span[dim][1] - span[dim][0] > top_noise &&
                         count >= 0.5 * std::sqrt(static_cast<double>(w.group_size[lit])) &&
                         walls_under_top(w, footprint_of(w, lit), footprint_of(w, dim));
    if (!lit_top) {
      if (count < p.min_border * fewer) continue;
      if (shared < p.min_height_overlap * smaller)
        continue;  // one above the other: a disk's rim under another
    }
    // A grey pole through a coloured disk borders it all round too: texture mixes hues,
    // so an achromatic group is never merged into a chromatic one.
    if ((comps[a].cls >= kWhite) != (comps[b].cls >= kWhite)) continue;
    // Never into something board-sized: pegs in a board's holes border it all round.
    bool too_big = false;
    for (int d = 0; d < 3; ++d)
      too_big |= std::max(w.group_box[a][3 + d], w.group_box[b][3 + d]) -
                     std::min(w.group_box[a][d], w.group_box[b][d]) >
                 p.max_extent;
    if (!too_big) w.merge.unite(a, b);
  }
}

}  // namespace onlooker::vision::segment_stages
