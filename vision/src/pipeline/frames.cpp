// 1. Per frame, on `threads` workers. The one state carried from frame to frame, the table
// plane, is passed on in frame order: a worker reads and masks its frame in parallel, waits
// for the previous frame's plane, chooses its own (cheap while the prior holds) and passes it
// on, then segments in parallel. So the result is the same for any number of threads and any
// scheduling: frame i's plane comes from frame i-1's, exactly as on one thread.
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <functional>
#include <mutex>

#include "onlooker/logic/workers.hpp"
#include "pipeline/sequence.hpp"

namespace onlooker::vision::pipeline {

namespace {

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

}  // namespace

std::vector<FrameResult> segment_frames(const FrameSource& source, size_t first, size_t n,
                                        const Thresholds& th, const ExtractOptions& opt) {
  std::vector<FrameResult> results(n);
  std::atomic<bool> stop{false};
  std::mutex chain_mutex;
  std::condition_variable chain_turn;
  size_t chain_next = 0;       // the frame whose turn it is to choose its plane
  std::optional<Plane> prior;  // the plane of the latest frame that had one
  logic::WorkerPool pool(logic::workers_for(static_cast<unsigned>(std::max(1, opt.threads)), n));
  // Reused by each worker: one allocation per worker, not per frame.
  std::vector<Frame> frames(pool.size());
  std::vector<std::vector<uint8_t>> masks(pool.size());
  auto job = [&](size_t i, unsigned w) {
    if (stop) return;
    Frame& frame = frames[w];
    std::vector<uint8_t>& mask = masks[w];
    FrameResult& r = results[i];
    const std::string read_error = source.read_into(first + i, frame);
    const bool readable = read_error.empty();
    Segmentation base;
    std::string unusable;
    if (!readable) {
      r.read_error = read_error;
      r.kind = "unreadable_frame";
    } else {
      try {
        base.valid_points = pass_through(frame, th.segment, mask);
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
          base.plane =
              table_plane(frame, mask, th.segment, from ? &*from : nullptr, &base.plane_inliers);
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
        Segmentation seg = segment_on_plane(frame, th.segment, mask, std::move(base));
        r.plane = seg.plane;
        r.hand_clusters = seg.hand_clusters;
        r.hand_u = seg.hand_u;
        r.hand_points = seg.hand_points;
        r.hand_u_min = seg.hand_u_min;
        r.hand_u_max = seg.hand_u_max;
        // The board's top: what stands over a board surface and does not rise above that
        // top by a piece's height (its side faces, a square's edge) is part of the board.
        // A piece waiting on the table beside the board (a player's supply) is lower than
        // the board's top and still a piece.
        double board_top = 0;
        std::vector<const Object*> boards;
        for (const auto& o : seg.objects)
          if (o.kind == Object::Kind::Surface) {
            board_top = std::max(board_top, o.top);
            boards.push_back(&o);
          }
        auto over_a_board = [&](const Object& o) {
          for (const Object* b : boards)
            if (o.plane_u >= b->plane_box[0] && o.plane_u <= b->plane_box[1] &&
                o.plane_v >= b->plane_box[2] && o.plane_v <= b->plane_box[3])
              return true;
          return false;
        };
        // Whether another object of the frame (not a board surface) lies under o's
        // footprint, its top no higher than o's bottom and a tolerance.
        auto above_another = [&](const Object& o) {
          for (const Object& b : seg.objects)
            if (&b != &o && b.kind != Object::Kind::Surface &&
                b.top <= o.bottom + th.scene.on_tolerance && o.plane_box[0] <= b.plane_box[1] &&
                b.plane_box[0] <= o.plane_box[1] && o.plane_box[2] <= b.plane_box[3] &&
                b.plane_box[2] <= o.plane_box[3])
              return true;
          return false;
        };
        for (auto& o : seg.objects) {
          // Over the board: inside a board surface's footprint, or (where the hand hides
          // part of the board, so its surfaces' footprints shrink) with its lowest points
          // nearer the board's top than the seen floor.
          const bool at_board_top =
              !boards.empty() && o.bottom >= 0.5 * (th.scene.seen_floor + board_top);
          o.over_board = o.kind != Object::Kind::Surface && (at_board_top || over_a_board(o));
          // Cut by the hand: what borders the hand's silhouette in the image (hand_gap: a
          // grid neighbour across the sensor's band at an occluding edge) may be a part of
          // something the hand hides. Beside a board, the hand cuts the board's rim (its
          // side face and the edge of its top, 10-18 mm up to the board's top) out of the
          // board's surfaces: a low object cut by the hand is the board's, as everything
          // lower than the board's top once was. A piece waiting beside the board (a
          // player's supply) borders the hand only in the few frames the hand passes by or
          // picks it up, and is seen whole in the others (object permanence keeps it).
          const bool cut_by_hand = !boards.empty() && o.hand_gap >= 0;
          // Flat but afloat: over a board, a flat object whose lowest points lie more than
          // a piece's least height above the board's top, away from the hand's silhouette
          // (a fragment of the fingers is afloat and flat too), is no board part or mark
          // (those lie at the board's top) but the top of a piece whose lower part the view
          // hides or a surface of its colour took: a knight seen from above on a square of
          // its colour shows its top face alone, 3 mm of span 42 mm over the board; a
          // bishop seen from above, its head (5 mm) over the body it hides. It is an object,
          // not a fixture. Where no other object lies under it (the top disk of a tower
          // rests on the disk below), the board's top is where it would stand
          // (top_face_base; extract decides, see there); a fixture keeps nothing.
          const bool afloat =
              o.over_board && o.hand_gap < 0 && o.bottom > board_top + th.scene.min_piece_height;
          if (afloat && o.top - o.bottom < th.scene.min_piece_height && !above_another(o))
            o.top_face_base = board_top;
          // Board parts, marks, poles and slivers are fixtures: never tracked, but a
          // piece may rest on them.
          if (o.kind == Object::Kind::Surface || o.extent < th.scene.min_piece_width ||
              (standing_height(o, th.scene) < th.scene.min_piece_height && !afloat) ||
              (o.top < board_top + th.scene.min_piece_height && (o.over_board || cut_by_hand))) {
            o.top_face_base = -1;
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
  };
  // Indices are handed out in frame order, so a frame waiting for its turn in the plane
  // chain waits only for frames already being worked on.
  pool.run_indices(n, job, opt.progress);
  return results;
}

}  // namespace onlooker::vision::pipeline
