// Tests of using a learned theory: the thesis' rules as move generators checked against the
// game models, play with them, the limits (theories that are not enough), bad input and GDL.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "onlooker/games/game.hpp"
#include "onlooker/games/theory.hpp"

using namespace onlooker::games;

namespace {

std::string kb() { return std::string(ONLOOKER_SOURCE_DIR) + "/kb/games.pl"; }

// Writes `text` to a fresh file in the temporary folder and returns its path.
std::string theory_file(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("onlooker_test_theory_" + name + ".pl");
  std::ofstream(p) << text;
  return p.string();
}

TheorySources sources(const std::string& path) {
  TheorySources s;
  s.theory_path = path;
  s.kb_path = kb();
  return s;
}

const char* kHanoi =
    "on(A,B) :- greatersize(B,A).\n"
    "fromto(A,B,C,D,E) :- top(C,B), top(C,E).\n";
const char* kPeg =
    "move(A,B,C) :- diff(B,C,-1), colour(A,blue).\n"
    "move(A,B,C) :- diff(B,C,-2), colour(A,blue).\n"
    "move(A,B,C) :- diff(B,C,1), colour(A,red).\n"
    "move(A,B,C) :- diff(B,C,2), colour(A,red).\n";

// Chess on an n x n board with the default pieces.
std::unique_ptr<Game> chess_board(int n) {
  GameOptions o;
  o.board = n;
  return make_game("chess", o);
}

}  // namespace

TEST_CASE("the thesis' Hanoi rules are the true legal-move relation and play optimally") {
  for (int disks : {3, 4, 5}) {
    GameOptions o;
    o.disks = disks;
    const auto g = make_game("hanoi", o);
    LearnedRules rules(*g, sources(theory_file("hanoi", kHanoi)));
    const CheckReport r = check_theory(*g, rules, {});
    CHECK_FALSE(r.sampled);
    CHECK(r.states == r.reachable);
    CHECK(r.fp == 0);
    CHECK(r.fn == 0);
    CHECK(r.tp > 0);
    CHECK(r.precision() == 1.0);
    CHECK(r.recall() == 1.0);
    const PlayReport p = play_with_theory(*g, rules);
    CHECK(p.verified);
    CHECK(p.moves.size() == (size_t(1) << disks) - 1);
    CHECK(p.optimal == p.moves.size());
  }
}

TEST_CASE("on/2 without the size test allows illegal moves, and check names them") {
  const auto g = make_game("hanoi", {});
  LearnedRules rules(*g, sources(theory_file("loose", "on(A,B) :- piece(A), piece(B).\n")));
  const CheckReport r = check_theory(*g, rules, {});
  CHECK(r.fp > 0);
  CHECK(r.fn == 0);
  CHECK(r.precision() < 1.0);
  REQUIRE_FALSE(r.wrong.empty());
  CHECK(r.wrong.front().theory_allows);
  CHECK_FALSE(g->is_legal(r.wrong.front().state, r.wrong.front().move));
  const PlayReport p = play_with_theory(*g, rules);
  // A shortest path under the loose rules puts a larger disk on a smaller one.
  CHECK(p.solved);
  CHECK_FALSE(p.verified);
  CHECK(p.verdict.find("not enough") != std::string::npos);
}

TEST_CASE("peg solitaire: the four thesis rules are exact; half of them are not enough") {
  for (int pegs : {2, 3}) {
    GameOptions o;
    o.pegs = pegs;
    const auto g = make_game("peg", o);
    LearnedRules rules(*g, sources(theory_file("peg", kPeg)));
    const CheckReport r = check_theory(*g, rules, {});
    CHECK(r.precision() == 1.0);
    CHECK(r.recall() == 1.0);
    const PlayReport p = play_with_theory(*g, rules);
    CHECK(p.verified);
    CHECK(p.moves.size() == size_t(pegs * pegs + 2 * pegs));  // (n+1)^2 - 1
    // legal/4 built on them (as learned from peg 3+3): exact with no filter, and plays the same.
    LearnedRules states(*g, sources(theory_file(
                                "peg_states", std::string(kPeg) + "legal(A,B,C,D) :- at(A,B,C), empty(A,D), move(B,C,D).\n")));
    const CheckReport rs = check_theory(*g, states, {});
    CHECK(rs.reads_state);
    CHECK(rs.tp == r.tp);
    CHECK(rs.fp == 0);
    CHECK(rs.fn == 0);
    CHECK(play_with_theory(*g, states).moves == p.moves);
  }
  const auto g = make_game("peg", {});
  LearnedRules blue_only(*g, sources(theory_file("blue", "move(A,B,C) :- diff(B,C,-1), colour(A,blue).\n"
                                                         "move(A,B,C) :- diff(B,C,-2), colour(A,blue).\n")));
  const CheckReport r = check_theory(*g, blue_only, {});
  CHECK(r.precision() == 1.0);
  CHECK(r.recall() < 1.0);
  const PlayReport p = play_with_theory(*g, blue_only);
  CHECK_FALSE(p.solved);
  CHECK(p.verdict.find("not enough to play") != std::string::npos);
}

