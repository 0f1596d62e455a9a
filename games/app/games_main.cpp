// games: the command line over the games library — list the games, solve one, or record
// its play as a synthetic RGB-D sequence (PCD frames + truth.json).
#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "onlooker/games/game.hpp"
#include "onlooker/games/play.hpp"
#include "onlooker/games/recorder.hpp"
#include "onlooker/games/two_player.hpp"
#include "onlooker/logic/progress.hpp"

#include "game_flags.hpp"

using namespace onlooker::games;

// games check / play / export gdl (app/cmd_theory.cpp): they run from their subcommand
// callbacks during parsing.
void register_theory_commands(CLI::App& app);
// games traces (app/cmd_two_player.cpp), the same way.
void register_two_player_commands(CLI::App& app);

namespace {

// The game parameters shared by `solve` and `render`.
struct GameArgs {
  std::string game;
  GameFlags flags;
  std::string moves = "optimal";
  uint64_t seed = 1;
};

void add_game_args(CLI::App* cmd, GameArgs& a) {
  cmd->add_option("game", a.game, GameFlags::game_names() + " (see `games list`)")->required();
  a.flags.add_to(cmd);
  cmd->add_option("--moves", a.moves,
                  "optimal (a shortest solution), random:N (N seeded random legal moves) or random:N+optimal "
                  "(then a shortest way from there to the goal)")
      ->capture_default_str();
  cmd->add_option("--seed", a.seed, "seed of random play and sensor noise")->capture_default_str();
}

std::unique_ptr<Game> build(const GameArgs& a) { return make_game(a.game, a.flags.given()); }

int run_list() {
  const size_t cap = 100000;  // Connect Four has about 4.5e12 positions: say "more than"
  for (const auto& info : game_table()) {
    const auto g = make_game(info.name, {});
    const size_t n = reachable_state_count(*g, cap + 1);
    const std::string states = n > cap ? "more than " + std::to_string(cap) : std::to_string(n);
    const std::string params = info.params.empty() ? "none" : info.parameters_text();
    std::printf(
        "%-15s %s\n%-15s   parameters: %s\n%-15s   default: %zu pieces, %zu places, %s "
        "reachable states%s\n",
        info.name.c_str(), info.description.c_str(), "", params.c_str(), "", g->pieces().size(),
        g->places().size(), states.c_str(),
        info.players < 2    ? ""
        : info.renderable ? ", two players, renderable (games render --play)"
                          : ", two players, not renderable yet");
  }
  return 0;
}

int run_solve(const GameArgs& a, bool json) {
  const auto g = build(a);
  const auto moves = choose_moves(*g, parse_moves_spec(a.moves), a.seed);
  State s = g->start();
  if (json) {
    nlohmann::ordered_json j;
    j["game"] = g->name();
    for (const auto& [k, v] : g->params()) j["params"][k] = v;
    j["start"] = state_text(*g, s);
    j["moves"] = nlohmann::ordered_json::array();
    for (const Move& m : moves) {
      j["moves"].push_back({{"piece", g->pieces()[m.piece].label},
                            {"from", g->places()[m.from].label},
                            {"to", g->places()[m.to].label}});
      s = g->apply(s, m);
    }
    j["end"] = state_text(*g, s);
    j["goal"] = g->has_goal() && g->is_goal(s);
    if (g->players() > 1) j["outcome"] = outcome_text(*g, g->outcome(s));
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "% " << g->name();
  for (const auto& [k, v] : g->params()) std::cout << " " << k << "=" << v;
  std::cout << ", " << moves.size() << " moves (" << a.moves << ")\n";
  std::cout << "% start " << state_text(*g, s) << "\n";
  for (size_t i = 0; i < moves.size(); ++i) {
    s = g->apply(s, moves[i]);
    std::cout << i + 1 << ". " << move_text(*g, moves[i]) << "    " << state_text(*g, s) << "\n";
  }
  if (g->has_goal()) std::cout << "% goal " << (g->is_goal(s) ? "reached" : "not reached") << "\n";
  if (g->players() > 1) std::cout << "% " << outcome_text(*g, g->outcome(s)) << "\n";
  return 0;
}

extern "C" void on_interrupt(int) { cancel_recording(); }

// The play a recording shows: --moves for puzzles; for two-player games one game to its end
// by --play (random when neither is given), or --moves random:N.
std::vector<Move> render_moves(const Game& g, const GameArgs& a, const std::string& play,
                               bool moves_given, RecordOptions& o) {
  if (g.players() < 2) {
    if (!play.empty())
      throw GameError(g.name() + " is a puzzle: --play is for two-player games (use --moves)");
    o.moves_spec = a.moves;
    return choose_moves(g, parse_moves_spec(a.moves), a.seed);
  }
  if (!play.empty() && moves_given) throw GameError("give --play or --moves, not both");
  if (moves_given) {
    o.moves_spec = a.moves;
    return choose_moves(g, parse_moves_spec(a.moves), a.seed);
  }
  const PlaySpec spec = parse_play_spec(play.empty() ? "random" : play);
  o.moves_spec = "play:" + spec.text();
  return play_moves(g, spec, a.seed);
}

int run_render(const GameArgs& a, RecordOptions o, const std::string& play, bool moves_given,
               bool quiet) {
  const auto g = build(a);
  check_renderable(*g);
  o.seed = a.seed;
  o.moves_spec = a.moves;
  validate(o);  // before solving: report a bad folder at once
  const auto moves = render_moves(*g, a, play, moves_given, o);
  // Ctrl-C or a kill stops rendering; record() then removes its temporary folder.
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  onlooker::logic::ProgressBar bar("rendering", !quiet);
  std::function<void(size_t, size_t)> progress;
  if (bar.shown()) progress = [&bar](size_t done, size_t total) { bar.update(done, total); };
  const RecordSummary s = record(*g, moves, o, progress);
  if (g->players() > 1) {
    State end = g->start();
    for (const Move& m : moves) end = g->apply(end, m);
    std::printf("%s: %s (%s)\n", o.out_dir.c_str(), outcome_text(*g, g->outcome(end)).c_str(),
                o.moves_spec.c_str());
  }
  std::printf("%s: %zu frames, %zu states, %zu moves, %.1f MB (%.0f kB/frame), %.1f s "
              "(%.1f frames/s)\n",
              o.out_dir.c_str(), s.frames, s.states, s.moves, s.bytes / 1e6,
              s.bytes / 1e3 / std::max<size_t>(1, s.frames), s.seconds,
              s.frames / std::max(1e-9, s.seconds));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "games — game models, solvers and a synthetic RGB-D recorder for Onlooker.\n\n"
      "Examples:\n"
      "  games list\n"
      "  games solve hanoi --disks 4\n"
      "  games solve peg --pegs 3 --json\n"
      "  games solve chess --board 5 --moves random:20 --seed 7\n"
      "  games render hanoi --disks 4 --out clouds/hanoi4\n"
      "  games render peg --pegs 2 --out /tmp/peg --width 320 --height 240 --pace 3 --noise 0\n"
      "  games render hanoi --disks 3 --out tum/hanoi3 --format tum\n"
      "  games render tic-tac-toe --out clouds/ttt --play strong,random --seed 4\n"
      "  games render connect-four --columns 5 --rows 4 --out clouds/c4 --play random"};
  app.require_subcommand(1);

  app.add_subcommand("list", "list the games, their parameters and sizes");

  GameArgs solve_args;
  bool json = false;
  CLI::App* solve = app.add_subcommand(
      "solve", "print a play of a game: a shortest solution, or seeded random legal moves");
  add_game_args(solve, solve_args);
  solve->add_flag("--json", json, "print the moves as JSON");

  GameArgs render_args;
  RecordOptions ro;
  bool no_hand = false, quiet = false;
  std::string play;
  CLI::App* render = app.add_subcommand(
      "render",
      "record a play as organized XYZRGB PCD frames (frame_000000.pcd, ...) or a TUM RGB-D folder "
      "(--format tum), plus truth.json, "
      "seen by a Kinect-like camera above and in front of the table, with a hand that moves "
      "the pieces at a human pace (a move takes about 1.5 s at --pace 1); two-player games "
      "(tic-tac-toe, hexapawn, connect-four) with each player's hand from their side of the table");
  add_game_args(render, render_args);
  render->add_option("--play", play,
                     "two-player games: one game to its end, played by random (seeded) or strong "
                     "(alpha-beta) players: random, strong, or FIRST,SECOND such as strong,random "
                     "(default random)");
  render->add_option("-o,--out", ro.out_dir, "output folder (created; written atomically)")->required();
  render->add_option("--format", ro.format,
                     "pcd: frame_000000.pcd, ...; tum: a TUM RGB-D folder (rgb/ and depth/ PNGs, rgb.txt, "
                     "depth.txt, groundtruth.txt, camera.json; depth in 1/5000 m)")
      ->check(CLI::IsMember({"pcd", "tum"}))->capture_default_str();
  render->add_flag("--force", ro.force, "replace an existing earlier recording in --out");
  render->add_option("--width", ro.width, "image width in pixels")->capture_default_str();
  render->add_option("--height", ro.height, "image height in pixels")->capture_default_str();
  render->add_option("--fps", ro.fps, "frames per second")->capture_default_str();
  render->add_option("--pace", ro.pace, "speed-up over human pace (3 = three times fewer frames)")
      ->capture_default_str();
  render->add_option("--noise", ro.noise,
                     "sensor realism: 0 = exact depth and colour; 1 = Kinect-like depth noise, "
                     "disparity steps, dropouts at edges and on dark surfaces, colour noise")
      ->capture_default_str();
  render->add_flag("--no-hand", no_hand, "pieces move by themselves (like the thesis' BlenSor data)");
  render->add_option("--threads", ro.threads, "render threads (0 = one per core); output unchanged")
      ->capture_default_str();
  render->add_option("--focal", ro.focal, "focal length in pixels at 640 wide")->capture_default_str();
  render->add_option("--cam-distance", ro.cam_distance, "camera distance to the board centre (m)")
      ->capture_default_str();
  render->add_option("--cam-pitch", ro.cam_pitch, "camera look-down angle (degrees)")
      ->capture_default_str();
  render->add_flag("--quiet", quiet, "no progress output");

  register_theory_commands(app);
  register_two_player_commands(app);
  CLI11_PARSE(app, argc, argv);
  try {
    if (app.got_subcommand("list")) return run_list();
    if (app.got_subcommand("solve")) return run_solve(solve_args, json);
    if (app.got_subcommand("render")) {
      ro.hand = !no_hand;
      return run_render(render_args, ro, play, render->get_option("--moves")->count() > 0, quiet);
    }
    return 0;  // the theory commands ran (and exited) in their callbacks
  } catch (const GameError& e) {
    std::fprintf(stderr, "games: error: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "games: internal error: %s\n", e.what());
    return 3;
  }
}
