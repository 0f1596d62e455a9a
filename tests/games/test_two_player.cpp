// Two-player games: the game table's options for them, the models of tic-tac-toe, hexapawn
// and Connect Four against facts known about the games, and the alpha-beta search against a
// random player, the perfect player and every line an opponent can play.
#include <doctest/doctest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>

#include "onlooker/games/game.hpp"
#include "onlooker/games/play.hpp"
#include "onlooker/games/two_player.hpp"

using namespace onlooker::games;
namespace fs = std::filesystem;

namespace {

// Runs the games binary; its exit code, and its standard error in `err`.
int run_games(const std::string& args, std::string* err) {
  const std::string errfile = (fs::temp_directory_path() / "onlooker-two-player-cli.err").string();
  const int rc = std::system(
      (std::string(ONLOOKER_GAMES_BINARY) + " " + args + " >/dev/null 2>" + errfile).c_str());
  std::ifstream f(errfile);
  std::stringstream ss;
  ss << f.rdbuf();
  *err = ss.str();
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// Plays `s` out with `player` (moving for `side`) against every move the opponent has
// (or, with `only_best`, every move of a perfect opponent); calls `leaf` with each end.
void every_line(const Game& g, const State& s, int side, const Player& player, Solver* only_best,
                const std::function<void(const State&)>& leaf) {
  if (g.outcome(s).over) return leaf(s);
  if (s.turn == side) return every_line(g, g.apply(s, player(s)), side, player, only_best, leaf);
  for (const Move& m : only_best ? only_best->best_moves(s) : g.legal_moves(s))
    every_line(g, g.apply(s, m), side, player, only_best, leaf);
}

// Positions (canonical) reachable in exactly `plies` moves.
size_t positions_at_ply(const Game& g, int plies) {
  std::set<State> layer{g.canonical(g.start())};
  for (int i = 0; i < plies; ++i) {
    std::set<State> next;
    for (const State& s : layer)
      for (const Move& m : g.legal_moves(s)) next.insert(g.canonical(g.apply(s, m)));
    layer.swap(next);
  }
  return layer.size();
}

// The state after `cells` (place indices) are filled in turn from the movers' supplies.
State place_all(const Game& g, const std::vector<int>& cells) {
  State s = g.start();
  for (int c : cells) {
    const int from = g.place_of(PlaceRole::Supply, s.turn);
    const Move m{s.places[from].back(), from, c};
    REQUIRE_MESSAGE(g.is_legal(s, m), move_text(g, m));
    s = g.apply(s, m);
  }
  return s;
}

}  // namespace

TEST_CASE("game table: two-player games, their options range-checked, negative values errors") {
  for (const char* name : {"tic-tac-toe", "hexapawn", "connect-four"}) {
    const GameSpec* spec = find_game(name);
    REQUIRE(spec);
    CHECK(spec->players == 2);
    CHECK(spec->renderable);
    const auto g = make_game(name, {});
    CHECK(g->players() == 2);
    CHECK(g->player_names().size() == 2);
    CHECK(g->outcome(g->start()) == Outcome::ongoing());
  }
  for (const auto& spec : game_table())  // every game names its true rules, and they exist
    for (const std::string& file : spec.rules)
      CHECK_MESSAGE(fs::exists(fs::path(ONLOOKER_SOURCE_DIR) / file), file);
  GameOptions neg;
  neg.columns = -3;
  CHECK_THROWS_WITH_AS(
      make_game("connect-four", neg),
      doctest::Contains("connect-four: --columns must be between 4 and 9 (got -3)"), GameError);
  GameOptions big;
  big.rows = 9;
  CHECK_THROWS_WITH_AS(make_game("connect-four", big),
                       doctest::Contains("--rows must be between 4 and 8 (got 9)"), GameError);
  GameOptions disks;
  disks.disks = 3;
  CHECK_THROWS_WITH_AS(make_game("tic-tac-toe", disks),
                       doctest::Contains("tic-tac-toe does not take --disks"), GameError);
  CHECK(find_game("tictactoe") == find_game("tic-tac-toe"));
  CHECK(find_game("connect4") == find_game("connect-four"));

  // The same through the command line, for every subcommand that builds a game.
  std::string err;
  CHECK(run_games("solve hanoi --disks -3", &err) == 1);
  CHECK(err.find("--disks must be between 3 and 8 (got -3)") != std::string::npos);
  for (const char* args : {"solve peg --pegs -1", "solve chess --board -5",
                           "solve chess --knights -1", "solve chess --bishops -2",
                           "solve coloured-hanoi --distractors -1", "solve connect-four --rows -6",
                           "check hanoi none.pl --disks -3", "play hanoi none.pl --disks -3"}) {
    CAPTURE(args);
    CHECK(run_games(args, &err) == 1);
    CHECK(err.find("must be between") != std::string::npos);
  }
  const std::string out = (fs::temp_directory_path() / "onlooker-ttt").string();
  CHECK(run_games("render tic-tac-toe --play clever --out " + out, &err) == 1);
  CHECK(err.find("--play must be random, strong or FIRST,SECOND") != std::string::npos);
  CHECK(run_games("render tic-tac-toe --play random --moves random:3 --out " + out, &err) == 1);
  CHECK(err.find("give --play or --moves, not both") != std::string::npos);
  CHECK(run_games("render hanoi --play strong --out " + out, &err) == 1);
  CHECK(err.find("hanoi is a puzzle: --play is for two-player games") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("tic-tac-toe: 5,478 positions, 958 of them final, 255,168 games, a draw with best play") {
  const auto g = make_game("tic-tac-toe", {});
  BreadthFirst all(*g, g->start(), [&](const State& s) { return g->legal_moves(s); });
  all.run();
  CHECK(all.states().size() == 5478);
  int x = 0, o = 0, draws = 0;
  for (const State& s : all.states()) {
    const Outcome out = g->outcome(s);
    CHECK(out.over == g->legal_moves(s).empty());
    if (out.over) (out.winner == 0 ? x : out.winner == 1 ? o : draws)++;
  }
  CHECK(x == 626);
  CHECK(o == 316);
  CHECK(draws == 16);
  // Every game as a sequence of moves (no positions merged).
  size_t games = 0;
  std::function<void(const State&)> count = [&](const State& s) {
    const auto moves = g->legal_moves(s);
    if (moves.empty()) ++games;
    for (const Move& m : moves) count(g->apply(s, m));
  };
  count(g->start());
  CHECK(games == 255168);
  Solver solver(*g, model_rules(*g));
  CHECK(solver.value(g->start()) == 0);
  CHECK(solver.positions() == 5478);
  // A placement takes the top piece of the mover's supply; the turn passes.
  const State s = g->apply(g->start(), g->legal_moves(g->start()).front());
  CHECK(s.turn == 1);
  CHECK(s.places[g->place_of(PlaceRole::Supply, 0)].size() == 4);
  for (const Move& m : g->legal_moves(s)) CHECK(m.from == g->place_of(PlaceRole::Supply, 1));
}

TEST_CASE("hexapawn: steps and diagonal captures; the second player wins with best play") {
  const auto g = make_game("hexapawn", {});
  const State start = g->start();
  CHECK(g->legal_moves(start).size() == 3);  // each white pawn one step; nothing to capture
  // White x2y1 -> x2y2; black x1y3 may then capture it diagonally.
  auto at = [&](const char* label) {
    for (size_t i = 0; i < g->places().size(); ++i)
      if (g->places()[i].label == label) return static_cast<int>(i);
    FAIL("no place ", label);
    return -1;
  };
  const State s1 = g->apply(start, {1, at("x2y1"), at("x2y2")});
  const Move capture{3, at("x1y3"), at("x2y2")};
  REQUIRE(g->is_legal(s1, capture));
  CHECK_FALSE(g->is_legal(s1, {4, at("x2y3"), at("x2y2")}));  // no straight capture
  const State s2 = g->apply(s1, capture);
  CHECK(s2.places[at("x2y2")] == std::vector<int>{3});
  CHECK(s2.places[g->place_of(PlaceRole::Aside, 1)] == std::vector<int>{1});  // taken off the board
  CHECK(s2.turn == 0);
  BreadthFirst all(*g, start, [&](const State& s) { return g->legal_moves(s); });
  all.run();
  for (const State& s : all.states()) {
    const Outcome o = g->outcome(s);
    CHECK(o.over == g->legal_moves(s).empty());
    CHECK((o.winner != -1 || !o.over));  // no draws
  }
  Solver solver(*g, model_rules(*g));
  CHECK(solver.value(start) == -1);  // white, to move, loses: black can force a win
}

TEST_CASE(
    "connect four: a piece goes to the lowest empty square; positions per ply; four in a line") {
  const auto g = make_game("connect-four", {});
  auto cell = [](int gx, int gy) { return (gy - 1) * 7 + (gx - 1); };
  for (const Move& m : g->legal_moves(g->start())) CHECK(g->places()[m.to].gy == 1);
  CHECK(g->legal_moves(g->start()).size() == 7);
  const State s = place_all(*g, {cell(4, 1), cell(4, 2)});
  for (const Move& m : g->legal_moves(s))
    CHECK(g->places()[m.to].gy == (g->places()[m.to].gx == 4 ? 3 : 1));
  const int from = g->place_of(PlaceRole::Supply, 0);
  CHECK_FALSE(g->is_legal(s, {s.places[from].back(), from, cell(3, 2)}));  // nothing below
  const State full =
      place_all(*g, {cell(1, 1), cell(1, 2), cell(1, 3), cell(1, 4), cell(1, 5), cell(1, 6)});
  for (const Move& m : g->legal_moves(full)) CHECK(g->places()[m.to].gx != 1);  // a full column
  CHECK(g->legal_moves(full).size() == 6);
  // Positions after 0..6 plies (Edelkamp and Kissmann; OEIS A212693).
  const size_t known[] = {1, 7, 49, 238, 1120, 4263, 16422};
  for (int ply = 0; ply <= 6; ++ply) CHECK(positions_at_ply(*g, ply) == known[ply]);
  // Four in a column, a row, a diagonal: red (first) wins and play stops.
  const State column = place_all(
      *g, {cell(1, 1), cell(2, 1), cell(1, 2), cell(2, 2), cell(1, 3), cell(2, 3), cell(1, 4)});
  CHECK(g->outcome(column) == Outcome::win(0));
  CHECK(g->legal_moves(column).empty());
  const State row = place_all(
      *g, {cell(1, 1), cell(1, 2), cell(2, 1), cell(2, 2), cell(3, 1), cell(3, 2), cell(4, 1)});
  CHECK(g->outcome(row) == Outcome::win(0));
  const State diagonal =
      place_all(*g, {cell(1, 1), cell(2, 1), cell(2, 2), cell(3, 1), cell(3, 2), cell(4, 1),
                     cell(3, 3), cell(4, 2), cell(4, 3), cell(7, 1), cell(4, 4)});
  CHECK(g->outcome(diagonal) == Outcome::win(0));
  const State three = place_all(*g, {cell(1, 1), cell(2, 1), cell(1, 2), cell(2, 2), cell(1, 3)});
  CHECK(g->outcome(three) == Outcome::ongoing());
  GameOptions small;
  small.columns = 4;
  small.rows = 4;
  CHECK(grid_lines(make_game("connect-four", small)->places(), 4).size() == 10);
  CHECK(grid_lines(g->places(), 4).size() == 69);
}

TEST_CASE(
    "alpha-beta: never loses tic-tac-toe, whatever the opponent plays; draws the perfect player") {
  const auto g = make_game("tic-tac-toe", {});
  AlphaBeta search(*g, model_rules(*g));
  const Player player = search_player(search);
  Solver solver(*g, model_rules(*g));
  for (int side : {0, 1}) {
    CAPTURE(side);
    size_t lines = 0, lost = 0, not_drawn_by_perfect = 0;
    every_line(*g, g->start(), side, player, nullptr, [&](const State& end) {
      ++lines;
      if (g->outcome(end).winner == 1 - side) ++lost;
    });
    CHECK(lines > 1);  // the opponent's every reply was tried
    CHECK(lost == 0);
    every_line(*g, g->start(), side, player, &solver, [&](const State& end) {
      if (g->outcome(end) != Outcome::draw()) ++not_drawn_by_perfect;
    });
    CHECK(not_drawn_by_perfect == 0);
  }
  // Seeded random play: same seeds, same results.
  const auto vs_random = [&](int side) {
    return play_match(
        *g, model_rules(*g), player, side, [&](int i) { return random_player(model_rules(*g), i); },
        40, &solver);
  };
  const MatchStats a = vs_random(0), b = vs_random(0);
  CHECK(a.losses == 0);
  CHECK(a.thrown_wins == 0);
  CHECK(a.wins == b.wins);
  CHECK(a.draws == b.draws);
  CHECK(a.wins + a.draws == 40);
}

TEST_CASE("alpha-beta: hexapawn won whenever the side it plays can force a win") {
  const auto g = make_game("hexapawn", {});
  AlphaBeta search(*g, model_rules(*g));
  const Player player = search_player(search);
  Solver solver(*g, model_rules(*g));
  for (int side : {0, 1}) {
    CAPTURE(side);
    // In every line, once it stands on a won position it wins.
    std::function<void(const State&, bool)> walk = [&](const State& s, bool won) {
      const Outcome o = g->outcome(s);
      if (o.over) {
        if (won) CHECK(o.winner == side);
        return;
      }
      if (s.turn == side) return walk(g->apply(s, player(s)), won || solver.value(s) == 1);
      for (const Move& m : g->legal_moves(s)) walk(g->apply(s, m), won);
    };
    walk(g->start(), false);
  }
  // Black (second) wins against every line white can play.
  size_t black_lost = 0;
  every_line(*g, g->start(), 1, player, nullptr,
             [&](const State& end) { black_lost += g->outcome(end).winner != 1; });
  CHECK(black_lost == 0);
}

TEST_CASE(
    "alpha-beta, depth-limited: Connect Four wins at once, blocks a line, beats random play") {
  const auto g = make_game("connect-four", {});
  auto cell = [](int gx, int gy) { return (gy - 1) * 7 + (gx - 1); };
  AlphaBeta search(*g, model_rules(*g), {4, line_heuristic(*g, 4)});
  // Red has three in column 1 and is to move: it completes the column.
  const State win =
      place_all(*g, {cell(1, 1), cell(2, 1), cell(1, 2), cell(2, 2), cell(1, 3), cell(7, 1)});
  CHECK(search.choose(win).to == cell(1, 4));
  // Yellow to move, red threatens column 1: yellow blocks it.
  const State block = place_all(*g, {cell(1, 1), cell(2, 1), cell(1, 2), cell(2, 2), cell(1, 3)});
  CHECK(search.choose(block).to == cell(1, 4));
  const Player player = search_player(search);
  for (int side : {0, 1}) {
    const MatchStats st = play_match(
        *g, model_rules(*g), player, side,
        [&](int i) { return random_player(model_rules(*g), 100 + i); }, 10);
    CHECK(st.losses == 0);
  }
  // Move order: the middle column first, then outwards.
  const auto ordered = ordered_moves(*g, g->legal_moves(g->start()));
  REQUIRE(ordered.size() == 7);
  CHECK(g->places()[ordered[0].to].gx == 4);
  CHECK(std::abs(g->places()[ordered[1].to].gx - 4) == 1);
  CHECK(std::abs(g->places()[ordered[6].to].gx - 4) == 3);
}
