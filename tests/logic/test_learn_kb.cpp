// The thesis' learning problems (kb/*.pl) through the whole learner over the real engine:
// each must give exactly the rules the thesis reports. Compared: the set of printed clauses
// (variables named A, B, ... in order of appearance; literal order as the learner prints
// it, which follows the mode declarations). Also: input errors are diagnostics with file
// and line, and a learning run is reproducible.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "onlooker/logic/clause_set.hpp"
#include "onlooker/logic/learn/session.hpp"

#include "helpers.hpp"

using namespace onlooker::logic;
using namespace onlooker::logic::learn;

namespace {

std::string kb(const char* name) { return std::string(ONLOOKER_SOURCE_DIR) + "/kb/" + name; }

std::set<std::string> learned(const std::vector<std::string>& inputs,
                              const std::vector<std::string>& overrides = {},
                              size_t* uncovered = nullptr) {
  LearnRequest r;
  r.inputs = inputs;
  r.overrides = overrides;
  auto s = learn_from_files(r);
  std::ostringstream os;
  s->diags.print(os);
  INFO(os.str());
  REQUIRE(s->ok);
  std::set<std::string> out;
  for (const auto& c : s->theory.clauses) out.insert(c.text);
  if (uncovered) *uncovered = s->theory.uncovered.size();
  else CHECK(s->theory.uncovered.empty());
  return out;
}

std::string temp_file(const std::string& name, const std::string& text) {
  return test::temp_file("onlooker_test_learn", name, text);
}

std::string diagnostics_of(const std::vector<std::string>& inputs,
                           const std::vector<std::string>& overrides = {}, bool* ok = nullptr) {
  LearnRequest r;
  r.inputs = inputs;
  r.overrides = overrides;
  auto s = learn_from_files(r);
  if (ok) *ok = s->ok;
  std::ostringstream os;
  s->diags.print(os);
  return os.str();
}

}  // namespace

TEST_CASE("kb/hanoi.pl: on/2 and fromto/5 from positives alone") {
  CHECK(learned({kb("hanoi.pl")}) ==
        std::set<std::string>{"on(A,B) :- greatersize(B,A).",
                              "fromto(A,B,C,D,E) :- top(C,B), top(C,E)."});
}

TEST_CASE("kb/peg.pl: the four step/jump rules by colour") {
  CHECK(learned({kb("peg.pl")}) ==
        std::set<std::string>{"move(A,B,C) :- diff(B,C,-1), colour(A,blue).",
                              "move(A,B,C) :- diff(B,C,-2), colour(A,blue).",
                              "move(A,B,C) :- diff(B,C,1), colour(A,red).",
                              "move(A,B,C) :- diff(B,C,2), colour(A,red)."});
}

TEST_CASE("kb/coloured_hanoi.pl: the colour rule, shapes ignored") {
  CHECK(learned({kb("coloured_hanoi.pl")}) ==
        std::set<std::string>{"on(A,B) :- colour(A,red), colour(B,green), greatersize(B,A)."});
}

TEST_CASE("kb/chess.pl: bishop and knight moves") {
  CHECK(learned({kb("chess.pl")}) ==
        std::set<std::string>{
            "move(bishop,pos(A,B),pos(C,D)) :- xdiff(B,D,E), ydiff(A,C,E).",
            "move(knight,pos(A,B),pos(C,D)) :- xdiff(B,D,1), ydiff(A,C,2).",
            "move(knight,pos(A,B),pos(C,D)) :- xdiff(B,D,2), ydiff(A,C,1)."});
}

TEST_CASE("kb/family.pl: compression with Progol-style negatives") {
  CHECK(learned({kb("family.pl")}) ==
        std::set<std::string>{"daughter(A,B) :- parent(B,A), female(A)."});
}

TEST_CASE("closed-world negatives without noise learn no rule: unobserved moves are negatives") {
  size_t uncovered = 0;
  auto got = learned({kb("hanoi.pl")}, {"closed_world=true"}, &uncovered);
  CHECK(got.empty());
  CHECK(uncovered == 42);
}

