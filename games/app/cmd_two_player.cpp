// games traces: the learning input of a two-player game from its model (seeded random games
// as a clause set, traces.hpp). Runs from its subcommand's callback during parsing and ends
// the process with its exit code, like the theory commands.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "onlooker/games/game.hpp"
#include "onlooker/games/traces.hpp"
#include "onlooker/logic/files.hpp"

#include "game_flags.hpp"

using namespace onlooker::games;

void register_two_player_commands(CLI::App& app) {
  static std::string game, out_dir;
  static GameFlags flags;
  static TraceOptions to;
  CLI::App* traces = app.add_subcommand(
      "traces",
      "seeded random games of a two-player game, written as the clause set a recording gives "
      "(states as at/4 and turn/2 facts, players, owners, supplies; the moves as legal/4 "
      "positives, the ends as wins/2 and draw/1 positives) for `ilp learn`:\n"
      "  games traces tic-tac-toe --games 5 -o obs/ttt && ilp learn kb/games.pl "
      "obs/ttt/clauses.json");
  traces->add_option("game", game, GameFlags::game_names())->required();
  flags.add_to(traces);
  traces->add_option("--games", to.games, "games to play, each to its end")->capture_default_str();
  traces
      ->add_option("--seed", to.seed,
                   "seed of the random players (game i: seed + 2i, seed + 2i + 1)")
      ->capture_default_str();
  traces->add_option(
      "-o,--out", out_dir,
      "output folder: clauses.json and clauses.pl (default: the Prolog text on standard output)");
  traces->callback([] {
    int code = 0;
    try {
      const auto g = make_game(game, flags.given());
      const Traces t = two_player_traces(*g, to);
      if (out_dir.empty()) {
        std::cout << t.prolog;
      } else {
        std::error_code ec;
        std::filesystem::create_directories(out_dir, ec);
        if (ec) throw GameError(out_dir + ": cannot create (" + ec.message() + ")");
        for (const auto& [name, text] :
             {std::pair{"/clauses.json", &t.json}, std::pair{"/clauses.pl", &t.prolog}})
          if (std::string why; !onlooker::logic::write_file_atomically(out_dir + name, *text, &why))
            throw GameError(out_dir + name + ": cannot write (" + why + ")");
        std::printf("%s: %d games (%zu won, %zu drawn), %zu states, %zu moves\n", out_dir.c_str(),
                    to.games, t.wins, t.draws, t.states, t.moves);
      }
    } catch (const GameError& e) {
      std::fflush(stdout);
      std::fprintf(stderr, "games: error: %s\n", e.what());
      code = 1;
    }
    std::cout.flush();
    std::exit(code);
  });
}
