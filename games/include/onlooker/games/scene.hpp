// The recorded scene: the virtual depth camera, the primitives that make up table, board,
// poles/holes, pieces and the hand with its arm, and the timeline that turns a move list
// into per-frame piece poses and hand poses at a human pace.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "onlooker/games/game.hpp"
#include "onlooker/games/raycast.hpp"

namespace onlooker::games {

/// A pinhole depth camera (Kinect-like). Points are reported in the camera's optical frame:
/// x right, y down, z forward along the optical axis, metres.
struct Camera {
  int width = 640, height = 480;
  double fx = 525, fy = 525, cx = 319.5, cy = 239.5;
  /// Rotation world_from_camera (columns = camera x, y, z axes in world), row-major.
  std::array<double, 9> rotation{};
  /// Camera centre in the world (board) frame.
  std::array<double, 3> position{};

  /// The camera ray through pixel (u, v); its t is the depth z along the optical axis.
  Ray pixel_ray(float u, float v) const;
  /// World point -> camera frame.
  Vec3 to_camera(const Vec3& w) const;
  /// Camera frame -> world point.
  Vec3 to_world(const Vec3& c) const;
};

/// A camera `distance` metres from `target` (world), looking down at `pitch_deg` degrees
/// below the horizontal, from the -y side, with square pixels of focal length `focal`
/// (scaled from 640 px width) and the principal point at the image centre.
Camera make_camera(int width, int height, double focal_at_640, double distance,
                   double pitch_deg, const Vec3& target);

/// What kind of analytic primitive.
enum class PrimKind : uint8_t { Plane, Box, Cylinder, Sphere, Capsule };

/// Owner ids used in label images besides piece indices (>= 0).
enum : int16_t { kOwnerNone = -1, kOwnerTable = -2, kOwnerBoard = -3, kOwnerFixture = -4,
                 kOwnerHand = -5, kOwnerFloor = -6 };

/// One primitive to ray-cast. Field use by kind:
///   Plane: a = normal, r = offset;   Box: a = centre, b = half extents, cos/sin yaw;
///   Cylinder: a = base centre, r = radius, h = height;   Sphere: a = centre, r = radius;
///   Capsule: a, b = segment ends, r = radius.
struct Primitive {
  PrimKind kind = PrimKind::Box;
  Vec3 a, b;
  float r = 0, h = 0, cos_yaw = 1, sin_yaw = 0;
  Rgb colour;
  int16_t owner = kOwnerNone;
  float checker = 0;   // > 0: a board top checkered with squares this size (dark = colour2)
  Rgb colour2;
  float checker_origin_x = 0, checker_origin_y = 0;

  /// Intersects the ray with this primitive (see raycast.hpp for the t/n contract).
  bool intersect(const Ray& ray, float& t, Vec3& n) const;
  /// An axis-aligned bounding box in the world, for culling.
  void bounds(Vec3& lo, Vec3& hi) const;
  /// The colour at world point p on the surface.
  Rgb colour_at(const Vec3& p) const;
};

/// The pose of the hand: palm centre, finger opening 0..1, and (optionally) the piece it
/// grips (its centre and radius/half-width, for placing the fingers). The arm comes from the
/// right of the table (side +1; puzzles, and the second player) or from the left (side -1,
/// the first player of a two-player game, who sits on the left as the camera sees it).
struct HandPose {
  bool visible = false;
  int side = 1;
  Vec3 palm;
  float open = 1;
  bool gripping = false;
  Vec3 grip_centre;
  float grip_radius = 0;
};

/// What a piece rests on besides another piece (FrameSpec::contacts).
enum : int { kContactBoard = -1, kContactTable = -2 };

/// Where everything is in one frame.
struct FrameSpec {
  std::vector<Vec3> centres;  // per piece: the centre of its bounding box (world)
  HandPose hand;
  int held = -1;       // piece in the hand (touching it), or -1
  int lifted = -1;     // piece off its support (no contact below), or -1
  int state = -1;      // index of the game state shown (hand away, nothing moving), or -1
  int move = -1;       // index of the move in progress, or -1
  const char* phase = "idle";
  /// (upper, lower) pairs; lower = piece index, kContactBoard or kContactTable (a piece
  /// lying in a supply or put-aside area beside the board).
  std::vector<std::pair<int, int>> contacts;
};

/// Durations of the phases of one move in seconds at pace 1 (a move takes about 1.5 s).
struct Pace {
  double start_idle = 0.5, idle = 0.27, end_idle = 0.5;
  double reach = 0.25, descend = 0.12, grasp = 0.07, lift = 0.17, carry = 0.27, lower = 0.17,
         release = 0.07, ascend = 0.10, withdraw = 0.25;
};

/// The whole play as frames, plus per state and per move the frames they span.
struct Timeline {
  std::vector<FrameSpec> frames;
  std::vector<Move> moves;                   // the moves played, in order
  std::vector<State> states;                 // states[0] = start; states.size() = moves + 1
  std::vector<std::pair<int, int>> state_frames;  // first and last frame of each state
  std::vector<std::pair<int, int>> move_frames;   // first and last frame of each move
};

/// Builds the timeline of `moves` from the start state at `fps` frames/s, `speed` times
/// faster than a human (1 = human pace). Throws GameError if a move is illegal.
Timeline build_timeline(const Game& g, const std::vector<Move>& moves, double fps, double speed,
                        bool hand, const Pace& pace = {});

/// Where the k-th piece (0 = bottom; k = its size: the next piece put there) of place `place`
/// of `s` rests: its x, y and bottom z. Board places stack their pieces; a supply or put-aside
/// place lays them out side by side on the table beside the board, in columns of as many pieces as
/// the board has rows, one square apart, the first column nearest the board and the others further
/// out.
Vec3 rest_position(const Game& g, const State& s, int place, int k);
/// The world-frame centre of the bounding box of a piece at rest with its bottom at z.
Vec3 piece_centre(const Piece& p, float x, float y, float bottom_z);
/// The board, table, floor, poles, holes and immovable pieces: what never moves.
std::vector<Primitive> static_primitives(const Game& g);
/// The movable pieces and the hand in frame `f`, appended to `out`.
void dynamic_primitives(const Game& g, const FrameSpec& f, std::vector<Primitive>& out);

}  // namespace onlooker::games
