// The sequence pipeline: frames segmented in parallel (the plane prior passed on in frame
// order, so any number of threads gives the same result), tracked in order, then semantic graphs, game states (still, resting runs of
// frames after a change), board discovery, stacks per place, moves.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <optional>
#include <tuple>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "onlooker/vision/extract.hpp"
#include "onlooker/vision/frame_source.hpp"

namespace onlooker::vision {

namespace {

bool boxes_overlap(const std::array<double, 4>& a, const std::array<double, 4>& b, double margin) {
  return a[0] <= b[1] + margin && b[0] <= a[1] + margin && a[2] <= b[3] + margin &&
         b[2] <= a[3] + margin;
}

struct FrameResult {
  std::string read_error;      // unreadable or unusable (see Warning's kinds): skipped
  const char* kind = nullptr;  // ... the warning's kind
  std::string fatal;           // anything else: the run stops
  uint32_t width = 0, height = 0;
  int hand_clusters = 0;
  Plane plane;
  std::vector<Object> objects;   // pieces (tracked), xyz dropped
  std::vector<Object> surfaces;  // board surface parts
  std::vector<std::vector<uint64_t>> keys;
};

double in_plane_distance(const Object& a, const Object& b) {
  return std::hypot(a.plane_u - b.plane_u, a.plane_v - b.plane_v);
}

// The middle value (the upper one of an even count); `v` must not be empty.
double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// The warning kind of a frame that cannot be segmented.
const char* problem_kind(FrameProblem p) {
  switch (p) {
    case FrameProblem::NoValidPoints:
      return "no_valid_points";
    case FrameProblem::NoPlane:
      return "no_table_plane";
    case FrameProblem::TooManyClusters:
      return "too_many_clusters";
    case FrameProblem::TooManyObjects:
      return "too_many_objects";
  }
  return "unusable_frame";
}

// The camera the scale is measured with: --focal, else the source's, else none (fitted to
// the points).
std::optional<Intrinsics> scale_camera(std::optional<Intrinsics> source, const ScaleOptions& o) {
  if (o.focal > 0) {
    Intrinsics k;
    k.fx = k.fy = o.focal;
    k.origin = "--focal";
    return k;
  }
  return source;
}

std::string piece_name(int i) {
  if (i < 26) return std::string(1, static_cast<char>('a' + i));
  return "p" + std::to_string(i + 1);
}

}  // namespace

bool rests_on(const Object& a, const Object& b, const SceneParams& params) {
  if (!boxes_overlap(a.plane_box, b.plane_box, 0.0)) return false;
  // The board's side faces reach down to the table: only its top counts.
  if (b.kind == Object::Kind::Surface) return a.bottom <= b.top + params.on_tolerance;
  if (std::abs(a.bottom - b.top) > params.on_tolerance) return false;
  return a.bottom > b.bottom + 0.5 * params.on_tolerance;
}

std::vector<bool> supported(const std::vector<Object>& objects, const SceneParams& params) {
  std::vector<bool> out(objects.size(), false);
  for (size_t i = 0; i < objects.size(); ++i) {
    // A piece whose foot is hidden behind something nearer cannot be seen to float.
    if (objects[i].bottom < params.on_tolerance || (objects[i].foot_hidden && objects[i].kind == Object::Kind::Piece)) {
      out[i] = true;
      continue;
    }
    for (size_t j = 0; j < objects.size() && !out[i]; ++j)
      if (j != i && rests_on(objects[i], objects[j], params)) out[i] = true;
  }
  return out;
}

SceneGraph scene_graph(const std::vector<Object>& objects, const std::vector<std::string>& names,
                       const std::vector<std::vector<uint64_t>>& keys, const SceneParams& params) {
  SceneGraph g;
  g.nodes.push_back("board");
  for (size_t i = 0; i < objects.size(); ++i)
    if (!names[i].empty()) g.nodes.push_back(names[i]);
  std::sort(g.nodes.begin() + 1, g.nodes.end());
  for (size_t i = 0; i < objects.size(); ++i) {
    if (names[i].empty()) continue;
    bool on_piece = false, on_board = objects[i].bottom < params.on_tolerance;
    for (size_t j = 0; j < objects.size(); ++j) {
      if (j == i || !rests_on(objects[i], objects[j], params)) continue;
      if (names[j].empty()) on_board = true;  // a fixture or surface is part of the board
      else {
        g.edges.push_back({names[i], names[j], true});
        on_piece = true;
      }
    }
    if (on_board && !on_piece) g.edges.push_back({names[i], "board", true});
    for (size_t j = i + 1; j < objects.size(); ++j) {
      if (names[j].empty() || i >= keys.size() || j >= keys.size()) continue;
      if (!boxes_overlap(objects[i].plane_box, objects[j].plane_box, 0.02)) continue;
      if (voxels_touch(keys[i], keys[j]))
        g.edges.push_back({std::min(names[i], names[j]), std::max(names[i], names[j]), false});
    }
  }
  std::sort(g.edges.begin(), g.edges.end(), [](const SceneGraph::Edge& x, const SceneGraph::Edge& y) {
    if (x.on != y.on) return x.on > y.on;  // on edges first
    return std::tie(x.a, x.b) < std::tie(y.a, y.b);
  });
  return g;
}

Extraction extract(const std::string& dir, const ExtractOptions& opt) {
  const auto source = open_source(dir, opt.source);
  return extract(*source, opt);
}

Extraction extract(const FrameSource& source, const ExtractOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string& dir = source.folder();
  Extraction x;
  // Every warning is kept for states.json and printed as it is given.
  auto warn = [&](const char* kind, int frame, bool skipped, const std::string& message) {
    Warning w;
    w.kind = kind;
    w.frame = frame;
    if (frame >= 0) w.file = source.name(static_cast<size_t>(frame));
    w.skipped = skipped;
    w.message = message;
    x.warnings.push_back(std::move(w));
    if (opt.warn) opt.warn(message);
  };
  for (const auto& note : source.notes()) warn("source", -1, false, note);
  const int total_files = static_cast<int>(source.size());
  const int a = std::max(0, opt.first_frame);
  const int b = opt.last_frame < 0 ? total_files : std::min(total_files, opt.last_frame);
  if (a >= b)
    throw std::runtime_error(dir + ": --frames " + std::to_string(opt.first_frame) + ":" +
                             std::to_string(opt.last_frame) + " selects no frame of the " +
                             std::to_string(total_files) + " there");
  const size_t n = static_cast<size_t>(b - a);
  x.first_frame = a;
  x.end_frame = b;

  // 0. The camera scale, on the first usable frame, and the thresholds that follow from it.
  CameraScale scale;
  SegmentParams seg_params = opt.segment;
  SceneParams scene = opt.scene;
  BoardParams board_given = opt.board;
  int height_resolution_mm = opt.scene.attribute_resolution_mm;
  if (opt.scale.world_scale) {
    Frame first;
    const std::optional<Intrinsics> camera = scale_camera(source.intrinsics(), opt.scale);
    for (size_t i = 0; i < n && !(scale.table_depth > 0); ++i) {
      if (!source.read_into(a + i, first).empty()) continue;
      try {
        scale = measure_scale(first, opt.segment, camera, opt.scale.depth_noise);
      } catch (const UnusableFrame&) {
        // no plane here: the next frame (the per-frame stage reports this one)
      }
    }
    seg_params = scaled(opt.segment, scale, opt.scene.min_piece_width);
    if (scale.focal > 0 && scale.table_depth > 0) {
      // The measurement noise of a piece at the table: its outline gains or loses a pixel at
      // either side (a table pixel: the pixel's width stretched along the view's slope), and
      // its heights carry the depth noise. Each threshold is at least its default.
      const double pixel = scale.table_pixel(), sigma = scale.sigma(scale.table_depth);
      // Still: its footprint centre moves by up to a pixel between frames, and its height
      // percentiles by 2 sigma.
      scene.still_distance = std::max(opt.scene.still_distance, pixel + 2 * sigma);
      // On: a bottom and a top, each off by up to a pixel and 1.5 sigma.
      scene.on_tolerance = std::max(opt.scene.on_tolerance, 2 * pixel + 3 * sigma);
      // One value: a size (from the footprint's side across the view and the height; medians
      // over the states) is off by half a pixel and a sigma; a height, the span from its bottom
      // percentile to its top one, each within half a pixel, by a whole pixel and a sigma.
      scene.attribute_resolution_mm = std::max(
          opt.scene.attribute_resolution_mm,
          static_cast<int>(std::lround(1000 * (0.5 * scale.pixel(scale.table_depth) + sigma))));
      height_resolution_mm = std::max(
          opt.scene.attribute_resolution_mm,
          static_cast<int>(std::lround(1000 * (scale.pixel(scale.table_depth) + sigma))));
      // The noise of a footprint's position in the board's place clusters.
      board_given.noise = std::max(opt.board.noise, 0.5 * pixel + sigma);
    }
  } else {
    seg_params.fixture_max_width = 0;
  }

  // 1. Per frame, on `threads` workers. The one state carried from frame to frame, the
  // table plane, is passed on in frame order: a worker reads and masks its frame in
  // parallel, waits for the previous frame's plane, chooses its own (cheap while the prior
  // holds) and passes it on, then segments in parallel. So the result is the same for any
  // number of threads and any scheduling: frame i's plane comes from frame i-1's, exactly
  // as on one thread.
  std::vector<FrameResult> results(n);
  std::atomic<size_t> next{0}, done{0};
  std::atomic<bool> stop{false};
  std::mutex progress_mutex, chain_mutex;
  std::condition_variable chain_turn;
  size_t chain_next = 0;          // the frame whose turn it is to choose its plane
  std::optional<Plane> prior;     // the plane of the latest frame that had one
  auto worker = [&] {
    Frame frame;                 // reused: one allocation per worker, not per frame
    std::vector<uint8_t> mask;
    for (;;) {
      if (stop) return;
      const size_t i = next++;
      if (i >= n) return;
      FrameResult& r = results[i];
      const std::string read_error = source.read_into(a + i, frame);
      const bool readable = read_error.empty();
      Segmentation base;
      std::string unusable;
      if (!readable) {
        r.read_error = read_error;
        r.kind = "unreadable_frame";
      } else {
        try {
          base.valid_points = pass_through(frame, seg_params, mask);
        } catch (const UnusableFrame& e) {
          unusable = e.what();
          r.kind = problem_kind(e.problem);
        }
      }
      {
        // This frame's turn in the plane chain.
        std::unique_lock<std::mutex> lock(chain_mutex);
        chain_turn.wait(lock, [&] { return chain_next == i || stop; });
        if (stop) return;
        if (readable && unusable.empty()) {
          std::optional<Plane> from = prior;
          lock.unlock();  // nobody else may take the next turn before this one is done
          try {
            base.plane = table_plane(frame, mask, seg_params, from ? &*from : nullptr, &base.plane_inliers);
          } catch (const UnusableFrame& e) {
            unusable = e.what();
            r.kind = problem_kind(e.problem);
          }
          lock.lock();
          if (unusable.empty()) prior = base.plane;
        }
        chain_next = i + 1;
      }
      chain_turn.notify_all();
      if (!unusable.empty()) r.read_error = unusable;
      if (readable && unusable.empty()) {
        r.width = frame.width;
        r.height = frame.height;
        try {
          Segmentation seg = segment_on_plane(frame, seg_params, mask, std::move(base));
          r.plane = seg.plane;
          r.hand_clusters = seg.hand_clusters;
          // The board's top: what does not rise above it by a piece's height (its side
          // faces, a square's edge) is part of the board.
          double board_top = 0;
          for (const auto& o : seg.objects)
            if (o.kind == Object::Kind::Surface) board_top = std::max(board_top, o.top);
          for (auto& o : seg.objects) {
            // Board parts, marks, poles and slivers are fixtures: never tracked, but a
            // piece may rest on them.
            if (o.kind == Object::Kind::Surface || o.extent < scene.min_piece_width ||
                o.top - o.bottom < scene.min_piece_height || o.top < board_top + scene.min_piece_height) {
              o.xyz.clear();
              r.surfaces.push_back(std::move(o));
              continue;
            }
            r.keys.push_back(voxel_keys(o.xyz, opt.track.voxel));
            o.xyz.clear();
            o.xyz.shrink_to_fit();
            r.objects.push_back(std::move(o));
          }
        } catch (const UnusableFrame& e) {
          // Too many clusters or objects: this frame is skipped like one without a table.
          // (Its plane has been passed on already: a cluttered frame still shows the table.)
          r = FrameResult{};
          r.read_error = e.what();
          r.kind = problem_kind(e.problem);
        } catch (const std::exception& e) {
          r.fatal = e.what();
          {
            std::lock_guard<std::mutex> lock(chain_mutex);
            stop = true;
          }
          chain_turn.notify_all();
        }
      }
      const size_t d = ++done;
      if (opt.progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        opt.progress(d, n);
      }
    }
  };
  const int threads = std::max(1, std::min<int>(opt.threads, static_cast<int>(n)));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  const auto t1 = std::chrono::steady_clock::now();

  // 2. In order: skip unusable frames, stop at the first fatal one, check sizes.
  std::vector<size_t> used;
  for (size_t i = 0; i < n; ++i) {
    FrameResult& r = results[i];
    if (!r.fatal.empty()) throw std::runtime_error(r.fatal);
    if (!r.read_error.empty()) {
      if (opt.strict) throw std::runtime_error(r.read_error);
      x.skipped.push_back(r.read_error + " (skipped)");
      warn(r.kind, a + static_cast<int>(i), true, x.skipped.back());
      continue;
    }
    const std::string name = source.name(a + i);
    if (used.empty()) {
      x.width = static_cast<int>(r.width);
      x.height = static_cast<int>(r.height);
      x.plane = r.plane;
    } else if (static_cast<int>(r.width) != x.width || static_cast<int>(r.height) != x.height) {
      throw std::runtime_error(name + ": frame is " + std::to_string(r.width) + "x" +
                               std::to_string(r.height) + " but " + x.frame_names.front() +
                               " is " + std::to_string(x.width) + "x" + std::to_string(x.height) +
                               "; all frames of a recording must have one size");
    }
    used.push_back(i);
    x.frame_names.push_back(name);
  }
  if (used.empty())
    throw std::runtime_error(dir + ": none of the " + std::to_string(n) + " frames could be used (" +
                             x.skipped.front() + ")");
  if (opt.scale.world_scale && !(scale.table_depth > 0))
    warn("no_camera_scale", -1, false,
         dir +
             ": no frame gave the camera scale (no table plane in any frame read for it): every "
             "threshold is as given");

  // A state needs this many quiet frames: with a hand in view, --stable-time at the frame
  // rate; pieces that move by themselves, two (see SceneParams::stable_time). A hand is
  // seen when hand clusters are in as many frames as make a track.
  if (scene.stable_frames <= 0) {
    int hand_frames = 0;
    for (size_t i : used) hand_frames += results[i].hand_clusters > 0;
    const bool hand = hand_frames >= scene.min_track_frames;
    scene.stable_frames = hand ? std::max(2, static_cast<int>(std::lround(scene.stable_time * opt.scale.fps))) : 2;
  }
  x.stable_frames = scene.stable_frames;
  x.scale = scale;
  if (scale.focal > 0) {
    x.notes.push_back(scale.text());
    char line[320];
    std::snprintf(line, sizeof line,
                  "thresholds: clusters from %d points, table inliers within %.1f mm, still below %.1f mm a frame, "
                  "on within %.1f mm, sizes within %d mm and heights within %d mm are one, states of %d quiet frames",
                  seg_params.min_points, 1000 * seg_params.plane_distance, 1000 * scene.still_distance,
                  1000 * scene.on_tolerance, scene.attribute_resolution_mm, height_resolution_mm, scene.stable_frames);
    x.notes.push_back(line);
  }

  // 3. Tracking.
  Tracker tracker(opt.track);
  for (size_t i : used) tracker.step(results[i].objects, results[i].keys, results[i].plane);
  const int F = static_cast<int>(used.size());
  const std::vector<Track> tracks = stitch_tracks(
      tracker.tracks(),
      [&](int f, int i) -> const Object* { return &results[used[f]].objects[i]; },
      opt.track);
  if (opt.trace)
    for (int f = 0; f < F; ++f) {
      std::string line = "frame " + x.frame_names[f] + ":";
      const auto& objs = results[used[f]].objects;
      for (size_t d = 0; d < objs.size(); ++d) {
        int tr = -1;
        for (const auto& t : tracks)
          if (t.obs[f] == static_cast<int>(d)) tr = t.id;
        char item[160];
        std::snprintf(item, sizeof item, " %s#%d(%d points, %.3f %.3f %.3f, bottom %.3f)", objs[d].colour.c_str(), tr,
                      objs[d].points, objs[d].centroid.x, objs[d].centroid.y, objs[d].centroid.z, objs[d].bottom);
        line += item;
      }
      opt.trace(line);
    }
  auto obj = [&](int track, int f) -> const Object* {
    const int o = tracks[track].obs[f];
    return o < 0 ? nullptr : &results[used[f]].objects[o];
  };

  // Support of every object of every frame (tracked objects and surfaces together).
  std::vector<std::vector<bool>> support(F);
  for (int f = 0; f < F; ++f) {
    const FrameResult& r = results[used[f]];
    std::vector<Object> all = r.objects;
    all.insert(all.end(), r.surfaces.begin(), r.surfaces.end());
    support[f] = supported(all, scene);
    support[f].resize(r.objects.size());
  }

  // 4. Pieces: tracks seen in most frames (a duplicate or a passing fragment is not) that
  // rest still for a while at two places more than --move-distance apart.
  auto established = [&](const Track& t) {
    if (t.frames_seen < scene.min_track_frames || t.frames_seen < scene.min_visible_share * F)
      return false;
    // Pieces stand up from their support; holes, marks and squares of the board do not.
    std::vector<double> h;
    for (int f = 0; f < F; ++f)
      if (const Object* o = obj(t.id, f)) h.push_back(o->top - o->bottom);
    return median(h) >= scene.min_piece_height;
  };
  auto still_runs = [&](int t) {
    std::vector<const Object*> centres;  // one object per still, resting run
    int start = -1;
    for (int f = 0; f <= F; ++f) {
      const Object* o = f < F ? obj(t, f) : nullptr;
      const bool rest = o && support[f][tracks[t].obs[f]] &&
                        (start < 0 || in_plane_distance(*o, *obj(t, start)) <= scene.still_distance * 2);
      if (rest && start < 0) start = f;
      if (!rest && start >= 0) {
        if (f - start >= scene.stable_frames) centres.push_back(obj(t, (start + f - 1) / 2));
        start = (o && support[f][tracks[t].obs[f]]) ? f : -1;
      }
    }
    return centres;
  };
  std::vector<int> piece_tracks;
  for (const auto& t : tracks) {
    if (!established(t)) continue;
    bool moved = scene.all_objects_are_pieces;
    const auto runs = still_runs(t.id);
    for (size_t i = 0; i < runs.size() && !moved; ++i)
      for (size_t j = i + 1; j < runs.size() && !moved; ++j)
        moved = in_plane_distance(*runs[i], *runs[j]) > scene.move_distance;
    if (moved) piece_tracks.push_back(t.id);
  }
  for (const auto& t : tracks) {
    if (t.frames_seen < scene.min_track_frames) continue;
    double span = 0;
    int resting = 0;
    const Object* first = nullptr;
    for (int f = 0; f < F; ++f)
      if (const Object* o = obj(t.id, f); o && support[f][t.obs[f]]) {
        ++resting;
        if (!first) first = o;
        span = std::max(span, in_plane_distance(*first, *o));
      }
    char line[200];
    std::snprintf(line, sizeof line, "track %d %s: seen in %d frames, resting in %d, moved up to %.3f m%s",
                  t.id, colour_names()[t.colour_class].c_str(), t.frames_seen, resting, span,
                  std::find(piece_tracks.begin(), piece_tracks.end(), t.id) != piece_tracks.end()
                      ? " (moves: a piece)" : "");
    x.notes.push_back(line);
  }

  // Objects that never move are pieces too when a moved piece rests on them (the bottom
  // disk of a tower) or when they are shaped like a moved piece (within 15% in width and
  // height); fixtures (poles, bases) are neither.
  if (!scene.all_objects_are_pieces && !piece_tracks.empty()) {
    auto dims = [&](int t) {
      std::vector<double> w, h;
      for (int f = 0; f < F; ++f)
        if (const Object* o = obj(t, f); o && support[f][tracks[t].obs[f]]) {
          w.push_back(o->extent);
          h.push_back(o->top - o->bottom);
        }
      if (w.empty()) return std::pair<double, double>{0, 0};
      return std::pair<double, double>{median(w), median(h)};
    };
    std::vector<std::pair<double, double>> moved_dims;
    for (int p : piece_tracks) moved_dims.push_back(dims(p));
    const std::vector<int> moved = piece_tracks;
    for (const auto& t : tracks) {
      if (!established(t)) continue;
      if (std::find(moved.begin(), moved.end(), t.id) != moved.end()) continue;
      bool piece = false;
      const auto d = dims(t.id);
      for (const auto& m : moved_dims)
        if (d.first > 0 && std::abs(d.first - m.first) < 0.15 * m.first &&
            std::abs(d.second - m.second) < 0.15 * m.second)
          piece = true;
      for (int f = 0; f < F && !piece; ++f) {
        const Object* base = obj(t.id, f);
        if (!base) continue;
        for (int p : moved)
          if (const Object* o = obj(p, f); o && rests_on(*o, *base, scene)) piece = true;
      }
      if (piece) piece_tracks.push_back(t.id);
    }
    std::sort(piece_tracks.begin(), piece_tracks.end());
  }

  // 5. Object permanence: a piece that is not seen (the arm passes in front of it, it
  // stands behind another piece, the hand closes round it) is where it was last seen
  // resting until it is seen again; those frames see it through that observation. (If it
  // was carried off unseen, those frames repeat the state before, which merges with it.)
  // seen_at[t][f]: the frame whose observation stands for piece track t in frame f, -1
  // when none does.
  std::vector<std::vector<int>> seen_at(tracks.size());
  for (int t : piece_tracks) {
    auto& at = seen_at[t];
    at.assign(F, -1);
    int last = -1;  // last frame it was seen resting
    for (int f = 0; f < F; ++f) {
      const Object* o = obj(t, f);
      if (!o) {
        at[f] = last;
        continue;
      }
      at[f] = f;
      const bool rest = support[f][tracks[t].obs[f]];
      if (!rest && last >= 0) {
        // Only its top is in view (the arm hides its foot): where its top has not moved,
        // it still rests as last seen whole.
        const Object* p = obj(t, last);
        if (in_plane_distance(*o, *p) <= 0.5 * scene.move_distance &&
            std::abs(o->top - p->top) <= 0.5 * scene.on_tolerance) {
          at[f] = last;
          continue;
        }
      }
      last = rest ? f : -1;
    }
    // Over each stay at one spot, its fullest view stands for every frame of the stay: a
    // view in part (the fingers letting go, the arm in front) would shift its footprint.
    for (int f = 0; f < F;) {
      const int g0 = at[f];
      if (g0 < 0 || !support[g0][tracks[t].obs[g0]]) { ++f; continue; }
      int end = f, best = g0;
      while (end < F && at[end] >= 0 && support[at[end]][tracks[t].obs[at[end]]] &&
             in_plane_distance(*obj(t, at[end]), *obj(t, g0)) <= 0.5 * scene.move_distance) {
        if (obj(t, at[end])->points > obj(t, best)->points) best = at[end];
        ++end;
      }
      for (int g = f; g < end; ++g) at[g] = best;
      f = end;
    }
  }
  auto piece_at = [&](int t, int f) -> const Object* { return seen_at[t][f] < 0 ? nullptr : obj(t, seen_at[t][f]); };
  auto rests_at = [&](int t, int f) {
    const int g = seen_at[t][f];
    return g >= 0 && support[g][tracks[t].obs[g]];
  };

  // Quiet frames: every piece resting and still.
  std::vector<char> quiet(F, 0);
  for (int f = 0; f < F; ++f) {
    bool ok = !piece_tracks.empty();
    for (int t : piece_tracks) {
      const Object* o = piece_at(t, f);
      if (!o || !rests_at(t, f)) { ok = false; break; }
      if (f > 0) {
        const Object* p = piece_at(t, f - 1);
        if (!p || in_plane_distance(*o, *p) > scene.still_distance) { ok = false; break; }
      }
    }
    quiet[f] = ok;
    if (opt.trace) {
      std::string line = "quiet " + x.frame_names[f] + (ok ? " yes:" : " no:");
      for (int t : piece_tracks) {
        const Object* o = piece_at(t, f);
        char item[160];
        std::snprintf(item, sizeof item, " track %d %s%s (%.3f, %.3f) bottom %.3f", t,
                      o ? (seen_at[t][f] == f ? "seen" : "hidden") : "not seen", o && rests_at(t, f) ? " resting" : "",
                      o ? o->plane_u : 0, o ? o->plane_v : 0, o ? o->bottom : 0);
        line += item;
      }
      opt.trace(line);
    }
  }
  struct Run { int first, last; };
  std::vector<Run> runs;
  for (int f = 0; f < F;) {
    if (!quiet[f]) { ++f; continue; }
    int g = f;
    while (g + 1 < F && quiet[g + 1]) ++g;
    if (g - f + 1 >= scene.stable_frames) runs.push_back({f, g});
    f = g + 1;
  }
  // Runs with the same configuration are one state (the hand came and went, nothing moved).
  std::vector<Run> state_runs;
  auto same_configuration = [&](int f, int g) {
    for (int t : piece_tracks)
      if (in_plane_distance(*piece_at(t, f), *piece_at(t, g)) > scene.move_distance) return false;
    return true;
  };
  int last_quiet = -1;  // middle of the latest still run: every piece is seen there
  for (const Run& r : runs) {
    const int middle = (r.first + r.last) / 2;
    if (!state_runs.empty() && same_configuration(last_quiet, middle)) {
      state_runs.back().last = r.last;
    } else {
      state_runs.push_back(r);
    }
    last_quiet = middle;
  }
  if (piece_tracks.empty() && scene.min_piece_points > 0 && scale.focal > 0 &&
      scale.points_of(scene.min_piece_width) < scene.min_piece_points) {
    char line[400];
    std::snprintf(line, sizeof line,
                  "%s: refused: no piece seen, and a piece %.0f mm wide (--min-piece-width) would show only %.0f "
                  "points at the table, %.2f m away (a pixel is %.1f mm there; focal length %.0f px), fewer than "
                  "the %d a piece is measured from",
                  dir.c_str(), 1000 * scene.min_piece_width, scale.points_of(scene.min_piece_width),
                  scale.table_depth, 1000 * scale.pixel(scale.table_depth), scale.focal, scene.min_piece_points);
    throw Refused(line);
  }
  // A piece the camera keeps losing: a track that rests at two places more than
  // --move-distance apart, as only a piece does, but is seen in too few frames to be one,
  // in a median of fewer than twice the points of the smallest cluster (so that the noise
  // or a partial view takes it under that threshold). The game it plays in is not seen
  // whole; refused like a piece under --min-piece-points.
  if (scene.min_piece_points > 0 && !scene.all_objects_are_pieces && scale.focal > 0)
    for (const auto& t : tracks) {
      if (t.frames_seen < scene.min_track_frames || established(t)) continue;
      const auto rests = still_runs(t.id);
      bool moved = false;
      for (size_t i = 0; i < rests.size() && !moved; ++i)
        for (size_t j = i + 1; j < rests.size() && !moved; ++j)
          moved = in_plane_distance(*rests[i], *rests[j]) > scene.move_distance;
      if (!moved) continue;
      std::vector<double> pts;
      for (int f = 0; f < F; ++f)
        if (const Object* o = obj(t.id, f)) pts.push_back(o->points);
      const int m = static_cast<int>(median(pts));
      if (m >= 2 * seg_params.min_points) continue;
      char line[500];
      std::snprintf(line, sizeof line,
                    "%s: refused: a %s object (track %d) moves like a piece but is seen in only %d of %d frames, "
                    "in %d points (median), near the %d a cluster needs: a pixel is %.1f mm wide at the table, "
                    "%.2f m away (focal length %.0f px); bring the camera closer, use a longer focal length or a "
                    "higher resolution, or accept it with --min-piece-points 0",
                    dir.c_str(), colour_names()[t.colour_class].c_str(), t.id, t.frames_seen, F, m,
                    seg_params.min_points, 1000 * scale.pixel(scale.table_depth), scale.table_depth, scale.focal);
      throw Refused(line);
    }
  if (piece_tracks.empty() || state_runs.empty()) {
    warn("no_game", -1, false,
         piece_tracks.empty()
             ? dir + ": no piece changed place: no game was seen"
             : dir + ": the pieces never rested still together for " +
                   std::to_string(scene.stable_frames) + " frames: no game state was seen");
    x.seconds_segment = std::chrono::duration<double>(t1 - t0).count();
    x.seconds_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    x.clauses = make_clauses(x);
    return x;  // no game seen: an empty, valid result (the CLI says so)
  }
  // Representative frame of a state: the middle of its first still run.
  std::vector<int> rep;
  for (const Run& r : state_runs) {
    int best = r.first;
    for (const Run& q : runs)
      if (q.first >= r.first && q.last <= r.last) { best = (q.first + q.last) / 2; break; }
    rep.push_back(best);
  }

  // Too small for the camera: a piece seen in fewer than --min-piece-points points (its
  // fullest view in each state, median over the states) is refused, not guessed at.
  if (scene.min_piece_points > 0) {
    int least = std::numeric_limits<int>::max(), least_track = -1;
    for (int t : piece_tracks) {
      std::vector<double> pts;
      for (int f : rep) pts.push_back(piece_at(t, f)->points);
      const int m = static_cast<int>(median(pts));
      if (m < least) least = m, least_track = t;
    }
    if (least < scene.min_piece_points) {
      char line[400];
      std::snprintf(line, sizeof line,
                    "%s: refused: a %s piece (track %d) is seen in only %d points (median over %zu states), fewer "
                    "than the %d its footprint, height and colour are measured from",
                    dir.c_str(), colour_names()[tracks[least_track].colour_class].c_str(), least_track, least,
                    rep.size(), scene.min_piece_points);
      std::string why = line;
      if (scale.focal > 0) {
        std::snprintf(line, sizeof line, ": a pixel is %.1f mm wide at the table, %.2f m away (focal length %.0f px)",
                      1000 * scale.pixel(scale.table_depth), scale.table_depth, scale.focal);
        why += line;
      }
      throw Refused(why + "; bring the camera closer, use a longer focal length or a higher resolution, or "
                          "accept it with --min-piece-points " + std::to_string(least));
    }
  }

  // 6. Board from the footprints of the pieces in every state.
  std::vector<Vec3> feet;
  for (int f : rep)
    for (int t : piece_tracks) feet.push_back(piece_at(t, f)->foot);
  BoardParams board_params = board_given;
  if (board_params.min_place_gap <= 0) {
    // Places are at least 3/4 of the narrowest piece apart (pieces cannot overlap).
    double narrowest = std::numeric_limits<double>::infinity();
    for (int t : piece_tracks) {
      std::vector<double> e;
      for (int f : rep) e.push_back(piece_at(t, f)->extent);
      narrowest = std::min(narrowest, median(e));
    }
    if (std::isfinite(narrowest)) board_params.min_place_gap = 0.75 * narrowest;
  }
  x.board = discover_board(feet, x.plane.normal, board_params);

  // 7. Names in reading order of the first state: by place, bottom to top.
  struct Key { int px, py; double z; int track; };
  std::vector<Key> order;
  for (int t : piece_tracks) {
    const Object* o = piece_at(t, rep.front());
    const Vec3 q = x.board.to_board(o->foot);
    order.push_back({x.board.x_place(q.x), x.board.y_place(q.y), o->bottom, t});
  }
  std::sort(order.begin(), order.end(), [](const Key& p, const Key& q) {
    return std::tie(p.py, p.px, p.z, p.track) < std::tie(q.py, q.px, q.z, q.track);
  });
  std::map<int, std::string> name_of;
  for (size_t i = 0; i < order.size(); ++i) {
    name_of[order[i].track] = piece_name(static_cast<int>(i));
    PieceInfo info;
    info.name = piece_name(static_cast<int>(i));
    info.track = order[i].track;
    info.colour = colour_names()[tracks[order[i].track].colour_class];
    info.frames_seen = tracks[order[i].track].frames_seen;
    // Measured where it is seen whole: in the states where no piece stands on it (a disk
    // above hides the far part of the rim below it from a low camera) and its foot is in
    // view; in every state when there are none.
    std::vector<int> whole;
    for (int f : rep) {
      const Object* o = piece_at(info.track, f);
      bool covered = o->foot_hidden;
      for (int p : piece_tracks)
        if (p != info.track && rests_on(*piece_at(p, f), *o, scene)) covered = true;
      if (!covered) whole.push_back(f);
    }
    if (whole.empty()) whole = rep;
    std::vector<double> sizes, heights, rgb[3];
    for (int f : whole) {
      const Object* o = piece_at(info.track, f);
      const auto& bx = o->plane_box;
      // The footprint's side across the view (the plane's u, the camera's x on the table)
      // stands for both sides: the one along the view loses the far rim behind a piece on
      // it or the foot behind a piece before it, and its pixels are the table's stretched
      // ones (at 25 degrees of pitch, 2.4 times as long).
      sizes.push_back((2 * (bx[1] - bx[0]) + (o->top - o->bottom)) / 3.0);
      heights.push_back(o->top - o->bottom);
      for (int c = 0; c < 3; ++c) rgb[c].push_back(o->mean_rgb[c]);
    }
    info.size_mm = static_cast<int>(std::lround(1000 * median(sizes)));
    info.height_mm = static_cast<int>(std::lround(1000 * median(heights)));
    for (int c = 0; c < 3; ++c) info.mean_rgb[c] = median(rgb[c]);
    x.pieces.push_back(info);
  }
  // Measurements closer than the attribute resolution are one value (15 mm disks measured
  // 14-16 mm must not be "taller" than one another): sorted values split where a gap
  // exceeds it, each run takes its median.
  auto same_within = [&](auto member, int resolution) {
    std::vector<size_t> order(x.pieces.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t p, size_t q) { return x.pieces[p].*member < x.pieces[q].*member; });
    for (size_t i = 0; i < order.size();) {
      size_t j = i + 1;
      while (j < order.size() &&
             x.pieces[order[j]].*member - x.pieces[order[j - 1]].*member <= resolution)
        ++j;
      const int value = x.pieces[order[i + (j - i) / 2]].*member;
      for (size_t k = i; k < j; ++k) x.pieces[order[k]].*member = value;
      i = j;
    }
  };
  same_within(&PieceInfo::size_mm, scene.attribute_resolution_mm);
  same_within(&PieceInfo::height_mm, height_resolution_mm);

