// Per-frame segmentation on the organized grid: crop, plane (plane.cpp), HSV colour
// classes, connected components per colour with a 3-D distance test between grid
// neighbours (the organized counterpart of Euclidean cluster extraction: O(pixels), no
// kd-tree), merging of same-colour fragments split by occlusion, hand removal, attributes.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <tuple>
#include <unordered_map>
#include <stdexcept>

#include "onlooker/vision/scale.hpp"
#include "onlooker/vision/segment.hpp"

namespace onlooker::vision {

const std::vector<std::string>& colour_names() {
  static const std::vector<std::string> names = {"red",    "orange", "yellow", "green",
                                                 "cyan",   "blue",   "purple", "magenta",
                                                 "white",  "grey",   "black"};
  return names;
}

std::array<double, 3> rgb_to_hsv(double r, double g, double b) {
  r /= 255.0, g /= 255.0, b /= 255.0;
  const double mx = std::max({r, g, b}), mn = std::min({r, g, b});
  const double delta = mx - mn;
  double h = 0;
  if (delta > 1e-12) {
    if (mx == r) h = 60.0 * std::fmod((g - b) / delta, 6.0);
    else if (mx == g) h = 60.0 * ((b - r) / delta + 2.0);
    else h = 60.0 * ((r - g) / delta + 4.0);
    if (h < 0) h += 360.0;
  }
  const double s = mx > 1e-12 ? delta / mx : 0.0;
  return {h, s, mx};
}

int colour_class(double hue, double sat, double val, const SegmentParams& params) {
  if (val < params.min_value) return 10;                 // black
  if (sat < params.min_saturation) return val > 0.75 ? 8 : (val > 0.35 ? 9 : 10);
  // Non-overlapping hue ranges (degrees), boundaries between the usual named colours.
  static const double upper[] = {15, 42, 70, 165, 195, 255, 290, 345};
  for (int k = 0; k < 8; ++k)
    if (hue < upper[k]) return k;
  return 0;  // 345..360 is red again
}

void plane_axes(const Plane& plane, Vec3& u, Vec3& v) {
  const Vec3 n = plane.normal;
  u = {1 - n.x * n.x, -n.x * n.y, -n.x * n.z};
  double ul = std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
  if (ul < 1e-6) u = {-n.y * n.x, 1 - n.y * n.y, -n.y * n.z}, ul = std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
  u = {u.x / ul, u.y / ul, u.z / ul};
  v = {n.y * u.z - n.z * u.y, n.z * u.x - n.x * u.z, n.x * u.y - n.y * u.x};
}

void merge_objects(Object& a, const Object& b, const Plane& plane) {
  const double wa = a.points, wb = b.points, w = std::max(1.0, wa + wb);
  auto mix = [&](double x, double y) { return (wa * x + wb * y) / w; };
  a.centroid = {mix(a.centroid.x, b.centroid.x), mix(a.centroid.y, b.centroid.y), mix(a.centroid.z, b.centroid.z)};
  a.bbox_min = {std::min(a.bbox_min.x, b.bbox_min.x), std::min(a.bbox_min.y, b.bbox_min.y),
                std::min(a.bbox_min.z, b.bbox_min.z)};
  a.bbox_max = {std::max(a.bbox_max.x, b.bbox_max.x), std::max(a.bbox_max.y, b.bbox_max.y),
                std::max(a.bbox_max.z, b.bbox_max.z)};
  for (int c = 0; c < 3; ++c) a.mean_rgb[c] = mix(a.mean_rgb[c], b.mean_rgb[c]);
  a.mean_hsv = rgb_to_hsv(a.mean_rgb[0], a.mean_rgb[1], a.mean_rgb[2]);
  a.bottom = std::min(a.bottom, b.bottom);
  a.top = std::max(a.top, b.top);
  a.plane_box = {std::min(a.plane_box[0], b.plane_box[0]), std::max(a.plane_box[1], b.plane_box[1]),
                 std::min(a.plane_box[2], b.plane_box[2]), std::max(a.plane_box[3], b.plane_box[3])};
  a.plane_u = 0.5 * (a.plane_box[0] + a.plane_box[1]);
  a.plane_v = 0.5 * (a.plane_box[2] + a.plane_box[3]);
  a.extent = std::max(a.plane_box[1] - a.plane_box[0], a.plane_box[3] - a.plane_box[2]);
  Vec3 u, v;
  plane_axes(plane, u, v);
  const Vec3 n = plane.normal;
  a.foot = {a.plane_u * u.x + a.plane_v * v.x - plane.d * n.x, a.plane_u * u.y + a.plane_v * v.y - plane.d * n.y,
            a.plane_u * u.z + a.plane_v * v.z - plane.d * n.z};
  a.points += b.points;
  a.pixel_box = {std::min(a.pixel_box[0], b.pixel_box[0]), std::min(a.pixel_box[1], b.pixel_box[1]),
                 std::max(a.pixel_box[2], b.pixel_box[2]), std::max(a.pixel_box[3], b.pixel_box[3])};
  if (!a.xyz.empty() && !b.xyz.empty()) a.xyz.insert(a.xyz.end(), b.xyz.begin(), b.xyz.end());
}

namespace {

constexpr int kFirstAchromatic = 8;  // white, grey, black in colour_names()

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
};

float dist2(const float* a, const float* b) {
  const float dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}

// Two percentiles q_lo <= q_hi of one vector (the value at rank q (n-1), rounded), the
// second found only among the values above the first, where nth_element leaves them.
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

// One connected component while it is being measured.
struct Component {
  int cls = 0;
  std::vector<int> pixels;
};

// Smallest 3-D distance between two point sets, on at most ~150 points of each.
double min_distance(const Frame& f, const std::vector<int>& a, const std::vector<int>& b) {
  const size_t sa = std::max<size_t>(1, a.size() / 150), sb = std::max<size_t>(1, b.size() / 150);
  float best = std::numeric_limits<float>::infinity();
  for (size_t i = 0; i < a.size(); i += sa)
    for (size_t j = 0; j < b.size(); j += sb)
      best = std::min(best, dist2(&f.xyz[3 * a[i]], &f.xyz[3 * b[j]]));
  return std::sqrt(best);
}

// Cuts off what rises narrow above an object's wide part: the tip of a pole above a disk
// threaded on it, when pole and disk fall in one colour class (a wooden pole and an orange
// disk), would make the disk as tall as the pole. The points are sliced by height (each
// slice as thick as the height noise and a pixel at the object's depth allow, at least 2
// mm); the object's top is the highest slice at least `fixture_max_width` wide. Only a
// narrow part at least --min-height tall over a wide part at least as tall is cut: the cap
// of a sphere narrows over a millimetre or two, a lone pole has no wide part.
template <class U, class V>
void cut_narrow_top(std::vector<int>& px, const float* heights, const U& pu, const V& pv, const float* xyz,
                    const SegmentParams& params) {
  if (px.size() < 8) return;
  std::vector<float> zs;
  zs.reserve(px.size());
  float h_lo = std::numeric_limits<float>::infinity(), h_hi = -h_lo;
  for (int i : px) {
    zs.push_back(xyz[3 * i + 2]);
    h_lo = std::min(h_lo, heights[i]);
    h_hi = std::max(h_hi, heights[i]);
  }
  std::nth_element(zs.begin(), zs.begin() + zs.size() / 2, zs.end());
  const double z = zs[zs.size() / 2];
  const double slice = std::max({0.002, params.focal_px > 0 ? z / params.focal_px : 0.0, 2 * params.noise_k * z * z});
  const int bins = static_cast<int>((h_hi - h_lo) / slice) + 1;
  if (bins < 3) return;
  std::vector<std::array<double, 4>> box(bins, {1e9, -1e9, 1e9, -1e9});
  std::vector<int> count(bins, 0);
  auto bin_of = [&](int i) { return std::min(bins - 1, static_cast<int>((heights[i] - h_lo) / slice)); };
  for (int i : px) {
    const int b = bin_of(i);
    const float* p = &xyz[3 * i];
    const double u = pu(p), v = pv(p);
    auto& bx = box[b];
    bx = {std::min(bx[0], u), std::max(bx[1], u), std::min(bx[2], v), std::max(bx[3], v)};
    ++count[b];
  }
  int top = -1;  // the highest wide slice
  for (int b = bins - 1; b >= 0 && top < 0; --b)
    if (count[b] >= 3 && std::max(box[b][1] - box[b][0], box[b][3] - box[b][2]) >= params.fixture_max_width) top = b;
  if (top < 0) return;
  const double wide_height = (top + 1) * slice, narrow_height = (bins - 1 - top) * slice;
  if (narrow_height < params.min_height || wide_height < params.min_height) return;
  px.erase(std::remove_if(px.begin(), px.end(), [&](int i) { return bin_of(i) > top; }), px.end());
}

}  // namespace