TEST_CASE("chess: the thesis' piece moves miss only the bishop's clear path") {
  GameOptions o;
  o.board = 4;
  const auto g = make_game("chess", o);
  LearnedRules rules(*g, sources(theory_file(
                             "chess", "move(bishop,pos(A,B),pos(C,D)) :- xdiff(B,D,E), ydiff(A,C,E).\n"
                                      "move(knight,pos(A,B),pos(C,D)) :- xdiff(B,D,1), ydiff(A,C,2).\n"
                                      "move(knight,pos(A,B),pos(C,D)) :- xdiff(B,D,2), ydiff(A,C,1).\n")));
  CheckOptions co;
  co.max_candidates = 20000;
  co.show = 1000;
  const CheckReport r = check_theory(*g, rules, co);
  CHECK(r.recall() == 1.0);
  CHECK(r.fp > 0);
  for (const WrongMove& w : r.wrong) {
    CHECK(w.theory_allows);
    CHECK(g->pieces()[w.move.piece].kind == "bishop");  // a blocked diagonal
  }
  const PlayReport p = play_with_theory(*g, rules);
  CHECK_FALSE(p.solved);
  CHECK(p.verdict.find("no goal") != std::string::npos);
}

// State-reading theories (legal/4 over the state's at/4 facts, kb/games.pl), in the form
// `ilp learn kb/games.pl obs/clauses.json` learns them from the e2e recordings.
const char* kHanoiStates =
    "on(A,B) :- greatersize(B,A).\n"
    "legal(A,B,C,D) :- top_at(A,B,C), empty(A,D).\n"
    "legal(A,B,C,D) :- top_at(A,B,C), top_at(A,E,D), greatersize(E,B).\n";

TEST_CASE("a state-reading theory generates the moves alone: every (piece, from, to), no filter") {
  for (int disks : {3, 4}) {
    GameOptions o;
    o.disks = disks;
    const auto g = make_game("hanoi", o);
    LearnedRules rules(*g, sources(theory_file("hanoi_states", kHanoiStates)));
    CHECK(rules.reads_state());
    CHECK(rules.move_predicates() == std::vector<std::string>{"legal/4"});
    const CheckReport r = check_theory(*g, rules, {});
    CHECK(r.reads_state);
    CHECK_FALSE(r.sampled);
    // Every piece from every place to every place, in every reachable state.
    CHECK(r.candidates == r.states * size_t(disks) * 9);
    CHECK(r.tp > 0);
    CHECK(r.fp == 0);
    CHECK(r.fn == 0);
    const PlayReport p = play_with_theory(*g, rules);
    CHECK(p.verified);
    CHECK(p.impossible == 0);
    CHECK(p.moves.size() == (size_t(1) << disks) - 1);
  }
  // The same theory restricted to its state-free on/2 goes the old way (the model's filter).
  const auto g = make_game("hanoi", {});
  TheorySources s = sources(theory_file("hanoi_states", kHanoiStates));
  s.use = {"on/2"};
  LearnedRules old_way(*g, s);
  CHECK_FALSE(old_way.reads_state());
  CHECK_FALSE(check_theory(*g, old_way, {}).reads_state);
  s.use = {"on/2", "legal/4"};
  CHECK_THROWS_WITH_AS(LearnedRules(*g, s), doctest::Contains("does not combine"), GameError);
}

TEST_CASE("a state-reading theory is checked with nothing left out: a missing condition shows") {
  // Without top_at/3 the piece need not stand at `from`, nor be on top there.
  const auto g = make_game("hanoi", {});
  LearnedRules loose(*g, sources(theory_file("hanoi_loose", "legal(A,B,C,D) :- empty(A,D).\n")));
  const CheckReport r = check_theory(*g, loose, {});
  CHECK(r.recall() < 1.0);  // moves onto a larger disk are missed
  CHECK(r.precision() < 0.5);
  const PlayReport p = play_with_theory(*g, loose);
  CHECK(p.impossible > 0);  // moves no hand can make are skipped and counted
  CHECK(p.verdict.find("no hand can make") != std::string::npos);
}

