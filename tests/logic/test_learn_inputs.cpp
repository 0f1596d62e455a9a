// The learner's inputs (Aleph single-file programs, CProgol 4.4's dialect, settings other
// systems have) and the posonly generality estimate (exact over small universes, a
// Hoeffding-sized sample otherwise, the same theory for every seed).
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "onlooker/logic/learn/engine_prover.hpp"
#include "onlooker/logic/learn/generality.hpp"
#include "onlooker/logic/learn/inputs.hpp"
#include "onlooker/logic/learn/score.hpp"
#include "onlooker/logic/learn/session.hpp"
#include "helpers.hpp"
#include "learn_run.hpp"

using namespace onlooker::logic;
using namespace onlooker::logic::learn;

namespace {

std::string kb(const char* name) { return std::string(ONLOOKER_SOURCE_DIR) + "/kb/" + name; }

std::string temp_file(const std::string& name, const std::string& text) {
  return test::temp_file("onlooker_test_learn_inputs", name, text);
}

using testing::Run;
using testing::run;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

const char* kAlephFamily =
    ":- use_module(library(aleph)).\n"
    ":- aleph.\n"
    ":- aleph_set(i, 2).\n"
    ":- aleph_set(verbosity, 0).\n"
    ":- modeh(1, daughter(+person, +person)).\n"
    ":- modeb(*, parent(-person, +person)).\n"
    ":- modeb(1, female(+person)).\n"
    ":- determination(daughter/2, parent/2).\n"
    ":- determination(daughter/2, female/1).\n"
    ":- begin_bg.\n"
    "person(h). person(m). person(t). person(g). person(e). person(n).\n"
    "parent(h,m). parent(h,t). parent(g,m). parent(t,e). parent(n,e).\n"
    "female(h). female(m). female(n). female(e).\n"
    ":- end_bg.\n"
    ":- begin_in_pos.\n"
    "daughter(m,h).\n"
    "daughter(e,t).\n"
    ":- end_in_pos.\n"
    ":- begin_in_neg.\n"
    "daughter(t,h).\n"
    "daughter(h,m).\n"
    "daughter(n,e).\n"
    ":- end_in_neg.\n"
    ":- aleph_read_all.\n"
    ":- induce.\n";

}  // namespace

TEST_CASE("Aleph single file: the negatives section holds negatives, never positives") {
  Run r = run({temp_file("aleph_family.pl", kAlephFamily)});
  INFO(r.diags);
  REQUIRE(r.s->ok);
  CHECK(r.s->problem.positives.size() == 2);
  CHECK(r.s->problem.negatives.size() == 3);
  CHECK(r.s->theory.negatives == 3);
  CHECK(r.s->theory.evalfn == EvalFn::Coverage);  // Aleph's own default for its files
  CHECK(r.clauses == std::set<std::string>{"daughter(A,B) :- parent(B,A), female(A)."});
  std::string text = theory_to_prolog(r.s->theory, r.s->problem);
  CHECK(has(text, "3 negative examples; 2 of 2 positives covered"));
  CHECK(has(theory_summary(r.s->theory), "2/2 positives covered"));
  CHECK(has(r.diags, "setting 'verbosity' ignored"));
  CHECK(!has(r.diags, "error"));
}