size_t pass_through(const Frame& frame, const SegmentParams& params, std::vector<uint8_t>& mask) {
  const size_t n = frame.size();
  const float* xyz = frame.xyz.data();
  // Farther off the optical axis than this no camera sees: coordinates such as 1e30 are
  // sensor garbage, not points.
  const double lateral = 10 * params.max_depth;
  mask.resize(n);
  size_t valid = 0;
  // Without a manual box, branch-free: every comparison with NaN or infinity is false, so
  // the range tests also drop non-finite coordinates. The bounds as the nearest floats
  // inside them compare a float exactly as the double bounds do.
  auto at_least = [](double t) {
    float f = static_cast<float>(t);
    return static_cast<double>(f) < t ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
  };
  auto at_most = [](double t) {
    float f = static_cast<float>(t);
    return static_cast<double>(f) > t ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
  };
  const float z0 = at_least(params.min_depth), z1 = at_most(params.max_depth), side = at_most(lateral);
  const bool box = params.crop_x || params.crop_y || params.crop_z;
  for (size_t i = 0; i < n; ++i) {
    const float x = xyz[3 * i], y = xyz[3 * i + 1], z = xyz[3 * i + 2];
    bool ok = (z >= z0) & (z <= z1) & (std::abs(x) <= side) & (std::abs(y) <= side);
    if (box && ok) {
      if (params.crop_x && (x < (*params.crop_x)[0] || x > (*params.crop_x)[1])) ok = false;
      if (params.crop_y && (y < (*params.crop_y)[0] || y > (*params.crop_y)[1])) ok = false;
      if (params.crop_z && (z < (*params.crop_z)[0] || z > (*params.crop_z)[1])) ok = false;
    }
    mask[i] = ok;
    valid += ok;
  }
  if (valid == 0) {
    size_t finite = 0;
    for (size_t i = 0; i < n; ++i)
      finite += std::isfinite(xyz[3 * i]) && std::isfinite(xyz[3 * i + 1]) &&
                std::isfinite(xyz[3 * i + 2]);
    throw UnusableFrame(
        FrameProblem::NoValidPoints,
        frame.name + ": no valid points (" +
            (finite == 0
                 ? "all " + std::to_string(n) + " are NaN"
                 : std::to_string(finite) + " finite, none at a depth of " +
                       std::to_string(params.min_depth) + ".." + std::to_string(params.max_depth) +
                       " m within 10 times that off the axis and the crop") +
            ")");
  }
  return valid;
}