  // 8. States: graph, positions, places, stacks.
  for (size_t s = 0; s < state_runs.size(); ++s) {
    const int f = rep[s];
    const FrameResult& r = results[used[f]];
    GameState st;
    st.frame = a + static_cast<int>(used[f]);
    st.first_frame = a + static_cast<int>(used[state_runs[s].first]);
    st.last_frame = a + static_cast<int>(used[state_runs[s].last]);
    st.frame_name = x.frame_names[f];
    // The frame's objects and surfaces, and the pieces hidden there as last seen.
    std::vector<Object> all = r.objects;
    std::vector<std::vector<uint64_t>> keys = r.keys;
    std::vector<std::string> names(all.size());
    for (int t : piece_tracks) {
      const int g = seen_at[t][f];
      if (g == f) {
        names[tracks[t].obs[f]] = name_of[t];
      } else {
        all.push_back(*obj(t, g));
        keys.push_back(results[used[g]].keys[tracks[t].obs[g]]);
        names.push_back(name_of[t]);
      }
    }
    all.insert(all.end(), r.surfaces.begin(), r.surfaces.end());
    names.resize(all.size());
    keys.resize(all.size());
    st.graph = scene_graph(all, names, keys, scene);
    std::map<std::pair<int, int>, std::vector<std::pair<double, std::string>>> stacks;
    for (const auto& p : x.pieces) {
      const Object* o = piece_at(p.track, f);
      Vec3 q = x.board.to_board(o->foot);
      q.z = o->bottom;
      st.positions.push_back(q);
      st.px.push_back(x.board.x_place(q.x));
      st.py.push_back(x.board.y_place(q.y));
      stacks[{st.px.back(), st.py.back()}].push_back({o->bottom, p.name});
    }
    for (auto& [place, items] : stacks) {
      std::sort(items.begin(), items.end());
      std::vector<std::string> names_bottom_up;
      for (auto& it : items) names_bottom_up.push_back(it.second);
      st.stacks.push_back({place, names_bottom_up});
    }
    x.states.push_back(std::move(st));
  }

