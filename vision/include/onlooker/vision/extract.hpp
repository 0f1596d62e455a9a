// `vision extract`: a recording in, observations out. Per frame segmentation (in parallel),
// tracking (in order), semantic graphs (thesis §2.5), game states, board discovery (§3.2),
// and the clause set (§3.3): facts piece/1, x/1 (y/1), colour/2, size/2, height/2, stack/1,
// positive examples on/2, move/3 and fromto/5, and the kb/bias/ files that apply.
#pragma once

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "onlooker/logic/clause_set.hpp"
#include "onlooker/vision/board.hpp"
#include "onlooker/vision/frame_source.hpp"
#include "onlooker/vision/scale.hpp"
#include "onlooker/vision/segment.hpp"
#include "onlooker/vision/track.hpp"

namespace onlooker::vision {

/// Thresholds of the sequence stages (each a flag of `vision extract`).
struct SceneParams {
  double on_tolerance = 0.015;     // |bottom of A - top of B| for A on B, metres
  double still_distance = 0.006;   // in-plane motion per frame below which a piece is still
  double move_distance = 0.03;     // in-plane displacement that counts as a move
  // A state is this many quiet frames in a row (every piece resting and still since the frame
  // before); 0: from the frame rate and the hand (see stable_time). Two is the fewest that
  // outvotes a one-frame glitch. A spurious short run mid-move does no harm: it shows the
  // state before or after the move and merges with it.
  int stable_frames = 0;
  // With a hand in view, a state lasts at least this long (seconds, at --fps): two frames of
  // a Kinect at 30 fps. Fast play rests no longer (at 16 fps and 7x pace a rest between two
  // moves lasts 2 frames: the vision matrix lost states with 0.1 s, 3 frames at an assumed
  // 30 fps); a camera of 60 fps needs 4 frames for it. Pieces that move by themselves (no
  // hand seen in the recording): the two frames that outvote a one-frame glitch.
  double stable_time = 1.0 / 15;
  // A piece seen in fewer points than this (median over the states) is too small for the
  // camera: extract refuses the recording ("refused: ..."), rather than give a wrong answer
  // (0: never refuse).
  int min_piece_points = 20;
  int min_track_frames = 5;        // tracks seen in fewer frames are noise
  double min_visible_share = 0.5;  // a piece is seen in at least this share of the frames
  double min_piece_height = 0.008;  // a piece is at least this tall (holes and marks are not)
  double min_piece_width = 0.015;   // ...and this wide: narrower objects (a pole above a stack,
                                    // a sliver of a hidden piece) are fixtures, never tracked
  bool all_objects_are_pieces = false;  // else only objects that change place are pieces
  int attribute_resolution_mm = 2;  // sizes/heights this close are one value (measurement noise)
  // No flags (fixed choices):
  int min_stable_frames = 2;        // frames: the fewest that outvote a one-frame glitch
  double still_run_drift = 2;       // a still run's footprint centre stays within this many
                                    // --still-distance of its first frame's (the noise either way)
  double on_rise = 0.5;             // A on B: A's bottom at least this share of --on-tolerance
                                    // above B's bottom (side by side is not on)
  double contact_margin = 0.02;     // metres: footprints this close are tested for touching voxels
};

/// How the thresholds follow the camera (scale.hpp). With world_scale (the default), the
/// recording's first usable frame gives the focal length (the source's camera, --focal, or
/// fitted to the points), the table's distance and the depth noise, and every threshold in
/// points, millimetres or frames that the user did not give follows them, never below its
/// default; without it, every threshold is as given (the fixed values of a 640x480 Kinect-like
/// camera a metre away).
struct ScaleOptions {
  bool world_scale = true;         // --no-world-scale: off
  double focal = 0;                // --focal: pixels (0: the source's camera, else fitted)
  double depth_noise = 0;          // --depth-noise: k of sigma(z) = k z^2 (0: estimated)
  double fps = 30;                 // --fps: frames per second of a recording without time
                                   // stamps (a PCD folder; OpenNI's Kinect runs at 30)
};

struct ExtractOptions {
  SourceOptions source;            // --format, --camera, --max-time-difference
  SegmentParams segment;
  TrackParams track;
  SceneParams scene;
  BoardParams board;
  ScaleOptions scale;
  int first_frame = 0;             // --frames A:B (B exclusive; -1 = to the end)
  int last_frame = -1;
  int threads = 2;
  bool strict = false;  // an unusable frame (unreadable, degenerate) is an error, not
                        // a skip with a warning
  bool goal_examples = true;  // goal/1 examples from the final state (--no-goal: false, for
                              // free play); start/1 examples are always written
  std::function<void(size_t done, size_t total)> progress;   // may be empty
  std::function<void(const std::string&)> warn;              // may be empty
  /// --trace: per frame, every object with its track, and why each frame is quiet or not.
  std::function<void(const std::string&)> trace;             // may be empty
};

/// A node-edge view of one frame: board "board" plus pieces.
struct SceneGraph {
  struct Edge {
    std::string a, b;   // on: a is on b (b may be "board"); contact: unordered, a < b
    bool on = false;
  };
  std::vector<std::string> nodes;
  std::vector<Edge> edges;
};

/// One resting configuration of the game.
struct GameState {
  int frame = 0;                   // representative frame (middle of the still run)
  int first_frame = 0, last_frame = 0;
  std::string frame_name;
  SceneGraph graph;
  /// Per piece (same order as Extraction::pieces): position and place.
  std::vector<Vec3> positions;     // board frame, metres (z = bottom height)
  std::vector<int> px, py;         // place numbers (py all 0 in 1-D)
  /// Stacks per place, bottom to top: key (x, y) -> piece names.
  std::vector<std::pair<std::pair<int, int>, std::vector<std::string>>> stacks;
};

struct Move {
  std::string piece;
  int from_x = 0, from_y = 0, to_x = 0, to_y = 0;
  std::vector<std::string> from_before, to_after;
  int state = 0;                   // index of the state after the move
};

struct PieceInfo {
  std::string name;
  int track = 0;
  std::string colour;
  int size_mm = 0;                 // mean of its board-frame box sides, median over states
  int height_mm = 0;
  std::array<double, 3> mean_rgb{};
  int frames_seen = 0;
};

/// One thing `vision extract` warns about, as states.json's `warnings` keep it. Kinds (a frame
/// of each of the first six is skipped):
///   unreadable_frame   the source cannot read it (not a PCD, truncated, unorganized, a
///                      dangling link or a folder named like a frame, ...)
///   no_valid_points    every point NaN, or none in the depth range (coordinates at 1e30)
///   no_table_plane     no table plane in view
///   too_many_clusters  more clusters above the table than a game has
///   too_many_objects   more objects than --max-objects
///   source             the recording holds something that is not a frame (a dangling link
///                      with another name, TUM images that pair with nothing)
///   no_camera_scale    no frame gave the camera scale: the thresholds are as given
///   not_one_move       two states apart by no or by more than one piece changing place
///   no_game            no piece changed place (the output has no examples)
///   one_state          one state only: no move was seen
///   final_state_seen_before  the recording ends in a state seen earlier: no goal/1
///                      examples (add_goal_examples)
struct Warning {
  std::string kind;
  int frame = -1;        // the frame's number in the recording (-1: not about one frame)
  std::string file;      // and its name
  bool skipped = false;  // the frame was left out
  std::string message;   // the text printed
};

/// Everything `vision extract` found.
struct Extraction {
  std::vector<std::string> frame_names;     // frames used, in order
  int first_frame = 0, end_frame = 0;       // the frames of the recording looked at (end exclusive)
  std::vector<std::string> skipped;         // messages about frames skipped
  std::vector<Warning> warnings;            // every warning, in the order given
  int width = 0, height = 0;
  Plane plane;
  std::vector<PieceInfo> pieces;
  std::vector<GameState> states;
  std::vector<Move> moves;
  Board board;
  CameraScale scale;                        // what the camera resolves (focal 0: not measured)
  int stable_frames = 0;                    // the quiet frames a state needed
  std::vector<std::string> notes;           // the scale and one line per established track (--verbose)
  double seconds_segment = 0, seconds_total = 0;
  logic::ClauseSet clauses;
};

/// A recording the camera cannot resolve (a piece seen in fewer than
/// SceneParams::min_piece_points points): its message starts with the folder and "refused:".
struct Refused : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Runs the whole pipeline over the recording `dir` (opened as options.source says). A frame
/// that cannot be used is skipped with a Warning (options.strict: an error). Throws
/// std::runtime_error with a message naming the folder or frame on bad input (no frames, no
/// usable frame, frames of different sizes), Refused when a piece is too small for the
/// camera.
Extraction extract(const std::string& dir, const ExtractOptions& options);
/// The same over an opened source.
Extraction extract(const FrameSource& source, const ExtractOptions& options);

/// Builds the clause set of an extraction (called by extract; public for tests): facts,
/// examples and `:- ensure_loaded(bias/NAME)` directives (obs::bias_files), no modes.
logic::ClauseSet make_clauses(const Extraction& x);

/// The state id (s1, s2, ... in order of first observation; a configuration seen again keeps
/// its id) of each of x.states, as the clause set names them.
std::vector<std::string> state_ids(const Extraction& x);

/// Adds the start and goal examples to x.clauses (docs/clause-sets.md): start(First) positive
/// and start(S) negative for every other state id; with `goal`, goal(Last) positive and goal(S)
/// negative for every other id — unless the final state was seen before, which adds a
/// Warning of kind final_state_seen_before to x.warnings and returns it, or is the only
/// state (no goal examples; extract() has warned one_state);
/// and the directive `:- ensure_loaded(bias/goal).`. Nothing when no state was seen.
/// extract() calls it last, with goal = ExtractOptions::goal_examples.
std::optional<Warning> add_goal_examples(Extraction& x, bool goal);

/// The states.json document (frames, graphs, representation, board, moves), written by
/// obs::states_to_json.
std::string states_json(const Extraction& x);
/// The Graphviz text of one state's semantic graph.
std::string graph_dot(const SceneGraph& g, const std::string& title);

/// The file every output folder holds: `--force` replaces only a folder that has it.
extern const char* const kOutputMarker;

/// Checks, before any work, that `out_dir` can be written: its parent exists; it is absent,
/// empty, or (with `force`) an earlier output folder (it holds kOutputMarker); and it is
/// neither the recording `input_dir` nor inside it nor around it (refused even with
/// `force`). Throws std::runtime_error naming the folders.
void check_output(const std::string& out_dir, bool force, const std::string& input_dir = {});

/// Writes clauses.json, clauses.pl, states.json, graphs/state_NNN.dot and kOutputMarker into
/// `out_dir`, through a temporary sibling folder renamed at the end (no half-written output),
/// after check_output. Throws std::runtime_error.
void write_output(const Extraction& x, const std::string& out_dir, bool force,
                  const std::string& input_dir = {});

/// `vision inspect`: segments one frame and describes its plane, objects and graph as text,
/// with the thresholds extract would use at its scale (options.scale, the source's camera).
/// `path` is a .pcd file, or a recording folder (opened as options.source says) of which
/// frame `index` is taken. Throws std::runtime_error naming the frame on bad input.
std::string inspect_frame(const std::string& path, const ExtractOptions& options, size_t index = 0);

/// Semantic graph of one frame's objects (pieces named by `names`, "" = not a piece).
SceneGraph scene_graph(const std::vector<Object>& objects, const std::vector<std::string>& names,
                       const std::vector<std::vector<uint64_t>>& keys, const SceneParams& params);

/// Whether object i rests on something (the board, a surface or another object).
std::vector<bool> supported(const std::vector<Object>& objects, const SceneParams& params);
/// Whether object a rests on object b.
bool rests_on(const Object& a, const Object& b, const SceneParams& params);

}  // namespace onlooker::vision