TEST_CASE("Aleph's inputs take Aleph's default score, coverage; Progol's text does not") {
  // The same IGGP-style problem without negatives: as an Aleph triple it learns what Aleph
  // learns (the most general clause covers every positive and no negative); as Progol text
  // it is a positives-only problem.
  const std::string bg =
      ":- modeh(1, legal(+role, +act)).\n"
      ":- modeb(1, role(+role)).\n"
      ":- determination(legal/2, role/1).\n"
      "role(p1). role(p2). act(up). act(down).\n";
  const std::string pos = "legal(p1, up).\nlegal(p1, down).\nlegal(p2, up).\nlegal(p2, down).\n";
  temp_file("legal_task.b", bg);
  std::string stem = temp_file("legal_task.f", pos);
  stem.resize(stem.size() - 2);
  Run aleph = run({stem});
  INFO(aleph.diags);
  REQUIRE(aleph.s->ok);
  CHECK(aleph.s->theory.evalfn == EvalFn::Coverage);
  CHECK(aleph.clauses == std::set<std::string>{"legal(A,B)."});
  Run progol = run({temp_file("legal_task.pl", bg + pos)});
  REQUIRE(progol.s->ok);
  CHECK(progol.s->theory.evalfn == EvalFn::PosOnly);
  // An explicit setting wins over the dialect's default.
  Run set = run({stem}, {"evalfn=compression"});
  REQUIRE(set.s->ok);
  CHECK(set.s->theory.evalfn == EvalFn::Compression);
}

TEST_CASE("coverage: a clause that covers only its seed is no better than the seed as a fact") {
  // As in Aleph, a clause must score p - n > 1. Here the only rule that excludes the
  // negative, q(A) :- r(A,a)., covers one positive; the other positive stays a fact.
  const std::string text =
      ":- modeh(1, q(+t)).\n"
      ":- modeb(1, r(+t, #c)).\n"
      ":- set(evalfn, coverage).\n"
      "t(1). t(2). t(3).\n"
      "r(1, a). r(2, b). r(3, b).\n"
      "q(1). q(2).\n"
      ":- q(3).\n";
  Run r = run({temp_file("coverage_seed.pl", text)});
  INFO(r.diags);
  REQUIRE(r.s->ok);
  CHECK(r.clauses.empty());
}

TEST_CASE("Aleph single file: a target fact in the background section stays background") {
  std::string text = kAlephFamily;
  text.replace(text.find(":- end_bg."), 0, "daughter(z,y).\n");
  Run r = run({temp_file("aleph_bgtarget.pl", text)});
  INFO(r.diags);
  REQUIRE(r.s->ok);
  CHECK(r.s->problem.positives.size() == 2);
  CHECK(r.s->problem.negatives.size() == 3);
}

TEST_CASE("Aleph single file: a rule in an examples section is an error; an open section warns") {
  Run r = run({temp_file("aleph_bad.pl",
                         ":- modeh(1, p(+t)).\n:- begin_in_pos.\np(X) :- t(X).\np(a).\n")});
  CHECK(!r.s->ok);
  CHECK(has(r.diags, "an example must be a fact"));
  CHECK(has(r.diags, "the begin_in_pos section is not closed"));
}

TEST_CASE("Aleph's mode/2: a head mode only for a predicate with examples, else background") {
  // As Aleph reads it: mode/2 declares a head and a body mode, and the examples files say
  // which predicate is learned. div4/1 here is background (its facts are not positives),
  // leap/1 the target; the integrity constraint is ignored with a warning.
  const std::string dir = temp_file("aleph_mode2.b",
                                    ":- mode(1, leap(+year)).\n:- mode(1, div4(+year)).\n"
                                    ":- determination(leap/1, div4/1).\n"
                                    "year(1). year(2). year(4). year(8). year(12).\n"
                                    "div4(4). div4(8). div4(12).\n"
                                    "false :- leap(X), \\+ year(X).\n");
  const std::string stem = dir.substr(0, dir.size() - 2);
  temp_file("aleph_mode2.f", "leap(4). leap(8). leap(12).\n");
  temp_file("aleph_mode2.n", "leap(1). leap(2).\n");
  Run r = run({stem});
  INFO(r.diags);
  REQUIRE(r.s->ok);
  size_t heads = 0, bodies = 0;
  for (const Mode& m : r.s->problem.modes) (m.head ? heads : bodies)++;
  CHECK(heads == 1);   // leap/1 only
  CHECK(bodies == 2);
  CHECK(r.s->problem.positives.size() == 3);
  CHECK(r.clauses == std::set<std::string>{"leap(A) :- div4(A)."});
  CHECK(has(r.diags, "integrity constraint"));
}

