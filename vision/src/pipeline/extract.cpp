// `vision extract`: the pipeline's driver. It wires the stages (pipeline/sequence.hpp) in
// the order data flows — thresholds, frames, tracking, pieces, permanence, quiet runs,
// board and attributes, states, moves, clauses — and turns their results into warnings,
// notes and --trace events; no stage prints.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "onlooker/vision/extract.hpp"
#include "onlooker/vision/frame_source.hpp"
#include "pipeline/sequence.hpp"

namespace onlooker::vision {

Extraction extract(const std::string& dir, const ExtractOptions& opt) {
  const auto source = open_source(dir, opt.source);
  return extract(*source, opt);
}

Extraction extract(const FrameSource& source, const ExtractOptions& opt) {
  using namespace pipeline;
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

  // 0. Thresholds, 1. frames.
  Thresholds th = derive_thresholds(source, a, n, opt);
  Sequence seq;
  seq.results = segment_frames(source, a, n, th, opt);
  const auto t1 = std::chrono::steady_clock::now();

  // 2. In order: skip unusable frames, stop at the first fatal one, check sizes.
  for (size_t i = 0; i < n; ++i) {
    const FrameResult& r = seq.results[i];
    if (!r.fatal.empty()) throw std::runtime_error(r.fatal);
    if (!r.read_error.empty()) {
      if (opt.strict) throw std::runtime_error(r.read_error);
      x.skipped.push_back(r.read_error + " (skipped)");
      warn(r.kind, a + static_cast<int>(i), true, x.skipped.back());
      continue;
    }
    const std::string name = source.name(a + i);
    if (seq.used.empty()) {
      x.width = static_cast<int>(r.width);
      x.height = static_cast<int>(r.height);
      x.plane = r.plane;
    } else if (static_cast<int>(r.width) != x.width || static_cast<int>(r.height) != x.height) {
      throw std::runtime_error(name + ": frame is " + std::to_string(r.width) + "x" +
                               std::to_string(r.height) + " but " + x.frame_names.front() +
                               " is " + std::to_string(x.width) + "x" + std::to_string(x.height) +
                               "; all frames of a recording must have one size");
    }
    seq.used.push_back(i);
    x.frame_names.push_back(name);
  }
  if (seq.used.empty())
    throw std::runtime_error(dir + ": none of the " + std::to_string(n) + " frames could be used (" +
                             x.skipped.front() + ")");
  if (opt.scale.world_scale && !(th.scale.table_depth > 0))
    warn("no_camera_scale", -1, false,
         dir +
             ": no frame gave the camera scale (no table plane in any frame read for it): every "
             "threshold is as given");

  // A hand is seen when hand clusters are in as many frames as make a track.
  int hand_frames = 0;
  for (size_t i : seq.used) hand_frames += seq.results[i].hand_clusters > 0;
  const bool hand = hand_frames >= th.scene.min_track_frames;
  // A state needs this many quiet frames: with a hand in view, --stable-time at the frame
  // rate; pieces that move by themselves, two (see SceneParams::stable_time).
  if (th.scene.stable_frames <= 0) {
    const int fewest = th.scene.min_stable_frames;
    th.scene.stable_frames =
        hand ? std::max(fewest, static_cast<int>(std::lround(th.scene.stable_time * opt.scale.fps))) : fewest;
  }
  x.stable_frames = th.scene.stable_frames;
  x.scale = th.scale;
  // A flat top afloat over the board (frames.cpp) is a piece's top, its lower part hidden,
  // where a hand moves the pieces: a carried piece borders the hand's silhouette and is no
  // such top. It stands on the board. Pieces that move by themselves are afloat and flat when
  // carried over the board too (a disk still for two frames at the top of its lift, seen from
  // above), so there it keeps the bottom it is seen at (an object that does not rest).
  if (hand)
    for (size_t i : seq.used)
      for (Object& o : seq.results[i].objects)
        if (o.top_face_base >= 0) o.bottom = o.top_face_base;
  if (th.scale.focal > 0) {
    x.notes.push_back(th.scale.text());
    char line[320];
    std::snprintf(line, sizeof line,
                  "thresholds: clusters from %d points, table inliers within %.1f mm, still below %.1f mm a frame, "
                  "on within %.1f mm, sizes within %d mm and heights within %d mm are one, states of %d quiet frames",
                  th.segment.min_points, 1000 * th.segment.plane_distance, 1000 * th.scene.still_distance,
                  1000 * th.scene.on_tolerance, th.scene.attribute_resolution_mm, th.height_resolution_mm,
                  th.scene.stable_frames);
    x.notes.push_back(line);
  }

  // 2. Tracking.
  track_frames(seq, opt.track, th.scene);
  const SceneParams& scene = th.scene;
  const int F = seq.frames();
  if (opt.trace)
    for (int f = 0; f < F; ++f) opt.trace(trace_frame_event(seq, f, x.frame_names[f]));

  // 3. Pieces.
  PieceParams piece_params;
  piece_params.size_resolution = 1e-3 * scene.attribute_resolution_mm;
  piece_params.height_resolution = 1e-3 * th.height_resolution_mm;
  const Pieces found = select_pieces(seq, scene, piece_params);
  const std::vector<int>& piece_tracks = found.tracks;
  for (const TrackSummary& s : found.summaries) {
    char line[200];
    std::snprintf(line, sizeof line, "track %d %s: seen in %d frames, resting in %d, moved up to %.3f m%s", s.track,
                  colour_names()[s.colour_class].c_str(), s.frames_seen, s.resting, s.span,
                  s.piece ? " (moves: a piece)" : "");
    x.notes.push_back(line);
  }

  // 4. Object permanence, 5. quiet frames and states.
  const Permanence perm = object_permanence(seq, piece_tracks, scene);
  const std::vector<char> quiet = quiet_frames(seq, piece_tracks, perm, scene);
  if (opt.trace)
    for (int f = 0; f < F; ++f) opt.trace(trace_quiet_event(seq, f, x.frame_names[f], quiet[f], piece_tracks, perm));
  const StateRuns runs = state_runs(seq, piece_tracks, perm, quiet, scene);
  refuse_unseen(dir, piece_tracks, th);
  refuse_lost(dir, seq, th);
  if (piece_tracks.empty() || runs.states.empty()) {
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
  refuse_small(dir, seq, piece_tracks, perm, runs.rep, th);

  // 6. Board and attributes, 7. states and moves.
  const TableSides sides =
      find_sides(seq, piece_tracks, perm, runs.rep, x.plane, th.segment.hand_min_extent);
  x.board = find_board(seq, piece_tracks, perm, runs.rep, x.plane.normal, th, sides);
  extend_to_footprint(x.board);
  x.pieces = piece_attributes(seq, piece_tracks, perm, runs.rep, x.board, th);
  make_states(x, seq, piece_tracks, perm, runs, a, scene);
  drop_capture_states(x);
  make_moves(x, [&](size_t s, int changed) {
    const GameState &p = x.states[s - 1], &q = x.states[s];
    warn("not_one_move", q.frame, false,
         "states " + std::to_string(s - 1) + " -> " + std::to_string(s) + " (frames " + p.frame_name + ", " +
             q.frame_name + "): " + std::to_string(changed) + " pieces changed place" +
             (changed == 0 ? " (a piece moved within its place)" : " at once"));
  });
  assign_turns(x, seq, a);
  if (x.states.size() == 1)
    warn("one_state", -1, false,
         dir + ": one game state only (frames " + std::to_string(x.states[0].first_frame) + "-" +
             std::to_string(x.states[0].last_frame) + "): no move was seen");
  x.seconds_segment = std::chrono::duration<double>(t1 - t0).count();
  x.clauses = make_clauses(x);
  if (const auto w = add_goal_examples(x, opt.goal_examples, opt.drawn); w && opt.warn) opt.warn(w->message);
  x.seconds_total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return x;
}

}  // namespace onlooker::vision