Plane table_plane(const Frame& frame, const std::vector<uint8_t>& mask, const SegmentParams& params,
                  const Plane* prior, size_t* inliers) {
  const float* xyz = frame.xyz.data();
  // Keep the previous plane while it still explains the table.
  const int stride = std::max(1, params.plane_stride);
  auto sample_fit = [&](const Plane& p) {
    size_t total = 0, in = 0;
    for (uint32_t r = 0; r < frame.height; r += stride)
      for (uint32_t c = 0; c < frame.width; c += stride) {
        const size_t i = static_cast<size_t>(r) * frame.width + c;
        if (!mask[i]) continue;
        ++total;
        if (std::abs(p.height(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2])) < params.plane_distance)
          ++in;
      }
    return std::pair<size_t, size_t>{in, total};
  };
  size_t found = 0;
  std::optional<Plane> plane;
  if (prior) {
    auto [in, total] = sample_fit(*prior);
    if (total > 0 && in >= (params.min_plane_fraction + 0.1) * total) {
      plane = *prior;
      found = in;
    }
  }
  if (!plane) plane = fit_plane(frame, mask, params, &found);
  if (!plane)
    throw UnusableFrame(FrameProblem::NoPlane,
                        frame.name + ": no plane found (RANSAC found no plane holding " +
                            std::to_string(static_cast<int>(params.min_plane_fraction * 100)) +
                            "% of the points; is the table in view? see --plane-distance)");
  if (inliers) *inliers = found;
  return *plane;
}

Segmentation segment_frame(const Frame& frame, const SegmentParams& params, const Plane* prior) {
  std::vector<uint8_t> mask;
  Segmentation base;
  base.valid_points = pass_through(frame, params, mask);
  base.plane = table_plane(frame, mask, params, prior, &base.plane_inliers);
  return segment_on_plane(frame, params, mask, std::move(base));
}

