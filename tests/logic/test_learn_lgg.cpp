// Targets learned by least general generalisation (`:- lgg(goal/1).`, lgg.hpp): the goal of
// 3-disk Hanoi from the final state of one optimal game, the other seven states negative;
// two games ending on different places; a final state equal to an earlier one; the same
// theory whatever the order of the lines and the number of threads.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "onlooker/logic/engine.hpp"
#include "onlooker/logic/learn/lgg.hpp"

#include "learn_run.hpp"

using namespace onlooker::logic;
using namespace onlooker::logic::learn;

namespace {

const char* kModes =
    ":- modeh(1, goal(+state)).\n"
    ":- modeb(*, at(+state, -piece, #loc, #level)).\n"
    ":- modeb(*, empty(+state, #loc)).\n"
    ":- modeb(1, colour(+piece, #colour)).\n"
    ":- modeb(*, greatersize(+piece, +piece)).\n"
    ":- lgg(goal/1).\n";

// One place's stack, bottom first.
using Board = std::array<std::vector<std::string>, 3>;

// The facts of one state: where each piece stands (place 1..3, level from 1) and the empty places.
std::vector<std::string> state_facts(const std::string& s, const Board& b) {
  std::vector<std::string> out{"state(" + s + ")."};
  for (int l = 0; l < 3; ++l) {
    if (b[l].empty()) out.push_back("empty(" + s + "," + std::to_string(l + 1) + ").");
    for (size_t k = 0; k < b[l].size(); ++k)
      out.push_back("at(" + s + "," + b[l][k] + "," + std::to_string(l + 1) + "," +
                    std::to_string(k + 1) + ").");
  }
  return out;
}

// An optimal 3-disk game from place 1 to place `to` (2 or 3) with pieces small, middle, large
// (red, green, blue): its eight states' facts, the pieces' facts, the final state positive
// and the seven others negative (`:- goal(S).`).
std::vector<std::string> hanoi_game(const std::string& prefix, const std::array<std::string, 3>& p,
                                    int to) {
  const int via = 5 - to;  // the third place (1-based: 1 + 2 + 3 - 1 - to)
  Board b{{{p[2], p[1], p[0]}, {}, {}}};
  const std::array<std::pair<int, int>, 7> moves{
      {{1, to}, {1, via}, {to, via}, {1, to}, {via, 1}, {via, to}, {1, to}}};
  std::vector<std::string> out;
  for (int i = 0; i <= 7; ++i) {
    if (i > 0) {
      auto [from, dest] = moves[static_cast<size_t>(i - 1)];
      b[static_cast<size_t>(dest - 1)].push_back(b[static_cast<size_t>(from - 1)].back());
      b[static_cast<size_t>(from - 1)].pop_back();
    }
    std::string s = prefix + std::to_string(i);
    for (auto& f : state_facts(s, b)) out.push_back(f);
    out.push_back(i == 7 ? "goal(" + s + ")." : ":- goal(" + s + ").");
  }
  const std::array<const char*, 3> colours{"red", "green", "blue"};
  for (size_t k = 0; k < 3; ++k) out.push_back("colour(" + p[k] + "," + colours[k] + ").");
  out.push_back("greatersize(" + p[2] + "," + p[1] + ").");
  out.push_back("greatersize(" + p[2] + "," + p[0] + ").");
  out.push_back("greatersize(" + p[1] + "," + p[0] + ").");
  return out;
}

std::string lines(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& l : v) out += l + "\n";
  return out;
}

std::string file(const std::string& name, const std::string& text) {
  return testing::temp_file("onlooker_test_learn_lgg", name, text);
}

// Whether goal(S) holds, for each state S of `facts`, with `clause` as goal/1's definition.
std::string proved(const std::vector<std::string>& facts, const std::string& clause,
                   const std::vector<std::string>& states) {
  Engine e;
  std::string bg;
  for (const auto& f : facts)
    if (f.rfind(":-", 0) != 0 && f.rfind("goal(", 0) != 0) bg += f + "\n";
  test::load(e, bg + clause + "\n");
  std::string out;
  for (const auto& s : states) out += s + "=" + test::run(e, "goal(" + s + ")") + " ";
  return out;
}

}  // namespace

