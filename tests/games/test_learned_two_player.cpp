// Two-player games learned from seeded random games of their models (games traces) with the
// generic background only (kb/games.pl, kb/grid.pl, kb/bias/two_player.pl), then checked
// against the models in every reachable state (a seeded sample for Connect Four) and played
// with the learned rules alone.
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "onlooker/games/game.hpp"
#include "onlooker/games/learned_two_player.hpp"
#include "onlooker/games/traces.hpp"
#include "onlooker/logic/learn/session.hpp"

using namespace onlooker::games;
namespace lrn = onlooker::logic::learn;

namespace {

std::string kb() {
  return std::string(ONLOOKER_SOURCE_DIR) + "/kb/games.pl";
}

// The theory `ilp learn kb/games.pl clauses.json` learns from `games` random games (seed
// `seed`) of `g`, written to a file; its clauses' text in `clauses`.
std::string learn(const Game& g, int games, uint64_t seed, std::vector<std::string>& clauses) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("onlooker_test_learn2p_" + g.name() + "_" + std::to_string(g.places().size()) +
                    "_" + std::to_string(games) + "_" + std::to_string(seed));
  std::filesystem::create_directories(dir);
  const Traces t = two_player_traces(g, {games, seed});
  std::ofstream(dir / "clauses.json") << t.json;
  lrn::LearnRequest req;
  req.inputs = {kb(), (dir / "clauses.json").string()};
  const auto s = lrn::learn_from_files(req);
  REQUIRE(s->ok);
  for (const auto& c : s->theory.clauses) clauses.push_back(c.text);
  const auto path = (dir / "theory.pl").string();
  std::ofstream(path) << lrn::theory_to_prolog(s->theory, s->problem);
  return path;
}

TheorySources sources(const std::string& theory) {
  TheorySources src;
  src.theory_path = theory;
  src.kb_path = kb();
  return src;
}