TEST_CASE("settings other systems have are warnings that name them; unknown --set is an error") {
  std::string f = temp_file("settings.pl",
                            ":- set(portray_literals, true).\n"
                            ":- set(mode_overlap_threshold, 0.95).\n"
                            ":- set(tree_type, classification).\n"
                            ":- set(no_such_setting, 3).\n"
                            ":- set(evalfn, entropy).\n"
                            ":- set(nodes, 300).\n"
                            ":- induce_tree.\n"
                            ":- modeh(*, p(+t)).\n:- modeb(1, q(+t)).\n"
                            "t(a). t(b). t(c). q(a). q(b).\np(a). p(b).\n");
  Run r = run({f}, {"verbosity=1"});
  INFO(r.diags);
  REQUIRE(r.s->ok);
  CHECK(r.s->problem.settings.nodes == 300);
  CHECK(!r.s->problem.settings.evalfn.has_value());
  CHECK(has(r.diags, "warning: setting 'portray_literals' ignored: an Aleph setting"));
  CHECK(has(r.diags, "warning: setting 'mode_overlap_threshold' ignored: an Aleph setting"));
  CHECK(has(r.diags, "warning: setting 'tree_type' ignored: tree learning"));
  CHECK(has(r.diags, "warning: setting 'no_such_setting' ignored: neither ilp learn, Aleph nor CProgol"));
  CHECK(has(r.diags, "warning: setting 'evalfn' ignored: evalfn entropy"));
  CHECK(has(r.diags, "warning: setting 'verbosity' ignored"));
  CHECK(has(r.diags, "directive ignored: tree learning (Aleph's induce_tree) is out of scope"));
  Run bad = run({f}, {"no_such_setting=1"});
  CHECK(!bad.s->ok);
  CHECK(has(bad.diags, "error: unknown setting 'no_such_setting'"));
}

TEST_CASE("a determination naming an undefined predicate is a warning") {
  Run r = run({temp_file("det.pl", ":- modeh(*, p(+t)).\n:- modeb(1, q(+t)).\n"
                                   ":- determination(p/1, q/1).\n:- determination(p/1, nowhere/2).\n"
                                   "t(a). t(b). t(c). t(d). t(e). t(f). q(a). q(b).\np(a). p(b).\n")});
  INFO(r.diags);
  REQUIRE(r.s->ok);
  CHECK(has(r.diags, "warning: determination names nowhere/2"));
  CHECK(r.clauses == std::set<std::string>{"p(A) :- q(A)."});
}

TEST_CASE("CProgol dialect: conjunctions of settings, large h, not in modes, consult lists") {
  auto dir = std::filesystem::temp_directory_path() / "onlooker_test_learn_inputs" / "progol";
  std::filesystem::create_directories(dir / "data");
  // Three of each class: from positives alone, two would not pay for a rule's literals.
  std::ofstream(dir / "data" / "ex.pl") << "class(dog,mammal). class(cat,mammal). class(bat,mammal).\n"
                                           "class(eagle,bird). class(ostrich,bird). class(owl,bird).\n";
  std::string main = (dir / "animals.pl").string();
  std::ofstream(main) << ":- set(i,2), set(c,3)?\n:- set(h,10000000)?\n:- set(posonly)?\n"
                         ":- modeh(1,class(+animal,#class))?\n"
                         ":- modeb(1,has_covering(+animal,#covering))?\n"
                         ":- modeb(1,not has_milk(+animal))?\n"
                         "animal(dog).  animal(cat).  animal(bat).\n"
                         "animal(eagle).  animal(ostrich).  animal(owl).\n"
                         "class(mammal).  class(bird).\n"
                         "has_covering(dog,hair). has_covering(cat,hair). has_covering(bat,hair). "
                         "has_covering(eagle,feathers). has_covering(ostrich,feathers). "
                         "has_covering(owl,feathers).\n"
                         "has_milk(dog).  has_milk(cat).  has_milk(bat).\n"
                         ":- [data/ex]?\n";
  Run r = run({main});
  INFO(r.diags);
  REQUIRE(r.s->ok);
  const Settings& s = r.s->problem.settings;
  CHECK(s.i == 2);
  CHECK(s.clauselength == 4);  // c = 3 body atoms
  CHECK(s.depth == 10000000);
  CHECK(r.s->problem.positives.size() == 6);
  bool negated_mode = false;
  for (const Mode& m : r.s->problem.modes) negated_mode = negated_mode || m.text == "modeb(1,not(has_milk(+animal)))";
  CHECK(negated_mode);
  CHECK(r.clauses.size() == 2);
  Run missing = run({temp_file("consult_missing.pl", ":- modeh(1,p(+t))?\n:- [no_such_file]?\np(a).\n")});
  CHECK(!missing.s->ok);
  CHECK(has(missing.diags, "consulted file 'no_such_file' not found"));
}

