// truth.json: the ground truth `games render` writes beside a recording — camera, world,
// places, pieces, every game state and move, per-frame poses and contacts — as a struct with
// its JSON codec ({"format": "onlooker-truth", "version": 1}). The recorder fills and writes
// it; the tests and `vision_truth_check` read it. The keys are described in docs/games.md.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "onlooker/obs/error.hpp"

namespace onlooker::obs {

inline constexpr const char* kTruthFormat = "onlooker-truth";
inline constexpr int kTruthVersion = 1;

/// The contents of truth.json (lengths in metres, in the board frame unless named otherwise).
struct Truth {
  using Vec3 = std::array<double, 3>;
  using Row = std::array<double, 4>;
  using Names = std::vector<std::string>;
  using NamePairs = std::vector<std::pair<std::string, std::string>>;
  struct Game {
    std::string name;
    std::vector<std::pair<std::string, int64_t>> params;  // in the game's order
    std::string moves;                                    // "optimal" or "random:N"
    uint64_t seed = 0;
    bool has_goal = false, hand = false;
    double pace = 1;
    // Two-player games only (absent from puzzles' files):
    std::optional<Names> players;             // in turn order (x, o; white, black; ...)
    std::optional<std::string> outcome;       // of the last state: "x wins", "draw", "not over"
  };
  struct Counts {
    uint64_t frames = 0, states = 0, moves = 0, pieces = 0, places = 0;
  };
  struct Camera {
    std::string model = "pinhole";
    int64_t width = 0, height = 0;
    double fx = 0, fy = 0, cx = 0, cy = 0, fps = 0;
    std::string points_frame;                 // how PCD points relate to pixels (text)
    double depth_resolution = 0;
    Vec3 position{};
    std::array<Row, 3> world_from_camera{};   // 4x4 row-major; the last row is 0 0 0 1
    std::array<Row, 3> camera_from_world{};
    double noise = 0, distance = 0, pitch_deg = 0;
  };
  struct World {
    std::string frame;                        // the board frame (text)
    double board_centre_z = 0;                // the board's centre is (0, 0, board_centre_z)
    Vec3 board_size{};                        // x, y, thickness
    bool checkered = false;
    double square = 0;
    double table_top_z = 0;
    double pole_radius = 0, pole_height = 0, hole_radius = 0;
  };
  struct Place {
    std::string label;                        // l1, ... ; chess squares x<col>y<row>
    uint64_t index = 0;
    double x = 0, y = 0;                      // position (z = 0, the board's top)
    std::vector<int64_t> grid;                // [n] on 1-D boards, [col, row] on 2-D ones
    std::optional<std::string> role;          // two-player games: board, supply or aside
    std::optional<std::string> owner;         // supply and aside places: the player's name
  };
  struct Piece {
    std::string label, kind, colour;
    std::array<int64_t, 3> rgb{};
    std::string shape;                        // cylinder, box, sphere
    int64_t size = 0;                         // largest horizontal extent, mm
    std::optional<Vec3> half_extents;         // boxes
    std::optional<double> radius;             // cylinders and spheres
    double height = 0;
    bool movable = true;
    std::optional<std::string> owner;         // two-player games: the player's name
  };
  struct State {
    uint64_t index = 0;
    int64_t first_frame = 0, last_frame = 0;
    std::vector<Names> places;                // per place, bottom to top
    std::string text;
    NamePairs assignment;                     // piece -> place
    NamePairs on;                             // upper, lower
    bool goal = false;
    std::optional<std::string> turn;          // two-player games: the player to move
    std::optional<std::string> outcome;       // two-player games: as Game::outcome
  };
  struct Move {
    uint64_t index = 0;
    std::string piece, from, to;              // place labels
    int64_t first_frame = 0, last_frame = 0;
    Names from_before, to_after;
    std::string fromto;                       // the thesis' fromto/5 fact as text
    std::optional<std::array<std::array<int64_t, 2>, 2>> grid;  // 2-D: [[col,row],[col,row]]
    std::optional<std::string> player;        // two-player games: who moved
    std::optional<std::string> captured;      // the piece taken from `to` (hexapawn) ...
    std::optional<std::string> aside;         // ... and the put-aside place it went to
  };
  struct Frame {
    uint64_t index = 0;
    std::string file;
    double time = 0;
    std::optional<int64_t> state, move;
    std::string phase;
    std::optional<std::string> held, lifted;
    std::optional<Vec3> hand;                 // palm centre when the hand is in view
    std::vector<std::pair<std::string, Vec3>> poses;
    NamePairs contacts;                       // upper, lower or "board" (or "table")
    std::optional<std::vector<std::pair<std::string, uint64_t>>> visible_pixels;
  };

  Game game;
  Counts counts;
  Camera camera;
  World world;
  std::vector<Place> places;
  std::vector<Piece> pieces;
  std::vector<State> states;
  std::vector<Move> moves;
  std::vector<Frame> frames;
};

/// The truth.json text: top-level keys one per line, array elements one per line, the rest
/// compact; a final newline.
std::string truth_to_json(const Truth& t);

/// Parses truth.json text; `file` names it in errors. Throws ObsError naming the file, the
/// JSON path and what was expected (also for another format or version).
Truth truth_from_json(const std::string& text, const std::string& file);

/// Reads and parses the file `path`.
Truth read_truth(const std::string& path);

}  // namespace onlooker::obs