Segmentation segment_on_plane(const Frame& frame, const SegmentParams& params, const std::vector<uint8_t>& mask,
                              Segmentation base) {
  const size_t n = frame.size();
  const float* xyz = frame.xyz.data();
  Segmentation out = std::move(base);
  const int stride = std::max(1, params.plane_stride);
  const Plane* plane = &out.plane;
  const Vec3 nrm = plane->normal;

  Vec3 u, v;
  plane_axes(*plane, u, v);
  auto pu = [&](const float* p) { return u.x * p[0] + u.y * p[1] + u.z * p[2]; };
  auto pv = [&](const float* p) { return v.x * p[0] + v.y * p[1] + v.z * p[2]; };

  // 3. Work area: the table's footprint on its own plane, from the sampled inliers.
  double fu0 = -1e9, fu1 = 1e9, fv0 = -1e9, fv1 = 1e9;
  {
    std::vector<float> us, vs;
    for (uint32_t r = 0; r < frame.height; r += stride)
      for (uint32_t c = 0; c < frame.width; c += stride) {
        const size_t i = static_cast<size_t>(r) * frame.width + c;
        if (!mask[i]) continue;
        const float* p = &xyz[3 * i];
        if (std::abs(plane->height(p[0], p[1], p[2])) >= params.plane_distance) continue;
        us.push_back(static_cast<float>(pu(p)));
        vs.push_back(static_cast<float>(pv(p)));
      }
    if (params.auto_work_area && us.size() > 20) {
      const auto [u_lo, u_hi] = percentiles(us, 0.005, 0.995);
      const auto [v_lo, v_hi] = percentiles(vs, 0.005, 0.995);
      fu0 = u_lo - params.work_area_margin;
      fu1 = u_hi + params.work_area_margin;
      fv0 = v_lo - params.work_area_margin;
      fv1 = v_hi + params.work_area_margin;
    }
    out.footprint = {fu0, fu1, fv0, fv1};
  }

  // 4. Colour class of every point above the table (-1: none). `above` lists those pixels
  // in row-major order: every later pass over the image visits only them. Per-pixel arrays
  // that are read only at those pixels (heights, component of a pixel, union-find parents)
  // are scratch kept by the thread and never cleared: a 640x480 frame would otherwise clear
  // megabytes it never reads.
  std::vector<int8_t> cls(n, -1);
  thread_local std::vector<float> heights_scratch;
  thread_local std::vector<int> comp_index_scratch, parent_scratch, comp_of_scratch;
  for (auto* v : {&comp_index_scratch, &parent_scratch, &comp_of_scratch})
    if (v->size() < n) v->resize(n);
  if (heights_scratch.size() < n) heights_scratch.resize(n);
  float* heights = heights_scratch.data();
  std::vector<int> above;
  // With a noise model a point is above the table from 3 sigma of its depth (0.13% of the
  // table's points, one-sided), never below --min-height.
  const double noise3 = 3 * params.noise_k;
  for (size_t i = 0; i < n; ++i) {
    if (!mask[i]) continue;
    const float* p = &xyz[3 * i];
    const double h = plane->height(p[0], p[1], p[2]);
    if (h < params.min_height || h > params.max_height) continue;
    if (noise3 > 0 && h < noise3 * p[2] * p[2]) continue;
    const auto hsv = rgb_to_hsv(frame.rgb[3 * i], frame.rgb[3 * i + 1], frame.rgb[3 * i + 2]);
    cls[i] = static_cast<int8_t>(colour_class(hsv[0], hsv[1], hsv[2], params));
    heights[i] = static_cast<float>(h);
    above.push_back(static_cast<int>(i));
  }

  // 5. Connected components per colour: grid neighbours (and neighbours two pixels away,
  // which bridges single missing returns) closer than the cluster tolerance in 3-D, of one
  // colour and one layer (see 5b).
  // The largest gap between neighbours of one object. With a camera scale it grows with
  // depth: 2.5 pixel widths (one grid step on a surface turned up to 66 degrees from the
  // view, two steps up to 37 degrees) plus 4 sigma of the depth noise (the difference of two
  // noisy depths, 2.8 sigma, with margin); never below --cluster-tolerance.
  const float tol_min = static_cast<float>(params.cluster_tolerance);
  const float tol_pixel = params.focal_px > 0 ? static_cast<float>(2.5 / params.focal_px) : 0.f;
  const float tol_noise = static_cast<float>(4 * params.noise_k);
  auto tol_at = [&](float z) { return std::max(tol_min, tol_pixel * z + tol_noise * z * z); };
  auto tol2_at = [&](const float* p, const float* q) {
    const float t = tol_at(std::max(p[2], q[2]));
    return t * t;
  };
  const int W = static_cast<int>(frame.width), H = static_cast<int>(frame.height);
  std::vector<uint8_t> layer(n, 0);
  // Of a pixel in layer 1: the level of the surface it stands on (read only there).
  thread_local std::vector<float> layer_base_scratch;
  if (layer_base_scratch.size() < n) layer_base_scratch.resize(n);
  float* layer_base = layer_base_scratch.data();
  int* comp_index = comp_index_scratch.data();  // component of every pixel of `above`
  std::vector<Component> comps;
  auto find_components = [&] {
    // Union-find over the pixels of `above` (the others are never joined), the root of a
    // set its smallest pixel.
    int* parent = parent_scratch.data();
    auto find = [parent](int x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for (int i : above) parent[i] = i;
    static const int offsets[][2] = {{1, 0}, {0, 1}, {1, 1}, {-1, 1}, {2, 0}, {0, 2}};
    const int steps[6] = {1, W, W + 1, W - 1, 2, 2 * W};  // the same neighbours as indices
    for (int i : above) {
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
        if (dist2(&xyz[3 * i], &xyz[3 * j]) < tol2_at(&xyz[3 * i], &xyz[3 * j])) {
          if (ri < 0) ri = find(i);
          const int rj = find(j);
          if (ri != rj) {
            parent[std::max(ri, rj)] = std::min(ri, rj);
            ri = std::min(ri, rj);
          }
        }
      }
    }
    int* comp_of = comp_of_scratch.data();
    for (int i : above) comp_of[i] = -1;
    comps.clear();
    for (int i : above) {
      const int root = find(i);
      if (comp_of[root] < 0) {
        comp_of[root] = static_cast<int>(comps.size());
        comps.push_back({cls[i], {}});
      }
      comp_index[i] = comp_of[root];
      comps[comp_of[root]].pixels.push_back(i);
    }
  };
  find_components();

  // 6. Merge fragments of one colour (and layer) that occlusion split in the image but
  // touch in 3-D.
  // 0: not derived from a camera scale (segment_frame called alone): today's fixed 40.
  const int min_points = params.min_points > 0 ? params.min_points : 40;
  const int min_fragment = std::max(5, min_points / 4);
  std::vector<int> big;
  std::vector<std::array<float, 6>> box;
  UnionFind merge(0);
  auto merge_fragments = [&] {
    big.clear();
    for (int k = 0; k < static_cast<int>(comps.size()); ++k)
      if (static_cast<int>(comps[k].pixels.size()) >= min_fragment) big.push_back(k);
    if (big.size() > 4 * static_cast<size_t>(params.max_objects) + 64)
      throw UnusableFrame(FrameProblem::TooManyClusters,
                          frame.name + ": " + std::to_string(big.size()) +
                              " clusters above the table, more than makes sense for a game "
                              "(see --max-objects, --min-points, --cluster-tolerance)");
    box.assign(comps.size(), {});
    for (int k : big) {
      std::array<float, 6> b{1e9f, 1e9f, 1e9f, -1e9f, -1e9f, -1e9f};
      for (int i : comps[k].pixels)
        for (int a = 0; a < 3; ++a) {
          b[a] = std::min(b[a], xyz[3 * i + a]);
          b[3 + a] = std::max(b[3 + a], xyz[3 * i + a]);
        }
      box[k] = b;
    }
    merge = UnionFind(comps.size());
    for (size_t x = 0; x < big.size(); ++x)
      for (size_t y = x + 1; y < big.size(); ++y) {
        const int a = big[x], b = big[y];
        if (comps[a].cls != comps[b].cls) continue;
        if (layer[comps[a].pixels.front()] != layer[comps[b].pixels.front()]) continue;
        // The tolerance at the nearer fragment's far side.
        const float tol = tol_at(std::min(box[a][5], box[b][5]));
        bool overlap = true;
        for (int d = 0; d < 3; ++d)
          if (box[a][d] > box[b][3 + d] + tol || box[b][d] > box[a][3 + d] + tol) overlap = false;
        if (!overlap) continue;
        if (min_distance(frame, comps[a].pixels, comps[b].pixels) < 1.5 * tol) merge.unite(a, b);
      }
  };
  merge_fragments();

  // 6b. Board surfaces: a board-sized group whose points mostly lie at one height is (part
  // of) a surface; whatever of it rises more than --min-height above that level stands on
  // it in the same colour (a knight on a dark square) and is put in a layer of its own,
  // then the components are found again.
  {
    std::vector<std::vector<int>> members(comps.size());
    for (int k : big) members[merge.find(k)].push_back(k);
    bool layered = false;
    for (int g : big) {
      if (members[g].empty()) continue;
      size_t count = 0;
      std::vector<float> us, vs;
      for (int k : members[g]) {
        count += comps[k].pixels.size();
        for (size_t q = 0; q < comps[k].pixels.size(); q += 4) {
          us.push_back(static_cast<float>(pu(&xyz[3 * comps[k].pixels[q]])));
          vs.push_back(static_cast<float>(pv(&xyz[3 * comps[k].pixels[q]])));
        }
      }
      if (static_cast<int>(count) < min_points * 4) continue;
      const auto [u_lo, u_hi] = percentiles(us, 0.02, 0.98);
      const auto [v_lo, v_hi] = percentiles(vs, 0.02, 0.98);
      const double extent = std::max(u_hi - u_lo, v_hi - v_lo);
      if (extent <= params.surface_min_extent) continue;
      std::unordered_map<int, int> bins;  // 2 mm height bins
      for (int k : members[g])
        for (int i : comps[k].pixels) ++bins[static_cast<int>(std::floor(heights[i] / 0.002f))];
      int mode = 0, best = -1;
      for (const auto& [b, c] : bins)
        if (c > best || (c == best && b < mode)) mode = b, best = c;
      const float level = (mode + 1) * 0.002f;  // upper edge of the most common bin
      size_t flat = 0, high = 0;
      for (int k : members[g])
        for (int i : comps[k].pixels) {
          flat += heights[i] <= level + 0.004f;
          high += heights[i] > level + params.min_height;
        }
      if (flat * 2 < count || high == 0) continue;
      for (int k : members[g])
        for (int i : comps[k].pixels)
          if (heights[i] > level + params.min_height) layer[i] = 1, layered = true, layer_base[i] = level;
    }
    if (layered) {
      find_components();
      merge_fragments();
    }
  }
  // Border lengths between the groups of one colour found so far: the grid neighbours
  // (closer than the tolerance) across each pair. A textured object splits into interleaved
  // groups of several colours with long borders; pieces of different colours touch along a
  // short edge only. The same counts tell which clusters touch the hand.
  std::vector<int> root_of(comps.size(), -1);
  std::vector<size_t> group_size(comps.size(), 0);
  std::vector<std::array<float, 6>> group_box(comps.size(), {1e9f, 1e9f, 1e9f, -1e9f, -1e9f, -1e9f});
  for (int k : big) {
    root_of[k] = merge.find(k);
    group_size[root_of[k]] += comps[k].pixels.size();
    for (int d = 0; d < 3; ++d) {
      group_box[root_of[k]][d] = std::min(group_box[root_of[k]][d], box[k][d]);
      group_box[root_of[k]][3 + d] = std::max(group_box[root_of[k]][3 + d], box[k][3 + d]);
    }
  }
  std::unordered_map<uint64_t, int> border;
  for (int i : above) {
    const int r = i / W, c = i - r * W;
    const int ra = root_of[comp_index[i]];
    if (ra < 0) continue;
    for (int k = 0; k < 2; ++k) {
      const int cc = c + (k == 0), rr = r + (k == 1);
      if (cc >= W || rr >= H) continue;
      const int j = rr * W + cc;
      if (cls[j] < 0 || cls[j] == cls[i]) continue;
      const int rb = root_of[comp_index[j]];
      if (rb < 0 || rb == ra || dist2(&xyz[3 * i], &xyz[3 * j]) >= tol2_at(&xyz[3 * i], &xyz[3 * j])) continue;
      ++border[(uint64_t(std::min(ra, rb)) << 32) | uint64_t(std::max(ra, rb))];
    }
  }
  // The hand and arm, before any merging across colours (fingers gripping a disk border it
  // closely): a large or floating group at the image border reaches in from outside the view, a large
  // skin-coloured group is a hand wherever it is, and a skin-coloured group touching either
  // (a palm beyond a sleeve, the fingers) is the hand too.
  std::vector<char> hand_group(comps.size(), 0);
  if (params.remove_hand) {
    std::vector<std::array<int, 4>> pixel_box(comps.size(), {W, H, -1, -1});
    std::vector<std::array<double, 3>> rgb_sum(comps.size(), {0, 0, 0});
    std::vector<size_t> raised(comps.size(), 0);  // points higher than a board surface
    for (int k : big)
      for (int i : comps[k].pixels) {
        auto& pb = pixel_box[root_of[k]];
        const int r = i / W, c = i % W;
        pb = {std::min(pb[0], c), std::min(pb[1], r), std::max(pb[2], c), std::max(pb[3], r)};
        for (int ch = 0; ch < 3; ++ch) rgb_sum[root_of[k]][ch] += frame.rgb[3 * i + ch];
        raised[root_of[k]] += heights[i] > params.surface_max_height;
      }
    auto skin = [&](int g) {
      const double n = std::max<size_t>(1, group_size[g]);
      const auto hsv = rgb_to_hsv(rgb_sum[g][0] / n, rgb_sum[g][1] / n, rgb_sum[g][2] / n);
      return hsv[0] >= 5 && hsv[0] <= 45 && hsv[1] >= 0.15 && hsv[1] <= 0.6 && hsv[2] >= 0.35;
    };
    // hand_min_points is meant for a 640x480 Kinect (525 px) a metre away: another camera
    // sees the same arm in (focal / depth)^2 / 525^2 as many points; without a camera
    // scale, in proportion to the image's pixels.
    const double pixel_scale =
        params.focal_px > 0 && params.table_depth > 0
            ? (525.0 * 525.0) / ((params.focal_px / params.table_depth) * (params.focal_px / params.table_depth))
            : (640.0 * 480.0) / std::max<double>(1, static_cast<double>(W) * H);
    const int m = params.border_margin;
    for (int k : big) {
      const int g = root_of[k];
      if (g != k) continue;
      const auto& pb = pixel_box[g];
      const bool at_border = pb[0] < m || pb[1] < m || pb[2] >= W - m || pb[3] >= H - m;
      const auto& b = group_box[g];
      const double diag = std::sqrt((b[3] - b[0]) * (b[3] - b[0]) + (b[4] - b[1]) * (b[4] - b[1]) +
                                    (b[5] - b[2]) * (b[5] - b[2]));
      // At the border, also anything that floats: pieces stand on the table or board.
      const bool afloat = raised[g] * 10 >= group_size[g] * 9;
      const bool large = group_size[g] * pixel_scale >= params.hand_min_points || diag >= params.hand_min_extent;
      if (at_border && afloat) {
        hand_group[g] = 1;
        continue;
      }
      // Wooden squares or a wooden board are skin-coloured too, but flat; and a board that a
      // near camera sees cut by the image border is flat, where an arm rises to its shoulder.
      const bool flat = raised[g] * 10 < group_size[g];
      hand_group[g] = large && !flat && (at_border || skin(g));
    }
    for (bool changed = true; changed;) {
      changed = false;
      for (const auto& [key, count] : border) {
        if (count < 3) continue;
        const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
        for (auto [x, y] : {std::pair{a, b}, std::pair{b, a}})
          if (hand_group[x] && !hand_group[y] && skin(y)) hand_group[y] = 1, changed = true;
      }
    }
  }
  // Height span (10th..90th percentile above the plane) of every group: texture mixes
  // colours at the same heights, a stack puts one colour above the other.
  std::vector<std::array<float, 2>> span(comps.size(), {0.f, 0.f});
  if (params.mixed_colour_border > 0) {
    std::vector<std::vector<float>> hs(comps.size());
    for (int k : big)
      for (size_t q = 0; q < comps[k].pixels.size(); q += 2) hs[root_of[k]].push_back(heights[comps[k].pixels[q]]);
    for (size_t g = 0; g < comps.size(); ++g)
      if (!hs[g].empty()) {
        const auto [lo, hi] = percentiles(hs[g], 0.1, 0.9);
        span[g] = {static_cast<float>(lo), static_cast<float>(hi)};
      }
  }
  if (params.mixed_colour_border > 0)
    for (const auto& [key, count] : border) {
      const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
      if (hand_group[a] || hand_group[b]) continue;
      if (count < params.mixed_colour_border * std::min(group_size[a], group_size[b])) continue;
      const float shared = std::min(span[a][1], span[b][1]) - std::max(span[a][0], span[b][0]);
      const float smaller = std::max(0.001f, std::min(span[a][1] - span[a][0], span[b][1] - span[b][0]));
      if (shared < 0.5f * smaller) continue;  // one above the other: a disk's rim under another
      // A grey pole through a coloured disk borders it all round too: texture mixes hues,
      // so an achromatic group is never merged into a chromatic one.
      if ((comps[a].cls >= kFirstAchromatic) != (comps[b].cls >= kFirstAchromatic)) continue;
      // Never into something board-sized: pegs in a board's holes border it all round.
      bool too_big = false;
      for (int d = 0; d < 3; ++d)
        too_big |= std::max(group_box[a][3 + d], group_box[b][3 + d]) - std::min(group_box[a][d], group_box[b][d]) >
                   1.5 * params.surface_min_extent;
      if (!too_big) merge.unite(a, b);
    }
  std::vector<std::vector<int>> groups(comps.size());
  for (int k : big) groups[merge.find(k)].push_back(k);

  // 7. Objects and their attributes.
  std::vector<Object> found;
  std::vector<char> hand;
  for (int root : big) {
    if (groups[root].empty()) continue;
    std::vector<int> px;
    for (int k : groups[root]) px.insert(px.end(), comps[k].pixels.begin(), comps[k].pixels.end());
    if (static_cast<int>(px.size()) < min_points) continue;
    if (params.fixture_max_width > 0) cut_narrow_top(px, heights, pu, pv, xyz, params);
    std::sort(px.begin(), px.end());
    Object o;
    int largest = groups[root].front();
    for (int k : groups[root])
      if (comps[k].pixels.size() > comps[largest].pixels.size()) largest = k;
    o.colour_class = comps[largest].cls;
    o.points = static_cast<int>(px.size());
    o.pixel_box = {W, H, -1, -1};
    double sx = 0, sy = 0, sz = 0, sr = 0, sg = 0, sb = 0;
    o.bbox_min = {1e9, 1e9, 1e9};
    o.bbox_max = {-1e9, -1e9, -1e9};
    std::vector<float> hs, us, vs;
    hs.reserve(px.size());
    o.xyz.reserve(3 * px.size());
    for (int i : px) {
      const float* p = &xyz[3 * i];
      sx += p[0], sy += p[1], sz += p[2];
      sr += frame.rgb[3 * i], sg += frame.rgb[3 * i + 1], sb += frame.rgb[3 * i + 2];
      o.bbox_min = {std::min(o.bbox_min.x, double(p[0])), std::min(o.bbox_min.y, double(p[1])),
                    std::min(o.bbox_min.z, double(p[2]))};
      o.bbox_max = {std::max(o.bbox_max.x, double(p[0])), std::max(o.bbox_max.y, double(p[1])),
                    std::max(o.bbox_max.z, double(p[2]))};
      hs.push_back(heights[i]);
      us.push_back(static_cast<float>(pu(p)));
      vs.push_back(static_cast<float>(pv(p)));
      o.xyz.insert(o.xyz.end(), p, p + 3);
      const int r = i / W, c = i % W;
      o.pixel_box = {std::min(o.pixel_box[0], c), std::min(o.pixel_box[1], r),
                     std::max(o.pixel_box[2], c), std::max(o.pixel_box[3], r)};
    }
    const double m = static_cast<double>(px.size());
    o.centroid = {sx / m, sy / m, sz / m};
    o.mean_rgb = {sr / m, sg / m, sb / m};
    o.mean_hsv = rgb_to_hsv(o.mean_rgb[0], o.mean_rgb[1], o.mean_rgb[2]);
    o.colour = colour_names()[colour_class(o.mean_hsv[0], o.mean_hsv[1], o.mean_hsv[2], params)];
    std::tie(o.bottom, o.top) = percentiles(hs, 0.02, 0.98);
    // Cut off a surface of its colour (6b), it stands on that surface: its lowest
    // --min-height went with the surface, and its bottom is the surface's level (else a
    // knight on a square of its colour measures 8 mm short of one on another square).
    if (layer[px.front()] == 1) o.bottom = std::min<double>(o.bottom, layer_base[px.front()]);
    const auto [u0, u1] = percentiles(us, 0.02, 0.98);
    const auto [v0, v1] = percentiles(vs, 0.02, 0.98);
    o.plane_u = 0.5 * (u0 + u1);
    o.plane_v = 0.5 * (v0 + v1);
    o.extent = std::max(u1 - u0, v1 - v0);
    o.plane_box = {u0, u1, v0, v1};
    {
      // Foot hidden: in most columns, the first valid pixel below the object's lowest one
      // is more than 1 cm nearer the camera (another piece or the arm in front of it).
      const int c0 = o.pixel_box[0], cols = o.pixel_box[2] - c0 + 1;
      std::vector<int> low(cols, -1);
      for (int i : px) low[i % W - c0] = std::max(low[i % W - c0], i / W);
      int checked = 0, hidden = 0;
      auto range = [&](int i) {
        const float* p = &xyz[3 * i];
        return std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
      };
      for (int k = 0; k < cols; ++k) {
        if (low[k] < 0) continue;
        const int own = low[k] * W + c0 + k;
        for (int rr = low[k] + 1; rr <= std::min(H - 1, low[k] + 3); ++rr) {
          const int j = rr * W + c0 + k;
          if (!std::isfinite(xyz[3 * j + 2])) continue;
          ++checked;
          hidden += range(j) < range(own) - 0.01f;
          break;
        }
      }
      o.foot_hidden = checked >= 3 && hidden * 2 >= checked;
    }
    o.foot = {o.plane_u * u.x + o.plane_v * v.x - plane->d * nrm.x,
              o.plane_u * u.y + o.plane_v * v.y - plane->d * nrm.y,
              o.plane_u * u.z + o.plane_v * v.z - plane->d * nrm.z};
    hand.push_back(hand_group[root_of[root]]);
    found.push_back(std::move(o));
  }
  for (size_t i = 0; i < found.size(); ++i) {
    Object& o = found[i];
    if (hand[i]) {
      ++out.hand_clusters;
      continue;
    }
    // The work area applies to whole clusters, so an object over the table's edge stays
    // whole and an arm reaching over it still touches the image border above.
    if (o.plane_u < fu0 || o.plane_u > fu1 || o.plane_v < fv0 || o.plane_v > fv1) continue;
    if (o.extent > params.surface_min_extent && o.top < params.surface_max_height)
      o.kind = Object::Kind::Surface;
    out.objects.push_back(std::move(o));
  }
  const auto pieces = std::count_if(out.objects.begin(), out.objects.end(),
                                    [](const Object& o) { return o.kind == Object::Kind::Piece; });
  if (pieces > params.max_objects)
    throw UnusableFrame(FrameProblem::TooManyObjects,
                        frame.name + ": " + std::to_string(pieces) +
                            " objects on the table, more than --max-objects " +
                            std::to_string(params.max_objects));
  return out;
}

