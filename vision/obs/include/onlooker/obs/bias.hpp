// The clause set's bias choice: which learning-bias files of kb/bias/ apply to a recording,
// decided by what `vision extract` discovered. Vision writes facts and examples only; the
// clause set names its bias files with `:- ensure_loaded(bias/NAME).` directives, and
// `ilp learn kb/games.pl obs/clauses.json` finds them beside kb/games.pl (docs/clause-sets.md).
#pragma once

#include <string>
#include <vector>

namespace onlooker::obs {

/// The folder of the bias files, relative to kb/.
inline constexpr const char* kBiasFolder = "bias";

/// The bias file of start/1 and goal/1 (kb/bias/goal.pl), named after the board's files by
/// a clause set that has start/1 or goal/1 examples (vision's add_goal_examples).
inline constexpr const char* kGoalBias = "goal";

/// The bias file of two-player games (kb/bias/two_player.pl), loaded after kb/grid.pl by a
/// clause set of a recording that shows two players (as `games traces` writes them).
inline constexpr const char* kTwoPlayerBias = "two_player";
inline constexpr const char* kGridBackground = "grid";

/// What vision discovered that decides the bias.
struct Discovery {
  int board_dimensions = 1;  // 1: places along one axis; 2: a grid of squares
  bool stacks = false;       // some piece was seen resting on another piece
};

/// The bias files (names in kb/bias/, without `.pl`), in the order they are loaded:
/// `stacks` when pieces were seen on pieces (on/2 is then a target, learned first), then
/// `board_1d` or `board_2d` for the moves, then, when no piece was seen on another, `moves`
/// (the state-reading legal/4 may build on the learned move/3).
std::vector<std::string> bias_files(const Discovery& d);

}  // namespace onlooker::obs
