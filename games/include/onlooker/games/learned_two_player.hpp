// Two-player games over a learned theory: the moves its legal/4 generates and the outcome its
// wins/2 and draw/1 give, asked of the engine once per position and cached (LearnedTurns); the
// check of both against the model in every reachable state or a seeded sample
// (check_two_player); and the alpha-beta player over those rules alone.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "onlooker/games/theory.hpp"
#include "onlooker/games/two_player.hpp"

namespace onlooker::games {

/// A learned theory as the rules of a two-player game. A state's outcome is the learned one,
/// as GDL's terminal and goal read it (the GDL export writes the same rules, docs/e2e.md): a
/// state where wins/2 holds is over, won by the first player in turn order for whom it holds,
/// whether draw/1 holds there or not; else drawn where draw/1 holds; else not over (and where
/// no move is left, play ends in a draw: play_game, AlphaBeta, and GDL's terminal). Where
/// wins/2 holds for several players or together with draw/1, overlap() says so and
/// check_two_player counts it. Its moves: none where that outcome is over; otherwise the moves
/// legal/4 generates (LearnedRules::generated_moves) that a hand can make — a piece on top of its
/// source, to another place (the others are dropped and counted). Each position
/// (Game::canonical) is asked once; the answers are mapped back to the state's own pieces
/// (the top piece of the source place).
/// How the moves of legal/4 are read: one query per state with piece, from and to open
/// (LearnedRules::generated_moves; games check and play on two-player games), or each
/// candidate (piece, from, to) asked in turn (LearnedRules::moves, as the puzzles' check
/// asks). The two agree wherever legal/4 enumerates its answers (tests/games).
enum class MoveQuery { Open, EachCandidate };

class LearnedTurns {
 public:
  LearnedTurns(const Game& g, LearnedRules& rules, MoveQuery query = MoveQuery::Open);
  std::vector<Move> moves(const State& s);
  Outcome outcome(const State& s);
  /// Where the learned ends overlap: wins/2 and draw/1 both hold; wins/2 holds for several
  /// players.
  struct Overlap {
    bool win_and_draw = false, several_winners = false;
  };
  Overlap overlap(const State& s);
  /// moves() and outcome() as TurnRules (they refer to this object).
  TurnRules rules();
  /// Positions asked of the engine so far.
  size_t positions() const { return cache_.size(); }
  /// Generated moves no hand can make (a piece not on top of its source, or to its source).
  size_t impossible() const { return impossible_; }

 private:
  struct Entry {
    std::vector<std::pair<int, int>> moves;  // (from, to); the piece is the top of `from`
    Outcome outcome;
    size_t winners = 0;  // players for whom wins/2 holds
    bool draw = false;   // draw/1 holds
  };
  const Entry& entry(const State& s);
  const Game& game_;
  LearnedRules& rules_;
  MoveQuery query_;
  std::map<State, Entry> cache_;
  size_t impossible_ = 0;
};

/// What check_two_player examines.
struct TwoPlayerCheckOptions {
  size_t max_states = 20000;  // every reachable state when there are at most this many
  size_t sample = 2000;       // otherwise this many distinct states of seeded random games
  uint64_t seed = 1;          // of the sample
  size_t show = 10;           // differences to keep for printing
  MoveQuery query = MoveQuery::Open;  // how legal/4 is asked
};

/// The learned moves and outcomes against the model's.
struct TwoPlayerCheck {
  size_t states = 0;
  bool sampled = false;              // a seeded sample (else every reachable state)
  size_t tp = 0, fp = 0, fn = 0;     // moves: learned and legal, learned only, legal only
  size_t otp = 0, ofp = 0, ofn = 0;  // ends: the same result, a learned end the model does
                                     // not have (or another result), a model end missed
  size_t over = 0;                   // states the model says are over
  size_t impossible = 0;             // generated moves no hand can make (LearnedTurns)
  size_t win_and_draw = 0;           // states where wins/2 and draw/1 both hold (a win)
  size_t several_winners = 0;        // states where wins/2 holds for more than one player
  std::vector<std::pair<State, std::string>> differences;  // the first few, described
  double seconds = 0;
  double precision() const;
  double recall() const;
  double outcome_precision() const;
  double outcome_recall() const;
};

/// The states check_two_player examines: every reachable one (at most o.max_states, breadth
/// first), or when there are more (`*sampled` true) o.sample distinct states (by
/// Game::canonical) of seeded random games, each played to its end.
std::vector<State> two_player_states(const Game& g, const TwoPlayerCheckOptions& o, bool* sampled);

/// Compares LearnedTurns' moves and outcome with the model's in every reachable state (at
/// most o.max_states, breadth first) or, when there are more, in a sample of distinct states
/// of seeded random games (each played to its end).
TwoPlayerCheck check_two_player(const Game& g, LearnedRules& rules, const TwoPlayerCheckOptions& o);

/// The k of the learned "k in a line" win (the constant of an in_line(_, _, K) literal of a
/// wins/2 clause), or 0 when the theory has none.
int learned_line_length(const LearnedRules& rules);

/// How the learned-rules player searches: full depth (exact) for games whose positions fit,
/// else `depth` plies with the open-lines heuristic of the learned line length (0: none).
SearchOptions learned_search_options(const Game& g, const LearnedRules& rules, int depth);

/// A player that plays only moves the model allows: `p`'s move, or a GameError naming the
/// state and the move when the model forbids it (a learned player's rules were wrong).
Player checked_player(const Game& g, Player p);

}  // namespace onlooker::games
