// Compiled body goals (body_code.cpp) give the interpreter's answers: random programs
// (seeded) are consulted into two engines, one whose clauses' body goals are compiled into
// BodyGoal records and one that decodes each stored goal at its call
// (Engine::set_compiled_bodies(false)), and the same random goals must give the same
// solutions in the same order, the same errors and the same inference counts. The bodies
// call user predicates of arity 0 to 5 with variable and built arguments, predicates defined
// after the clause that calls them (the program lists callers first), undefined ones
// (existence errors) and dynamic ones without clauses, a predicate that exists only once a
// goal has asserted it, clauses asserted with bodies while calls run (compiled at assert
// time), call/N, cut, if-then-else, negation, catch/throw, and assert/retract of a dynamic
// predicate during a call.
#include <doctest/doctest.h>

#include <random>
#include <string>
#include <vector>

#include "onlooker/logic/engine.hpp"

#include "helpers.hpp"

using namespace onlooker::logic;
using namespace onlooker::logic::test;

namespace {

struct Gen {
  std::mt19937_64 rng;
  explicit Gen(uint64_t seed) : rng(seed) {}
  int pick(int n) { return static_cast<int>(rng() % static_cast<uint64_t>(n)); }
  const std::string& var(const std::vector<std::string>& vars) {
    return vars[pick(static_cast<int>(vars.size()))];
  }

  std::string term(const std::vector<std::string>& vars, int depth) {
    switch (pick(depth > 0 ? 9 : 5)) {
      case 0:
      case 1:
        return var(vars);
      case 2:
        return pick(2) ? "a" : "b";
      case 3:
        return std::to_string(pick(3));
      case 4:
        return pick(3) ? "[]" : "_";
      case 5:
      case 6:
        return "[" + term(vars, depth - 1) + "|" + term(vars, depth - 1) + "]";
      case 7:
        return "f(" + term(vars, depth - 1) + ")";
      default:
        return pick(2) ? "1.5" : "g(" + term(vars, depth - 1) + "," + term(vars, depth - 1) + ")";
    }
  }

