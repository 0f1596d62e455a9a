// Two-player play: minimax with alpha-beta pruning over a game's rules (the model's today; a
// learned theory's when learning two-player games exists), an exact solver (the perfect
// player of small games), a seeded random player, and matches between players.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "onlooker/games/game.hpp"

namespace onlooker::games {

/// A two-player game's rules as the search sees them: the moves of the player to move and
/// the outcome of a state. A move's effect is Game::apply (placement, capture, turn).
struct TurnRules {
  std::function<std::vector<Move>(const State&)> moves;
  std::function<Outcome(const State&)> outcome;
};

/// The game model's own rules (legal_moves, outcome).
TurnRules model_rules(const Game& g);

/// A state's value for the player to move, when the search stops before the game ends.
using Heuristic = std::function<int(const State&)>;

/// The open-lines heuristic of k-in-a-row games: over every line of `k` board places
/// (grid_lines), a line holding n >= 1 pieces of one player and none of the other counts
/// 4^(n-1) for that player (1, 4, 16 for one, two, three of four); the value is the mover's
/// sum minus the opponent's. |value| < 20 * lines, far below a won game's value.
Heuristic line_heuristic(const Game& g, int k);

/// The order the search tries moves in: the target place nearest the centre of the board
/// places first (squared distance in grid units; for Connect Four the middle column, for
/// tic-tac-toe the centre square), ties in the sorted (piece, from, to) order. Deterministic.
std::vector<Move> ordered_moves(const Game& g, std::vector<Move> moves);

/// How far and with what the search looks.
struct SearchOptions {
  int depth = 0;        // plies looked ahead; 0: to the end of the game (exact)
  Heuristic heuristic;  // the value where `depth` stops it (empty: 0)
};

/// Negamax with alpha-beta pruning. Values are for the player to move: a win found `n`
/// plies ahead is kWin - n, a loss -(kWin - n) (so it wins soonest and loses latest), a
/// draw 0, a state cut off by the depth its heuristic value.
class AlphaBeta {
 public:
  static constexpr int kWin = 1000000;
  AlphaBeta(const Game& g, TurnRules rules, SearchOptions o = {});
  /// The move it plays in `s` (which must not be over): the first in ordered_moves() of the
  /// best value.
  Move choose(const State& s);
  /// The value of `s` for the player to move.
  int value(const State& s);
  /// States visited since construction.
  size_t nodes() const { return nodes_; }

 private:
  int search(const State& s, int ply, int alpha, int beta);
  const Game& game_;
  TurnRules rules_;
  SearchOptions opts_;
  size_t nodes_ = 0;
};

/// Exact values by full search, each position (Game::canonical) solved once. For games
/// whose positions fit in memory (tic-tac-toe: 5,478).
class Solver {
 public:
  Solver(const Game& g, TurnRules rules);
  /// +1 when the player to move can force a win, 0 a draw, -1 a loss (with best play).
  int value(const State& s);
  /// The moves of `s` that keep its value: every choice of a perfect player.
  std::vector<Move> best_moves(const State& s);
  /// Positions solved so far.
  size_t positions() const { return memo_.size(); }

 private:
  const Game& game_;
  TurnRules rules_;
  std::map<State, int> memo_;
};

/// A player: the move it makes in a state that is not over.
using Player = std::function<Move(const State&)>;
/// Uniformly random among the rules' moves; a SplitMix64 stream seeded with `seed`.
Player random_player(TurnRules rules, uint64_t seed);
/// A perfect player: uniformly random (seeded) among Solver::best_moves.
Player perfect_player(Solver& solver, uint64_t seed);
/// AlphaBeta::choose.
Player search_player(AlphaBeta& search);

/// One game from the start; `players[p]` moves for player p. Returns the outcome; the moves
/// played go to `moves` when given. Stops with a draw when the rules leave the player to
/// move no move without the game being over (a learned theory can do that).
Outcome play_game(const Game& g, const TurnRules& rules, const Player (&players)[2],
                  std::vector<Move>* moves = nullptr);

/// The results of a series of games from one player's side.
struct MatchStats {
  int games = 0, wins = 0, draws = 0, losses = 0;
  /// Games in which the player stood, at one of its turns, on a position the solver says it
  /// can force a win from, and in which it then did not win (needs a solver; else 0).
  int won_positions = 0, thrown_wins = 0;
};

/// `n` games of `player` as player `side` against the player `opponent(i)` makes for game i.
/// With `solver`, the player's positions are checked as MatchStats says.
MatchStats play_match(const Game& g, const TurnRules& rules, const Player& player, int side,
                      const std::function<Player(int)>& opponent, int n, Solver* solver = nullptr);

/// The search `--play strong` uses: exact (to the end) on boards of at most 9 squares
/// (tic-tac-toe, hexapawn: a move takes milliseconds), else 4 plies with the open-lines
/// heuristic of four in a row (Connect Four; it wins every one of 400 games against random
/// play, docs/two-player.md).
SearchOptions strong_search(const Game& g);

/// Who plays each side of a recorded game: a seeded random player or the strong search.
struct PlaySpec {
  bool strong[2] = {false, false};
  std::string text() const;  // "random", "strong", "random,strong", ...
};

/// Parses "random", "strong" (both sides) or "A,B" (A the first player, B the second, each
/// random or strong); throws GameError otherwise.
PlaySpec parse_play_spec(const std::string& text);

/// One game of the two-player game `g` from its start to its end, played as `spec` says
/// with the model's rules; player p's random choices come from a stream seeded with
/// seed + p. Deterministic. Throws GameError for a puzzle.
std::vector<Move> play_moves(const Game& g, const PlaySpec& spec, uint64_t seed);

}  // namespace onlooker::games
