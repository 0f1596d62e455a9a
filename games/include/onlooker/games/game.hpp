// Game models: pieces, places, states (pieces per place, bottom to top, as thesis §3.2),
// the true legal-move relation, goal tests and start states of every game Onlooker knows.
// Two-player games use the same vocabulary: a player's pieces wait in a supply place beside
// the board (placing one is a move from the supply), a captured piece goes to the capturer's
// put-aside place, the state says whose turn it is, and outcome() says who has won.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace onlooker::games {

/// A bad game name or parameter; the message is meant for the user as is.
class GameError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An 8-bit sRGB colour.
struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

/// The geometric shape of a piece (how the renderer draws it).
enum class Shape { Cylinder, Box, Sphere };

/// "cylinder", "box" or "sphere".
const char* shape_name(Shape s);

/// A game piece. Dimensions are in metres; `size` is an integer size attribute in the
/// thesis' sense (here: the largest horizontal extent in millimetres).
struct Piece {
  std::string label;   // a, b, c, ... (Prolog atoms)
  std::string kind;    // disk, peg, knight, bishop, distractor
  std::string colour;  // colour name: red, green, blue, ...
  Rgb rgb;
  Shape shape = Shape::Cylinder;
  double radius = 0;      // cylinders and spheres
  double half_x = 0, half_y = 0;  // boxes (half extents)
  double height = 0;      // full height (spheres: 2*radius)
  int size = 0;
  bool movable = true;    // false: a distractor standing beside the places
  int owner = -1;         // the player (0 moves first, 1) the piece belongs to; -1: none
  double fixed_x = 0, fixed_y = 0;  // where an immovable piece stands (board frame)
};

/// What a place is for: a square of the board (pole, hole), a player's supply of pieces
/// beside the board, or where a player puts the pieces they captured.
enum class PlaceRole { Board, Supply, Aside };

/// A discrete location a piece can occupy (pole, hole, square), in the board frame:
/// origin at the centre of the board's top surface, x to the right as seen from the
/// camera, y away from the camera, z up; metres.
struct Place {
  std::string label;   // l1, l2, ... ; chess squares x<col>y<row>
  double x = 0, y = 0;
  int gx = 0, gy = 0;  // grid coordinates (1-based); gy = 0 for one-dimensional games
  PlaceRole role = PlaceRole::Board;
  int owner = -1;  // supply and put-aside places: the player whose they are
};

/// A game state: for every place, the pieces on it from bottom to top (piece indices), and
/// the player to move (always 0 in one-player games).
struct State {
  std::vector<std::vector<int>> places;
  int turn = 0;
  bool operator==(const State& o) const { return places == o.places && turn == o.turn; }
  bool operator<(const State& o) const {
    return std::tie(places, turn) < std::tie(o.places, o.turn);
  }
};

/// How a state stands: play goes on, a player has won, or the game is drawn.
struct Outcome {
  bool over = false;
  int winner = -1;  // the winning player when over; -1 with over: a draw
  static Outcome ongoing() { return {}; }
  static Outcome win(int player) { return {true, player}; }
  static Outcome draw() { return {true, -1}; }
  bool operator==(const Outcome& o) const { return over == o.over && winner == o.winner; }
};

/// A move: the top piece of place `from` goes on top of place `to` (a placement when `from`
/// is a supply; a capture when `to` holds a piece of the other player, which then goes to
/// the mover's put-aside place).
struct Move {
  int piece = -1;
  int from = -1;
  int to = -1;
  bool operator==(const Move& o) const {
    return piece == o.piece && from == o.from && to == o.to;
  }
  bool operator<(const Move& o) const {
    return std::tie(piece, from, to) < std::tie(o.piece, o.from, o.to);
  }
};

/// What the scene around the places looks like, for the renderer.
struct BoardLook {
  double size_x = 0.4, size_y = 0.2, thickness = 0.02;  // the board box, top at z = 0
  Rgb colour{205, 200, 190};
  bool checkered = false;      // chess: alternate squares dark
  Rgb dark_colour{120, 90, 60};
  double square = 0;           // chess square side
  double pole_radius = 0, pole_height = 0;  // Hanoi poles (0 = none)
  Rgb pole_colour{190, 160, 110};
  double hole_radius = 0;      // peg holes drawn as dark disks (0 = none)
  Rgb hole_colour{35, 35, 35};
  double grid_line = 0;         // > 0: lines this wide drawn around the squares of a grid
                                // board (`square` apart), 1 mm proud of its top
  Rgb line_colour{70, 70, 78};  // dark grey: above the sensor's dark-dropout luminance
};

/// One named integer parameter of a game (e.g. disks = 4).
using Param = std::pair<std::string, int>;

/// The options a game is built from. An option left empty takes the game's default (see
/// game_table()); a value given for an option the game does not take, or outside its range,
/// is an error of make_game().
struct GameOptions {
  std::optional<int> disks;        // hanoi, coloured-hanoi
  std::optional<int> pegs;         // peg: pegs per colour
  std::optional<int> board;        // chess: board side
  std::optional<int> knights;      // chess
  std::optional<int> bishops;      // chess
  std::optional<int> distractors;  // coloured-hanoi
  std::optional<int> columns;      // connect-four
  std::optional<int> rows;         // connect-four
};