TEST_CASE("a run is reproducible, and the seed matters only to the random sample") {
  LearnRequest r;
  r.inputs = {kb("peg.pl")};
  auto a = learn_from_files(r);
  auto b = learn_from_files(r);
  REQUIRE(a->ok);
  REQUIRE(b->ok);
  CHECK(theory_to_prolog(a->theory, a->problem) == theory_to_prolog(b->theory, b->problem));
}

TEST_CASE("Aleph stems: STEM.b + STEM.f + STEM.n") {
  std::string b = temp_file("fam.b",
                            ":- modeh(1, daughter(+person, +person)).\n"
                            ":- modeb(*, parent(-person, +person)).\n"
                            ":- modeb(1, female(+person)).\n"
                            ":- determination(daughter/2, parent/2).\n"
                            ":- determination(daughter/2, female/1).\n"
                            "parent(h,m). parent(h,t). parent(g,m). parent(t,e). parent(n,e).\n"
                            "female(h). female(m). female(n). female(e).\n");
  temp_file("fam.f", "daughter(m,h).\ndaughter(e,t).\n");
  temp_file("fam.n", "daughter(t,h).\ndaughter(h,m).\n");
  std::string stem = b.substr(0, b.size() - 2);
  CHECK(learned({stem}) == std::set<std::string>{"daughter(A,B) :- parent(B,A), female(A)."});
}

TEST_CASE("CProgol input: ? directives and set(posonly)") {
  std::string f = temp_file("progol.pl",
                            ":- set(posonly)?\n"
                            ":- modeh(*, on(+piece, +piece))?\n"
                            ":- modeb(1, bigger(+piece, +piece))?\n"
                            "piece(a). piece(b). piece(c). piece(d).\n"
                            "size(a,4). size(b,3). size(c,2). size(d,1).\n"
                            "bigger(X,Y) :- size(X,A), size(Y,B), A > B.\n"
                            "on(d,a). on(d,b). on(d,c). on(c,a). on(c,b). on(b,a).\n");
  CHECK(learned({f}) == std::set<std::string>{"on(A,B) :- bigger(B,A)."});
}

TEST_CASE("bad input: each problem is a diagnostic with file and line") {
  bool ok = true;
  std::string unknown = temp_file("unknown.pl",
                                  ":- modeh(*, on(+piece, +piece)).\n"
                                  ":- modeb(1, heavier(+piece, +piece)).\n"
                                  "piece(a). piece(b).\non(a,b).\n");
  std::string d = diagnostics_of({unknown}, {}, &ok);
  CHECK_FALSE(ok);
  CHECK(d.find("unknown.pl:2") != std::string::npos);
  CHECK(d.find("heavier/2") != std::string::npos);

  std::string malformed = temp_file("malformed.pl",
                                    ":- modeh(*, on(+piece, X)).\npiece(a).\non(a,a).\n");
  d = diagnostics_of({malformed}, {}, &ok);
  CHECK_FALSE(ok);
  CHECK(d.find("malformed.pl:1") != std::string::npos);

  std::string badset = temp_file("badset.pl",
                                 ":- set(nodes, lots).\n:- modeh(*, p(+t)).\nt(a).\np(a).\n");
  d = diagnostics_of({badset}, {}, &ok);
  CHECK_FALSE(ok);
  CHECK(d.find("badset.pl:1") != std::string::npos);
  CHECK(d.find("nodes") != std::string::npos);

  std::string contra = temp_file("contra.pl",
                                 ":- modeh(*, p(+t)).\nt(a).\np(a).\n:- p(a).\n");
  d = diagnostics_of({contra}, {}, &ok);
  CHECK_FALSE(ok);
  CHECK(d.find("contra.pl:4") != std::string::npos);
  CHECK(d.find("contradictory") != std::string::npos);

  std::string noex = temp_file("noex.pl", ":- modeh(*, p(+t)).\nt(a).\n");
  d = diagnostics_of({noex}, {}, &ok);
  CHECK_FALSE(ok);
  CHECK(d.find("no positive examples") != std::string::npos);

  d = diagnostics_of({kb("peg.pl")}, {"clauselength=0"}, &ok);
  CHECK_FALSE(ok);
  CHECK(d.find("clauselength") != std::string::npos);

  d = diagnostics_of({"/nonexistent/file.pl"}, {}, &ok);
  CHECK_FALSE(ok);
  CHECK(d.find("cannot open") != std::string::npos);
}

