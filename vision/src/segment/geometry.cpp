// 5g. Geometric segmentation (--segment geometry): one object is one connected surface
// above the table whatever its texture or shading. In place of colour classes, components
// and colour merging (steps 4-6):
//   a. every point above the table is compared with the plane fitted to its neighbours
//      within a radius R in 3-D: when the centroid of those within R/2 lies behind that
//      plane by more than a concave crease of `min_crease_angle` would put it (and more
//      than the depth noise allows), the point sits in a concave edge, where one object
//      meets another (a box on a box, a can against a box); convex edges (a box's own
//      corners) and smooth curvature (a can) stay joined;
//   b. patches: connected components of the other points on the organized grid, neighbours
//      joined within the depth-gap tolerance (Tolerance: pixel footprint z / f and the depth
//      noise sigma(z) = k z^2) and within one cell of a grid of side R laid on the table;
//   c. the crease points given to the nearest patch across the grid; slivers without a
//      plane to the patch they border most; every patch's plane fitted to its points;
//   d. region-level convexity (convexity.cpp, after Stein et al.'s LCCP): patches join only
//      across a convex edge (or one concave by less than SegmentParams::convex_tolerance or
//      3 standard errors of the two normals), wherever they meet: a stretch of contact the
//      crease test missed no longer joins two objects;
//   e. the inside of a cup or bowl, concave and so apart from its outside, joins the segment
//      whose rim it is seen through: they meet mostly off the creases, the rim hides it and
//      it hides the rim nowhere, and it reaches up to the rim's top (convexity.hpp,
//      join_insides); the rest of an inside joins after it;
//   f. segments too small to be an object (below --min-points) to the neighbour they border
//      most.
// O(pixels x window samples); no kd-tree. The groups it leaves are what hand removal and
// measurement (steps 7-8) take as objects.
#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "onlooker/vision/scale.hpp"
#include "segment/convexity.hpp"
#include "segment/stages.hpp"