TEST_CASE("chess: legal/4 with path_clear/3 is exact, bishops blocked by pieces included") {
  const auto g = chess_board(4);
  // The model's colours: knights orange and yellow, bishops violet and blue.
  const std::string moves =
      "move(A,pos(B,C),pos(D,E)) :- colour(A,orange), xdiff(C,E,1), ydiff(B,D,2).\n"
      "move(A,pos(B,C),pos(D,E)) :- colour(A,orange), xdiff(C,E,2), ydiff(B,D,1).\n"
      "move(A,pos(B,C),pos(D,E)) :- colour(A,yellow), xdiff(C,E,1), ydiff(B,D,2).\n"
      "move(A,pos(B,C),pos(D,E)) :- colour(A,yellow), xdiff(C,E,2), ydiff(B,D,1).\n"
      "move(A,pos(B,C),pos(D,E)) :- colour(A,violet), xdiff(C,E,F), ydiff(B,D,F).\n"
      "move(A,pos(B,C),pos(D,E)) :- colour(A,blue), xdiff(C,E,F), ydiff(B,D,F).\n";
  const std::string clear =
      "legal(A,B,pos(C,D),pos(E,F)) :- at(A,B,pos(C,D)), empty(A,pos(E,F)), "
      "path_clear(A,pos(C,D),pos(E,F)), move(B,pos(C,D),pos(E,F)).\n";
  const std::string unclear =
      "legal(A,B,pos(C,D),pos(E,F)) :- at(A,B,pos(C,D)), empty(A,pos(E,F)), move(B,pos(C,D),pos(E,F)).\n";
  CheckOptions co;
  co.max_candidates = 100000;
  co.show = 1000;
  LearnedRules exact(*g, sources(theory_file("chess_clear", moves + clear)));
  const CheckReport r = check_theory(*g, exact, co);
  CHECK(r.reads_state);
  CHECK(r.tp > 0);
  CHECK(r.fp == 0);
  CHECK(r.fn == 0);
  LearnedRules blind(*g, sources(theory_file("chess_unclear", moves + unclear)));
  const CheckReport b = check_theory(*g, blind, co);
  CHECK(b.states == r.states);  // the same seeded sample
  CHECK(b.recall() == 1.0);
  CHECK(b.fp > 0);
  for (const WrongMove& w : b.wrong) {
    CHECK(w.theory_allows);
    CHECK(g->pieces()[w.move.piece].kind == "bishop");  // a blocked diagonal
  }
}

TEST_CASE("a learned goal/1 and start/1: compared with the model's in every reachable state, used by play") {
  const auto g = make_game("hanoi", [] {
    GameOptions o;
    o.disks = 3;
    return o;
  }());
  // As the lgg of one recording's final and first states gives them: every disk at place 3
  // (resp. 1), the levels by size.
  const std::string goal =
      "goal(A) :- at(A,B,3,1), at(A,C,3,2), at(A,D,3,3), greatersize(B,C), greatersize(C,D), empty(A,1), "
      "empty(A,2).\n";
  const std::string start = "start(A) :- at(A,B,1,1), at(A,C,1,2), at(A,D,1,3), greatersize(B,C).\n";
  LearnedRules rules(*g, sources(theory_file("hanoi_goal", kHanoiStates + goal + start)));
  CHECK(rules.defines_goal());
  CHECK(rules.defines_start());
  const CheckReport c = check_theory(*g, rules, {});
  CHECK(c.goal.agrees());
  CHECK(c.goal.states == 27);
  CHECK(c.goal.learned_holds == 1);
  CHECK(c.start.agrees());
  CHECK(c.goal.text(*g) == "learned goal/1 agrees with the model's goal in all 27 reachable states (it holds in 1)");
  const PlayReport p = play_with_theory(*g, rules);
  CHECK(p.learned_goal);
  CHECK(p.verified);
  CHECK(p.moves.size() == 7);
  CHECK(p.start.agrees());

  // A goal learned from a game that ended on the middle pole: play stops there, and both the
  // comparison and the verification say it is not the model's goal.
  const std::string middle = "goal(A) :- at(A,B,2,3).\n";
  LearnedRules other(*g, sources(theory_file("hanoi_goal_middle", kHanoiStates + middle)));
  const PlayReport q = play_with_theory(*g, other);
  CHECK(q.learned_goal);
  CHECK(q.solved);
  CHECK_FALSE(q.verified);
  CHECK(q.verdict.find("not a goal by the true rules") != std::string::npos);
  CHECK(q.goal.differ == 2);  // all on pole 2 (learned only) and all on pole 3 (model only)
  CHECK(q.goal.text(*g).find("learned goal/1 differs from the model's goal in 2 of 27 reachable states") == 0);
  CHECK(q.start.text(*g) == "the theory defines no start/1: the model's start state is used");

  // Without goal/1 the model's goal, as before.
  LearnedRules plain(*g, sources(theory_file("hanoi_states", kHanoiStates)));
  const PlayReport r = play_with_theory(*g, plain);
  CHECK_FALSE(r.learned_goal);
  CHECK(r.verified);
  CHECK(r.goal.text(*g) == "the theory defines no goal/1: the model's goal is used");
}