  // 9. Moves: the pieces whose place changed between consecutive states.
  auto stack_at = [](const GameState& st, int px, int py) {
    for (const auto& [place, names] : st.stacks)
      if (place.first == px && place.second == py) return names;
    return std::vector<std::string>{};
  };
  for (size_t s = 1; s < x.states.size(); ++s) {
    const GameState &p = x.states[s - 1], &q = x.states[s];
    int changed = 0;
    for (size_t i = 0; i < x.pieces.size(); ++i) {
      if (p.px[i] == q.px[i] && p.py[i] == q.py[i]) continue;
      ++changed;
      Move m;
      m.piece = x.pieces[i].name;
      m.from_x = p.px[i], m.from_y = p.py[i], m.to_x = q.px[i], m.to_y = q.py[i];
      m.from_before = stack_at(p, m.from_x, m.from_y);
      m.to_after = stack_at(q, m.to_x, m.to_y);
      m.state = static_cast<int>(s);
      x.moves.push_back(m);
    }
    if (changed != 1)
      warn("not_one_move", q.frame, false,
           "states " + std::to_string(s - 1) + " -> " + std::to_string(s) + " (frames " +
               p.frame_name + ", " + q.frame_name + "): " + std::to_string(changed) +
               " pieces changed place" +
               (changed == 0 ? " (a piece moved within its place)" : " at once"));
  }
  if (x.states.size() == 1)
    warn("one_state", -1, false,
         dir + ": one game state only (frames " + std::to_string(x.states[0].first_frame) + "-" +
             std::to_string(x.states[0].last_frame) + "): no move was seen");
  x.seconds_segment = std::chrono::duration<double>(t1 - t0).count();
  x.clauses = make_clauses(x);
  x.seconds_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return x;
}

