// 5. Connected components per colour on the organized grid: grid neighbours (and
// neighbours two pixels away, which bridges single missing returns) closer than the
// neighbour tolerance in 3-D, of one colour class and one layer (surfaces.cpp). The
// organized counterpart of Euclidean cluster extraction: O(pixels), no kd-tree.
//
// White and grey are one lightness scale cut at an HSV value of 0.75, and a light surface
// shaded near the cut, with the sensor's colour noise on it, breaks into fragments of both:
// a light board lit to 0.76 into hundreds of grey fragments inside the white (a close
// 640x480 camera at noise 2-3: 400-480 fragments of 10 points or more a frame, more than a
// game has, and every frame skipped). So a white or grey component too small to be an object
// (fewer points than measurement keeps of one at its depth) joins the component of the other
// of the two that it borders most, when that one holds most of its outline (it lies inside
// it), and a component takes the class of most of its pixels. Components as large as an
// object keep their own class (a grey box against a white board's face), and so does a
// fragment along another's edge. The hue cuts are left alone: joined the same way (the skin
// of a hand by the red/orange cut), seed 1's matrix gained four configurations, but seed
// 2026's lost two and seed 1's one (pieces that never rested still, a carried peg's track).
#include <algorithm>
#include <array>
#include <unordered_map>

#include "onlooker/vision/scale.hpp"
#include "segment/stages.hpp"

namespace onlooker::vision::segment_stages {

namespace {

// Whether classes a and b are white and grey.
bool across_cut(int a, int b) {
  return (a == kWhite && b == kGrey) || (a == kGrey && b == kWhite);
}

// The joins of small fragments across the white/grey cut (see the top), on the sets
// `find` gives: each small set to the set across a cut it shares the most grid-neighbour
// pairs (within the tolerance, in one layer) with, the smaller root on a tie.
template <class Find>
void join_cut_fragments(FrameWork& w, Find& find) {
  const int W = w.W, H = w.H;
  const int8_t* cls = w.cls.data();
  int* size = w.comp_of;  // of a root: its set's pixels (scratch: find_components reuses it)
  for (int i : w.above) size[find(i)] = 0;
  for (int i : w.above) ++size[find(i)];
  // A set is too small for an object with fewer than w.min_points, or, with the camera scale,
  // fewer than the points of the least cluster's area at its own mean depth (at least
  // kMinPiecePoints): measure_objects' least_points, so that no set it would keep joins.
  std::unordered_map<int, double> depth;  // root of a set under w.min_points: depth sum
  for (int i : w.above)
    if (const int a = find(i); size[a] < w.min_points) depth[a] += w.xyz[3 * i + 2];
  const double area = w.params.min_points_area, focal = w.params.focal_px;
  std::unordered_map<int, char> small;
  for (const auto& [a, sum] : depth) {
    int least = w.min_points;
    if (area > 0 && focal > 0) {
      const double pixel = sum / size[a] / focal;
      least = std::clamp(static_cast<int>(std::lround(area / (pixel * pixel))), kMinPiecePoints,
                         w.min_points);
    }
    small[a] = size[a] < least;
  }
  auto is_small = [&](int a) {
    const auto it = small.find(a);
    return it != small.end() && it->second;
  };
  std::unordered_map<uint64_t, int> border;  // small root << 32 | neighbour root: pairs
  static const int offsets[][2] = {{1, 0}, {0, 1}, {1, 1}, {-1, 1}};
  for (int i : w.above) {
    const int r = i / W, c = i - r * W;
    for (const auto& o : offsets) {
      const int cc = c + o[0], rr = r + o[1];
      if (cc < 0 || cc >= W || rr >= H) continue;
      const int j = rr * W + cc;
      if (cls[j] < 0 || !across_cut(cls[i], cls[j]) || w.layer[j] != w.layer[i]) continue;
      if (dist2(&w.xyz[3 * i], &w.xyz[3 * j]) >= w.tol.squared(&w.xyz[3 * i], &w.xyz[3 * j]))
        continue;
      const int a = find(i), b = find(j);
      if (is_small(a)) ++border[uint64_t(uint32_t(a)) << 32 | uint32_t(b)];
      if (is_small(b)) ++border[uint64_t(uint32_t(b)) << 32 | uint32_t(a)];
    }
  }
  std::unordered_map<int, std::pair<int, int>> best;  // small root: (pairs, neighbour root)
  for (const auto& [key, count] : border) {
    const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
    auto& e = best[a];
    if (count > e.first || (count == e.first && b < e.second)) e = {count, b};
  }
  // Its outline: the pairs of one of its pixels and an 8-neighbour not in it (any pixel: of
  // another set, not above the table, or without a return). It joins only a set that holds
  // most of it, as a fragment inside a surface is held (a fragment along a piece's edge is
  // not: the table and the view behind border it too).
  std::unordered_map<int, int> outline;
  for (int i : w.above) {
    const int a = find(i);
    if (!best.count(a)) continue;
    const int r = i / W, c = i - r * W;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int rr = r + dr, cc = c + dc;
        if ((dr == 0 && dc == 0) || rr < 0 || rr >= H || cc < 0 || cc >= W) continue;
        const int j = rr * W + cc;
        if (cls[j] < 0 || find(j) != a) ++outline[a];
      }
  }
  std::vector<std::pair<int, int>> joins;
  for (const auto& [a, e] : best)
    if (2 * e.first > outline[a]) joins.push_back({a, e.second});
  std::sort(joins.begin(), joins.end());  // the same sets whatever the maps' order
  int* parent = w.parent;
  for (const auto& [a, b] : joins) {
    const int ra = find(a), rb = find(b);
    if (ra != rb) parent[std::max(ra, rb)] = std::min(ra, rb);
  }
}

}  // namespace

