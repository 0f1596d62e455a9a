// games check / play / export gdl: the commands that use a learned theory. Each runs from
// its subcommand's callback during parsing and ends the process with its exit code, so
// games_main.cpp only has to call register_theory_commands(app) before parsing.
#include <CLI/CLI.hpp>
#include <chrono>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "onlooker/games/game.hpp"
#include "onlooker/games/learned_two_player.hpp"
#include "onlooker/games/theory.hpp"
#include "onlooker/logic/files.hpp"

#include "game_flags.hpp"

using namespace onlooker::games;

namespace {

struct TheoryArgs {
  std::string game;
  GameFlags flags;
  TheorySources src;
  bool json = false;
};

void add_source_args(CLI::App* cmd, TheoryArgs& a) {
  cmd->add_option("--obs", a.src.obs_dir,
                  "a `vision extract` output folder: use its background facts and piece names "
                  "(default: the game model's own facts)");
  cmd->add_option("--kb", a.src.kb_path, "shared background knowledge")->capture_default_str();
  cmd->add_option("--use", a.src.use,
                  "move predicates that generate moves: --use legal/4 (reads the state), or e.g. "
                  "--use on/2 --use fromto/5 (default: legal/4 when the theory defines it, else "
                  "every one of on/2, fromto/5, move/3 it defines)");
  cmd->add_option("--inference-limit", a.src.inference_limit,
                  "inferences allowed per candidate move (more is an error, not a hang)")
      ->capture_default_str();
}

std::unique_ptr<Game> build(const TheoryArgs& a) { return make_game(a.game, a.flags.given()); }

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4f", x);
  return b;
}

// Runs `body`, turning errors into messages and exit codes, then ends the process.
template <class F>
[[noreturn]] void run_and_exit(F body) {
  int code = 0;
  try {
    code = body();
  } catch (const GameError& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "games: error: %s\n", e.what());
    code = 1;
  } catch (const std::exception& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "games: internal error: %s\n", e.what());
    code = 3;
  }
  std::cout.flush();
  std::fflush(stdout);
  std::exit(code);
}

nlohmann::ordered_json agreement_json(const Agreement& a, const Game& g) {
  return {{"learned", a.learned}, {"model", a.model},     {"states", a.states},
          {"all_reachable", a.all_reachable}, {"learned_holds", a.learned_holds},
          {"model_holds", a.model_holds}, {"differ", a.differ}, {"text", a.text(g)}};
}

void print_header(const Game& g, const LearnedRules& r, const TheorySources& s) {
  std::cout << "% " << g.name();
  for (const auto& [k, v] : g.params()) std::cout << " " << k << "=" << v;
  std::cout << ", theory " << s.theory_path << " (";
  const auto preds = r.move_predicates();
  for (size_t i = 0; i < preds.size(); ++i) std::cout << (i ? ", " : "") << preds[i];
  std::cout << ")\n";
  for (const auto& n : r.notes()) std::cout << "% " << n << "\n";
}

// The run's time goes to standard error, so that the report on standard output (text or
// JSON) is the same bytes on every run.
void print_seconds(double seconds) {
  std::cout.flush();
  std::fprintf(stderr, "%% %.2f s\n", seconds);
}

TwoPlayerCheckOptions two_player_check_options;