std::optional<Intrinsics> fit_intrinsics(const Frame& frame) {
  // Two independent line fits, u on x/z and v on y/z, over every 2nd pixel of every 2nd
  // row (a quarter of the points is plenty for four numbers).
  double su = 0, sa = 0, saa = 0, sau = 0, sv = 0, sb = 0, sbb = 0, sbv = 0;
  double m = 0;
  for (uint32_t r = 0; r < frame.height; r += 2)
    for (uint32_t c = 0; c < frame.width; c += 2) {
      const float* p = &frame.xyz[3 * (static_cast<size_t>(r) * frame.width + c)];
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !(p[2] > 0)) continue;
      const double a = p[0] / p[2], b = p[1] / p[2];
      su += c, sa += a, saa += a * a, sau += a * c;
      sv += r, sb += b, sbb += b * b, sbv += b * r;
      ++m;
    }
  if (m < 100) return std::nullopt;
  const double da = m * saa - sa * sa, db = m * sbb - sb * sb;
  if (!(da > 0) || !(db > 0)) return std::nullopt;
  Intrinsics k;
  k.width = frame.width;
  k.height = frame.height;
  k.fx = (m * sau - sa * su) / da;
  k.cx = (su - k.fx * sa) / m;
  k.fy = (m * sbv - sb * sv) / db;
  k.cy = (sv - k.fy * sb) / m;
  k.origin = "fitted to the points of " + frame.name;
  if (!(k.fx > 1) || !(k.fy > 1)) return std::nullopt;
  return k;
}

