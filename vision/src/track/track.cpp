// Tracking: OctoMap voxel keys as the occupancy of an object, IoU of key sets as the
// affinity (thesis Fig. 2.7), our own Kuhn-Munkres assignment, and a per-axis
// constant-velocity Kalman filter that predicts hidden or lifted pieces.
#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <optional>

#include <octomap/OcTree.h>

#include "onlooker/vision/track.hpp"
#include "stats.hpp"

namespace onlooker::vision {

std::vector<int> hungarian(const std::vector<double>& cost_in, int rows, int cols, double forbidden) {
  std::vector<int> result(rows, -1);
  if (rows == 0 || cols == 0) return result;
  // Square the problem; forbidden and padding cells get a cost larger than any real sum.
  const int n = std::max(rows, cols);
  double finite_max = 0;
  for (double c : cost_in)
    if (c < forbidden && std::isfinite(c)) finite_max = std::max(finite_max, std::abs(c));
  const double big = (finite_max + 1) * (n + 1) * 4;
  auto cost = [&](int r, int c) -> double {
    if (r >= rows || c >= cols) return big / 2;
    const double v = cost_in[static_cast<size_t>(r) * cols + c];
    return (v >= forbidden || !std::isfinite(v)) ? big : v;
  };
  // Shortest augmenting paths with row/column potentials; 1-based with a virtual column 0.
  std::vector<double> pu(n + 1, 0), pv(n + 1, 0);
  std::vector<int> match(n + 1, 0), way(n + 1, 0);
  for (int r = 1; r <= n; ++r) {
    match[0] = r;
    int c0 = 0;
    std::vector<double> minv(n + 1, std::numeric_limits<double>::infinity());
    std::vector<char> used(n + 1, 0);
    do {
      used[c0] = 1;
      const int r0 = match[c0];
      double delta = std::numeric_limits<double>::infinity();
      int c1 = 0;
      for (int c = 1; c <= n; ++c) {
        if (used[c]) continue;
        const double cur = cost(r0 - 1, c - 1) - pu[r0] - pv[c];
        if (cur < minv[c]) minv[c] = cur, way[c] = c0;
        if (minv[c] < delta) delta = minv[c], c1 = c;
      }
      for (int c = 0; c <= n; ++c) {
        if (used[c]) pu[match[c]] += delta, pv[c] -= delta;
        else minv[c] -= delta;
      }
      c0 = c1;
    } while (match[c0] != 0);
    do {
      const int c1 = way[c0];
      match[c0] = match[c1];
      c0 = c1;
    } while (c0);
  }
  for (int c = 1; c <= n; ++c) {
    const int r = match[c] - 1, col = c - 1;
    if (r < 0 || r >= rows || col >= cols) continue;
    const double v = cost_in[static_cast<size_t>(r) * cols + col];
    if (v < forbidden && std::isfinite(v)) result[r] = col;
  }
  return result;
}

std::vector<uint64_t> voxel_keys(const std::vector<float>& xyz, double resolution) {
  thread_local std::unique_ptr<octomap::OcTree> tree;
  if (!tree || tree->getResolution() != resolution) tree = std::make_unique<octomap::OcTree>(resolution);
  std::vector<uint64_t> keys;
  keys.reserve(xyz.size() / 3);
  octomap::OcTreeKey k;
  for (size_t i = 0; i + 2 < xyz.size(); i += 3) {
    if (!tree->coordToKeyChecked(octomap::point3d(xyz[i], xyz[i + 1], xyz[i + 2]), k)) continue;
    keys.push_back(uint64_t(k[0]) | (uint64_t(k[1]) << 16) | (uint64_t(k[2]) << 32));
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

namespace {

// Keys two sorted key sets have in common.
size_t common_keys(const std::vector<uint64_t>& a, const std::vector<uint64_t>& b) {
  size_t i = 0, j = 0, common = 0;
  while (i < a.size() && j < b.size()) {
    if (a[i] == b[j]) ++common, ++i, ++j;
    else if (a[i] < b[j]) ++i;
    else ++j;
  }
  return common;
}

double distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

}  // namespace

double voxel_iou(const std::vector<uint64_t>& a, const std::vector<uint64_t>& b) {
  if (a.empty() || b.empty()) return 0;
  const size_t common = common_keys(a, b);
  return double(common) / double(a.size() + b.size() - common);
}

bool voxels_touch(const std::vector<uint64_t>& a, const std::vector<uint64_t>& b) {
  const auto& small = a.size() < b.size() ? a : b;
  const auto& large = a.size() < b.size() ? b : a;
  for (uint64_t key : small) {
    const int64_t k0 = key & 0xffff, k1 = (key >> 16) & 0xffff, k2 = (key >> 32) & 0xffff;
    for (int d0 = -1; d0 <= 1; ++d0)
      for (int d1 = -1; d1 <= 1; ++d1)
        for (int d2 = -1; d2 <= 1; ++d2) {
          const uint64_t q = uint64_t(k0 + d0) | (uint64_t(k1 + d1) << 16) | (uint64_t(k2 + d2) << 32);
          if (std::binary_search(large.begin(), large.end(), q)) return true;
        }
  }
  return false;
}

std::vector<Track> stitch_tracks(std::vector<Track> tracks,
                                 const std::function<const Object*(int, int)>& observation,
                                 const TrackParams& params) {
  const int T = static_cast<int>(tracks.size());
  // Track t's object in frame f (in the tracks as stitched so far), nullptr when not seen.
  auto object = [&](int t, int f) -> const Object* {
    const int o = tracks[t].obs[f];
    return o < 0 ? nullptr : observation(f, o);
  };
  if (T == 0) return tracks;
  const int F = static_cast<int>(tracks.front().obs.size());
  auto first = [&](const Track& t) {
    for (int f = 0; f < F; ++f)
      if (t.obs[f] >= 0) return f;
    return F;
  };
  auto median_extent = [&](int t) {
    std::vector<double> e;
    for (int f = 0; f < F; ++f)
      if (const Object* o = object(t, f)) e.push_back(o->extent);
    return e.empty() ? 0.0 : median(e);
  };
  // `into[t]`: the track t continues (itself when none).
  std::vector<int> into(T);
  for (int t = 0; t < T; ++t) into[t] = t;
  std::vector<int> order(T);
  for (int t = 0; t < T; ++t) order[t] = t;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return first(tracks[a]) < first(tracks[b]); });
  std::vector<int> begin(T);  // first frame seen
  std::vector<double> size(T);
  for (int t = 0; t < T; ++t) begin[t] = first(tracks[t]), size[t] = median_extent(t);
  for (int b : order) {
    if (begin[b] == 0) continue;  // seen from the start: nothing to continue
    const Object* ob = object(b, begin[b]);
    int best = -1;
    double best_dist = params.reacquire_gate;
    for (int a = 0; a < T; ++a) {
      if (a == b || into[a] != a || tracks[a].colour_class != tracks[b].colour_class) continue;
      if (begin[a] >= begin[b]) continue;
      bool together = false;  // seen in one frame with b: a different object
      int before = -1;        // a's last frame before b starts
      for (int f = 0; f < F && !together; ++f) {
        together = tracks[a].obs[f] >= 0 && tracks[b].obs[f] >= 0;
        if (f < begin[b] && tracks[a].obs[f] >= 0) before = f;
      }
      if (together || before < 0) continue;
      if (size[a] <= 0 || size[b] <= 0 || size[b] > params.fragment_growth * size[a] ||
          size[a] > params.fragment_growth * size[b])
        continue;
      const double d = distance(object(a, before)->centroid, ob->centroid);
      if (d < best_dist) best = a, best_dist = d;
    }
    if (best < 0) continue;
    // b continues best: the frames where b is seen are best's.
    for (int f = begin[b]; f < F; ++f)
      if (tracks[b].obs[f] >= 0) tracks[best].obs[f] = tracks[b].obs[f];
    tracks[best].frames_seen += tracks[b].frames_seen;
    into[b] = best;
  }
  std::vector<Track> out;
  for (int t = 0; t < T; ++t)
    if (into[t] == t) {
      out.push_back(std::move(tracks[t]));
      out.back().id = static_cast<int>(out.size()) - 1;
    }
  return out;
}

std::vector<Track> untangle_tracks(std::vector<Track> tracks,
                                   const std::function<const Object*(int, int)>& observation,
                                   const std::function<bool(int, int)>& rests, double same_spot) {
  const int T = static_cast<int>(tracks.size());
  if (T < 2) return tracks;
  const int F = static_cast<int>(tracks.front().obs.size());
  // An unseen stretch of a track: seen in frame a, then unseen until frame b, where it is
  // seen again.
  struct Gap {
    int a = 0, b = 0;
  };
  auto gaps = [&](const Track& t) {
    std::vector<Gap> out;
    int last = -1;
    for (int f = 0; f < F; ++f) {
      if (t.obs[f] < 0) continue;
      if (last >= 0 && f > last + 1) out.push_back({last, f});
      last = f;
    }
    return out;
  };
  // Whether a piece seen as track t's object in frame a and as track u's in frame b stayed.
  auto stays = [&](int t, int a, int u, int b) {
    const int i = tracks[t].obs[a], j = tracks[u].obs[b];
    if (!rests(a, i) || !rests(b, j)) return false;
    const Object *p = observation(a, i), *q = observation(b, j);
    return std::hypot(p->plane_u - q->plane_u, p->plane_v - q->plane_v) <= same_spot;
  };
  for (bool changed = true; changed;) {
    changed = false;
    // The earliest exchange that adds a stay: (frame from which the tails are exchanged, t, u).
    struct Exchange {
      int from = 0, t = 0, u = 0;
    };
    std::optional<Exchange> best;
    for (int t = 0; t < T; ++t)
      for (int u = t + 1; u < T; ++u) {
        if (tracks[t].colour_class != tracks[u].colour_class) continue;
        for (const Gap& g : gaps(tracks[t]))
          for (const Gap& h : gaps(tracks[u])) {
            const int from = std::max(g.a, h.a) + 1;  // both unseen from here...
            if (from > std::min(g.b, h.b)) continue;  // ...until one of them is seen again
            const int before = stays(t, g.a, t, g.b) + stays(u, h.a, u, h.b);
            const int after = stays(t, g.a, u, h.b) + stays(u, h.a, t, g.b);
            if (after > before && (!best || from < best->from)) best = Exchange{from, t, u};
          }
      }
    if (!best) break;
    Track &t = tracks[best->t], &u = tracks[best->u];
    for (int f = best->from; f < F; ++f) std::swap(t.obs[f], u.obs[f]);
    for (Track* k : {&t, &u})
      k->frames_seen = static_cast<int>(F - std::count(k->obs.begin(), k->obs.end(), -1));
    changed = true;
  }
  return tracks;
}

std::vector<Track> split_jumps(std::vector<Track> tracks,
                               const std::function<const Object*(int, int)>& observation,
                               const std::function<bool(int, int)>& rests,
                               const std::function<bool(int, int)>& near_hand, double max_step) {
  if (tracks.empty()) return tracks;
  const int F = static_cast<int>(tracks.front().obs.size());
  // Tracks appended while the loop runs are checked in turn (a tail may jump again).
  auto step = [&](const Object* a, const Object* b) {
    return std::array<double, 2>{b->plane_u - a->plane_u, b->plane_v - a->plane_v};
  };
  for (size_t t = 0; t < tracks.size(); ++t) {
    // Whether the step into frame f-1 was followed: within max_step, or within max_step of
    // the followed step before it (constant velocity, as the tracker's filter predicts). A
    // piece carried without a hand (pieces that move by themselves) gathers speed from
    // rest a step at a time and may be seen "resting" in the air where its bottom comes
    // within the on-tolerance of a piece or a pole's tip below (a Hanoi disk carried 96 mm
    // a frame 1.8 m away at noise 3, the tolerance 54 mm): its steps are followed. Table
    // noise, a new blob every frame 0.1-0.5 m from the last, has no followed step to go on.
    bool followed = false;
    std::array<double, 2> last_step{0, 0};
    for (int f = 1; f < F; ++f) {
      const int i = tracks[t].obs[f - 1], j = tracks[t].obs[f];
      if (i < 0 || j < 0) {
        followed = false;
        continue;
      }
      const Object *p = observation(f - 1, i), *q = observation(f, j);
      const std::array<double, 2> s = step(p, q);
      const bool was_followed = followed;
      followed = std::hypot(s[0], s[1]) <= max_step ||
                 (was_followed && std::hypot(s[0] - last_step[0], s[1] - last_step[1]) <= max_step);
      last_step = s;
      if (followed || !rests(f - 1, i) || !rests(f, j) || near_hand(f - 1, i) || near_hand(f, j))
        continue;
      // Footprints that overlap are the same ground: one object merged with a square of
      // the board or a piece beside it in one frame and not in the next (its footprint's
      // centre moves by half the merged part's width).
      const auto &a = p->plane_box, &b = q->plane_box;
      if (a[1] >= b[0] && b[1] >= a[0] && a[3] >= b[2] && b[3] >= a[2]) continue;
      Track tail;
      tail.colour_class = tracks[t].colour_class;
      tail.obs.assign(F, -1);
      for (int g = f; g < F; ++g) std::swap(tail.obs[g], tracks[t].obs[g]);
      for (Track* k : {&tracks[t], &tail})
        k->frames_seen = static_cast<int>(F - std::count(k->obs.begin(), k->obs.end(), -1));
      tracks.push_back(std::move(tail));  // may reallocate: tracks[t] is not held across this
      break;
    }
  }
  for (size_t t = 0; t < tracks.size(); ++t) tracks[t].id = static_cast<int>(t);
  return tracks;
}

void Tracker::predict(State& s) const {
  const double q = params_.process_noise * params_.process_noise;
  for (int a = 0; a < 3; ++a) {
    s.x[a] += s.v[a];
    auto& P = s.P[a];
    // P = F P F^T + Q with F = [1 1; 0 1], Q from a random acceleration per frame.
    const double p00 = P[0][0] + P[0][1] + P[1][0] + P[1][1] + q / 4;
    const double p01 = P[0][1] + P[1][1] + q / 2;
    const double p11 = P[1][1] + q;
    P[0][0] = p00, P[0][1] = P[1][0] = p01, P[1][1] = p11;
  }
}

void Tracker::correct(State& s, const Vec3& z) const {
  const double r = params_.measurement_noise * params_.measurement_noise;
  const double zz[3] = {z.x, z.y, z.z};
  for (int a = 0; a < 3; ++a) {
    auto& P = s.P[a];
    const double sden = P[0][0] + r;
    const double k0 = P[0][0] / sden, k1 = P[1][0] / sden;
    const double innov = zz[a] - s.x[a];
    s.x[a] += k0 * innov;
    s.v[a] += k1 * innov;
    const double p00 = (1 - k0) * P[0][0], p01 = (1 - k0) * P[0][1];
    const double p11 = P[1][1] - k1 * P[0][1];
    P[0][0] = p00, P[0][1] = P[1][0] = p01, P[1][1] = p11;
  }
}

namespace {

// Share of `a`'s voxels that are in `b` (both sorted).
double containment(const std::vector<uint64_t>& a, const std::vector<uint64_t>& b) {
  return a.empty() ? 0 : double(common_keys(a, b)) / double(a.size());
}

// Gap between two axis-aligned boxes (0 when they overlap).
double box_gap(const Object& a, const Object& b) {
  const double dx = std::max({0.0, a.bbox_min.x - b.bbox_max.x, b.bbox_min.x - a.bbox_max.x});
  const double dy = std::max({0.0, a.bbox_min.y - b.bbox_max.y, b.bbox_min.y - a.bbox_max.y});
  const double dz = std::max({0.0, a.bbox_min.z - b.bbox_max.z, b.bbox_min.z - a.bbox_max.z});
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

std::vector<uint64_t> key_union(const std::vector<uint64_t>& a, const std::vector<uint64_t>& b) {
  std::vector<uint64_t> out;
  out.reserve(a.size() + b.size());
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

}  // namespace

void Tracker::step(std::vector<Object>& objects, std::vector<std::vector<uint64_t>>& keys, const Plane& plane) {
  const int T = static_cast<int>(tracks_.size()), D = static_cast<int>(objects.size());
  for (auto& s : states_) {
    if (s.missed > 0)
      for (double& v : s.v) v *= params_.hidden_damping;  // hidden pieces slow down rather than fly away
    predict(s);
  }
  // Without overlap, an object must also be of the track's size: a fixture's track must
  // not take the hand, nor a hidden disk's track a fragment of another.
  // A piece bordering the hand may be held tilted, and its footprint is then up to its
  // diameter (the diagonal of its width and height at rest: a 24 mm peg 45 mm tall, lifted
  // at 0.7 m, is seen 36-40 mm wide), however exactly it is measured at rest.
  auto largest = [&](const State& s, const Object& o) {
    double out = params_.fragment_growth * s.extent;
    if (o.hand_gap >= 0) out = std::max(out, std::hypot(s.extent, s.height));
    return out;
  };
  auto size_fits = [&](const State& s, const Object& o) {
    if (s.extent <= 0) return true;
    return o.extent <= largest(s, o) && o.extent >= s.extent / 3;
  };
  const double forbidden = 1e9;
  // Columns D.. are "not seen in this frame", one per track, at a cost above any gated match
  // (1 + dist / gate < 2) alone: a track that overlaps an object keeps it rather than give
  // it up so that two tracks match by distance (a peg that lands next to a still one of its
  // colour, predicted onward by its velocity, must not take the still one's place). A track
  // left free here still gets the second chance below.
  const int C = D + T;
  const double miss = 2.0;
  std::vector<double> cost(static_cast<size_t>(T) * C, forbidden);
  for (int t = 0; t < T; ++t) cost[static_cast<size_t>(t) * C + D + t] = miss;
  for (int t = 0; t < T; ++t)
    for (int d = 0; d < D; ++d) {
      if (objects[d].colour_class != tracks_[t].colour_class || states_[t].closed) continue;
      const State& s = states_[t];
      const double iou = voxel_iou(s.keys, keys[d]);
      // A hidden track never seen in as many frames in a row as make a track (noise: blobs
      // of a disk's colour at a pole's tip, seen for a frame or two now and then, taken up
      // one after another) whose last voxels overlap an object larger than its size gate:
      // the object has come where the blob was (the disk put down over it, falling more
      // than the gate in its last frame, and the blob's track took it from the disk's). The
      // overlap does not match them; the size gate decides (and the second chance). A track
      // seen longer keeps the overlap: a piece merged with a square of its colour, or two
      // small disks merged, is still where it was.
      const bool larger = s.missed > 0 && s.longest_run < params_.noise_frames && s.extent > 0 &&
                          objects[d].extent > largest(s, objects[d]);
      if (iou >= params_.min_overlap && !larger) {
        cost[static_cast<size_t>(t) * C + d] = 1.0 - iou;
        continue;
      }
      if (!size_fits(s, objects[d])) continue;
      // A hidden track: where its velocity takes it or where it was last seen, the nearer.
      // A disk carried fast and then hidden in the hand is predicted on past where it is put
      // down, however damped its velocity (Connect Four at 640x480: 0.3-0.5 m past), and a
      // resting disk hidden under the arm nearer its landing took it (as in the second
      // chance below).
      double dist = distance({s.x[0], s.x[1], s.x[2]}, objects[d].centroid);
      if (s.missed > 0) dist = std::min(dist, distance(s.seen, objects[d].centroid));
      const double g = s.missed > 0 ? params_.reacquire_gate : params_.gate;
      if (dist < g) cost[static_cast<size_t>(t) * C + d] = 1.0 + dist / g;
    }
  std::vector<int> assign = hungarian(cost, T, C, forbidden);
  for (int& a : assign)
    if (a >= D) a = -1;
  std::vector<int> owner(D, -1);
  for (int t = 0; t < T; ++t)
    if (assign[t] >= 0) owner[assign[t]] = t;
  // Fragments first: a leftover against the assigned object of a track of its colour (or
  // inside that track's last voxels), whose union with it keeps the track's size, is part
  // of that object (a disk split by the fingers) and is merged into it.
  std::vector<char> erased(D, 0);
  auto absorb_fragments = [&] {
    for (int d = 0; d < D; ++d) {
      if (owner[d] >= 0 || erased[d]) continue;
      int best = -1;
      double best_gap = params_.fragment_gap;
      for (int t = 0; t < T; ++t) {
        const int o = assign[t];
        if (o < 0 || objects[o].colour_class != objects[d].colour_class) continue;
        const State& s = states_[t];
        const double gap = containment(keys[d], s.keys) >= params_.contained ? 0.0 : box_gap(objects[o], objects[d]);
        if (gap > best_gap || (gap == best_gap && best >= 0)) continue;
        Object merged = objects[o];
        merge_objects(merged, objects[d], plane);
        if (s.extent > 0 && merged.extent > params_.fragment_growth * s.extent) continue;
        best = t, best_gap = gap;
      }
      if (best < 0) continue;
      merge_objects(objects[assign[best]], objects[d], plane);
      keys[assign[best]] = key_union(keys[assign[best]], keys[d]);
      erased[d] = 1;
    }
  };
  absorb_fragments();
  // Then a second chance before anything counts as new: the pieces of a game do not come
  // and go, so a leftover goes to a free track of its colour and size within the
  // re-acquire gate (a piece lifted faster than the gate allows, or seen again after being
  // hidden).
  {
    std::vector<int> free_tracks, left;
    for (int t = 0; t < T; ++t)
      if (assign[t] < 0) free_tracks.push_back(t);
    for (int d = 0; d < D; ++d)
      if (owner[d] < 0 && !erased[d]) left.push_back(d);
    if (!free_tracks.empty() && !left.empty()) {
      const int R = static_cast<int>(free_tracks.size()), C = static_cast<int>(left.size());
      std::vector<double> second(static_cast<size_t>(R) * C, forbidden);
      for (int i = 0; i < R; ++i)
        for (int j = 0; j < C; ++j) {
          const int t = free_tracks[i], d = left[j];
          if (objects[d].colour_class != tracks_[t].colour_class || states_[t].closed) continue;
          const State& s = states_[t];
          if (!size_fits(s, objects[d])) continue;
          // Where its velocity takes it or where it was last seen, the nearer: a piece
          // carried fast (without a hand at 8x pace, 12 cm a frame) stops where it is put
          // down, and its prediction then lies a frame's travel beyond it, as far as a still
          // piece of its colour next to it; the still one, unseen in that frame, took it (an
          // identity swap, "2 pieces changed place at once"). The same for one carried out of
          // sight for frames (above).
          const Vec3 predicted{s.x[0], s.x[1], s.x[2]};
          const double dist =
              std::min(distance(predicted, objects[d].centroid), distance(s.seen, objects[d].centroid));
          if (dist < params_.reacquire_gate) second[static_cast<size_t>(i) * C + j] = dist;
        }
      const std::vector<int> extra = hungarian(second, R, C, forbidden);
      for (int i = 0; i < R; ++i)
        if (extra[i] >= 0) assign[free_tracks[i]] = left[extra[i]], owner[left[extra[i]]] = free_tracks[i];
    }
  }
  absorb_fragments();  // the other half of a piece found again in the second chance
  if (std::find(erased.begin(), erased.end(), 1) != erased.end()) {
    std::vector<int> new_index(D, -1);
    int kept = 0;
    for (int d = 0; d < D; ++d)
      if (!erased[d]) {
        new_index[d] = kept;
        if (kept != d) objects[kept] = std::move(objects[d]), keys[kept] = std::move(keys[d]);
        ++kept;
      }
    objects.resize(kept);
    keys.resize(kept);
    for (int t = 0; t < T; ++t)
      if (assign[t] >= 0) assign[t] = new_index[assign[t]];
  }
  const int kept = static_cast<int>(objects.size());
  std::vector<char> taken(kept, 0);
  for (int t = 0; t < T; ++t) {
    tracks_[t].obs.push_back(assign[t]);
    State& s = states_[t];
    if (assign[t] < 0) {
      // A new track lost before it was seen in confirm_frames frames in a row was a glitch:
      // hidden, its track would be taken up again within the re-acquire gate, and a glitch at
      // an empty pole's tip took the disk put down there from the disk's own track (which
      // took the next glitch: one disk over three tracks, each seen in under half the
      // frames). A piece seen so briefly that is seen again starts a new track, and
      // stitch_tracks joins the two.
      if (tracks_[t].frames_seen < params_.confirm_frames) s.closed = true;
      ++s.missed;
      s.run = 0;
      continue;
    }
    taken[assign[t]] = 1;
    const Object& o = objects[assign[t]];
    correct(s, o.centroid);
    s.seen = o.centroid;
    // Its usual size: the largest median extent of params_.recent_views frames where it
    // overlapped its last
    // voxels (at rest, seen whole); a piece carried in the hand is seen in parts.
    if (s.recent.empty() || voxel_iou(s.keys, keys[assign[t]]) >= params_.min_overlap)
      s.recent.push_back({o.extent, o.top - o.bottom});
    s.keys = keys[assign[t]];
    s.missed = 0;
    s.longest_run = std::max(s.longest_run, ++s.run);
    if (s.recent.size() > params_.recent_views) s.recent.erase(s.recent.begin());
    // It only grows: a hand closing round a piece hides part of it for many frames.
    std::vector<double> extents, heights;
    for (const State::View& v : s.recent) extents.push_back(v.extent), heights.push_back(v.height);
    s.extent = std::max(s.extent, median(extents));
    s.height = std::max(s.height, median(heights));
    ++tracks_[t].frames_seen;
  }
  for (int d = 0; d < kept; ++d) {
    if (taken[d]) continue;
    Track t;
    t.id = static_cast<int>(tracks_.size());
    t.colour_class = objects[d].colour_class;
    t.obs.assign(frames_, -1);
    t.obs.push_back(d);
    t.frames_seen = 1;
    tracks_.push_back(std::move(t));
    State s;
    const Vec3& c = objects[d].centroid;
    s.x[0] = c.x, s.x[1] = c.y, s.x[2] = c.z;
    s.seen = c;
    for (auto& P : s.P)
      P[0][0] = params_.measurement_noise * params_.measurement_noise, P[1][1] = params_.initial_velocity_variance;
    s.keys = keys[d];
    s.extent = objects[d].extent;
    s.height = objects[d].top - objects[d].bottom;
    s.recent = {{s.extent, s.height}};
    s.run = s.longest_run = 1;
    states_.push_back(std::move(s));
  }
  ++frames_;
}

}  // namespace onlooker::vision
