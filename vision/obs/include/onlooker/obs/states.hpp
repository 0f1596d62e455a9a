// states.json: what `vision extract` saw — frames, warnings, table plane, board, pieces, every
// game state (semantic graph, piece places, stacks per place) and every move — as a struct with
// its JSON codec ({"format": "onlooker-states", "version": 1}). Vision fills the struct
// (values already rounded as they are to be printed) and writes it; `games check` and
// `vision_truth_check` read it. The layout is described in docs/vision.md.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "onlooker/obs/error.hpp"

namespace onlooker::obs {

inline constexpr const char* kStatesFormat = "onlooker-states";
inline constexpr int kStatesVersion = 1;

/// The contents of states.json. On 1-D boards (`board.dimensions == 1`) every `y` is 0 and
/// the 2-D-only members (`board.y_places`, `board.y_sse`) are empty and not written.
struct States {
  using Vec3 = std::array<double, 3>;
  struct Frames {
    uint64_t count = 0;
    std::string first, last;            // file names of the first and last frame used
    int64_t width = 0, height = 0;
    std::vector<std::string> skipped;   // one message per skipped frame
    // The recording's frames looked at, [first, end) in its numbering (--frames A:B). Files
    // written before it was kept read as [0, count + skipped).
    int64_t range_first = 0, range_end = 0;
  };
  /// One warning of vision extract (see vision's Warning for the kinds). Files written before
  /// warnings were kept read with none.
  struct Warning {
    std::string kind;              // machine-readable: "too_many_clusters", "no_game", ...
    std::optional<int64_t> frame;  // the frame's number in the recording, if about one
    std::string file;              // ... and its name
    bool skipped = false;          // the frame was left out
    std::string message;
  };
  struct Plane {
    Vec3 normal{};
    double d = 0;
  };
  struct Place {
    int64_t number = 0;                 // the place's number along its axis (1, 2, ...)
    double centre = 0;                  // its centre along the axis, metres
  };
  struct Board {
    int64_t dimensions = 1;             // 1 or 2
    Vec3 origin{}, x_axis{}, y_axis{}, z_axis{};
    std::vector<double> singular_values;
    std::vector<Place> x_places;
    std::vector<double> x_sse;          // the error curve the place count was chosen from
    std::vector<Place> y_places;        // 2-D only
    std::vector<double> y_sse;          // 2-D only
    /// Two players: the places off the board (a supply or put-aside place and its player).
    struct OffPlace {
      std::string name, role, player;
    };
    std::vector<OffPlace> off_board;
  };
  struct Piece {
    std::string name;
    int64_t track = 0;
    std::string colour;
    int64_t size_mm = 0, height_mm = 0;
    std::array<int64_t, 3> rgb{};
    int64_t frames_seen = 0;
    std::string owner;                  // two players: the player it belongs to ("" unknown)
  };
  struct Graph {
    std::vector<std::string> nodes;
    std::vector<std::pair<std::string, std::string>> on;       // a on b (b may be "board")
    std::vector<std::pair<std::string, std::string>> contact;  // unordered, a < b
  };
  struct PiecePlace {
    std::string name;
    int64_t x = 0, y = 0;               // place numbers
    Vec3 position{};                    // board frame, metres
    std::string place;                  // two players: an off-board place's name (x, y 0)
  };
  struct Cell {
    int64_t x = 0, y = 0;
    std::vector<std::string> stack;     // bottom to top; empty places are listed too
    std::string place;                  // two players: an off-board place's name (x, y 0;
                                        // its pieces side by side)
  };
  struct State {
    uint64_t index = 0;
    int64_t frame = 0;                  // the representative frame
    std::string frame_name;
    int64_t first_frame = 0, last_frame = 0;
    Graph graph;
    std::vector<PiecePlace> pieces;
    std::vector<Cell> representation;
    std::string turn;                   // two players: the player to move
  };
  struct Move {
    int64_t state = 0;                  // the state after the move
    std::string piece;
    int64_t from_x = 0, from_y = 0, to_x = 0, to_y = 0;
    std::vector<std::string> from_before, to_after;
    std::string from_place, to_place;   // two players: off-board places by name (x, y 0)
    std::string player;                 // two players: who made it
  };

  Frames frames;
  std::vector<Warning> warnings;
  Plane plane;
  Board board;
  std::vector<Piece> pieces;
  std::vector<std::string> players;     // two players, in turn order (else empty, not written)
  std::vector<State> states;
  std::vector<Move> moves;

  bool two_d() const { return board.dimensions == 2; }
};

/// The states.json text: two-space indentation, keys in a fixed order, a final newline.
std::string states_to_json(const States& s);

/// Parses states.json text; `file` names it in errors. Throws ObsError naming the file, the
/// JSON path and what was expected (also for another format or version).
States states_from_json(const std::string& text, const std::string& file);

/// Reads and parses the file `path`.
States read_states(const std::string& path);

}  // namespace onlooker::obs
