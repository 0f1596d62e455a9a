// What the sequence stages of `vision extract` hand on (extract.cpp wires them, in the order
// data flows):
//   pipeline/thresholds.cpp  0. the camera scale and the thresholds that follow from it
//   pipeline/frames.cpp      1. every frame segmented on a worker pool (the plane chained)
//   track/track.cpp          2. objects tracked over the frames (tracker and stitching)
//   track/pieces.cpp         3. which tracks are pieces
//   track/permanence.cpp     4. where a piece is while it is not seen
//   states/quiet_runs.cpp    5. quiet frames, still runs and the states they make
//   states/refusals.cpp         recordings the camera cannot resolve (Refused)
//   board/attributes.cpp     6. the board's places, names and attributes of the pieces
//   states/states.cpp        7. every state's graph, positions and stacks; the moves
// Trace events (pipeline/trace.cpp) are built by the driver from these results.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "onlooker/vision/extract.hpp"

namespace onlooker::vision::pipeline {

/// One frame after segmentation: its tracked objects, surfaces and voxel keys, or why it
/// is skipped.
struct FrameResult {
  std::string read_error;      // unreadable or unusable (see Warning's kinds): skipped
  const char* kind = nullptr;  // ... the warning's kind
  std::string fatal;           // anything else: the run stops
  uint32_t width = 0, height = 0;
  int hand_clusters = 0;
  double hand_u = 0;           // where the hand is (Segmentation::hand_u), when hand_points > 0
  int hand_points = 0;
  double hand_u_min = 0, hand_u_max = 0;  // the in-plane u the hand's footprint spans
  Plane plane;
  std::vector<Object> objects;   // pieces (tracked), xyz dropped
  std::vector<Object> surfaces;  // board surface parts
  std::vector<std::vector<uint64_t>> keys;
};

double in_plane_distance(const Object& a, const Object& b);
std::string piece_name(int i);

// --- 0. thresholds
/// The thresholds of one recording: the options' own, or (world scale) the camera's.
struct Thresholds {
  CameraScale scale;
  SegmentParams segment;
  SceneParams scene;
  BoardParams board;
  int height_resolution_mm = 2;  // heights this close are one value
};
/// The camera the scale is measured with: --focal, else the source's, else none (fitted).
std::optional<Intrinsics> scale_camera(std::optional<Intrinsics> source, const ScaleOptions& o);
/// Measures the scale on the first usable frame of source frames first..first+n-1.
Thresholds derive_thresholds(const FrameSource& source, size_t first, size_t n, const ExtractOptions& opt);

// --- 1. frames
/// Segments frames first..first+n-1 on opt.threads workers; each frame's table plane comes
/// from the previous frame's, whatever the threads (pipeline/frames.cpp).
std::vector<FrameResult> segment_frames(const FrameSource& source, size_t first, size_t n, const Thresholds& th,
                                        const ExtractOptions& opt);

/// The usable frames once tracked: every stage after tracking reads them through this.
struct Sequence {
  std::vector<FrameResult> results;
  std::vector<size_t> used;           // indices into results, in order
  std::vector<Track> tracks;
  std::vector<std::vector<bool>> support;  // per frame, per tracked object: rests on something
  int frames() const { return static_cast<int>(used.size()); }
  const FrameResult& at(int f) const { return results[used[f]]; }
  /// Track t's object in frame f, or nullptr.
  const Object* obj(int t, int f) const {
    const int o = tracks[t].obs[f];
    return o < 0 ? nullptr : &results[used[f]].objects[o];
  }
  /// Whether track t's object in frame f (which must exist) rests on something.
  bool rests(int t, int f) const { return support[f][tracks[t].obs[f]]; }
};

// --- 2. tracking
/// Tracks the objects of the used frames and computes every object's support.
void track_frames(Sequence& seq, const TrackParams& track, const SceneParams& scene);

// --- 3. pieces
/// Seen in most frames (a duplicate or a passing fragment is not), and standing up.
bool established(const Sequence& seq, const Track& t, const SceneParams& scene);
/// One object per still, resting run of at least --stable-frames frames of track t.
std::vector<const Object*> still_runs(const Sequence& seq, int t, const SceneParams& scene);
/// Whether two of the runs are more than --move-distance apart.
bool rests_at_two_places(const std::vector<const Object*>& runs, const SceneParams& scene);
/// A track of at least --min-track-frames frames, summarised for --verbose.
struct TrackSummary {
  int track = 0;
  int colour_class = 0;
  int frames_seen = 0, resting = 0;
  double span = 0;                   // metres: farthest from where it first rested
  bool piece = false;
};
struct Pieces {
  std::vector<int> tracks;           // piece tracks, sorted
  std::vector<TrackSummary> summaries;
};
struct PieceParams {
  double same_shape = 0.15;      // share of width and height within which an unmoved object
                                 // is shaped like a moved piece (and so a piece too)...
  double size_resolution = 0;    // ...or within these (metres), the camera's resolution of a
  double height_resolution = 0;  // size and a height (Thresholds): closer cannot be told apart
};
Pieces select_pieces(const Sequence& seq, const SceneParams& scene, const PieceParams& p = {});

// --- 4. object permanence
struct PermanenceParams {
  double same_spot = 0.5;            // share of --move-distance within which a piece stays put
  double same_top = 0.5;             // share of --on-tolerance its top may move while hidden
};
struct Permanence {
  /// seen_at[t][f]: the frame whose observation stands for piece track t in frame f, -1
  /// when none does.
  std::vector<std::vector<int>> seen_at;
  const Object* piece_at(const Sequence& seq, int t, int f) const {
    return seen_at[t][f] < 0 ? nullptr : seq.obj(t, seen_at[t][f]);
  }
  bool rests_at(const Sequence& seq, int t, int f) const {
    const int g = seen_at[t][f];
    return g >= 0 && seq.rests(t, g);
  }
};
Permanence object_permanence(const Sequence& seq, const std::vector<int>& pieces, const SceneParams& scene,
                             const PermanenceParams& p = {});

// --- 5. quiet runs and states
struct Run {
  int first = 0, last = 0;
};
/// Quiet frames: every piece resting, and still since the frame before where it was seen there.
std::vector<char> quiet_frames(const Sequence& seq, const std::vector<int>& pieces, const Permanence& perm,
                               const SceneParams& scene);
struct StateRuns {
  std::vector<Run> runs;             // runs of at least --stable-frames quiet frames
  std::vector<Run> states;           // runs with one configuration merged
  std::vector<int> rep;              // representative frame of each state
};
StateRuns state_runs(const Sequence& seq, const std::vector<int>& pieces, const Permanence& perm,
                     const std::vector<char>& quiet, const SceneParams& scene);

// --- refusals (states/refusals.cpp): throw Refused
struct RefusalParams {
  int lost_piece_factor = 2;         // a piece the camera keeps losing: in fewer than this many
                                     // times --min-piece-points (median)
};
void refuse_unseen(const std::string& dir, const std::vector<int>& pieces, const Thresholds& th);
void refuse_lost(const std::string& dir, const Sequence& seq, const Thresholds& th, const RefusalParams& p = {});
void refuse_small(const std::string& dir, const Sequence& seq, const std::vector<int>& pieces,
                  const Permanence& perm, const std::vector<int>& rep, const Thresholds& th);

// --- 6a. the table's sides (board/sides.cpp)
/// The board surface's footprint over the state frames `rep`, whether arms reach in from
/// both sides of it (two players), and the first state's pieces beside it (the supplies).
/// `arm_length`: --hand-min-extent, the least length of an arm (TableSides::arm_length).
TableSides find_sides(const Sequence& seq, const std::vector<int>& pieces, const Permanence& perm,
                      const std::vector<int>& rep, const Plane& plane, double arm_length = 0);
/// The side (0 left, 1 right of the board's centre) the arm reaches in from between frames a
/// and b (exclusive): the end of its footprint farther from the board's centre, weighted by
/// its points, over the frames where it spans at least `sides.arm_length`; -1 when no arm
/// is seen there.
int hand_side(const Sequence& seq, int a, int b, const TableSides& sides);
/// Two-player boards: places added along each grid axis, at the pitch of the places found,
/// where their numbers skip one and beyond them while three quarters of the next square lie
/// over the board's footprint (Board::sides.board_box): a row or column no piece reached
/// (Connect Four's top row in a short game, a column in the middle) is still the board's.
void extend_to_footprint(Board& board);

// --- 6. board and attributes
struct AttributeParams {
  double place_gap = 0.75;           // places are at least this share of the narrowest piece apart
};
/// The board from the pieces' footprints in every state (two players: those over the
/// board's footprint; `sides` is kept in Board::sides).
Board find_board(const Sequence& seq, const std::vector<int>& pieces, const Permanence& perm,
                 const std::vector<int>& rep, const Vec3& normal, const Thresholds& th,
                 const TableSides& sides = {}, const AttributeParams& p = {});
/// The pieces, named in reading order of the first state, with their attributes.
std::vector<PieceInfo> piece_attributes(const Sequence& seq, const std::vector<int>& pieces, const Permanence& perm,
                                        const std::vector<int>& rep, const Board& board, const Thresholds& th);

// --- 7. states and moves
void make_states(Extraction& x, const Sequence& seq, const std::vector<int>& pieces, const Permanence& perm,
                 const StateRuns& runs, int first_frame, const SceneParams& scene);
/// The moves; `warn(state index)` for two states apart by no or more than one change. In a
/// two-player recording a piece carried from the board to a put-aside place is the one a
/// move captured, not a move.
void make_moves(Extraction& x, const std::function<void(size_t state, int changed)>& not_one_move);
/// Two-player recordings (x.board.sides.two_player), before make_moves: a state reached by
/// carrying captured pieces aside only is the middle of a capture, not a state of the game.
void drop_capture_states(Extraction& x);
/// Two-player recordings, after make_moves: the owner of each piece (the side of the supply
/// it waits in at the first state, else the side of the hand that first moves it, else the
/// owner of the pieces of its colour), the players in turn order, each move's player and
/// each state's turn. `first_frame`: the recording's frame of seq's first.
void assign_turns(Extraction& x, const Sequence& seq, int first_frame);

// --- trace events (pipeline/trace.cpp), JSON lines
std::string trace_frame_event(const Sequence& seq, int f, const std::string& name);
std::string trace_quiet_event(const Sequence& seq, int f, const std::string& name, bool quiet,
                              const std::vector<int>& pieces, const Permanence& perm);

}  // namespace onlooker::vision::pipeline