TEST_CASE("CProgol dialect: set(c,1) allows one body atom, enough for a recursive append") {
  // CProgol's c counts the body's atoms (our clauselength counts the head too). From
  // positives alone, with a recursive type for lists, the two clauses of append/3 come out.
  std::string text =
      ":- set(c,1)?\n"
      ":- modeh(1,append([+elem|+list],+list,[-elem|-list]))?\n"
      ":- modeh(1,append(+list,+list,-list))?\n"
      ":- modeb(1,+list = [])?\n"
      ":- modeb(1,append(+list,+list,-list))?\n"
      "list([]).\nlist([H|T]) :- elem(H), list(T).\n"
      "elem(p). elem(q). elem(r). elem(s). elem(t).\n";
  const char* lists[] = {"[]", "[p]", "[q,r]", "[s]", "[t,p,q]", "[r,r]", "[q]", "[p,s,t]"};
  auto cat = [](std::string a, std::string b) {
    if (a == "[]") return b;
    if (b == "[]") return a;
    return a.substr(0, a.size() - 1) + "," + b.substr(1);
  };
  for (const char* a : lists)
    for (const char* b : {"[]", "[s]", "[p,q]", "[t]"}) text += "append(" + std::string(a) + "," + b + "," + cat(a, b) + ").\n";
  Run r = run({temp_file("append_cprogol.pl", text)});
  INFO(r.diags);
  REQUIRE(r.s->ok);
  CHECK(r.s->problem.settings.clauselength == 2);
  CHECK(r.clauses == std::set<std::string>{"append(A,B,B) :- =(A,[]).",
                                           "append([A|B],C,[A|D]) :- append(B,C,D)."});
  CHECK(r.s->theory.uncovered.empty());
}

TEST_CASE("conditional compilation picks one branch") {
  Run r = run({temp_file("cond.pl",
                         ":- if(current_predicate(use_rendering/1)).\n:- use_rendering(prolog).\n"
                         ":- else.\nq(a). q(b).\n:- endif.\n"
                         ":- if(fail).\nq(c).\n:- elif(true).\nq(d).\n:- endif.\n"
                         ":- modeh(*, p(+t)).\n:- modeb(1, q(+t)).\n"
                         "t(a). t(b). t(c). t(d). t(e). t(f). t(g). t(h).\np(a). p(b). p(d).\n")});
  INFO(r.diags);
  REQUIRE(r.s->ok);
  CHECK(r.clauses == std::set<std::string>{"p(A) :- q(A)."});
  CHECK(r.s->theory.uncovered.empty());
  CHECK(!has(r.diags, "warning"));
}

// ---- posonly generality ---------------------------------------------------------------

TEST_CASE("Hoeffding's sample size") {
  CHECK(hoeffding_sample_size(0.01, 0.05) == 18445);
  CHECK(hoeffding_sample_size(0.05, 0.05) == 738);
}