TEST_CASE("chess has no goal: a learned goal/1 is counted, not compared") {
  const auto g = chess_board(4);
  const std::string theory =
      "legal(A,B,C,D) :- at(A,B,C), empty(A,D).\n"
      "goal(A) :- at(A,B,pos(1,1),1), colour(B,orange).\n"
      "start(A) :- at(A,B,pos(1,1),1), colour(B,orange), at(A,C,pos(1,2),1).\n";
  LearnedRules rules(*g, sources(theory_file("chess_goal", theory)));
  CheckOptions co;
  co.max_candidates = 20000;
  const CheckReport c = check_theory(*g, rules, co);
  CHECK_FALSE(c.goal.model);
  CHECK(c.goal.learned_holds > 0);
  CHECK(c.goal.text(*g).find("chess has no goal (free play)") == 0);
  CHECK(c.start.model);
  LearnedRules none(*g, sources(theory_file("chess_nogoal", "legal(A,B,C,D) :- at(A,B,C), empty(A,D).\n")));
  const PlayReport p = play_with_theory(*g, none, 2000);
  CHECK_FALSE(p.verified);
  CHECK(p.verdict.find("has no goal (free play) and the theory defines no goal/1") != std::string::npos);
}

TEST_CASE("bad theories are errors naming the file") {
  const auto g = make_game("hanoi", {});
  const std::string bad = theory_file("syntax", "on(A,B) :- greatersize(B,A.\n");
  CHECK_THROWS_WITH_AS(LearnedRules(*g, sources(bad)), doctest::Contains((bad + ":1:").c_str()), GameError);
  const std::string none = theory_file("none", "colour(a, red).\n");
  CHECK_THROWS_WITH_AS(LearnedRules(*g, sources(none)), doctest::Contains("none of legal/4, on/2"), GameError);
  CHECK_THROWS_AS(LearnedRules(*g, sources("/nonexistent/theory.pl")), GameError);
  TheorySources s = sources(theory_file("hanoi", kHanoi));
  s.obs_dir = "/nonexistent/obs";
  CHECK_THROWS_WITH_AS(LearnedRules(*g, s), doctest::Contains("/nonexistent/obs/clauses.json"), GameError);
  // A theory that loops is stopped by the inference limit, as an error.
  const std::string loop = theory_file("loop", "on(A,B) :- on(B,A).\n");
  LearnedRules looping(*g, sources(loop));
  CHECK_THROWS_AS(check_theory(*g, looping, {}), GameError);
}

TEST_CASE("GDL export: learned rules, ground background, legal and next") {
  GameOptions o;
  o.disks = 3;
  const auto g = make_game("hanoi", o);
  const std::string path = theory_file("hanoi", kHanoi);
  LearnedRules rules(*g, sources(path));
  const std::string gdl = theory_to_gdl(path, g.get(), &rules);
  CHECK(gdl.find("(<= (on ?a ?b)\n    (greatersize ?b ?a))") != std::string::npos);
  CHECK(gdl.find("(greatersize a b)") != std::string::npos);
  CHECK(gdl.find("(greatersize b a)") == std::string::npos);
  CHECK(gdl.find("(<= (legal player (move ?p ?f ?t))") != std::string::npos);
  CHECK(gdl.find("(init (stack 1 (cons a (cons b (cons c nil)))))") != std::string::npos);
  CHECK(gdl.find("(true (stack 3 (cons a (cons b (cons c nil)))))") != std::string::npos);
  const std::string bare = theory_to_gdl(path, nullptr, nullptr);
  CHECK(bare.find("greatersize/2") != std::string::npos);
  CHECK(bare.find("(init") == std::string::npos);
}