TEST_CASE(
    "lgg: one game's final state gives its reduced bottom clause, which no other state satisfies") {
  auto game = hanoi_game("s", {"a", "b", "c"}, 3);
  auto r = testing::run({file("one.pl", kModes + lines(game))});
  INFO(r.diags << r.text);
  REQUIRE(r.s->ok);
  REQUIRE(r.s->theory.clauses.size() == 1);
  const LearnedClause& c = r.s->theory.clauses[0];
  // All three disks on place 3, largest at the bottom; the redundant literals of the bottom
  // clause are gone (it has each greatersize pair once, each empty place once).
  CHECK(c.text ==
        "goal(A) :- at(A,B,3,1), at(A,C,3,2), at(A,D,3,3), colour(B,blue), colour(C,green), "
        "colour(D,red), empty(A,1), empty(A,2), greatersize(B,C), greatersize(B,D), "
        "greatersize(C,D).");
  CHECK(c.lgg_positives == 1);
  CHECK(c.negatives == 0);
  CHECK(r.s->theory.uncovered.empty());
  CHECK(r.text.find("lgg of 1 positive\n") != std::string::npos);
  // The eight states of the game: only the last satisfies it; so does the same final state
  // with other pieces, but not the disks on place 3 in the wrong order.
  std::vector<std::string> facts = game;
  for (auto& f : state_facts("u", Board{{{}, {}, {"x", "y", "z"}}})) facts.push_back(f);
  for (auto& f : state_facts("w", Board{{{}, {}, {"a", "b", "c"}}})) facts.push_back(f);
  for (const char* f : {"colour(x,blue).", "colour(y,green).", "colour(z,red).",
                        "greatersize(x,y).", "greatersize(x,z).", "greatersize(y,z)."})
    facts.push_back(f);
  CHECK(proved(facts, c.text, {"s0", "s1", "s2", "s3", "s4", "s5", "s6", "s7", "u", "w"}) ==
        "s0=false s1=false s2=false s3=false s4=false s5=false s6=false s7=true u=true w=false ");
}

TEST_CASE("lgg: two games ending on places 3 and 2 share one place variable") {
  auto g1 = hanoi_game("s", {"a", "b", "c"}, 3);
  auto g2 = hanoi_game("t", {"x", "y", "z"}, 2);
  auto r = testing::run({file("two.pl", kModes + lines(g1) + lines(g2))});
  INFO(r.diags << r.text);
  REQUIRE(r.s->ok);
  REQUIRE(r.s->theory.clauses.size() == 1);
  const LearnedClause& c = r.s->theory.clauses[0];
  CHECK(c.lgg_positives == 2);
  CHECK(c.positives == 2);
  // The three disks stand on one place C, in size order; place 1 is empty in both. (Places
  // and levels are typed apart: the disk at level 3 on place 3 and the one at level 2 on
  // place 2 do not make a literal at(A,_,C,C).)
  CHECK(c.text ==
        "goal(A) :- at(A,B,C,1), at(A,D,C,2), at(A,E,C,3), colour(B,blue), colour(D,green), "
        "colour(E,red), empty(A,1), greatersize(B,D), greatersize(B,E), greatersize(D,E).");
  CHECK(r.text.find("lgg of 2 positives\n") != std::string::npos);
  // Neither game's other states satisfy it (the start, all on place 1, neither).
  std::vector<std::string> facts = g1;
  facts.insert(facts.end(), g2.begin(), g2.end());
  CHECK(proved(facts, c.text, {"s0", "s3", "s6", "s7", "t0", "t4", "t6", "t7"}) ==
        "s0=false s3=false s6=false s7=true t0=false t4=false t6=false t7=true ");
}

TEST_CASE("lgg: a positive equal to a negative is kept as a fact with a warning") {
  auto game = hanoi_game("s", {"a", "b", "c"}, 3);
  // A recording whose last state s8 is the first one again (all disks on place 1).
  for (auto& f : state_facts("s8", Board{{{"c", "b", "a"}, {}, {}}})) game.push_back(f);
  game.push_back("goal(s8).");
  auto r = testing::run({file("same.pl", kModes + lines(game))});
  INFO(r.diags << r.text);
  REQUIRE(r.s->ok);
  REQUIRE(r.s->theory.clauses.size() == 1);
  CHECK(r.s->theory.clauses[0].seed == "goal(s7)");
  REQUIRE(r.s->theory.uncovered.size() == 1);
  CHECK(r.s->problem.bank.text(r.s->theory.uncovered[0]) == "goal(s8)");
  CHECK(r.diags.find("warning: lgg of goal/1: the bottom clause of goal(s8) covers the negative "
                     "goal(s0)") != std::string::npos);
  CHECK(r.text.find("% uncovered positives (1):\n%   goal(s8).\n") != std::string::npos);
  CHECK(r.text.find("% warning: lgg of goal/1") != std::string::npos);
}

TEST_CASE("lgg: the theory does not depend on the order of lines, modes or threads") {
  auto g1 = hanoi_game("s", {"a", "b", "c"}, 3);
  auto g2 = hanoi_game("t", {"x", "y", "z"}, 2);
  auto g3 = hanoi_game("v", {"d", "e", "f"}, 3);
  std::vector<std::string> all;
  {
    std::istringstream m(kModes);
    for (std::string l; std::getline(m, l);) all.push_back(l);
  }
  for (auto* g : {&g1, &g2, &g3}) all.insert(all.end(), g->begin(), g->end());
  auto first = testing::run({file("order0.pl", lines(all))}, {"threads=1"});
  INFO(first.diags << first.text);
  REQUIRE(first.s->ok);
  REQUIRE(first.s->theory.clauses.size() == 1);
  CHECK(first.s->theory.clauses[0].lgg_positives == 3);
  std::mt19937 rng(2026);  // fixed: the shuffles are the same on every run
  for (int k = 1; k <= 4; ++k) {
    std::shuffle(all.begin(), all.end(), rng);
    auto again = testing::run({file("order" + std::to_string(k) + ".pl", lines(all))},
                              {k % 2 ? "threads=2" : "threads=1"});
    INFO("shuffle " << k << "\n" << again.diags << again.text);
    CHECK(again.text == first.text);
  }
}