TEST_CASE("generality sample: the whole universe when small, without duplicates") {
  std::string f = temp_file("univ.pl", ":- modeh(*, p(+t, +u)).\n:- modeh(*, p(+t, +t)).\n"
                                       ":- modeb(1, q(+t)).\n"
                                       "t(a). t(b). t(c). u(a). u(x).\nq(a).\np(a,a). p(b,x).\n");
  LearnRequest r;
  r.inputs = {f};
  auto s = learn_from_files(r);  // exact by default
  REQUIRE(s->ok);
  // p(+t,+u): 3 x 2; p(+t,+t): 3 x 3; shared tuples p(a,a), p(b,a), p(c,a) count once.
  CHECK(s->theory.random == 12);
  CHECK(s->theory.sampled_targets.empty());
}

TEST_CASE("learning reports its progress: the target and its open positives, never more open") {
  LearnRequest r;
  r.inputs = {kb("peg.pl")};
  std::vector<std::pair<std::string, size_t>> calls;
  size_t total = 0;
  r.progress = [&](PredKey target, size_t open, size_t positives) {
    calls.emplace_back(pred_text(target), open);
    total = positives;
  };
  auto s = learn_from_files(r);
  REQUIRE(s->ok);
  REQUIRE(!calls.empty());
  CHECK(calls.front().first == "move/3");
  CHECK(calls.front().second == total);  // the first seed: every positive is open
  CHECK(total == s->problem.positives.size());
  for (size_t k = 1; k < calls.size(); ++k) CHECK(calls[k].second <= calls[k - 1].second);
}

namespace {

// A toy recording as vision writes one: pieces, places, states and the moves made in them.
std::string recording(const std::string& moves) {
  return "piece(a). piece(b). x(1). x(2). x(3).\n"
         "state(s1). state(s2).\n"
         "at(s1,a,1,1). at(s1,b,2,1). at(s2,a,3,1). at(s2,b,2,1).\n" +
         moves;
}

const char* kStatesBias =
    ":- modeh(1, legal(+state, +piece, +loc, +loc)).\n"
    ":- modeb(1, at(+state, +piece, +loc)).\n"
    ":- modeb(1, empty(+state, +loc)).\n"
    "loc(L) :- x(L).\n"
    "at(S, P, L) :- at(S, P, L, _).\n"
    "empty(S, L) :- loc(L), \\+ at(S, _, L).\n";

std::set<std::string> positive_texts(const Run& r) {
  std::set<std::string> out;
  for (TermId p : r.s->problem.positives) out.insert(r.s->problem.bank.text(p));
  return out;
}

}  // namespace