  // Arguments: mostly variables (the compiled all-variable shapes), else any term.
  std::string args(const std::vector<std::string>& vars, int arity, bool head) {
    std::string s;
    for (int i = 0; i < arity; ++i)
      s += (i ? "," : "") + (!head && pick(4) ? var(vars) : term(vars, 2));
    return s;
  }
};

constexpr int kPreds = 7;
const int kArity[kPreds] = {1, 0, 2, 3, 4, 5, 2};

std::string name(int pred) {
  return "p" + std::to_string(pred);
}

std::string call_of(Gen& g, const std::vector<std::string>& vars, int pred) {
  if (kArity[pred] == 0) return name(pred);
  return name(pred) + "(" + g.args(vars, kArity[pred], false) + ")";
}

// A body goal of a clause of p<i>: calls go to lower predicates only, so every program
// terminates (asserted clauses call p0, the lowest, which calls no other p).
std::string body_goal(Gen& g, const std::vector<std::string>& vars, int i) {
  int k = g.pick(i > 0 ? 22 : 10);
  const std::string& v = g.var(vars);
  switch (k) {
    case 0:
      return "!";
    case 1:
      return v + " = " + g.term(vars, 2);
    case 2:
      return "d(" + g.term(vars, 1) + ")";
    case 3:
      return "assertz(d(" + g.term(vars, 1) + "))";
    case 4:
      return "retract(d(" + g.term(vars, 1) + "))";
    case 5:
      return g.pick(2) ? "u(" + v + ")"
                       : "e(" + v + ", " + g.var(vars) + ")";  // undefined, dynamic
    case 6:
      return "n(" + v + ")";  // exists once a goal asserts it
    case 7:
      return g.pick(2) ? "assertz(n(" + g.term(vars, 1) + "))" : "retract(n(" + v + "))";
    case 8:
      return "r(" + v + ")";  // clauses asserted with bodies
    case 9:
      return "assertz((r(" + g.term(vars, 1) + ") :- " + v + " = " + g.term(vars, 1) + ", d(" +
             g.var(vars) + ")))";
    default:
      break;
  }
  int j = g.pick(i);
  switch (k) {
    case 10:
      return "(" + call_of(g, vars, j) + " -> " + v + " = a ; " + v + " = b)";
    case 11:
      return "\\+ " + call_of(g, vars, j);
    case 12:
      return "catch(" + call_of(g, vars, j) + ", ex(" + v + "), true)";
    case 13:
      return "(" + call_of(g, vars, j) + " ; throw(ex(" + g.term(vars, 1) + ")))";
    case 14:
      if (kArity[j] == 0) return "call(" + name(j) + ")";
      return "call(" + name(j) +
             (kArity[j] > 1 ? "(" + g.args(vars, kArity[j] - 1, false) + ")" : "") + ", " + v + ")";
    case 15:
      return "(" + call_of(g, vars, j) + ", !)";
    default:
      return call_of(g, vars, j);
  }
}

std::string program(Gen& g) {
  std::string text = ":- dynamic(d/1).\n:- dynamic(e/2).\n:- dynamic(n/1).\n:- dynamic(r/1).\n";
  text += "d(a).\nd(f(_)).\nd([1|_]).\nr(a).\n";
  // Callers before their callees: the higher predicates first.
  for (int i = kPreds - 1; i >= 0; --i) {
    int n = 1 + g.pick(4);
    for (int c = 0; c < n; ++c) {
      std::vector<std::string> vars;
      int nv = 1 + g.pick(5);
      for (int v = 0; v < nv; ++v) vars.push_back("X" + std::to_string(v));
      std::string clause = name(i);
      if (kArity[i]) clause += "(" + g.args(vars, kArity[i], true) + ")";
      int goals = g.pick(5);
      for (int b = 0; b < goals; ++b) clause += (b ? ", " : " :- ") + body_goal(g, vars, i);
      text += clause + ".\n";
    }
  }
  return text;
}

std::string goal(Gen& g) {
  std::vector<std::string> vars = {"Q0", "Q1", "Q2"};
  int p = g.pick(kPreds);
  std::string call = call_of(g, vars, p);
  switch (g.pick(5)) {
    case 0:
      return "Q0 = f(Q0), " + call;
    case 1:
      return "findall(Q1, " + call + ", Q2)";
    default:
      return call;
  }
}

// Every solution's bindings of Q0..Q2, then the error if it raised.
std::string solutions(Engine& e, const std::string& goal) {
  return solutions_text(e, goal, {"Q0", "Q1", "Q2"}, 100000, 30);
}

}  // namespace

TEST_CASE("compiled body goals: random programs give the interpreter's answers in order") {
  int compared = 0, nonempty = 0, errors = 0;
  for (uint64_t seed = 1; seed <= 300; ++seed) {
    Gen g(seed);
    std::string text = program(g);
    Engine compiled, decoded;
    decoded.set_compiled_bodies(false);
    load(compiled, text);
    load(decoded, text);
    for (int k = 0; k < 12; ++k) {
      std::string q = goal(g);
      std::string a = solutions(compiled, q);
      std::string b = solutions(decoded, q);
      INFO("seed " << seed << "\n" << text << "goal: " << q);
      REQUIRE(a == b);
      REQUIRE(compiled.total_inferences() == decoded.total_inferences());
      ++compared;
      if (a.size() > 2) ++nonempty;
      if (a.find("<error") != std::string::npos) ++errors;
    }
  }
  // The programs are not trivial: a good share of the goals have answers or raise, and
  // some raise (undefined predicates, throw/1, the inference limit).
  CHECK(nonempty * 4 > compared);
  CHECK(errors * 20 > compared);
}

TEST_CASE("compiled body goals: a later definition, abolish and reconsult are seen") {
  Engine e;
  load(e, "t(X) :- later(X).\n");
  CHECK(iso_error(e, "t(_)") == "existence_error(procedure,later/1)");
  load(e, ":- dynamic(later/1).\n", "decl.pl");
  CHECK(all(e, "t(X)", "X") == "");
  CHECK(first(e, "assertz(later(1)), t(X)", "X") == "1");
  CHECK(first(e, "abolish(later/1), catch(t(_), error(E, _), true)", "E") ==
        "existence_error(procedure,later/1)");
  load(e, "later(2).\n", "def.pl");
  CHECK(first(e, "t(X)", "X") == "2");
}