/// A game: pieces, places, start state, legal moves and goal.
class Game {
 public:
  virtual ~Game() = default;
  /// The game's CLI name (hanoi, peg, coloured-hanoi, chess).
  virtual std::string name() const = 0;
  /// The parameters it was built with, in a fixed order.
  virtual std::vector<Param> params() const = 0;
  /// The start state.
  virtual State start() const = 0;
  /// Every legal move in `s`, sorted (piece, from, to).
  virtual std::vector<Move> legal_moves(const State& s) const = 0;
  /// True when the game has a goal test (chess here has none: free play).
  virtual bool has_goal() const { return true; }
  /// The goal test.
  virtual bool is_goal(const State& s) const = 0;
  /// 1 for puzzles, 2 for two-player games (players 0 and 1 alternate, 0 first).
  virtual int players() const { return 1; }
  /// The players' names as Prolog atoms, in turn order (empty for puzzles).
  virtual std::vector<std::string> player_names() const { return {}; }
  /// Who has won `s`. Puzzles: over (won by player 0) exactly at a goal. A state that is
  /// over has no legal moves.
  virtual Outcome outcome(const State& s) const {
    return has_goal() && is_goal(s) ? Outcome::win(0) : Outcome::ongoing();
  }

  /// Whether `m` is legal in `s` (membership in legal_moves()).
  bool is_legal(const State& s, const Move& m) const;
  /// The state after `m` (which must be a move of the top piece of m.from): a piece of the
  /// other player on a board place `to` is captured (goes to the mover's put-aside place),
  /// and the turn passes to the next player.
  State apply(const State& s, const Move& m) const;
  /// `s` with the pieces of each (owner, kind) renumbered in the order they stand (places in
  /// order, stacks bottom to top): two states that differ only in which of a player's
  /// interchangeable pieces stands where are one position. Pieces without owner keep their
  /// identity, so for puzzles this is `s` itself.
  State canonical(const State& s) const;

  const std::vector<Piece>& pieces() const { return pieces_; }
  const std::vector<Place>& places() const { return places_; }
  const BoardLook& look() const { return look_; }
  /// Index of the piece labelled `label`, or -1.
  int piece_index(const std::string& label) const;
  /// Index of the place of `role` owned by `player`, or -1.
  int place_of(PlaceRole role, int player) const;

 protected:
  std::vector<Piece> pieces_;
  std::vector<Place> places_;
  BoardLook look_;
};

/// One integer parameter a game takes: its CLI name (`disks` for --disks), range, default
/// and the GameOptions field that carries it.
struct GameParamSpec {
  std::string name;
  int lo = 0, hi = 0, def = 0;
  std::string help;  // what the number counts, e.g. "disks"
  std::optional<int> GameOptions::*field = nullptr;
};

/// A game Onlooker knows: the one table that `games list`, the CLIs' game options, their
/// checks and make_game() are all generated from.
struct GameSpec {
  std::string name;                  // CLI name
  std::vector<std::string> aliases;  // other accepted spellings
  std::string description;           // one line
  std::vector<GameParamSpec> params;
  std::unique_ptr<Game> (*make)(const GameOptions&) = nullptr;  // options already resolved
  std::vector<std::string> rules;  // its true rules: files below the repository root, in order
  int players = 1;         // 1: a puzzle; 2: a two-player game
  bool renderable = true;  // `games render` can record it

  /// "--disks N (3..8, default 4)", one entry per parameter.
  std::string parameters_text() const;
  /// The parameter called `name`, or nullptr.
  const GameParamSpec* param(const std::string& name) const;
};

/// Every game, in `games list` order.
const std::vector<GameSpec>& game_table();
/// The game called `name` (or one of its aliases), or nullptr.
const GameSpec* find_game(const std::string& name);
/// Every parameter name any game takes, each once, in table order (the CLIs' options).
std::vector<std::string> game_param_names();

/// Builds a game by name: every option the game takes and that is empty gets its default,
/// every given one is range-checked; throws GameError naming the bad name or parameter
/// (also an option the game does not take).
std::unique_ptr<Game> make_game(const std::string& name, const GameOptions& opts);

/// The thesis' string form of a state: {{a,b},{},{c}} (pieces per place bottom to top).
std::string state_text(const Game& g, const State& s);
/// "d: l1 -> l2".
std::string move_text(const Game& g, const Move& m);

/// "x wins", "draw" or "not over" (player names from the game).
std::string outcome_text(const Game& g, const Outcome& o);

/// Every straight line (row, column, diagonal, anti-diagonal) of `k` consecutive board
/// places of a grid board (places with gx, gy >= 1), each as place indices in order along
/// the line. A 3x3 board has 8 lines of 3; a 7x6 board 69 lines of 4.
std::vector<std::vector<int>> grid_lines(const std::vector<Place>& places, int k);

}  // namespace onlooker::games