std::string inspect_frame(const std::string& path, const ExtractOptions& opt, size_t index) {
  const SegmentParams& segment = opt.segment;
  const SceneParams& scene = opt.scene;
  const double voxel = opt.track.voxel;
  std::optional<Intrinsics> source_camera;
  const FrameRead fr = read_one_frame(path, opt.source, index, &source_camera);
  if (!fr.frame) throw std::runtime_error(fr.error);
  // The thresholds extract would use, at this frame's scale: the same camera (--focal, the
  // source's, else fitted to the points), depth noise and world-scale choice as extract.
  std::string scale_line;
  SegmentParams params = segment;
  if (opt.scale.world_scale) {
    CameraScale scale;
    try {
      scale = measure_scale(*fr.frame, segment, scale_camera(source_camera, opt.scale),
                            opt.scale.depth_noise);
      if (scale.focal > 0) scale_line = scale.text() + "\n";
    } catch (const UnusableFrame&) {
      // segment_frame below says why
    }
    params = scaled(segment, scale, scene.min_piece_width);
  } else {
    params.fixture_max_width = 0;
  }
  const Segmentation seg = segment_frame(*fr.frame, params);
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%s: %ux%u, %zu valid points\n", fr.frame->name.c_str(),
                fr.frame->width, fr.frame->height, seg.valid_points);
  out += line;
  out += scale_line;
  std::snprintf(line, sizeof line, "plane: n = (%.4f, %.4f, %.4f), d = %.4f m, %zu sampled inliers\n",
                seg.plane.normal.x, seg.plane.normal.y, seg.plane.normal.z, seg.plane.d, seg.plane_inliers);
  out += line;
  std::snprintf(line, sizeof line, "hand/arm clusters removed: %d\n", seg.hand_clusters);
  out += line;
  std::snprintf(line, sizeof line, "%-4s %-8s %-8s %7s %8s %8s %8s %7s %7s %7s  %s\n", "id", "kind", "colour",
                "points", "x", "y", "z", "bottom", "top", "extent", "rgb");
  out += line;
  std::vector<std::string> names;
  std::vector<std::vector<uint64_t>> keys;
  for (size_t i = 0; i < seg.objects.size(); ++i) {
    const Object& o = seg.objects[i];
    const bool piece = o.kind == Object::Kind::Piece;
    names.push_back(piece ? "o" + std::to_string(i + 1) : std::string());
    keys.push_back(voxel_keys(o.xyz, voxel));
    std::snprintf(line, sizeof line, "%-4s %-8s %-8s %7d %8.3f %8.3f %8.3f %7.3f %7.3f %7.3f  %d,%d,%d\n",
                  ("o" + std::to_string(i + 1)).c_str(), piece ? "object" : "surface", o.colour.c_str(),
                  o.points, o.centroid.x, o.centroid.y, o.centroid.z, o.bottom, o.top, o.extent,
                  int(std::lround(o.mean_rgb[0])), int(std::lround(o.mean_rgb[1])),
                  int(std::lround(o.mean_rgb[2])));
    out += line;
  }
  const SceneGraph g = scene_graph(seg.objects, names, keys, scene);
  out += "graph:";
  if (g.edges.empty()) out += " (no edges)";
  out += "\n";
  for (const auto& e : g.edges) out += "  " + e.a + (e.on ? " on " : " touches ") + e.b + "\n";
  return out;
}

}  // namespace onlooker::vision