std::string CameraScale::text() const {
  char line[512];
  std::snprintf(line, sizeof line,
                "camera scale: focal length %.0f px (%s); table at %.2f m (view %.0f degrees off its normal): "
                "a pixel is %.1f mm there; depth noise sigma(z) = %.2e z^2 (%s): %.1f mm at the table",
                focal, focal_origin.c_str(), table_depth, std::acos(std::min(1.0, incidence)) * 180 / M_PI,
                1000 * pixel(table_depth), noise_k, noise_origin.c_str(), 1000 * sigma(table_depth));
  return line;
}

CameraScale measure_scale(const Frame& frame, const SegmentParams& params, const std::optional<Intrinsics>& camera,
                          double depth_noise) {
  CameraScale s;
  const std::optional<Intrinsics> k = camera ? camera : fit_intrinsics(frame);
  if (k) {
    s.focal = 0.5 * (k->fx + k->fy);
    s.focal_origin = camera ? "the recording's camera, " + k->origin : k->origin;
  }
  std::vector<uint8_t> mask;
  pass_through(frame, params, mask);
  const Plane plane = table_plane(frame, mask, params, nullptr);
  // Heights and depths of the sampled points near the plane.
  struct Sample { float h, z; };
  std::vector<Sample> near;
  const int stride = std::max(1, params.plane_stride);
  const double reach = std::max(params.plane_distance, 0.1);  // the widest window considered
  double cx = 0, cy = 0, cz = 0;
  for (uint32_t r = 0; r < frame.height; r += stride)
    for (uint32_t c = 0; c < frame.width; c += stride) {
      const size_t i = static_cast<size_t>(r) * frame.width + c;
      if (!mask[i]) continue;
      const float* p = &frame.xyz[3 * i];
      const double h = plane.height(p[0], p[1], p[2]);
      if (std::abs(h) < reach) near.push_back({static_cast<float>(h), p[2]});
      if (std::abs(h) < params.plane_distance) cx += p[0], cy += p[1], cz += p[2];
    }
  // k from the residuals: 1.4826 x median(|h| / z^2) (the median absolute deviation of a
  // normal distribution), over the points within the window; the window starts at the
  // RANSAC inlier distance and widens to 4 sigma at the far end of the table until it holds.
  double window = params.plane_distance, noise = 0, far = 0;
  std::vector<float> ratios, depths;
  for (int round = 0; round < 8; ++round) {
    ratios.clear();
    depths.clear();
    for (const auto& q : near)
      if (std::abs(q.h) < window) ratios.push_back(std::abs(q.h) / (q.z * q.z)), depths.push_back(q.z);
    if (ratios.size() < 20) break;
    std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
    noise = 1.4826 * ratios[ratios.size() / 2];
    std::nth_element(depths.begin(), depths.begin() + depths.size() * 9 / 10, depths.end());
    far = depths[depths.size() * 9 / 10];
    const double wider = 4 * noise * far * far;
    if (wider <= window || window >= reach) break;
    window = std::min(reach, wider);
  }
  if (!depths.empty()) {
    std::nth_element(depths.begin(), depths.begin() + depths.size() / 2, depths.end());
    s.table_depth = depths[depths.size() / 2];
  }
  const double len = std::sqrt(cx * cx + cy * cy + cz * cz);
  if (len > 0) s.incidence = std::abs(plane.normal.x * cx + plane.normal.y * cy + plane.normal.z * cz) / len;
  if (depth_noise > 0) {
    s.noise_k = depth_noise;
    s.noise_origin = "--depth-noise";
  } else {
    s.noise_k = noise;
    s.noise_origin = "from the table's plane-fit residuals in " + frame.name;
  }
  return s;
}

