// Semantic graphs (thesis §2.5): which object rests on which, from footprints and heights.
// SceneParams also holds the thresholds of the later sequence stages (quiet runs, states,
// piece selection), which read the same on/still/move distances.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "onlooker/vision/segment.hpp"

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
  double seen_floor = 0.008;        // metres, set from --min-height: segmentation keeps no point
                                    // lower, so an object on the table is seen from here up
};

/// How tall an object stands: its seen span, or, when it is not over a board surface and its
/// lowest seen points lie at the seen floor (within --on-tolerance), its top: it stands on
/// the table and the floor hid its foot (a 12 mm counter above an 8 mm floor shows a 4 mm
/// span). Over a board the span is the height: a 2 cm board's top lies within the floor's
/// tolerance, and a square's mark on it must not stand as tall as the board.
inline double standing_height(const Object& o, const SceneParams& s) {
  return !o.over_board && o.bottom <= s.seen_floor + s.on_tolerance ? o.top : o.top - o.bottom;
}

/// A node-edge view of one frame: board "board" plus pieces.
struct SceneGraph {
  struct Edge {
    std::string a, b;   // on: a is on b (b may be "board"); contact: unordered, a < b
    bool on = false;
  };
  std::vector<std::string> nodes;
  std::vector<Edge> edges;
};

/// Semantic graph of one frame's objects (pieces named by `names`, "" = not a piece).
SceneGraph scene_graph(const std::vector<Object>& objects, const std::vector<std::string>& names,
                       const std::vector<std::vector<uint64_t>>& keys, const SceneParams& params);

/// Whether object i rests on something (the board, a surface or another object).
std::vector<bool> supported(const std::vector<Object>& objects, const SceneParams& params);
/// Whether object a rests on object b.
bool rests_on(const Object& a, const Object& b, const SceneParams& params);

}  // namespace onlooker::vision
