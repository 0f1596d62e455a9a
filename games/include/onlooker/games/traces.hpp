// Learning input for two-player games from a model: seeded random games written as the
// clause set a recording gives (kb/games.pl's states and at/4 facts, kb/grid.pl's players,
// owners, turns, supplies), with the moves and the ends of the games as positive examples.
// `games traces` prints or writes it; `ilp learn kb/games.pl DIR/clauses.json` learns from it.
#pragma once

#include <cstdint>
#include <string>

#include "onlooker/games/game.hpp"

namespace onlooker::games {

/// How many games, and the seed of the random players.
struct TraceOptions {
  int games = 5;      // seeded random games, each played to its end
  uint64_t seed = 1;  // game i's players are seeded from seed + i
};

/// The clause set of `games` random games, in both encodings.
struct Traces {
  std::string prolog;          // Prolog text (Progol conventions; examples as example/2 directives)
  std::string json;            // the same as an onlooker-clauses JSON document
  size_t states = 0;           // distinct states (each one state/1 id)
  size_t moves = 0;            // legal/4 positives (distinct)
  size_t wins = 0, draws = 0;  // games won (either player) and drawn
};

/// The place as a learned theory names it: a board place of a 2-D grid pos(Row, Col), of a
/// 1-D board its number; a supply or put-aside place its label (sx, aw, ...).
std::string theory_place_term(const Game& g, int place);

/// home_row(Player, Row) facts (kb/grid.pl): for each player whose pieces all start on one
/// board row, that row; empty for games that start with an empty board.
std::string home_row_facts(const Game& g);

/// Seeded random games of a two-player game (throws GameError for a puzzle). Facts: piece/1,
/// colour/2, owner/2, player/1, supply/2, aside/2, home_row/2 (when a player's pieces start on
/// one board row), x/1, y/1; per distinct state state/1, turn/2 and at/4. Positives: legal/4
/// (each move in the state it was made in), wins/2 (a won game's final state and winner),
/// draw/1 (a drawn game's final state). Directives: ensure_loaded(grid), then
/// ensure_loaded(bias/two_player).
Traces two_player_traces(const Game& g, const TraceOptions& o);

}  // namespace onlooker::games
