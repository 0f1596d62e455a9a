// bench_two_player: how well the alpha-beta search (two_player.hpp) plays the two-player
// games over their model's rules: against a seeded random player, and against the perfect
// player (the exact solver, choosing at random among its best moves) where the game is
// small enough to solve (tic-tac-toe, hexapawn). Each row is `games` games from one side;
// game i's opponent is seeded with seed + i. "thrown" counts games in which the search stood
// on a position the solver says it can force a win from, and did not win.
// With --learned DIR KB, the same rows for the search over learned rules only (LearnedTurns:
// the engine runs DIR/<game>.pl, with KB/games.pl and KB/grid.pl, to generate the moves and
// detect the ends; the model only referees and plays the opponents), Connect Four at
// --learned-depth plies (default 2).
// Usage: bench_two_player [games=200] [seed=1] [connect-four depth=4]
//                         [--learned DIR KB [--learned-depth N]]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "onlooker/games/game.hpp"
#include "onlooker/games/learned_two_player.hpp"
#include "onlooker/games/two_player.hpp"

using namespace onlooker::games;

int main(int argc, char** argv) {
  std::vector<std::string> pos;
  std::string learned_dir, kb_dir;
  int learned_depth = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--learned" && i + 2 < argc) {
      learned_dir = argv[++i];
      kb_dir = argv[++i];
    } else if (a == "--learned-depth" && i + 1 < argc) {
      learned_depth = std::atoi(argv[++i]);
    } else {
      pos.push_back(a);
    }
  }
  const int games = pos.size() > 0 ? std::atoi(pos[0].c_str()) : 200;
  const uint64_t seed = pos.size() > 1 ? std::strtoull(pos[1].c_str(), nullptr, 10) : 1;
  const int depth = pos.size() > 2 ? std::atoi(pos[2].c_str()) : 4;
  std::printf("%-13s %-12s %-8s %-7s %5s %5s %6s %5s %7s %8s %9s\n", "game", "search", "side",
              "against", "games", "wins", "draws", "losses", "won-pos", "thrown", "seconds");
  for (const char* name : {"tic-tac-toe", "hexapawn", "connect-four"}) {
    const auto g = make_game(name, {});
    const TurnRules model = model_rules(*g);
    const bool solvable = g->name() != "connect-four";
    // The rules the search plays over: the model's, or (--learned) the learned theory's.
    std::unique_ptr<LearnedRules> learned;
    std::unique_ptr<LearnedTurns> turns;
    TurnRules rules = model;
    SearchOptions opts;
    std::string how = solvable ? "full" : "d=" + std::to_string(depth);
    if (!learned_dir.empty()) {
      TheorySources src;
      src.theory_path = learned_dir + "/" + name + ".pl";
      src.kb_path = kb_dir + "/games.pl";
      learned = std::make_unique<LearnedRules>(*g, src);
      turns = std::make_unique<LearnedTurns>(*g, *learned);
      rules = turns->rules();
      opts = learned_search_options(*g, *learned, solvable ? 0 : learned_depth);
      how = solvable ? "learned" : "learned d=" + std::to_string(learned_depth);
    } else if (!solvable) {
      opts = {depth, line_heuristic(*g, 4)};
    }
    std::unique_ptr<Solver> solver;
    if (solvable) solver = std::make_unique<Solver>(*g, model);
    for (int side : {0, 1}) {
      for (const bool perfect : {false, true}) {
        if (perfect && !solvable) continue;
        AlphaBeta search(*g, rules, opts);
        const auto t0 = std::chrono::steady_clock::now();
        // The model referees; a learned player's move it forbids stops the bench.
        const MatchStats st = play_match(
            *g, model, checked_player(*g, search_player(search)), side,
            [&](int i) {
              return perfect ? perfect_player(*solver, seed + i) : random_player(model, seed + i);
            },
            games, solver.get());
        const double secs =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::printf("%-13s %-12s %-8s %-7s %5d %5d %6d %5d %7d %8d %9.2f\n", name, how.c_str(),
                    g->player_names()[side].c_str(), perfect ? "perfect" : "random", st.games,
                    st.wins, st.draws, st.losses, st.won_positions, st.thrown_wins, secs);
        std::fflush(stdout);
      }
    }
    if (turns)
      std::printf("%-13s %zu positions asked of the learned rules\n", name, turns->positions());
    if (solver)
      std::printf("%-13s the start is a %s for %s (%zu positions solved)\n", name,
                  solver->value(g->start()) > 0   ? "win"
                  : solver->value(g->start()) < 0 ? "loss"
                                                  : "draw",
                  g->player_names()[0].c_str(), solver->positions());
  }
  return 0;
}