TEST_CASE("lgg: malformed directives and targets without a modeh are reported") {
  auto r = testing::run({file("bad.pl", std::string(kModes) + ":- lgg(goal).\n:- lgg(start/1).\n" +
                                            lines(hanoi_game("s", {"a", "b", "c"}, 3)))});
  CHECK(r.diags.find("lgg/1 takes a predicate indicator Name/Arity") != std::string::npos);
  auto w = testing::run({file("nomodeh.pl", std::string(kModes) + ":- lgg(start/1).\n" +
                                                lines(hanoi_game("s", {"a", "b", "c"}, 3)))});
  INFO(w.diags);
  CHECK(w.s->ok);
  CHECK(w.diags.find("lgg(start/1) names no target") != std::string::npos);
}

TEST_CASE("lgg: 2-D places pos(R,C) are generalised argument by argument with one table") {
  // One piece on a 2x2 board, two games: down column 1, down column 2.
  const std::string text =
      ":- modeh(1, goal(+state)).\n"
      ":- modeb(*, at(+state, -piece, pos(#row,#col), #level)).\n"
      ":- modeb(*, empty(+state, pos(#row,#col))).\n"
      ":- lgg(goal/1).\n"
      "state(s0). state(s1). state(t0). state(t1).\n"
      "at(s0,p,pos(1,1),1). empty(s0,pos(1,2)). empty(s0,pos(2,1)). empty(s0,pos(2,2)).\n"
      "at(s1,p,pos(2,1),1). empty(s1,pos(1,1)). empty(s1,pos(1,2)). empty(s1,pos(2,2)).\n"
      "at(t0,q,pos(1,2),1). empty(t0,pos(1,1)). empty(t0,pos(2,1)). empty(t0,pos(2,2)).\n"
      "at(t1,q,pos(2,2),1). empty(t1,pos(1,1)). empty(t1,pos(1,2)). empty(t1,pos(2,1)).\n"
      "goal(s1). goal(t1).\n"
      ":- goal(s0). :- goal(t0).\n";
  auto r = testing::run({file("grid.pl", text)});
  INFO(r.diags << r.text);
  REQUIRE(r.s->ok);
  REQUIRE(r.s->theory.clauses.size() == 1);
  // The piece on row 2 in some column C, the cell above it empty (the same C), row 1 empty,
  // and the other column D empty on both rows.
  CHECK(r.s->theory.clauses[0].text ==
        "goal(A) :- at(A,B,pos(2,C),1), empty(A,pos(1,1)), empty(A,pos(1,2)), empty(A,pos(1,C)), "
        "empty(A,pos(1,D)), empty(A,pos(2,D)).");
  CHECK(r.s->theory.clauses[0].lgg_positives == 2);
}

TEST_CASE("lgg: the negatives of an lgg target leave the other targets' default evalfn posonly") {
  // goal/1 has the game's seven other states as negatives; big/1 has positives only.
  std::string text = std::string(kModes) + ":- modeh(1, big(+piece)).\n" +
                     lines(hanoi_game("s", {"a", "b", "c"}, 3)) +
                     "piece(a). piece(b). piece(c).\nbig(c).\n";
  auto r = testing::run({file("mixed.pl", text)});
  INFO(r.diags << r.text);
  REQUIRE(r.s->ok);
  CHECK(r.s->theory.evalfn == EvalFn::PosOnly);
  CHECK(r.s->theory.negatives == 7);
  bool goal_by_lgg = false;
  for (const auto& c : r.s->theory.clauses)
    goal_by_lgg = goal_by_lgg || (c.lgg_positives == 1 && c.seed == "goal(s7)");
  CHECK(goal_by_lgg);
}

TEST_CASE("lgg: several targets, goal/1 and start/1, each from its own positives") {
  auto game = hanoi_game("s", {"a", "b", "c"}, 3);
  std::string text = std::string(kModes) + ":- modeh(1, start(+state)).\n:- lgg(start/1).\n" +
                     lines(game) + "start(s0).\n";
  for (int i = 1; i <= 7; ++i) text += ":- start(s" + std::to_string(i) + ").\n";
  auto r = testing::run({file("both.pl", text)});
  INFO(r.diags << r.text);
  REQUIRE(r.s->ok);
  std::set<std::string> want{
      "goal(A) :- at(A,B,3,1), at(A,C,3,2), at(A,D,3,3), colour(B,blue), colour(C,green), "
      "colour(D,red), empty(A,1), empty(A,2), greatersize(B,C), greatersize(B,D), "
      "greatersize(C,D).",
      "start(A) :- at(A,B,1,1), at(A,C,1,2), at(A,D,1,3), colour(B,blue), colour(C,green), "
      "colour(D,red), empty(A,2), empty(A,3), greatersize(B,C), greatersize(B,D), "
      "greatersize(C,D)."};
  CHECK(r.clauses == want);
  CHECK(r.s->theory.negatives == 14);
}