void find_components(FrameWork& w) {
  // Union-find over the pixels of `above` (the others are never joined), the root of a set
  // its smallest pixel.
  int* parent = w.parent;
  auto find = [parent](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  const int W = w.W, H = w.H;
  const float* xyz = w.xyz;
  const int8_t* cls = w.cls.data();  // locals: the stores into parent cannot move them
  const uint8_t* layer = w.layer.data();
  const Tolerance tol = w.tol;
  for (int i : w.above) parent[i] = i;
  static const int offsets[][2] = {{1, 0}, {0, 1}, {1, 1}, {-1, 1}, {2, 0}, {0, 2}};
  const int steps[6] = {1, W, W + 1, W - 1, 2, 2 * W};  // the same neighbours as indices
  for (int i : w.above) {
    const int r = i / W, c = i - r * W;
    const bool inside = c >= 1 && c + 2 < W && r + 2 < H;  // every neighbour in the image
    const int8_t ci = cls[i];
    const uint8_t li = layer[i];
    int ri = -1;  // root of i's set, found at the first join
    for (int k = 0; k < 6; ++k) {
      if (!inside) {
        const int cc = c + offsets[k][0], rr = r + offsets[k][1];
        if (cc < 0 || cc >= W || rr >= H) continue;
      }
      const int j = i + steps[k];
      if (cls[j] != ci || layer[j] != li) continue;
      if (dist2(&xyz[3 * i], &xyz[3 * j]) < tol.squared(&xyz[3 * i], &xyz[3 * j])) {
        if (ri < 0) ri = find(i);
        const int rj = find(j);
        if (ri != rj) {
          parent[std::max(ri, rj)] = std::min(ri, rj);
          ri = std::min(ri, rj);
        }
      }
    }
  }
  join_cut_fragments(w, find);
  int* comp_of = w.comp_of;
  for (int i : w.above) comp_of[i] = -1;
  w.comps.clear();
  for (int i : w.above) {
    const int root = find(i);
    if (comp_of[root] < 0) {
      comp_of[root] = static_cast<int>(w.comps.size());
      w.comps.push_back({w.cls[i], {}});
    }
    w.comp_index[i] = comp_of[root];
    w.comps[comp_of[root]].pixels.push_back(i);
  }
  // A component's class: the one of most of its pixels (the first on a tie).
  for (auto& comp : w.comps) {
    std::array<size_t, kBlack + 1> count{};
    for (int i : comp.pixels) ++count[cls[i]];
    comp.cls = static_cast<int>(std::max_element(count.begin(), count.end()) - count.begin());
  }
}

}  // namespace onlooker::vision::segment_stages
