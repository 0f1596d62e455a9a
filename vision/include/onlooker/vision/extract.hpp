// `vision extract`: a recording in, observations out. Per frame segmentation (in parallel),
// tracking (in order), semantic graphs (thesis §2.5), game states, board discovery (§3.2),
// and the clause set (§3.3): facts piece/1, x/1 (y/1), colour/2, size/2, height/2, stack/1,
// positive examples on/2, move/3 and fromto/5, and the kb/bias/ files that apply. The
// result types are in extraction.hpp, the output folder in output.hpp.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "onlooker/logic/clause_set.hpp"
#include "onlooker/vision/board.hpp"
#include "onlooker/vision/extraction.hpp"
#include "onlooker/vision/frame_source.hpp"
#include "onlooker/vision/scale.hpp"
#include "onlooker/vision/scene_graph.hpp"
#include "onlooker/vision/segment.hpp"
#include "onlooker/vision/track.hpp"

namespace onlooker::vision {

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
  bool drawn = false;         // two players: the recorded game ended drawn (--drawn): draw/1,
                              // not wins/2 for the last mover
  bool goal_examples = true;  // goal/1 examples from the final state (--no-goal: false, for
                              // free play); start/1 examples are always written
  std::function<void(size_t done, size_t total)> progress;   // may be empty
  std::function<void(const std::string&)> warn;              // may be empty
  /// --trace: per frame, every object with its track, and why each frame is quiet or not.
  std::function<void(const std::string&)> trace;             // may be empty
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
/// Two-player recordings (x.board.sides.two_player) instead: with `goal`, wins(Last, P) for
/// the player P of the last move, or with `drawn` draw(Last); no start/1, no directive.
std::optional<Warning> add_goal_examples(Extraction& x, bool goal, bool drawn = false);

/// `vision inspect`: segments one frame and describes its plane, objects and graph as text,
/// with the thresholds extract would use at its scale (options.scale, the source's camera).
/// `path` is a .pcd file, or a recording folder (opened as options.source says) of which
/// frame `index` is taken. Throws std::runtime_error naming the frame on bad input.
std::string inspect_frame(const std::string& path, const ExtractOptions& options, size_t index = 0);

}  // namespace onlooker::vision