SegmentParams scaled(const SegmentParams& params, const CameraScale& scale, double min_piece_width) {
  SegmentParams p = params;
  p.fixture_max_width = min_piece_width;
  if (!(scale.focal > 0) || !(scale.table_depth > 0)) return p;
  p.focal_px = scale.focal;
  p.table_depth = scale.table_depth;
  p.noise_k = scale.noise_k;
  // RANSAC's inliers: within 3 sigma of the plane at 1.2 x the table's median depth (about
  // its far end), never less than --plane-distance.
  const double far = 1.2 * scale.table_depth;
  p.plane_distance = std::max(params.plane_distance, 3 * scale.sigma(far));
  // Clusters: the fixed 40 points were set, and the truth suite passes with them, for a
  // 320x240 camera (262.5 px) a metre from the table, where they cover 5.8 cm^2. A camera
  // that resolves less sees that area in fewer points, and the threshold follows it down to
  // kMinPiecePoints, so that a piece too small for the camera is still found and then refused
  // (extract), not silently lost. One that resolves more keeps 40 (tested at 640x480: smaller
  // fragments of a piece the fingers split are merged back, see the tracker).
  if (params.min_points <= 0) {
    const double area = 40 * (1.0 / 262.5) * (1.0 / 262.5);  // m^2 at 1 m
    const double pixel = scale.pixel(scale.table_depth);
    p.min_points = std::clamp(static_cast<int>(std::lround(area / (pixel * pixel))), kMinPiecePoints, 40);
  }
  return p;
}

}  // namespace onlooker::vision
