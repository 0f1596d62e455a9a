// Region-level convexity (convexity.hpp): edges of the patch graph classified from normals and
// centroids, patches joined across supported convex edges.
#include "segment/convexity.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "segment/stages.hpp"

namespace onlooker::vision::segment_stages {

namespace {

constexpr double kDegree = M_PI / 180;

}  // namespace

EdgeKind classify_edge(const Patch& a, const Patch& b, const ConvexityParams& p) {
  const Eigen::Vector3d d = a.centroid - b.centroid;
  const double length = d.norm();
  if (length <= 0) return EdgeKind::Convex;
  const double bend = std::acos(std::clamp(a.normal.dot(b.normal), -1.0, 1.0));
  // Convex when each patch's normal leans away from the other: the surface bends away from
  // the viewer's side between them (a box's corner), concave when it bends towards it (where
  // a box stands on another).
  if ((a.normal - b.normal).dot(d) <= 0) {
    const double noise = p.error_sigmas * std::hypot(a.normal_error, b.normal_error);
    return bend < std::max(p.concave_tolerance * kDegree, noise) ? EdgeKind::Convex : EdgeKind::Concave;
  }
  if (bend >= p.sanity_min_bend * kDegree && bend <= M_PI - p.sanity_min_bend * kDegree) {
    // The two planes meet in a line along a x b (ill-defined when they are nearly parallel
    // or folded back on each other, a rim); patches across the bend have centroids
    // apart across that line, patches beside each other along it (a box's side beside the
    // face of another box it touches) apart along it.
    const Eigen::Vector3d line = a.normal.cross(b.normal).normalized();
    if (std::abs(line.dot(d) / length) > std::cos(p.sanity_angle * kDegree)) return EdgeKind::Singular;
  }
  return EdgeKind::Convex;
}

std::vector<int> planar_neighbour(const std::vector<Patch>& patches, const std::vector<PatchEdge>& edges) {
  // In rounds outwards from the planar patches; ties go to the smaller patch number, so the
  // result does not depend on the order of the edges.
  const int n = static_cast<int>(patches.size());
  std::vector<int> to(n, -1);
  for (int i = 0; i < n; ++i)
    if (patches[i].planar) to[i] = i;
  for (bool changed = true; changed;) {
    changed = false;
    std::unordered_map<uint64_t, int> shared;  // patch << 32 | planar patch: border
    for (const auto& e : edges)
      for (auto [x, y] : {std::pair{e.a, e.b}, std::pair{e.b, e.a}})
        if (to[x] < 0 && to[y] >= 0) shared[(uint64_t(uint32_t(x)) << 32) | uint32_t(to[y])] += e.border;
    std::unordered_map<int, std::pair<int, int>> best;  // patch: (border, planar patch)
    for (const auto& [key, border] : shared) {
      const int x = static_cast<int>(key >> 32), y = static_cast<int>(key & 0xffffffffu);
      auto& b = best.try_emplace(x, 0, n).first->second;
      if (border > b.first || (border == b.first && y < b.second)) b = {border, y};
    }
    for (const auto& [x, b] : best) to[x] = b.second, changed = true;
  }
  for (int i = 0; i < n; ++i)
    if (to[i] < 0) to[i] = i;
  return to;
}

std::vector<int> convex_segments(const std::vector<Patch>& patches, const std::vector<PatchEdge>& edges,
                                 const ConvexityParams& p) {
  const int n = static_cast<int>(patches.size());
  UnionFind sets(n);
  ConvexityParams smooth = p;
  smooth.concave_tolerance = std::max(p.concave_tolerance, p.smooth_tolerance);
  smooth.sanity_min_bend = 180;  // off the creases the surface runs on: no line to cross
  for (const auto& e : edges) {
    if (!patches[e.a].planar || !patches[e.b].planar) continue;
    if (classify_edge(patches[e.a], patches[e.b], 2 * e.smooth > e.border ? smooth : p) == EdgeKind::Convex)
      sets.unite(e.a, e.b);
  }
  std::vector<int> segment = planar_neighbour(patches, edges);
  for (int& s : segment) s = sets.find(s);
  return segment;
}

}  // namespace onlooker::vision::segment_stages