// games check on a two-player game: the learned moves and outcomes against the model's.
int check_two_player_command(const Game& g, LearnedRules& rules, const TheoryArgs& a, double min_p,
                             double min_r) {
  TwoPlayerCheckOptions o = two_player_check_options;
  const TwoPlayerCheck r = check_two_player(g, rules, o);
  if (a.json) {
    nlohmann::ordered_json j;
    j["game"] = g.name();
    for (const auto& [k, v] : g.params()) j["params"][k] = v;
    j["theory"] = a.src.theory_path;
    j["states"] = r.states;
    j["sampled"] = r.sampled;
    j["moves"] = {{"tp", r.tp},
                  {"fp", r.fp},
                  {"fn", r.fn},
                  {"precision", r.precision()},
                  {"recall", r.recall()}};
    j["outcomes"] = {{"over", r.over},
                     {"tp", r.otp},
                     {"fp", r.ofp},
                     {"fn", r.ofn},
                     {"precision", r.outcome_precision()},
                     {"recall", r.outcome_recall()}};
    j["impossible"] = r.impossible;
    j["overlaps"] = {{"win_and_draw", r.win_and_draw}, {"several_winners", r.several_winners}};
    j["differences"] = nlohmann::ordered_json::array();
    for (const auto& [s, what] : r.differences)
      j["differences"].push_back({{"state", state_text(g, s)}, {"what", what}});
    std::cout << j.dump(2) << "\n";
  } else {
    print_header(g, rules, a.src);
    std::cout << "states      " << r.states
              << (r.sampled ? " (distinct states of seeded random games)" : " (all reachable)")
              << "\n"
              << "moves       tp " << r.tp << ", fp " << r.fp << ", fn " << r.fn << "\n"
              << "precision   " << fmt(r.precision()) << "\n"
              << "recall      " << fmt(r.recall()) << "\n"
              << "outcomes    " << r.over << " states over by the model; tp " << r.otp << ", fp "
              << r.ofp << ", fn " << r.ofn << "\n"
              << "precision   " << fmt(r.outcome_precision()) << "\n"
              << "recall      " << fmt(r.outcome_recall()) << "\n";
    if (r.impossible)
      std::cout << "% " << r.impossible << " generated moves no hand can make (dropped)\n";
    std::cout << "overlaps    wins/2 and draw/1 both hold in " << r.win_and_draw
              << " states, wins/2 for more than one player in " << r.several_winners
              << " (a win counts before a draw, the first player's before the next's)\n";
    for (const auto& [s, what] : r.differences)
      std::cout << "  " << what << "   in " << state_text(g, s) << "\n";
  }
  print_seconds(r.seconds);
  const bool low = std::min(r.precision(), r.outcome_precision()) < min_p ||
                   std::min(r.recall(), r.outcome_recall()) < min_r;
  return low ? 2 : 0;
}

// games play on a two-player game: the alpha-beta search over the learned rules alone against
// a random or a perfect opponent, refereed by the model.
struct TwoPlayerPlayArgs {
  std::string opponent = "random";
  std::string side;  // a player's name; empty: both
  int games = 10;
  int depth = 0;
  uint64_t seed = 1;
};
TwoPlayerPlayArgs two_player_play_args;

int play_two_player_command(const Game& g, LearnedRules& rules, const TheoryArgs& a) {
  const TwoPlayerPlayArgs& o = two_player_play_args;
  if (o.opponent != "random" && o.opponent != "perfect")
    throw GameError("--opponent must be random or perfect (got " + o.opponent + ")");
  if (o.games < 1)
    throw GameError("--games must be at least 1 (got " + std::to_string(o.games) + ")");
  if (o.depth < 0)
    throw GameError("--depth must be 0 (to the end) or more (got " + std::to_string(o.depth) + ")");
  const auto names = g.player_names();
  std::vector<int> sides;
  for (int p = 0; p < 2; ++p)
    if (o.side.empty() || o.side == names[p]) sides.push_back(p);
  if (sides.empty())
    throw GameError("--side must be " + names[0] + " or " + names[1] + " (got " + o.side + ")");
  const auto t0 = std::chrono::steady_clock::now();
  const TurnRules model = model_rules(g);
  std::unique_ptr<Solver> solver;
  if (o.opponent == "perfect") solver = std::make_unique<Solver>(g, model);
  LearnedTurns turns(g, rules);
  AlphaBeta search(g, turns.rules(), learned_search_options(g, rules, o.depth));
  if (!a.json) print_header(g, rules, a.src);
  nlohmann::ordered_json rows = nlohmann::ordered_json::array();
  for (int side : sides) {
    const MatchStats st = play_match(
        g, model, checked_player(g, search_player(search)), side,
        [&](int i) {
          return solver ? perfect_player(*solver, o.seed + i) : random_player(model, o.seed + i);
        },
        o.games, solver.get());
    if (a.json) {
      rows.push_back({{"side", names[side]},
                      {"opponent", o.opponent},
                      {"games", st.games},
                      {"wins", st.wins},
                      {"draws", st.draws},
                      {"losses", st.losses},
                      {"won_positions", st.won_positions},
                      {"thrown", st.thrown_wins}});
    } else {
      std::printf("%s (learned rules, %s) against %s: %d games, %d won, %d drawn, %d lost",
                  names[side].c_str(),
                  o.depth ? ("depth " + std::to_string(o.depth)).c_str() : "full search",
                  o.opponent.c_str(), st.games, st.wins, st.draws, st.losses);
      if (solver) std::printf("; a forced win in %d, thrown %d", st.won_positions, st.thrown_wins);
      std::printf("\n");
    }
  }
  if (a.json) {
    nlohmann::ordered_json j;
    j["game"] = g.name();
    j["theory"] = a.src.theory_path;
    j["matches"] = rows;
    j["positions_asked"] = turns.positions();
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf(
        "%% %zu positions asked of the learned rules, %zu generated moves no hand can make\n",
        turns.positions(), turns.impossible());
  }
  print_seconds(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return 0;
}

}  // namespace

