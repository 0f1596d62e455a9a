// Compiled clause heads (head_code.cpp) give the interpreter's answers: random programs
// (seeded) are consulted into two engines, one running heads as compiled instructions and
// one interpreting the stored head cells (Engine::set_compiled_heads(false)), and the same
// random goals must give the same solutions, in the same order, with the same errors. The
// heads mix first and later variable occurrences at every depth, atoms, small integers,
// floats, bignums, lists and other compounds; the bodies call other predicates and use cut,
// if-then-else, negation, catch/throw and a dynamic predicate that calls assert and
// retract while they run. Goals pass partial, deep (10,000 levels) and cyclic terms.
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

  // A term over the variables `vars` (a clause's or a goal's), at most `depth` deep.
  std::string term(const std::vector<std::string>& vars, int depth) {
    int k = pick(depth > 0 ? 12 : 7);
    switch (k) {
      case 0:
      case 1:
      case 2:
        return vars[pick(static_cast<int>(vars.size()))];
      case 3:
        return pick(2) ? "a" : "b";
      case 4:
        return pick(2) ? "[]" : std::to_string(pick(3) - 1);
      case 5:
        return pick(2) ? "1.5" : "2305843009213693952";  // a float, a bignum
      case 6:
        return "_";
      case 7:
      case 8:
        return "[" + term(vars, depth - 1) + "|" + term(vars, depth - 1) + "]";
      case 9:
        return "f(" + term(vars, depth - 1) + ")";
      case 10:
        return "g(" + term(vars, depth - 1) + "," + term(vars, depth - 1) + ")";
      default:
        return "[" + term(vars, depth - 1) + "," + term(vars, depth - 1) + "]";
    }
  }

  std::string args(const std::vector<std::string>& vars, int arity, int depth) {
    std::string s;
    for (int i = 0; i < arity; ++i) s += (i ? "," : "") + term(vars, depth);
    return s;
  }
};

constexpr int kPreds = 5;
const int kArity[kPreds] = {1, 2, 3, 2, 3};

std::string call_of(Gen& g, const std::vector<std::string>& vars, int pred) {
  return "p" + std::to_string(pred) + "(" + g.args(vars, kArity[pred], 2) + ")";
}

// A body goal of a clause of p<i>: calls go to lower predicates only, so every program
// terminates.
std::string body_goal(Gen& g, const std::vector<std::string>& vars, int i) {
  int k = g.pick(i > 0 ? 13 : 6);
  const std::string& v = vars[g.pick(static_cast<int>(vars.size()))];
  switch (k) {
    case 0:
      return "!";
    case 1:
      return v + " = " + g.term(vars, 2);
    case 2:
      return v + " == " + vars[g.pick(static_cast<int>(vars.size()))];
    case 3:
      return "d(" + g.term(vars, 1) + ")";
    case 4:
      return "assertz(d(" + g.term(vars, 1) + "))";
    case 5:
      return "retract(d(" + g.term(vars, 1) + "))";
    default:
      break;
  }
  int j = g.pick(i);
  switch (k) {
    case 6:
      return "(" + call_of(g, vars, j) + " -> " + v + " = a ; " + v + " = b)";
    case 7:
      return "\\+ " + call_of(g, vars, j);
    case 8:
      return "catch(" + call_of(g, vars, j) + ", ex(" + v + "), true)";
    case 9:
      return "(" + call_of(g, vars, j) + " ; throw(ex(" + g.term(vars, 1) + ")))";
    default:
      return call_of(g, vars, j);
  }
}

std::string program(Gen& g) {
  std::string text = ":- dynamic(d/1).\nd(a).\nd(f(_)).\nd([1|_]).\n";
  // Deep and cyclic arguments for the goals.
  text += "deep(0, z) :- !.\ndeep(N, f(T)) :- M is N - 1, deep(M, T).\n";
  text += "deepl(0, []) :- !.\ndeepl(N, [N|T]) :- M is N - 1, deepl(M, T).\n";
  for (int i = 0; i < kPreds; ++i) {
    int n = 1 + g.pick(5);
    for (int c = 0; c < n; ++c) {
      std::vector<std::string> vars;
      int nv = 1 + g.pick(5);
      for (int v = 0; v < nv; ++v) vars.push_back("X" + std::to_string(v));
      std::string clause = "p" + std::to_string(i) + "(" + g.args(vars, kArity[i], 3) + ")";
      int goals = g.pick(4);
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
  switch (g.pick(6)) {
    case 0:
      return "Q0 = f(Q0), " + call;  // cyclic
    case 1:
      return "Q1 = [a|Q1], " + call;  // a cyclic list
    case 2:
      return "deep(10000, Q0), " + call;  // deep
    case 3:
      return "deepl(10000, Q2), " + call;  // long
    default:
      return call;
  }
}

// Every solution's bindings of Q0..Q2, then the error if it raised.
std::string solutions(Engine& e, const std::string& goal) {
  return solutions_text(e, goal, {"Q0", "Q1", "Q2"}, 200000, 50);
}

}  // namespace

TEST_CASE("compiled heads: random programs give the interpreter's answers in order") {
  int compared = 0, nonempty = 0;
  for (uint64_t seed = 1; seed <= 300; ++seed) {
    Gen g(seed);
    std::string text = program(g);
    Engine compiled, interpreted;
    interpreted.set_compiled_heads(false);
    load(compiled, text);
    load(interpreted, text);
    for (int k = 0; k < 12; ++k) {
      std::string q = goal(g);
      std::string a = solutions(compiled, q);
      std::string b = solutions(interpreted, q);
      INFO("seed " << seed << "\n" << text << "goal: " << q);
      REQUIRE(a == b);
      ++compared;
      if (a.size() > 2) ++nonempty;
    }
  }
  // The programs are not trivial: a good share of the goals have answers or raise.
  CHECK(nonempty * 4 > compared);
}

TEST_CASE("compiled heads: a head over the bound runs the interpreter, with its answers") {
  // 600 arguments: beyond kHeadCodeMaxArity, so the clause keeps no code.
  std::string head = "w(", call = "w(", expect;
  for (int i = 0; i < 600; ++i) {
    head += std::string(i ? "," : "") + (i % 3 == 0 ? "X" : i % 3 == 1 ? "[X|_]" : "a");
    call += std::string(i ? "," : "") + (i % 3 == 0 ? "Y" : i % 3 == 1 ? "[b|_]" : "_");
  }
  Engine e;
  load(e, head + ").\n");
  CHECK(first(e, call + ")", "Y") == "b");
}