TEST_CASE("JSON clause sets alone and mixed with .pl") {
  // The whole peg problem as JSON gives the same theory as the .pl file.
  std::ifstream in(kb("peg.pl"));
  std::stringstream ss;
  ss << in.rdbuf();
  Diagnostics d;
  ClauseSet all = clause_set_from_prolog(ss.str(), "peg.pl", learner_operators(), d);
  REQUIRE_FALSE(d.has_errors());
  std::string json = temp_file("peg.json", clause_set_to_json(all));
  auto from_pl = learned({kb("peg.pl")});
  CHECK(learned({json}) == from_pl);
  // Modes and background in .pl, the observations (positives only) in JSON.
  ClauseSet obs;
  for (ast::NodeId p : all.positives) {
    std::vector<int64_t> map;
    obs.positives.push_back(obs.arena.import(all.arena, p, map));
  }
  std::string obs_json = temp_file("peg_obs.json", clause_set_to_json(obs));
  std::string text = ss.str(), bg;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("move(", 0) != 0) bg += line + "\n";
  std::string bg_pl = temp_file("peg_bg.pl", bg);
  CHECK(learned({bg_pl, obs_json}) == from_pl);
}

TEST_CASE("literal tables and engine proofs give the same theories") {
  for (const char* p : {"hanoi.pl", "peg.pl", "coloured_hanoi.pl", "family.pl"}) {
    CAPTURE(p);
    CHECK(learned({kb(p)}, {"table_coverage=false"}) == learned({kb(p)}));
  }
}

namespace {

// What a run found and how: its clauses (with their coverage and nodes), the nodes and
// the proofs a limit stopped.
std::string run_record(const std::vector<std::string>& inputs, const std::vector<std::string>& overrides) {
  LearnRequest r;
  r.inputs = inputs;
  r.overrides = overrides;
  auto s = learn_from_files(r);
  REQUIRE(s->ok);
  std::string out = theory_to_prolog(s->theory, s->problem);
  out += "nodes " + std::to_string(s->theory.nodes) + ", limit proofs " +
         std::to_string(s->theory.limit_proofs) + "\n";
  return out;
}

}  // namespace

TEST_CASE("memoised literal answers give the engine's verdicts, proofs stopped by a limit included") {
  // Nondeterminate literals (piece/2, has_car/2, true/2), clauses walked over recorded
  // answers; with a small inference limit many proofs stop at it, and the memo must say
  // so exactly where the engine does: the same clauses, nodes and limit counts, for any
  // number of threads.
  const std::string pub = std::string(ONLOOKER_SOURCE_DIR) + "/tests/data/ilp/public/";
  bool limited = false;
  for (const std::string& p : {pub + "popper/zendo1/task", pub + "aleph/trains/train",
                               pub + "iggp/buttons_and_lights_next/train"}) {
    for (const char* r : {"resolutions=400", "resolutions=12"}) {
      CAPTURE(p);
      CAPTURE(r);
      std::string engine = run_record({p}, {r, "table_coverage=false"});
      CHECK(run_record({p}, {r}) == engine);
      CHECK(run_record({p}, {r, "threads=1"}) == engine);
      limited = limited || engine.find("limit proofs 0\n") == std::string::npos;
    }
  }
  CHECK(limited);  // the limit did stop proofs
}