TEST_CASE("several recordings: states and pieces kept apart, whatever the order and the folder names") {
  namespace fs = std::filesystem;
  const std::string bias = temp_file("states_bias.pl", kStatesBias);
  // Two recordings in folders of the same name (one/obs, two/obs), same file name.
  auto in_folder = [](const std::string& folder, const std::string& text) {
    fs::path dir = fs::temp_directory_path() / "onlooker_test_learn_inputs" / folder / "obs";
    fs::create_directories(dir);
    std::ofstream((dir / "clauses.pl").string()) << text;
    return (dir / "clauses.pl").string();
  };
  const std::string one = in_folder("one", recording("legal(s1,a,1,3).\nlegal(s2,b,2,1).\n"));
  const std::string two = in_folder("two", recording("legal(s1,b,2,3).\nlegal(s2,a,3,1).\n"));

  Run alone = run({bias, one});
  INFO(alone.diags);
  REQUIRE(alone.s->ok);
  CHECK(positive_texts(alone) == std::set<std::string>{"legal(s1,a,1,3)", "legal(s2,b,2,1)"});

  Run ab = run({bias, one, two});
  Run ba = run({two, bias, one});
  INFO(ab.diags);
  REQUIRE(ab.s->ok);
  REQUIRE(ba.s->ok);
  // Four moves in four states: s1 of one recording is not s1 of the other.
  std::set<std::string> pos = positive_texts(ab);
  REQUIRE(pos.size() == 4);
  std::set<std::string> tags;
  for (const std::string& p : pos) {
    CHECK(p.rfind("legal(r", 0) == 0);
    tags.insert(p.substr(6, 9));  // rNNNNNNNN
  }
  CHECK(tags.size() == 2);
  CHECK(has(ab.diags, "pieces and states are named"));
  // The order of the inputs changes nothing: the same examples in the same order, the same
  // background, the same theory.
  std::vector<std::string> ab_pos, ba_pos;
  for (TermId p : ab.s->problem.positives) ab_pos.push_back(ab.s->problem.bank.text(p));
  for (TermId p : ba.s->problem.positives) ba_pos.push_back(ba.s->problem.bank.text(p));
  CHECK(ab_pos == ba_pos);
  CHECK(ab.clauses == ba.clauses);
  CHECK(ab.clauses == std::set<std::string>{"legal(A,B,C,D) :- at(A,B,C), empty(A,D)."});

  // The same recording twice is two showings of it, still apart (the second tag _2).
  const std::string copy = in_folder("three", recording("legal(s1,a,1,3).\nlegal(s2,b,2,1).\n"));
  Run twice = run({bias, one, copy});
  REQUIRE(twice.s->ok);
  std::set<std::string> pos2 = positive_texts(twice);
  CHECK(pos2.size() == 4);
  bool repeat = false;
  for (const std::string& p : pos2) repeat = repeat || has(p, "_2_s");
  CHECK(repeat);
}

namespace {

// The generality examples of legal/4 from `inputs`, read as ilp learn reads them.
GeneralitySample legal_universe(const std::vector<std::string>& inputs, uint64_t exact_generality) {
  OperatorTable ops = learner_operators();
  InputSet in;
  Diagnostics diags;
  Problem problem;
  REQUIRE(read_inputs(inputs, ops, in, diags));
  classify_examples(in);
  REQUIRE(build_problem(in, {}, problem, diags));
  problem.settings.exact_generality = exact_generality;
  problem.settings.gsample_epsilon = 0;
  problem.settings.gsamplesize = 400;
  EngineProver prover(std::make_shared<Program>(), ProofLimits{}, 1);
  REQUIRE(load_background(in, prover.engine(), diags));
  const PredKey legal{intern("legal"), 4};
  GeneralitySample g = generality_sample(problem, legal, prover);
  if (g.exact) {  // closed-world negatives: the same universe but the positives
    std::set<TermId> pos(problem.positives.begin(), problem.positives.end());
    CHECK(closed_world_negatives(problem, legal, 1000000, prover).size() ==
          g.examples.size() - pos.size());
  }
  // Every tuple's state and piece come from one recording: the same rNNNNNNNN tag, or none.
  for (TermId e : g.examples) {
    std::span<const TermId> a = problem.bank.args(e);
    std::string state = problem.bank.text(a[0]), piece = problem.bank.text(a[1]);
    INFO(problem.bank.text(e));
    CHECK(state.substr(0, state.rfind('_') + 1) == piece.substr(0, piece.rfind('_') + 1));
  }
  return g;
}

}  // namespace

