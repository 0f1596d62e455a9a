// What `vision extract` finds in a recording: pieces, states, moves, the board, warnings
// and the clause set (the result types of extract(), see extract.hpp).
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "onlooker/logic/clause_set.hpp"
#include "onlooker/vision/board.hpp"
#include "onlooker/vision/scale.hpp"
#include "onlooker/vision/scene_graph.hpp"
#include "onlooker/vision/segment.hpp"

namespace onlooker::vision {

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
  int turn = -1;                   // two players: the side (kSideNames) whose turn it is
};

struct Move {
  std::string piece;
  int from_x = 0, from_y = 0, to_x = 0, to_y = 0;
  std::vector<std::string> from_before, to_after;
  int state = 0;                   // index of the state after the move
  int player = -1;                 // two players: the side (kSideNames) that made it
};

struct PieceInfo {
  std::string name;
  int track = 0;
  std::string colour;
  int size_mm = 0;                 // mean of its board-frame box sides, median over states
  int height_mm = 0;
  std::array<double, 3> mean_rgb{};
  int frames_seen = 0;
  int owner = -1;                  // two players: the side (kSideNames) it belongs to, if known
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
  std::vector<int> players;                 // two players (board.sides.two_player): their sides,
                                            // in turn order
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

}  // namespace onlooker::vision