void register_theory_commands(CLI::App& app) {
  // --- games check
  static TheoryArgs ca;
  static CheckOptions co;
  static TwoPlayerCheckOptions& tpo = two_player_check_options;
  static double min_p = 0, min_r = 0;
  CLI::App* check = app.add_subcommand(
      "check",
      "run a learned theory against the game's true legal moves: every candidate move of every "
      "reachable state, or a seeded sample when there are more than --max-candidates; prints "
      "precision, recall and the moves it gets wrong. A theory that defines legal/4 reads the "
      "state: every (piece, from, to) is a candidate, with no filter; otherwise a candidate is a "
      "top piece to another place (the state-free path). Two-player games: the moves legal/4 "
      "generates and the outcome wins/2 and draw/1 give, against the model's, in every reachable "
      "state (at most --max-states) or --sample states of seeded random games. Standard output "
      "is the same on every run; the run's time goes to standard error.\n"
      "  games check hanoi theory.pl --disks 4 --obs obs/hanoi4\n"
      "  games check tic-tac-toe ttt.pl");
  check->add_option("game", ca.game, GameFlags::game_names())->required();
  check->add_option("theory", ca.src.theory_path, "the learned theory (.pl, as `ilp learn` prints it)")
      ->required();
  ca.flags.add_to(check);
  add_source_args(check, ca);
  check
      ->add_option(
          "--sample", tpo.sample,
          "two-player games with more reachable states than --max-states: distinct states of "
          "seeded random games to compare")
      ->capture_default_str();
  check
      ->add_option("--max-states", tpo.max_states,
                   "two-player games: every reachable state when there are at most this many")
      ->capture_default_str();
  static bool each_candidate = false;
  check->add_flag("--each-candidate", each_candidate,
                  "two-player games: ask legal/4 about each candidate (piece, from, to) in turn, "
                  "as the puzzles' check does, instead of once per state with them open (slower; "
                  "the report is the same where legal/4 enumerates its answers)");
  check->add_option("--max-candidates", co.max_candidates, "candidate moves to examine at most")
      ->capture_default_str();
  check
      ->add_option("--seed", co.seed,
                   "seed of the state sample (two-player games: of the random games)")
      ->capture_default_str();
  check->add_option("--show", co.show, "wrong moves to print")->capture_default_str();
  check->add_option("--min-precision", min_p, "exit 2 when precision is below this");
  check->add_option("--min-recall", min_r, "exit 2 when recall is below this");
  check->add_flag("--json", ca.json,
                  "print the report as JSON (the run's time goes to standard error, as in text)");
  check->callback([] {
    run_and_exit([] {
      const auto g = build(ca);
      LearnedRules rules(*g, ca.src);
      if (g->players() == 2) {
        tpo.seed = co.seed;
        tpo.show = co.show;
        tpo.query = each_candidate ? MoveQuery::EachCandidate : MoveQuery::Open;
        return check_two_player_command(*g, rules, ca, min_p, min_r);
      }
      const CheckReport r = check_theory(*g, rules, co);
      if (ca.json) {
        nlohmann::ordered_json j;
        j["game"] = g->name();
        for (const auto& [k, v] : g->params()) j["params"][k] = v;
        j["theory"] = ca.src.theory_path;
        j["moves"] = r.reads_state ? "legal/4: reads the state, every (piece, from, to), no filter"
                                   : "state-free: a top piece to another place (the model's filter)";
        j["states"] = r.states;
        j["sampled"] = r.sampled;
        j["candidates"] = r.candidates;
        j["tp"] = r.tp;
        j["fp"] = r.fp;
        j["fn"] = r.fn;
        j["tn"] = r.tn;
        j["precision"] = r.precision();
        j["recall"] = r.recall();
        j["wrong"] = nlohmann::ordered_json::array();
        for (const auto& w : r.wrong)
          j["wrong"].push_back({{"state", state_text(*g, w.state)},
                                {"move", rules.move_text(w.move)},
                                {"theory", w.theory_allows ? "allows" : "forbids"}});
        j["goal"] = agreement_json(r.goal, *g);
        j["start"] = agreement_json(r.start, *g);
        std::cout << j.dump(2) << "\n";
      } else {
        print_header(*g, rules, ca.src);
        std::cout << "states      " << r.states
                  << (r.sampled ? " (seeded sample of the reachable states)" : " (all reachable)") << "\n"
                  << "candidates  " << r.candidates << " moves (tp " << r.tp << ", fp " << r.fp << ", fn "
                  << r.fn << ", tn " << r.tn << ")\n"
                  << "precision   " << fmt(r.precision()) << "\n"
                  << "recall      " << fmt(r.recall()) << "\n";
        for (const auto& w : r.wrong)
          std::cout << (w.theory_allows ? "  allows illegal  " : "  misses legal    ") << rules.move_text(w.move)
                    << "   in " << state_text(*g, w.state) << "\n";
        if (r.fp + r.fn > r.wrong.size())
          std::cout << "  ... " << (r.fp + r.fn - r.wrong.size()) << " more wrong (--show N)\n";
        std::cout << "goal        " << r.goal.text(*g) << "\n"
                  << "start       " << r.start.text(*g) << "\n";
      }
      print_seconds(r.seconds);
      return r.precision() < min_p || r.recall() < min_r ? 2 : 0;
    });
  });

  // --- games play
  static TheoryArgs pa;
  static size_t max_states = 500000;
  CLI::App* play = app.add_subcommand(
      "play",
      "solve the puzzle from its start state with only the learned rules generating moves "
      "(breadth-first, so a solution is shortest under the theory) to the theory's goal/1 (else "
      "the "
      "model's goal), then verify it with the true rules; says whether the learned goal/1 and "
      "start/1 agree with the model's in every reachable state. Exit 0: solved and verified; 2: "
      "the theory is not enough to play. Two-player games: the alpha-beta search over the learned "
      "rules only (legal/4 generates the moves, wins/2 and draw/1 end the game) against a random "
      "or "
      "perfect opponent, the model refereeing; prints won, drawn and lost games per side.\n"
      "  games play hanoi theory.pl --disks 4 --obs obs/hanoi4\n"
      "  games play tic-tac-toe --theory ttt.pl --opponent perfect --games 20");
  play->add_option("game", pa.game, GameFlags::game_names())->required();
  play->add_option("theory", pa.src.theory_path, "the learned theory (.pl)");
  play->add_option("--theory", pa.src.theory_path,
                   "the learned theory (.pl), as the second argument");
  static TwoPlayerPlayArgs& tpa = two_player_play_args;
  play->add_option(
          "--opponent", tpa.opponent,
          "two-player games: random (seeded) or perfect (the exact solver over the model's rules)")
      ->capture_default_str();
  play->add_option("--side", tpa.side,
                   "two-player games: the player the learned rules play (default: each in turn)");
  play->add_option("--games", tpa.games, "two-player games: games per side")->capture_default_str();
  play->add_option("--depth", tpa.depth,
                   "two-player games: plies searched (0: to the end of the game; else the "
                   "open-lines heuristic "
                   "of the learned line length where the search stops)")
      ->capture_default_str();
  play->add_option("--seed", tpa.seed,
                   "two-player games: game i's opponent is seeded with seed + i")
      ->capture_default_str();
  pa.flags.add_to(play);
  add_source_args(play, pa);
  play->add_option("--max-states", max_states, "stop the search after this many states")->capture_default_str();
  play->add_flag("--json", pa.json, "print the result as JSON");
  play->callback([] {
    run_and_exit([] {
      if (pa.src.theory_path.empty())
        throw GameError("play needs a theory (games play GAME THEORY.pl)");
      const auto g = build(pa);
      LearnedRules rules(*g, pa.src);
      if (g->players() == 2) return play_two_player_command(*g, rules, pa);
      const PlayReport r = play_with_theory(*g, rules, max_states);
      if (pa.json) {
        nlohmann::ordered_json j;
        j["game"] = g->name();
        for (const auto& [k, v] : g->params()) j["params"][k] = v;
        j["solved"] = r.solved;
        j["verified"] = r.verified;
        j["length"] = r.moves.size();
        j["optimal"] = r.optimal;
        j["impossible"] = r.impossible;
        j["expanded"] = r.expanded;
        j["moves"] = nlohmann::ordered_json::array();
        for (const Move& m : r.moves) j["moves"].push_back(rules.move_text(m));
        j["learned_goal"] = r.learned_goal;
        j["goal"] = agreement_json(r.goal, *g);
        j["start"] = agreement_json(r.start, *g);
        j["verdict"] = r.verdict;
        std::cout << j.dump(2) << "\n";
      } else {
        print_header(*g, rules, pa.src);
        std::cout << "% goal: " << r.goal.text(*g) << "\n% start: " << r.start.text(*g) << "\n";
        State s = g->start();
        std::cout << "% start " << state_text(*g, s) << "\n";
        for (size_t i = 0; i < r.moves.size(); ++i) {
          s = g->apply(s, r.moves[i]);
          std::cout << i + 1 << ". " << rules.move_text(r.moves[i]) << "    " << state_text(*g, s) << "\n";
        }
        std::printf("%% %s; %zu states expanded\n", r.verdict.c_str(), r.expanded);
      }
      print_seconds(r.seconds);
      return r.verified ? 0 : 2;
    });
  });

  // --- games export gdl
  static TheoryArgs ea;
  static std::string out_path;
  CLI::App* exp = app.add_subcommand("export", "write a learned theory in another language");
  exp->require_subcommand(1);
  CLI::App* gdl = exp->add_subcommand(
      "gdl",
      "the learned rules as Game Description Language (KIF syntax). With --game the output is "
      "a whole game: role, init, legal, next, goal and terminal. A theory with legal/4 gives "
      "legal over (at Piece Place Level) fluents, kb/games.pl's state predicates as GDL rules; "
      "otherwise (or with --use on/2 ...) the state-free export, named as such. Background "
      "the rules use is ground facts over the game's pieces and places. Two-player games: "
      "legal/4, wins/2 and draw/1 as two roles taking turns ((control Player); noop for the "
      "role not to move; goal 100/0 for a win, 50 each otherwise).\n"
      "  games export gdl hanoi theory.pl --disks 4 -o hanoi.kif   (or: theory.pl --game hanoi)");
  static std::vector<std::string> positional;
  gdl->add_option("[game] theory", positional, "the game (as in games check) and the learned theory (.pl)")
      ->required()
      ->expected(1, 2);
  gdl->add_option("--game", ea.game, GameFlags::game_names());
  ea.flags.add_to(gdl);
  add_source_args(gdl, ea);
  gdl->add_option("-o,--out", out_path, "output file (default: standard output; written atomically)");
  gdl->callback([] {
    run_and_exit([] {
      std::string text;
      ea.src.theory_path = positional.back();
      if (positional.size() == 2) {
        if (!ea.game.empty()) throw GameError("the game is given twice (" + positional[0] + " and --game " + ea.game + ")");
        ea.game = positional[0];
      }
      if (ea.game.empty()) {
        if (const std::string opt = ea.flags.first_given(); !opt.empty())
          throw GameError(opt + " needs --game");
        text = theory_to_gdl(ea.src.theory_path, nullptr, nullptr);
      } else {
        const auto g = build(ea);
        LearnedRules rules(*g, ea.src);
        text = theory_to_gdl(ea.src.theory_path, g.get(), &rules);
      }
      if (out_path.empty()) {
        std::cout << text;
        return 0;
      }
      if (std::string why; !onlooker::logic::write_file_atomically(out_path, text, &why))
        throw GameError(out_path + ": cannot write (" + why + ")");
      return 0;
    });
  });
}