TEST_CASE("several recordings: the universe is the sum of the recordings', not their product") {
  const std::string bias = temp_file("states_bias.pl", kStatesBias);
  // Two pieces in two states, and three pieces in three states; places 1..3 in both.
  const std::string one =
      temp_file("universe_one.pl", recording("legal(s1,a,1,3).\nlegal(s2,b,2,1).\n"));
  const std::string two =
      temp_file("universe_two.pl", recording("piece(c). state(s3). at(s3,c,1,1).\n"
                                             "legal(s1,b,2,3).\nlegal(s2,a,3,1).\n"));
  GeneralitySample g1 = legal_universe({bias, one}, 1000000);
  GeneralitySample g2 = legal_universe({bias, two}, 1000000);
  CHECK(g1.exact);
  CHECK(g1.universe == 2 * 2 * 3 * 3);
  CHECK(g2.universe == 3 * 3 * 3 * 3);
  // Together: 36 + 81 tuples, not the (2 + 3) x (2 + 3) x 9 that pairing a state of one
  // recording with a piece of the other would make.
  GeneralitySample both = legal_universe({bias, one, two}, 1000000);
  CHECK(both.exact);
  CHECK(both.universe == 36 + 81);
  CHECK(both.examples.size() == 36 + 81);
  CHECK(legal_universe({two, bias, one}, 1000000).universe == 36 + 81);
  // Sampled (the universe above exact_generality): the same sum, and no sampled tuple pairs
  // the recordings either (legal_universe checks each).
  GeneralitySample sampled = legal_universe({bias, one, two}, 10);
  CHECK_FALSE(sampled.exact);
  CHECK(sampled.universe == 36 + 81);
  CHECK(sampled.examples.size() == 400);
  // The learner counts the same universe.
  Run r = run({bias, one, two});
  REQUIRE(r.s->ok);
  CHECK(r.s->theory.random == 36 + 81);
}

namespace {

// A hexapawn-like recording as vision writes one: what every recording of the game states
// alike (the players, their home rows and put-aside places, the 3x3 board), then its own
// pieces, states and move (white's pawn on column `col` steps ahead).
std::string pawn_recording(int col) {
  const std::string c = std::to_string(col);
  return ":- ensure_loaded(grid).\n"
         ":- ensure_loaded(bias/two_player).\n"
         "player(white). player(black). aside(aw,white). aside(ab,black).\n"
         "home_row(white,1). home_row(black,3).\n"
         "x(1). x(2). x(3). y(1). y(2). y(3).\n"
         "piece(a). piece(d). owner(a,white). owner(d,black).\n"
         "state(s1). state(s2). turn(s1,white). turn(s2,black).\n"
         "at(s1,a,pos(1," +
         c +
         "),1). at(s1,d,pos(3,2),1).\n"
         "at(s2,a,pos(2," +
         c +
         "),1). at(s2,d,pos(3,2),1).\n"
         "legal(s1,a,pos(1," +
         c + "),pos(2," + c + ")).\n";
}

}  // namespace

TEST_CASE("several recordings: a fact they all state is one fact, so a call answers as over one") {
  // Each recording states the board and the players; merged, every shared fact once. Were
  // they repeated, a call through k of them would answer n^k times over n recordings (and
  // take n^k times the inferences): ahead/4 reads home_row/2 and place/1's x/1 and y/1 for
  // two places, 3^6 = 729 answers from three recordings where one gives one.
  const std::string games = kb("games.pl");
  std::vector<std::string> inputs{games};
  for (int col = 1; col <= 3; ++col)
    inputs.push_back(temp_file("pawn_" + std::to_string(col) + ".pl", pawn_recording(col)));
  OperatorTable ops = learner_operators();
  InputSet in;
  Diagnostics diags;
  REQUIRE(read_inputs(inputs, ops, in, diags));
  classify_examples(in);
  REQUIRE(in.positives.size() == 3);
  EngineProver prover(std::make_shared<Program>(), ProofLimits{}, 1);
  REQUIRE(load_background(in, prover.engine(), diags));
  Engine& e = prover.engine();
  CHECK(test::all(e, "x(L)", "L") == "1,2,3");
  CHECK(test::all(e, "home_row(P, R)", "P") == "white,black");
  CHECK(test::first(e, "findall(L, place(L), Ls), length(Ls, N)", "N") == "9");
  // Each recording's own state: one answer, as from that recording alone.
  CHECK(test::all(e,
                  "turn(S, white), findall(N, ahead(S, pos(1,1), pos(2,1), N), Ns), "
                  "length(Ns, K)",
                  "K") == "1,1,1");
  // Its own facts are still its own: three pieces a, three states s1.
  CHECK(test::first(e, "findall(P, owner(P, white), Ps), length(Ps, N)", "N") == "3");
}