std::string read_file(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Runs `games ARGS` (the CLI) with standard output into `out` (and standard error into `err`
// when given); returns the exit status.
int games_cli(const std::string& args, std::string& out, std::string* err = nullptr) {
  const auto dir = std::filesystem::temp_directory_path();
  const auto file = dir / "onlooker_test_learn2p_cli.out",
             efile = dir / "onlooker_test_learn2p_cli.err";
  const int rc = std::system((std::string(ONLOOKER_GAMES_BINARY) + " " + args + " >" +
                              file.string() + " 2>" + efile.string())
                                 .c_str());
  out = read_file(file);
  if (err) *err = read_file(efile);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// Moves and outcomes exactly the model's.
void check_exact(const TwoPlayerCheck& r) {
  CHECK(r.precision() == 1.0);
  CHECK(r.recall() == 1.0);
  CHECK(r.outcome_precision() == 1.0);
  CHECK(r.outcome_recall() == 1.0);
  CHECK(r.impossible == 0);
}

// `n` games of the search over the learned rules alone as `side` against the perfect player
// (seeds 100, 101, ...), refereed by the model.
MatchStats against_perfect(const Game& g, LearnedRules& rules, int side, int n) {
  LearnedTurns turns(g, rules);
  AlphaBeta search(g, turns.rules());
  const TurnRules model = model_rules(g);
  Solver solver(g, model);
  return play_match(
      g, model, checked_player(g, search_player(search)), side,
      [&](int i) { return perfect_player(solver, 100 + i); }, n, &solver);
}

bool has(const std::vector<std::string>& xs, const std::string& x) {
  return std::find(xs.begin(), xs.end(), x) != xs.end();
}

}  // namespace

TEST_CASE("traces: the learning input of a two-player game") {
  const auto g = make_game("tic-tac-toe", {});
  const Traces t = two_player_traces(*g, {3, 7});
  CHECK(t.wins + t.draws == 3);
  CHECK(t.prolog.find(":- ensure_loaded(bias/two_player).") != std::string::npos);
  CHECK(t.prolog.find("supply(sx,x).") != std::string::npos);
  CHECK(t.prolog.find("turn(s1,x).") != std::string::npos);
  CHECK(t.prolog.find("at(s1,e,sx,5).") != std::string::npos);  // x's five pieces, e on top
  // The same games from the same seed; a puzzle has no two-player traces.
  CHECK(two_player_traces(*g, {3, 7}).json == t.json);
  CHECK_THROWS_AS(two_player_traces(*make_game("hanoi", {}), {3, 7}), GameError);
  CHECK_THROWS_AS(two_player_traces(*g, {0, 7}), GameError);
  // Hexapawn's pawns start on the board: each player's home row.
  const Traces h = two_player_traces(*make_game("hexapawn", {}), {1, 1});
  CHECK(h.prolog.find("home_row(white,1).") != std::string::npos);
  CHECK(h.prolog.find("home_row(black,3).") != std::string::npos);
}

TEST_CASE(
    "tic-tac-toe learned from 2 random games: exact in all 5,478 positions, never loses to perfect "
    "play") {
  const auto g = make_game("tic-tac-toe", {});
  std::vector<std::string> clauses;
  const std::string theory = learn(*g, 2, 1, clauses);
  CHECK(has(clauses, "legal(A,B,C,D) :- own(A,B,C), supply(C,E), empty(A,D)."));
  CHECK(has(clauses, "wins(A,B) :- in_line(A,B,3)."));
  CHECK(has(clauses, "draw(A) :- full(A)."));
  LearnedRules rules(*g, sources(theory));
  const TwoPlayerCheck r = check_two_player(*g, rules, {});
  CHECK_FALSE(r.sampled);
  CHECK(r.states == 5478);
  CHECK(r.fp == 0);
  CHECK(r.fn == 0);
  CHECK(r.over == 958);
  CHECK(r.otp == 958);
  // The 62 full boards that x's ninth piece completes a line: wins/2 and draw/1 both hold,
  // and the win counts, as the model says.
  CHECK(r.win_and_draw == 62);
  CHECK(r.several_winners == 0);
  check_exact(r);

  // The search over the learned rules alone, from both sides, against 10 perfect games each.
  for (int side : {0, 1}) {
    const MatchStats st = against_perfect(*g, rules, side, 10);
    CHECK(st.losses == 0);
    CHECK(st.draws == 10);  // tic-tac-toe is a draw with best play
  }

  // games play --theory ... --json (traces to check and play through the command-line tools:
  // games.two_player.*, tests/games/two_player_pipeline.sh; the GDL export: games.gdl.*).
  std::string out;
  REQUIRE(games_cli("play tic-tac-toe --theory " + theory + " --kb " + kb() +
                        " --opponent perfect --games 3 --seed 5 --json",
                    out) == 0);
  const auto j = nlohmann::json::parse(out);
  REQUIRE(j["matches"].size() == 2);
  for (const auto& m : j["matches"]) {
    CHECK(m["games"] == 3);
    CHECK(m["losses"] == 0);
  }
}

TEST_CASE(
    "hexapawn learned from 20 random games: exact in every reachable position, wins when it can") {
  const auto g = make_game("hexapawn", {});
  std::vector<std::string> clauses;
  const std::string theory = learn(*g, 20, 1, clauses);
  CHECK(has(clauses, "legal(A,B,C,D) :- own(A,B,C), empty(A,D), ahead(A,C,D,1), sideways(C,D,0)."));
  CHECK(
      has(clauses, "legal(A,B,C,D) :- own(A,B,C), foe_at(A,D), ahead(A,C,D,1), sideways(C,D,1)."));
  CHECK(has(clauses, "wins(A,B) :- at(A,C,D), owner(C,B), rank(B,D,3)."));
  CHECK(has(clauses, "wins(A,B) :- opponent(B,C), stuck(A,C)."));
  LearnedRules rules(*g, sources(theory));
  const TwoPlayerCheck r = check_two_player(*g, rules, {});
  CHECK_FALSE(r.sampled);
  CHECK(r.states == 135);
  check_exact(r);
  // As black (white cannot force a win), against perfect play: wins every game.
  const MatchStats st = against_perfect(*g, rules, 1, 10);
  CHECK(st.wins == 10);
  CHECK(st.thrown_wins == 0);
}

TEST_CASE("Connect Four learned on a 4x4 board (where draws occur) holds on 7x6") {
  GameOptions small;
  small.columns = 4;
  small.rows = 4;
  const auto g4 = make_game("connect-four", small);
  std::vector<std::string> clauses;
  const std::string theory = learn(*g4, 10, 1, clauses);
  CHECK(has(clauses, "legal(A,B,C,D) :- own(A,B,C), supply(C,E), empty(A,D), row(D,1)."));
  CHECK(has(clauses, "wins(A,B) :- in_line(A,B,4)."));
  CHECK(has(clauses, "draw(A) :- full(A)."));
  const auto g = make_game("connect-four", {});
  LearnedRules rules(*g, sources(theory));
  TwoPlayerCheckOptions o;
  o.sample = 300;
  const TwoPlayerCheck r = check_two_player(*g, rules, o);
  CHECK(r.sampled);
  CHECK(r.states == 300);
  check_exact(r);
}

TEST_CASE("games check and play: the same standard output on every run, text and JSON; time on stderr") {
  const std::string src = ONLOOKER_SOURCE_DIR;
  const std::string cases[] = {
      // a puzzle (candidate by candidate) and a two-player game (legal/4 generates)
      "check hanoi " + src + "/tests/e2e/expected/hanoi.pl --disks 3 --use legal/4",
      "check hexapawn " + src + "/tests/gdl/two_player/hexapawn.pl",
      "check connect-four " + src + "/tests/gdl/two_player/connect_four.pl --sample 50",
      // play: a puzzle solved by search over the learned rules, and a two-player match
      "play hanoi " + src + "/tests/e2e/expected/hanoi.pl --disks 3",
      "play hexapawn " + src + "/tests/gdl/two_player/hexapawn.pl --games 3"};
  for (const std::string& c : cases)
    for (const char* json : {"", " --json"}) {
      CAPTURE(c);
      CAPTURE(json);
      std::string first, second, err;
      REQUIRE(games_cli(c + json + " --kb " + kb(), first, &err) == 0);
      REQUIRE(games_cli(c + json + " --kb " + kb(), second) == 0);
      CHECK(first == second);
      CHECK(first.find("seconds") == std::string::npos);
      CHECK(first.find(" s\n") == std::string::npos);
      CHECK(err.find(" s\n") != std::string::npos);  // the run's time, "% 0.12 s"
    }
}

// Two check reports, field by field, the differences listed included.
void check_same_report(const TwoPlayerCheck& a, const TwoPlayerCheck& b) {
  CHECK(a.states == b.states);
  CHECK(a.sampled == b.sampled);
  CHECK(a.tp == b.tp);
  CHECK(a.fp == b.fp);
  CHECK(a.fn == b.fn);
  CHECK(a.otp == b.otp);
  CHECK(a.ofp == b.ofp);
  CHECK(a.ofn == b.ofn);
  CHECK(a.over == b.over);
  CHECK(a.impossible == b.impossible);
  CHECK(a.differences == b.differences);
}

TEST_CASE(
    "two-player check: legal/4 asked open (games check) and candidate by candidate (the puzzles' "
    "way) give the same report, right and wrong theories") {
  const std::string dir = std::string(ONLOOKER_SOURCE_DIR) + "/tests/gdl/two_player/";
  struct Case {
    const char* game;
    const char* theory;
    size_t max_states, sample;  // every reachable state up to max_states, else a sample
    bool exact;                 // the theory is right (else it must be found wrong)
  };
  GameOptions c4;
  c4.columns = c4.rows = 4;
  // Every reachable tic-tac-toe and hexapawn state; samples of random games for the wrong
  // tic-tac-toe theory and Connect Four (1,089 and 5,184 candidates a state: 16 and 18 places).
  for (const Case c : {Case{"tic-tac-toe", "tic_tac_toe.pl", 20000, 0, true},
                       Case{"hexapawn", "hexapawn.pl", 20000, 0, true},
                       Case{"connect-four", "connect_four.pl", 0, 50, true},
                       Case{"hexapawn", "wrong_hexapawn.pl", 20000, 0, false},
                       Case{"tic-tac-toe", "wrong_tic_tac_toe.pl", 0, 300, false}}) {
    CAPTURE(c.theory);
    const auto g = make_game(c.game, std::string(c.game) == "connect-four" ? c4 : GameOptions{});
    LearnedRules rules(*g, sources(dir + c.theory));
    TwoPlayerCheckOptions open;
    open.max_states = c.max_states;
    open.sample = c.sample;
    open.show = 1000000;  // every difference
    TwoPlayerCheckOptions each = open;
    each.query = MoveQuery::EachCandidate;
    const TwoPlayerCheck a = check_two_player(*g, rules, open);
    const TwoPlayerCheck b = check_two_player(*g, rules, each);
    check_same_report(a, b);
    CHECK(a.sampled == (c.sample > 0));
    if (c.exact) {
      check_exact(a);
    } else {
      CHECK(a.fp + a.fn > 0);
      CHECK(!a.differences.empty());
    }
  }
}

TEST_CASE("learned ends that overlap: a win counts before a draw, the first player's first") {
  const auto g = make_game("tic-tac-toe", {});
  // Two in a line wins, for each player: states where both have two in a line are won by x.
  const std::string path =
      std::string(ONLOOKER_SOURCE_DIR) + "/tests/gdl/two_player/wrong_tic_tac_toe_two.pl";
  LearnedRules rules(*g, sources(path));
  const TwoPlayerCheck r = check_two_player(*g, rules, {});
  CHECK(r.several_winners > 0);
  CHECK(r.ofp > 0);  // ends the model does not have
  // x at (1,1), (1,2); o at (2,1), (2,2): both have two in a row; x to move.
  State s = g->start();
  for (int to : {0, 3, 1, 4}) {  // board places row by row: 0, 1 row 1; 3, 4 row 2
    const auto legal = g->legal_moves(s);
    const auto it =
        std::find_if(legal.begin(), legal.end(), [&](const Move& m) { return m.to == to; });
    REQUIRE(it != legal.end());
    s = g->apply(s, *it);
  }
  LearnedTurns turns(*g, rules);
  CHECK(turns.overlap(s).several_winners);
  CHECK_FALSE(turns.overlap(s).win_and_draw);
  CHECK(turns.outcome(s) == Outcome::win(0));
  CHECK(turns.moves(s).empty());  // over: no moves

  std::string out;
  REQUIRE(games_cli("check tic-tac-toe " + path + " --kb " + kb() + " --json", out) == 0);
  const auto j = nlohmann::json::parse(out);
  CHECK(j["overlaps"]["several_winners"] == r.several_winners);
  CHECK(j["overlaps"]["win_and_draw"] == r.win_and_draw);
}