TEST_CASE("GDL export of a state-reading theory: legal from legal/4 over (at Piece Place Level)") {
  GameOptions o;
  o.disks = 3;
  const auto g = make_game("hanoi", o);
  const std::string path = theory_file("hanoi_states_gdl", kHanoiStates);
  LearnedRules rules(*g, sources(path));
  const std::string gdl = theory_to_gdl(path, g.get(), &rules);
  // The state argument is dropped; kb/games.pl's state predicates become GDL rules.
  CHECK(gdl.find("(<= (legal player (move_piece ?b ?c ?d))\n    (top_at ?b ?c)\n    (empty ?d))") !=
        std::string::npos);
  CHECK(gdl.find("(<= (top_at ?p ?l) (true (at ?p ?l ?h)) (succ ?h ?h1) (not (filled ?l ?h1)))") !=
        std::string::npos);
  CHECK(gdl.find("(<= (empty ?l) (place ?l) (not (occupied ?l)))") != std::string::npos);
  CHECK(gdl.find("(greatersize a b)") != std::string::npos);
  CHECK(gdl.find("(init (at c 1 3))") != std::string::npos);
  CHECK(gdl.find("(<= (next (at ?p ?t ?h1))") != std::string::npos);
  CHECK(gdl.find("(<= (base (at ?p ?l ?h)) (movable ?p) (place ?l) (level ?h))") !=
        std::string::npos);
  // The model's one goal state; on/2 is not called by legal/4, so it is not exported.
  CHECK(gdl.find("(<= goal_reached\n    (true (at a 3 1))\n    (true (at b 3 2))\n    (true (at c "
                 "3 3)))") != std::string::npos);
  CHECK(gdl.find("not exported: on/2") != std::string::npos);
  CHECK(gdl.find("(stack") == std::string::npos);
  // --use on/2 asks for the state-free export, which says so.
  TheorySources s = sources(path);
  s.use = {"on/2"};
  LearnedRules free_rules(*g, s);
  CHECK(theory_to_gdl(path, g.get(), &free_rules).find("The state-free export") !=
        std::string::npos);
  // A learned goal/1 replaces the model's goal.
  const std::string with_goal =
      theory_file("hanoi_goal", std::string(kHanoiStates) +
                                    "goal(A) :- at(A,a,3,1), at(A,b,3,2), at(A,c,3,3).\n");
  LearnedRules goal_rules(*g, sources(with_goal));
  const std::string gg = theory_to_gdl(with_goal, g.get(), &goal_rules);
  CHECK(gg.find("(<= goal_reached\n    (true (at a 3 1))") != std::string::npos);
  CHECK(gg.find("the theory's goal/1") != std::string::npos);
  // The state passed to a predicate that is not a state predicate cannot be translated.
  const std::string odd =
      theory_file("hanoi_odd", "legal(A,B,C,D) :- top_at(A,B,C), empty(A,D), piece(A).\n");
  LearnedRules odd_rules(*g, sources(odd));
  CHECK_THROWS_WITH_AS(theory_to_gdl(odd, g.get(), &odd_rules),
                       doctest::Contains("the state reaches (piece ?a)"), GameError);
}

TEST_CASE("GDL export: path_clear/3 as (not (blocked A B)) over ground strictly_between facts") {
  GameOptions o;
  o.board = 3;
  o.knights = 0;
  o.bishops = 1;
  const auto g = make_game("chess", o);
  const std::string path =
      theory_file("chess_gdl",
                  "move(A,pos(B,C),pos(D,E)) :- colour(A,violet), xdiff(C,E,F), ydiff(B,D,F).\n"
                  "legal(A,B,pos(C,D),pos(E,F)) :- at(A,B,pos(C,D)), empty(A,pos(E,F)), "
                  "path_clear(A,pos(C,D),pos(E,F)), move(B,pos(C,D),pos(E,F)).\n");
  LearnedRules rules(*g, sources(path));
  const std::string gdl = theory_to_gdl(path, g.get(), &rules);
  CHECK(gdl.find("(stands ?b (pos ?c ?d))") != std::string::npos);
  CHECK(gdl.find("(not (blocked (pos ?c ?d) (pos ?e ?f)))") != std::string::npos);
  CHECK(gdl.find("(strictly_between (pos 1 1) (pos 3 3) (pos 2 2))") != std::string::npos);
  CHECK(gdl.find("(xdiff 1 3 2)") != std::string::npos);
  CHECK(gdl.find(";; free play: the game has no goal") != std::string::npos);
}
