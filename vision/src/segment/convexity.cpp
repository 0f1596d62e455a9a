// Region-level convexity (convexity.hpp): edges of the patch graph classified from normals and
// centroids, patches joined across supported convex edges.
#include "segment/convexity.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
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
  for (const auto& e : edges) {
    if (!patches[e.a].planar || !patches[e.b].planar) continue;
    if (classify_edge(patches[e.a], patches[e.b], p) == EdgeKind::Convex) sets.unite(e.a, e.b);
  }
  std::vector<int> segment = planar_neighbour(patches, edges);
  for (int& s : segment) s = sets.find(s);
  return segment;
}

std::vector<int> join_insides(const std::vector<SegmentTop>& tops, const std::vector<SegmentContact>& contacts,
                              const ConvexityParams& p) {
  const int n = static_cast<int>(tops.size());
  auto smooth = [](const SegmentContact& c) { return c.border > 0 && 2 * c.smooth > c.border; };
  // Segments linked by contacts off the creases: an inside and the rim it is seen through
  // are linked so (round the rim), two objects in contact are not (their contact is a
  // crease); an inside may also touch its rim only in a crease band (a thin rim's fold,
  // where the crease test's neighbourhood spans the wall's both faces).
  UnionFind linked(n);
  for (const auto& c : contacts)
    if (smooth(c)) linked.unite(c.a, c.b);
  UnionFind sets(n);
  std::vector<char> inside(n, 0);
  for (bool changed = true; changed;) {
    changed = false;
    // The tops and contacts of the segments joined so far (a top: the highest of its members').
    std::vector<SegmentTop> top(n, {-1e9, 0});
    for (int i = 0; i < n; ++i) {
      SegmentTop& t = top[sets.find(i)];
      t.top = std::max(t.top, tops[i].top), t.noise = std::max(t.noise, tops[i].noise);
    }
    std::map<std::pair<int, int>, std::pair<int, int>> hidden;  // (a, b): (a hidden by b, b by a)
    for (const auto& c : contacts) {
      const int a = sets.find(c.a), b = sets.find(c.b);
      if (a == b) continue;
      auto& h = hidden[{std::min(a, b), std::max(a, b)}];
      (a < b ? h.first : h.second) += c.a_hidden;
      (a < b ? h.second : h.first) += c.b_hidden;
    }
    std::set<std::pair<int, int>> touching;  // joined on the grid somewhere, creased or not
    for (const auto& c : contacts) {
      const int a = sets.find(c.a), b = sets.find(c.b);
      if (a != b && c.border > 0) touching.insert({std::min(a, b), std::max(a, b)});
    }
    auto hidden_by = [&](int s, int o) {  // s's pixels that o hides, and o's that s hides
      const auto it = hidden.find({std::min(s, o), std::max(s, o)});
      if (it == hidden.end()) return std::pair{0, 0};
      return s < o ? it->second : std::pair{it->second.second, it->second.first};
    };
    auto join = [&](int s, int o) {
      for (int i = 0; i < n; ++i)
        if (sets.find(i) == s) inside[i] = 1;
      sets.unite(s, o);
      changed = true;
    };
    // Seen through the opening: o hides s, s hides o nowhere, s reaches up to o's top (an
    // inside meets its rim; a box that another stands on or before ends lower).
    for (auto it = hidden.begin(); it != hidden.end() && !changed; ++it) {
      const auto [a, b] = it->first;
      if (linked.find(a) != linked.find(b) && touching.count({a, b}) == 0) continue;
      for (auto [s, o] : {std::pair{a, b}, std::pair{b, a}}) {
        const auto [s_hidden, o_hidden] = hidden_by(s, o);
        if (s_hidden >= p.min_occlusion && o_hidden == 0 && std::abs(top[s].top - top[o].top) <= top[s].noise) {
          join(s, o);
          break;
        }
      }
    }
    if (changed) continue;
    // The rest of an inside: segments meeting a joined inside off the creases, below the
    // top of what it joined and hiding none of it.
    for (auto it = contacts.begin(); it != contacts.end() && !changed; ++it) {
      if (!smooth(*it)) continue;
      for (auto [x, y] : {std::pair{it->a, it->b}, std::pair{it->b, it->a}}) {
        const int s = sets.find(x), o = sets.find(y);
        if (s == o || inside[x] || !inside[y]) continue;
        if (hidden_by(s, o).second == 0 && top[s].top <= top[o].top + top[s].noise) {
          join(s, o);
          break;
        }
      }
    }
  }
  std::vector<int> out(n);
  for (int i = 0; i < n; ++i) out[i] = sets.find(i);
  return out;
}

}  // namespace onlooker::vision::segment_stages
