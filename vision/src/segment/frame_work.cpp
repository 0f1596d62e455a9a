// What the segmentation stages share: the frame's scratch arrays, the neighbour tolerance,
// union-find and percentiles.
#include <algorithm>
#include <numeric>

#include "segment/stages.hpp"

namespace onlooker::vision::segment_stages {

UnionFind::UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }

int UnionFind::find(int x) {
  while (parent[x] != x) x = parent[x] = parent[parent[x]];
  return x;
}

void UnionFind::unite(int a, int b) {
  a = find(a), b = find(b);
  if (a != b) parent[std::max(a, b)] = std::min(a, b);
}

Tolerance::Tolerance(const SegmentParams& params)
    : min(static_cast<float>(params.cluster_tolerance)),
      per_depth(params.focal_px > 0 ? static_cast<float>(pixel_widths / params.focal_px) : 0.f),
      per_depth2(static_cast<float>(noise_sigmas * params.noise_k)) {}

FrameWork::FrameWork(const Frame& f, const SegmentParams& p, const std::vector<uint8_t>& m, const Plane& pl)
    : frame(f), params(p), mask(m), plane(pl), xyz(f.xyz.data()), n(f.size()), W(static_cast<int>(f.width)),
      H(static_cast<int>(f.height)), tol(p), min_points(p.min_points > 0 ? p.min_points : 40) {
  plane_axes(plane, u, v);
  cls.assign(n, -1);
  layer.assign(n, 0);
  thread_local std::vector<float> heights_scratch, layer_base_scratch;
  thread_local std::vector<int> comp_index_scratch, parent_scratch, comp_of_scratch;
  for (auto* s : {&comp_index_scratch, &parent_scratch, &comp_of_scratch})
    if (s->size() < n) s->resize(n);
  for (auto* s : {&heights_scratch, &layer_base_scratch})
    if (s->size() < n) s->resize(n);
  heights = heights_scratch.data();
  layer_base = layer_base_scratch.data();
  comp_index = comp_index_scratch.data();
  parent = parent_scratch.data();
  comp_of = comp_of_scratch.data();
}

// The second percentile is found only among the values above the first, where nth_element
// leaves them.
std::pair<double, double> percentiles(std::vector<float>& v, double q_lo, double q_hi) {
  if (v.empty()) return {0, 0};
  const size_t lo = std::min(v.size() - 1, static_cast<size_t>(q_lo * (v.size() - 1) + 0.5));
  const size_t hi = std::min(v.size() - 1, static_cast<size_t>(q_hi * (v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + lo, v.end());
  const double low = v[lo];
  if (hi <= lo) return {low, low};
  std::nth_element(v.begin() + lo + 1, v.begin() + hi, v.end());
  return {low, v[hi]};
}

}  // namespace onlooker::vision::segment_stages