namespace onlooker::vision::segment_stages {

namespace {

// The grid neighbours a pixel is joined with (the later half of its 8-neighbourhood and the
// pixels two steps right and down, which bridge a single missing return), as components.cpp.
constexpr int kOffsets[6][2] = {{1, 0}, {0, 1}, {1, 1}, {-1, 1}, {2, 0}, {0, 2}};

// Calls f(j) for each of pixel i's grid neighbours j above the table (every pair once).
template <class F>
void for_each_neighbour(const FrameWork& w, int i, F&& f) {
  const int r = i / w.W, c = i - r * w.W;
  for (const auto& o : kOffsets) {
    const int cc = c + o[0], rr = r + o[1];
    if (cc < 0 || cc >= w.W || rr >= w.H) continue;
    const int j = rr * w.W + cc;
    if (w.cls[j] >= 0) f(j);
  }
}

}  // namespace

GeometryParams geometry_params(const SegmentParams& params, const Frame& frame) {
  GeometryParams p;
  if (params.focal_px > 0) {
    p.focal_px = params.focal_px;
  } else if (const auto k = fit_intrinsics(frame)) {
    p.focal_px = 0.5 * (k->fx + k->fy);
  }
  if (params.noise_k > 0) p.noise_k = params.noise_k;
  p.min_crease_angle = params.crease_angle;
  p.convexity.concave_tolerance = params.convex_tolerance;
  return p;
}

double GeometryParams::crease_offset(double z, int inner) const {
  // Points of a disk of radius R split by a straight crease through its centre lie on
  // average 4R/(3 pi) from it; each half is tilted by half the crease angle from their
  // common fitted plane, so their centroid lies 4R/(3 pi) sin(angle / 2) in front of the
  // crease, the inner disk's (radius R/2) half that: the offset is 2R/(3 pi) sin(angle / 2).
  const double geometric = 2 * crease_radius / (3 * M_PI) * std::sin(0.5 * min_crease_angle * M_PI / 180);
  // The inner centroid's depth noise: sigma(z) over the root of its points.
  return std::max(geometric, noise_sigmas * noise_k * z * z / std::sqrt(std::max(1, inner)));
}

void segment_geometry(FrameWork& w, const GeometryParams& p) {
  const int W = w.W, H = w.H;
  const float* xyz = w.xyz;
  const auto& above = w.above;
  // a. Concave creases.
  std::vector<uint8_t> crease(w.n, 0);
  const double r2 = p.crease_radius * p.crease_radius;
  for (int i : above) {
    const float* q = &xyz[3 * i];
    const int r = i / W, c = i - r * W;
    const int reach = std::max(1, static_cast<int>(std::ceil(p.crease_radius * p.focal_px / q[2])));
    const int step = std::max(1, reach / p.window_steps);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero(), inner_sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
    int count = 0, inner = 0;
    for (int rr = std::max(0, r - reach); rr <= std::min(H - 1, r + reach); rr += step)
      for (int cc = std::max(0, c - reach); cc <= std::min(W - 1, c + reach); cc += step) {
        const int j = rr * W + cc;
        if (w.cls[j] < 0) continue;
        const float* s = &xyz[3 * j];
        const float d2 = dist2(q, s);
        if (d2 > r2) continue;
        // Relative to the centre: no cancellation in the covariance.
        const Eigen::Vector3d d(s[0] - q[0], s[1] - q[1], s[2] - q[2]);
        sum += d;
        outer += d * d.transpose();
        ++count;
        if (4 * d2 <= r2) inner_sum += d, ++inner;
      }
    if (count < p.min_samples || inner < 1) continue;
    const Eigen::Vector3d mean = sum / count;
    const Eigen::Matrix3d cov = outer / count - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
    eig.computeDirect(cov);
    Eigen::Vector3d n = eig.eigenvectors().col(0);
    if (n.dot(Eigen::Vector3d(q[0], q[1], q[2])) > 0) n = -n;  // towards the camera
    // The neighbours' plane lies in front of the inner disk's centroid: a valley.
    if (n.dot(mean - inner_sum / inner) > p.crease_offset(q[2], inner)) crease[i] = 1;
  }
  // b. Patches: the points off the creases joined with grid neighbours within the tolerance
  // and in the same cell of a grid of side `patch_size` laid on the table (height, u, v).
  int* parent = w.parent;
  auto find = [parent](int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto joined = [&](int i, int j) { return dist2(&xyz[3 * i], &xyz[3 * j]) < w.tol.squared(&xyz[3 * i], &xyz[3 * j]); };
  const double inv_cell = 1 / p.patch_size;
  auto cell = [&](int i) {
    const float* q = &xyz[3 * i];
    return std::array<int64_t, 3>{static_cast<int64_t>(std::floor(w.pu(q) * inv_cell)),
                                  static_cast<int64_t>(std::floor(w.pv(q) * inv_cell)),
                                  static_cast<int64_t>(std::floor(w.heights[i] * inv_cell))};
  };
  for (int i : above) parent[i] = i;
  for (int i : above)
    for_each_neighbour(w, i, [&](int j) {
      if (crease[i] != crease[j] || !joined(i, j) || (!crease[i] && cell(i) != cell(j))) return;
      const int a = find(i), b = find(j);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    });
  // c. Crease points to the nearest patch, breadth first over the grid (each crease band is
  // split down its middle); crease points that reach none keep theirs.
  int* label = w.comp_index;
  for (int i : above) label[i] = crease[i] ? -1 : find(i);
  std::deque<int> queue;
  for (int i : above)
    if (!crease[i]) queue.push_back(i);
  while (!queue.empty()) {
    const int i = queue.front();
    queue.pop_front();
    const int r = i / W, c = i - r * W;
    for (int dr = -1; dr <= 1; ++dr)
      for (int dc = -1; dc <= 1; ++dc) {
        const int rr = r + dr, cc = c + dc;
        if (rr < 0 || rr >= H || cc < 0 || cc >= W) continue;
        const int j = rr * W + cc;
        if (w.cls[j] < 0 || label[j] >= 0 || !crease[j] || !joined(i, j)) continue;
        label[j] = label[i];
        queue.push_back(j);
      }
  }
  for (int i : above)
    if (label[i] < 0) label[i] = find(i);
  // d. Each patch's plane, from its points off the creases; the patches' graph.
  struct Graph {
    std::unordered_map<int, int> patch_of;  // label: patch (numbered in row-major order)
    std::vector<int> label_of;              // patch: its label
    std::vector<Patch> patches;
    std::vector<PatchEdge> edges;
  };
  auto patch_graph = [&] {
    Graph g;
    for (int i : above)
      if (g.patch_of.try_emplace(label[i], static_cast<int>(g.label_of.size())).second) g.label_of.push_back(label[i]);
    const int patches = static_cast<int>(g.label_of.size());
    std::vector<Eigen::Vector3d> origin(patches), sum(patches, Eigen::Vector3d::Zero());
    std::vector<Eigen::Matrix3d> outer(patches, Eigen::Matrix3d::Zero());
    g.patches.resize(patches);
    for (int i : above) {
      if (crease[i]) continue;
      const int k = g.patch_of[label[i]];
      const Eigen::Vector3d q(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
      if (!g.patches[k].points) origin[k] = q;  // relative to a member: no cancellation
      const Eigen::Vector3d d = q - origin[k];
      sum[k] += d;
      outer[k] += d * d.transpose();
      ++g.patches[k].points;
    }
    for (int k = 0; k < patches; ++k) {
      Patch& pk = g.patches[k];
      if (pk.points < p.min_samples) continue;
      const Eigen::Vector3d mean = sum[k] / pk.points;
      const Eigen::Matrix3d cov = outer[k] / pk.points - mean * mean.transpose();
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
      eig.computeDirect(cov);
      pk.centroid = origin[k] + mean;
      pk.normal = eig.eigenvectors().col(0);
      if (pk.normal.dot(pk.centroid) > 0) pk.normal = -pk.normal;  // towards the camera
      const Eigen::Vector3d lambda = eig.eigenvalues().cwiseMax(0);
      // The tilt's standard error: the residual over the root of the points and the spread
      // across the patch's narrow direction (a line's slope); a patch narrower than two
      // pixel widths has no plane.
      const double pixel = pk.centroid.z() / p.focal_px;
      pk.planar = lambda[1] > pixel * pixel;
      pk.normal_error = pk.planar ? std::sqrt(lambda[0] / (pk.points * lambda[1])) : 0;
    }
    std::unordered_map<uint64_t, int> shared;  // patch a << 32 | b (a < b): border
    for (int i : above)
      for_each_neighbour(w, i, [&](int j) {
        if (label[i] == label[j] || !joined(i, j)) return;
        int a = g.patch_of[label[i]], b = g.patch_of[label[j]];
        if (a > b) std::swap(a, b);
        ++shared[(uint64_t(uint32_t(a)) << 32) | uint32_t(b)];
      });
    for (const auto& [key, count] : shared)
      g.edges.push_back({static_cast<int>(key >> 32), static_cast<int>(key & 0xffffffffu), count});
    std::sort(g.edges.begin(), g.edges.end(), [](const PatchEdge& x, const PatchEdge& y) {
      return std::pair{x.a, x.b} < std::pair{y.a, y.b};
    });
    return g;
  };
  Graph g = patch_graph();
  // Slivers the cells cut off (too few points, or a line of them: no plane) join the patch
  // with a plane they border most, and the planes are fitted again: a sliver left alone
  // would stand between two patches of one surface (a cup's rim) and keep them apart.
  const std::vector<int> to = planar_neighbour(g.patches, g.edges);
  for (int i : above) label[i] = g.label_of[to[g.patch_of[label[i]]]];
  g = patch_graph();
  // Objects: patches joined across convex edges.
  const std::vector<int> segment = convex_segments(g.patches, g.edges, p.convexity);
  for (int i : above) label[i] = segment[g.patch_of[label[i]]];
  // e. Insides seen through a rim's opening join the segment of their rim: each segment's top
  // (its noise: the largest gap between grid neighbours of one surface, at its mean depth)
  // and, for every two that neighbour on the grid, where they join and where one hides the
  // other (neighbours too far apart in depth to join, the farther one hidden).
  {
    std::unordered_map<int, int> index;  // segment label: 0, 1, ...
    std::vector<int> label_of;
    for (int i : above)
      if (index.try_emplace(label[i], static_cast<int>(label_of.size())).second) label_of.push_back(label[i]);
    const int n = static_cast<int>(label_of.size());
    std::vector<std::vector<float>> heights(n);
    std::vector<double> depth(n, 0);
    for (int i : above) {
      const int k = index[label[i]];
      heights[k].push_back(w.heights[i]);
      depth[k] += xyz[3 * i + 2];
    }
    std::vector<SegmentTop> tops(n);
    for (int k = 0; k < n; ++k) {
      const double z = depth[k] / static_cast<double>(heights[k].size());
      tops[k] = {percentiles(heights[k], p.convexity.top_percentile, p.convexity.top_percentile).second, w.tol.at(static_cast<float>(z))};
    }
    std::map<std::pair<int, int>, SegmentContact> contact;
    for (int i : above)
      for_each_neighbour(w, i, [&](int j) {
        int a = index[label[i]], b = index[label[j]];
        if (a == b) return;
        int ia = i, ib = j;
        if (a > b) std::swap(a, b), std::swap(ia, ib);
        auto& c = contact[{a, b}];
        c.a = a, c.b = b;
        if (joined(i, j)) {
          ++c.border;
          c.smooth += !crease[i] && !crease[j];
        } else {
          (xyz[3 * ia + 2] > xyz[3 * ib + 2] ? c.a_hidden : c.b_hidden) += 1;
        }
      });
    std::vector<SegmentContact> contacts;
    for (const auto& [key, c] : contact) contacts.push_back(c);
    const std::vector<int> joined_to = join_insides(tops, contacts, p.convexity);
    for (int i : above) label[i] = label_of[joined_to[index[label[i]]]];
  }
  // f. Segments too small for an object join the neighbour they share the longest border with.
  std::unordered_map<int, int> size;
  for (int i : above) ++size[label[i]];
  std::unordered_map<uint64_t, int> border;  // small segment << 32 | neighbour
  for (int i : above)
    for_each_neighbour(w, i, [&](int j) {
      if (label[i] == label[j] || !joined(i, j)) return;
      for (auto [a, b] : {std::pair{label[i], label[j]}, std::pair{label[j], label[i]}})
        if (size[a] < w.min_points) ++border[(uint64_t(uint32_t(a)) << 32) | uint32_t(b)];
    });
  std::unordered_map<int, std::pair<int, int>> best;  // small segment: (border, neighbour)
  for (const auto& [key, count] : border) {
    const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
    auto& e = best[a];
    if (count > e.first || (count == e.first && b < e.second)) e = {count, b};
  }
  // Follow chains of small components to one that is large enough (or the end of the chain).
  auto target = [&](int a) {
    for (int hops = 0; hops < 64 && size[a] < w.min_points; ++hops) {
      const auto it = best.find(a);
      if (it == best.end() || it->second.second == a) break;
      a = it->second.second;
    }
    return a;
  };
  std::unordered_map<int, int> final_label;
  for (const auto& [a, n] : size) final_label[a] = n < w.min_points ? target(a) : a;
  // The components as the later stages take them: each its own group, its colour class the
  // class of its mean colour (for the name measurement gives it).
  std::unordered_map<int, int> index;
  w.comps.clear();
  for (int i : above) {
    const int l = final_label[label[i]];
    auto [it, fresh] = index.try_emplace(l, static_cast<int>(w.comps.size()));
    if (fresh) w.comps.push_back({0, {}});
    w.comps[it->second].pixels.push_back(i);
  }
  for (int i : above) w.comp_index[i] = index[final_label[label[i]]];
  w.big.clear();
  w.box.assign(w.comps.size(), {});
  for (int k = 0; k < static_cast<int>(w.comps.size()); ++k) {
    auto& comp = w.comps[k];
    std::array<double, 3> rgb{0, 0, 0};
    std::array<float, 6> b{1e9f, 1e9f, 1e9f, -1e9f, -1e9f, -1e9f};
    for (int i : comp.pixels) {
      for (int a = 0; a < 3; ++a) {
        rgb[a] += w.frame.rgb[3 * i + a];
        b[a] = std::min(b[a], xyz[3 * i + a]);
        b[3 + a] = std::max(b[3 + a], xyz[3 * i + a]);
      }
    }
    const double m = static_cast<double>(comp.pixels.size());
    const auto hsv = rgb_to_hsv(rgb[0] / m, rgb[1] / m, rgb[2] / m);
    comp.cls = colour_class(hsv[0], hsv[1], hsv[2], w.params);
    w.box[k] = b;
    w.big.push_back(k);
  }
  w.merge = UnionFind(w.comps.size());
}

}  // namespace onlooker::vision::segment_stages
