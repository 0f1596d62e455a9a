// The solver's fast paths give the answers of its general paths:
// - arithmetic called from a clause body on small integers (evaluated from the clause's
//   cells) against the same goal called as a term (evaluated by the general evaluator), on
//   random operands including the edges of the small-integer range, floats, unbound and
//   non-numeric operands (each raises the same error either way);
// - clause selection without a cursor (predicates with a few clauses) finds the same
//   clauses and keeps the logical update view when clauses are added or retracted while a
//   call is open;
// - head variables whose first occurrence is marked in the clause (no test, no
//   initialisation) bind as in general unification, whatever the order of their occurrences;
// - a clause `h :- !, ...` tried before a choicepoint is left (its head matched, its cut
//   would remove the choicepoint): a head that fails part way leaves no binding behind,
//   also of variables newer than the last choicepoint, and the next candidates are tried;
// - functor/3 and =../2 (functors remembered per thread) and arg/3 with a small integer.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "onlooker/logic/engine.hpp"

#include "helpers.hpp"

using namespace onlooker::logic;
using namespace onlooker::logic::test;

namespace {

// Every solution's bindings, then the error text if it raised.
std::string solutions(Engine& e, const std::string& goal) {
  Limits lim;
  lim.inferences = 100000;
  Query q = e.query(goal, lim);
  std::string out;
  while (q.next()) {
    out += "{";
    for (auto& [name, value] : q.bindings()) out += name + "=" + value + ";";
    out += "}";
  }
  if (q.outcome() == Outcome::Error) {
    // Where the error arose ("called from b_add/3 at fast.pl:2") differs by design: the
    // general path here runs from the query, not from a clause.
    std::string text = q.error_text();
    text = text.substr(0, text.find(", called from"));
    out += "<error: " + text + ">";
  }
  return out;
}

// body_OP(X, Y, R) runs the goal from a clause body; the same goal through call/1 is a heap
// term, which takes the general path.
const char* kArith = R"(
  b_add(X, Y, R) :- R is X + Y.
  b_sub(X, Y, R) :- R is X - Y.
  b_mul(X, Y, R) :- R is X * Y.
  b_is(X, R) :- R is X.
  b_lt(X, Y) :- X < Y.
  b_gt(X, Y) :- X > Y.
  b_le(X, Y) :- X =< Y.
  b_ge(X, Y) :- X >= Y.
  b_eq(X, Y) :- X =:= Y.
  b_ne(X, Y) :- X =\= Y.
  b_const(R) :- R is 2 + 3.
  b_const_lhs(X) :- 5 is X + 1.
  b_nested(X, Y, R) :- R is (X + Y) * 2.
)";

std::string operand(std::mt19937_64& rng) {
  static const std::vector<std::string> edges = {
      "0", "1", "-1", "1152921504606846975", "-1152921504606846976", "1152921504606846976",
      "9223372036854775807", "-9223372036854775808", "4294967296", "2.5", "-0.0", "a",
      "_", "f(1)", "3"};
  if (rng() % 3 == 0) return edges[rng() % edges.size()];
  int64_t v = static_cast<int64_t>(rng() % 2001) - 1000;
  return std::to_string(v);
}

}  // namespace

TEST_CASE("fast paths: body arithmetic on small integers equals the general evaluator") {
  Engine e;
  load(e, kArith);
  std::mt19937_64 rng(20261216);
  const std::vector<std::pair<std::string, std::string>> binary = {
      {"b_add", "R is X + Y"}, {"b_sub", "R is X - Y"}, {"b_mul", "R is X * Y"},
      {"b_nested", "R is (X + Y) * 2"}};
  const std::vector<std::pair<std::string, std::string>> compare = {
      {"b_lt", "X < Y"}, {"b_gt", "X > Y"},    {"b_le", "X =< Y"},
      {"b_ge", "X >= Y"}, {"b_eq", "X =:= Y"}, {"b_ne", "X =\\= Y"}};
  int checked = 0;
  for (int round = 0; round < 400; ++round) {
    std::string x = operand(rng), y = operand(rng);
    std::string bind = "X = " + x + ", Y = " + y + ", ";
    for (auto& [name, goal] : binary) {
      std::string fast = solutions(e, bind + name + "(X, Y, R)");
      std::string slow = solutions(e, bind + "call((" + goal + "))");
      INFO(name << " X=" << x << " Y=" << y);
      CHECK(fast == slow);
      ++checked;
    }
    for (auto& [name, goal] : compare) {
      std::string fast = solutions(e, bind + name + "(X, Y)");
      std::string slow = solutions(e, bind + "call((" + goal + "))");
      INFO(name << " X=" << x << " Y=" << y);
      CHECK(fast == slow);
      ++checked;
    }
    // The left side of is/2 bound already: an integer, a float, an atom or a compound.
    std::string lhs = operand(rng);
    std::string fast = solutions(e, "X = " + x + ", R = " + lhs + ", b_is(X, R)");
    std::string slow = solutions(e, "X = " + x + ", R = " + lhs + ", call((R is X))");
    INFO("is/2 X=" << x << " R=" << lhs);
    CHECK(fast == slow);
  }
  CHECK(checked == 4000);
  CHECK(solutions(e, "b_const(R)") == "{R=5;}");
  CHECK(solutions(e, "b_const_lhs(4)") == "{}");
  CHECK(solutions(e, "b_const_lhs(5)") == "");
  // Overflow of the small range goes on to big integers, as the general path does.
  CHECK(solutions(e, "b_add(1152921504606846975, 1, R)") == "{R=1152921504606846976;}");
  CHECK(solutions(e, "b_mul(4294967296, 4294967296, R)") ==
        solutions(e, "call((R is 4294967296 * 4294967296))"));
  // Errors name the builtin, whichever path raised them.
  CHECK(solutions(e, "b_add(_, 1, R)").find("not sufficiently instantiated") != std::string::npos);
  CHECK(solutions(e, "b_lt(a, 1)").find("evaluable") != std::string::npos);
}

TEST_CASE("fast paths: clause selection without a cursor") {
  Engine e;
  load(e, R"(
    app([], L, L).
    app([H|T], L, [H|R]) :- app(T, L, R).
    :- dynamic(q/1).
    q(1). q(2). q(3).
    grow(X) :- q(X), X < 3, Y is X + 10, assertz(q(Y)).
    shrink(X) :- q(X), retract(q(3)).
    kinds(X, a) :- atom(X).
    kinds(X, i) :- integer(X).
    kinds(_, any).
  )");
  // First-argument keys tell the clauses apart; with an unbound first argument both match.
  CHECK(solutions(e, "app([1,2], [3], L)") == "{L=[1,2,3];}");
  CHECK(solutions(e, "app(X, Y, [1,2])") == "{X=[];Y=[1,2];}{X=[1];Y=[2];}{X=[1,2];Y=[];}");
  // Logical update view: the call sees the clauses as they were when it started.
  CHECK(solutions(e, "findall(X, grow(X), L)") == "{L=[1,2];}");
  CHECK(solutions(e, "findall(X, q(X), L)") == "{L=[1,2,3,11,12];}");
  CHECK(solutions(e, "findall(X, shrink(X), L)") == "{L=[1];}");
  CHECK(solutions(e, "findall(X, q(X), L)") == "{L=[1,2,11,12];}");
  CHECK(solutions(e, "findall(K, kinds(a, K), L)") == "{L=[a,any];}");
  CHECK(solutions(e, "findall(K, kinds(7, K), L)") == "{L=[i,any];}");
}

TEST_CASE("fast paths: head variables met first take the argument") {
  // Variables whose first occurrence is a head argument or an argument of one are stored
  // without a test; the others (first met deeper or in the body) start unbound. Each head
  // below puts a variable's occurrences in another order, called with arguments bound and
  // unbound.
  Engine e;
  load(e, R"(
    h1(f(g(X)), X).
    h2(X, f(X)).
    h3([H|T], H, T).
    h4(f(X, X)).
    h5(f(X, g(Y)), Y, X).
    h6(X, Y, Z) :- W = [X, Y|Z], W = [_|V], V = [_|Z2], Z2 == Z.
    h7(X, X).
    h8(X, [X|T], T).
  )");
  CHECK(solutions(e, "h1(f(g(1)), B)") == "{B=1;}");
  CHECK(solutions(e, "h1(f(g(1)), 2)") == "");
  CHECK(solutions(e, "h1(A, 3)") == "{A=f(g(3));}");
  CHECK(solutions(e, "h2(1, Y)") == "{Y=f(1);}");
  CHECK(solutions(e, "h2(X, f(2))") == "{X=2;}");
  CHECK(solutions(e, "h2(1, f(2))") == "");
  CHECK(solutions(e, "h3([a,b], H, T)") == "{H=a;T=[b];}");
  CHECK(solutions(e, "h3(L, a, [b])") == "{L=[a,b];}");
  CHECK(solutions(e, "h3([a|T], b, U)") == "");
  CHECK(solutions(e, "h4(f(1, 1))") == "{}");
  CHECK(solutions(e, "h4(f(1, 2))") == "");
  CHECK(solutions(e, "h4(f(A, 2))") == "{A=2;}");
  CHECK(solutions(e, "h4(T), T = f(3, Y)") == "{T=f(3,3);Y=3;}");
  CHECK(solutions(e, "h5(f(1, g(2)), Y, X)") == "{Y=2;X=1;}");
  CHECK(solutions(e, "h5(T, 2, 1)") == "{T=f(1,g(2));}");
  CHECK(solutions(e, "h5(f(1, g(2)), 3, _)") == "");
  CHECK(solutions(e, "h6(1, 2, [3])") == "{}");
  CHECK(solutions(e, "h7(A, B), A == B, A = 5") == "{A=5;B=5;}");
  CHECK(solutions(e, "h8(1, L, [2]), L = [_|R]") == "{L=[1,2];R=[2];}");
  CHECK(solutions(e, "h8(1, [2|_], _)") == "");
}

TEST_CASE("fast paths: a neck-cut clause is tried before its choicepoint") {
  Engine e;
  load(e, R"(
    q(X, X, b) :- !.
    q(_, _, c).
    r(f(Y), Y, z) :- !.
    r(_, _, w).
    s(_, a, 1) :- !.
    s(_, b, 2) :- !.
    s(_, _, 3).
    t(g(A, B), A, B, 1) :- !, A = B.
    t(_, _, _, 2).
    fresh :- V = v(A, B), q(A, B, c), V = v(A2, B2), A2 \== B2.
    fresh_r :- U = u(T), r(T, _, w), U = u(T2), var(T2).
    ff(N) :- X = g(_, _), t(X, 1, 2, N).
  )");
  // The first clause's head binds A = B, then fails on its third argument.
  CHECK(holds(e, "q(A, B, c), A \\== B"));
  CHECK(holds(e, "fresh"));
  CHECK(holds(e, "q(A, B, b), A == B"));
  // A compound built for a caller's variable is undone too.
  CHECK(holds(e, "r(T, U, w), var(T), var(U)"));
  CHECK(holds(e, "fresh_r"));
  CHECK(holds(e, "r(T, U, z), T == f(U)"));
  // Neck cuts one after another: the first whose head matches is the only answer.
  CHECK(solutions(e, "s(x, a, N)") == "{N=1;}");
  CHECK(solutions(e, "s(x, b, N)") == "{N=2;}");
  CHECK(solutions(e, "s(x, c, N)") == "{N=3;}");
  CHECK(solutions(e, "findall(N, s(_, _, N), L)") == "{L=[1];}");
  // The head matches, the body after the cut fails: no alternative is tried.
  CHECK(solutions(e, "t(g(1, 2), 1, 2, N)") == "");
  CHECK(solutions(e, "ff(N)") == "");
  CHECK(solutions(e, "t(g(1, 1), 1, 1, N)") == "{N=1;}");
  CHECK(solutions(e, "t(h, 1, 1, N)") == "{N=2;}");
}

TEST_CASE(
    "fast paths: functor/3 and =../2 build the functor asked for, names and arities "
    "that share a slot of the remembered functors") {
  // 400 names x arities 1-6 in a random order, twice over: every slot of the table of
  // remembered functors is taken, replaced and asked for again.
  std::mt19937_64 rng(20261225);
  std::vector<std::pair<int, int>> asks;
  for (int round = 0; round < 2; ++round)
    for (int name = 0; name < 400; ++name)
      for (int arity = 1; arity <= 6; ++arity) asks.emplace_back(name, arity);
  std::shuffle(asks.begin(), asks.end(), rng);
  Engine e;
  std::string wrong;
  for (size_t i = 0; i < asks.size(); i += 50) {
    // 50 asks a query: functor/3 one way, =.. the other, each read back both ways.
    std::string goal = "true";
    for (size_t j = i; j < std::min(asks.size(), i + 50); ++j) {
      std::string name = "n" + std::to_string(asks[j].first);
      std::string ar = std::to_string(asks[j].second);
      std::string args;
      for (int k = 0; k < asks[j].second; ++k) args += ", " + std::to_string(k);
      goal += ", functor(T" + std::to_string(j) + ", " + name + ", " + ar + "), functor(T" +
              std::to_string(j) + ", " + name + ", " + ar + "), T" + std::to_string(j) + " =.. [" +
              name + "|_], U" + std::to_string(j) + " =.. [" + name + args + "], functor(U" +
              std::to_string(j) + ", " + name + ", " + ar + "), arg(" + ar + ", U" +
              std::to_string(j) + ", " + std::to_string(asks[j].second - 1) + ")";
    }
    if (run(e, goal) != "true") wrong += goal.substr(0, 200) + "\n";
  }
  CHECK(wrong.empty());
  // The same name under another arity is another functor.
  CHECK(run(e, "functor(T, g, 2), functor(U, g, 3), T \\= U, functor(U, g, 3)") == "true");
  CHECK(run(e, "X =.. [g, 1], Y =.. [g, 1, 2], X \\= Y, Y = g(1, 2)") == "true");
}

TEST_CASE("fast paths: arg/3 with a small integer and a compound answers as the general path") {
  Engine e;
  CHECK(first(e, "arg(1, f(a, b), X)", "X") == "a");
  CHECK(first(e, "arg(2, f(a, b), X)", "X") == "b");
  CHECK(run(e, "arg(0, f(a, b), _)") == "false");
  CHECK(run(e, "arg(3, f(a, b), _)") == "false");
  CHECK(run(e, "arg(1, f(a, b), b)") == "false");
  CHECK(run(e, "arg(4294967297, f(a), _)") == "false");  // not cut to 32 bits
  CHECK(run(e, "arg(9223372036854775807, f(a), _)") == "false");
  CHECK(iso_error(e, "arg(-1, f(a), _)") == "domain_error(not_less_than_zero,-1)");
  CHECK(iso_error(e, "arg(-9223372036854775807, f(a), _)") ==
        "domain_error(not_less_than_zero,-9223372036854775807)");
  CHECK(iso_error(e, "arg(a, f(a), _)") == "type_error(integer,a)");
  CHECK(iso_error(e, "arg(1, a, _)") == "type_error(compound,a)");
  CHECK(iso_error(e, "arg(_, f(a), _)") == "instantiation_error");
  CHECK(iso_error(e, "arg(1, _, _)") == "instantiation_error");
  CHECK(first(e, "X = f(Y), arg(1, g(X), f(Z)), Z = 1", "Y") == "1");
  // Under the occurs_check flag the argument is unified as =/2 does.
  CHECK(run(e, "set_prolog_flag(occurs_check, true), arg(1, f(g(X)), X)") == "false");
  run(e, "set_prolog_flag(occurs_check, false)");
}

TEST_CASE("fast paths: =../2 both ways, built in place, with ISO's errors") {
  Engine e;
  CHECK(first(e, "f(A, b, [c]) =.. L, L = [F, X|T], X == A, T == [b, [c]]", "F") == "f");
  CHECK(run(e, "f(A, b) =.. [f, B, b], A == B") == "true");
  CHECK(first(e, "a =.. L", "L") == "[a]");
  CHECK(first(e, "1.5 =.. L", "L") == "[1.5]");
  CHECK(first(e, "X =.. [g, 1, Y, h(Y)], Y = 2", "X") == "g(1,2,h(2))");
  CHECK(first(e, "X =.. [7]", "X") == "7");
  CHECK(first(e, "X =.. [foo]", "X") == "foo");
  CHECK(run(e, "f(a) =.. [f, b]") == "false");
  CHECK(iso_error(e, "X =.. [f|a]") == "type_error(list,[f|a])");
  CHECK(iso_error(e, "X =.. [f|_]") == "instantiation_error");
  CHECK(iso_error(e, "X =.. []") == "domain_error(non_empty_list,[])");
  CHECK(iso_error(e, "X =.. [F, 1]") == "instantiation_error");
  CHECK(iso_error(e, "X =.. [f(a), 1]") == "type_error(atomic,f(a))");
  CHECK(iso_error(e, "X =.. [f(a)]") == "type_error(atomic,f(a))");
  CHECK(iso_error(e, "X =.. [1, 2]") == "type_error(atom,1)");
  CHECK(iso_error(e, "L = [f|L], X =.. L").find("type_error(list,") != std::string::npos);
}

TEST_CASE("fast paths: body arithmetic binding when the trail is full is undone on backtracking") {
  // 200,000 variables older than the choicepoint bound by `X is 1 + 2` from a clause body:
  // the trail grows many times inside the arithmetic fast path.
  Engine e;
  load(e, "three(X) :- X is 1 + 2.\n");
  CHECK(run(e, "length(L, 200000), (maplist(three, L), fail ; true), maplist(var, L)") == "true");
  CHECK(run(e, "length(L, 200000), maplist(three, L), L = [3|_], last(L, 3)") == "true");
}

namespace {
// Body goals of the builtins that run from the clause's stored arguments (type tests, =/2,
// ==/2, \==/2, arg/3, functor/3: Machine::quick_arith and quick_builtin), each beside the
// same goal through call/1, a heap term, which takes the builtin's general path.
const char* kQuick = R"(
  q_var(X) :- var(X).
  q_nonvar(X) :- nonvar(X).
  q_atom(X) :- atom(X).
  q_number(X) :- number(X).
  q_integer(X) :- integer(X).
  q_atomic(X) :- atomic(X).
  q_compound(X) :- compound(X).
  q_callable(X) :- callable(X).
  q_unify(X, Y) :- X = Y.
  q_unify_s(X, Y) :- X = f(Y, _, a).
  q_unify_l(X, Y) :- [Y|_] = X.
  q_eq(X, Y) :- X == Y.
  q_neq(X, Y) :- X \== Y.
  q_eq_s(X) :- X == f(a).
  q_arg(N, T, A) :- arg(N, T, A).
  q_arg_s(N, T) :- arg(N, T, g(_)).
  q_functor(T, F, N) :- functor(T, F, N).
  q_const :- atom(foo), integer(3), atomic(7), \+ var(a), nonvar(f(_)), compound(f(x)),
             3 == 3, a \== b, arg(1, f(z), z), functor(f(z), f, 1), functor(T, g, 2),
             T = g(_, _), a = a.
  % Canonical text of the arguments after the goal: variables named by first occurrence.
  canon(T) :- term_variables(T, Vs), canon_vars(Vs, 0).
  canon_vars([], _).
  canon_vars([V|Vs], N) :- V = v(N), N1 is N + 1, canon_vars(Vs, N1).
)";

// A random term over the variables A, B, C (so that arguments share them).
std::string quick_term(std::mt19937_64& rng, int depth) {
  static const std::vector<std::string> leaves = {
      "A",   "B",    "C", "_", "a", "[]", "'b c'", "0", "3", "-7", "1152921504606846976",
      "2.5", "-0.0", "f", "g"};
  if (depth <= 0 || rng() % 3 != 0) return leaves[rng() % leaves.size()];
  switch (rng() % 4) {
    case 0:
      return "f(" + quick_term(rng, depth - 1) + ")";
    case 1:
      return "g(" + quick_term(rng, depth - 1) + ", " + quick_term(rng, depth - 1) + ")";
    case 2:
      return "[" + quick_term(rng, depth - 1) + "|" + quick_term(rng, depth - 1) + "]";
    default:
      return "f(" + quick_term(rng, depth - 1) + ", _, a)";
  }
}
}  // namespace

TEST_CASE("fast paths: type tests, =/2, ==/2, arg/3 and functor/3 in a body equal the builtins") {
  Engine e;
  load(e, kQuick);
  std::mt19937_64 rng(20261222);
  struct Case {
    const char* fast;  // the clause-body predicate
    const char* slow;  // the builtin goal over the same variables
    int arity;         // of X, Y, Z used
  };
  const std::vector<Case> cases = {{"q_var(X)", "var(X)", 1},
                                   {"q_nonvar(X)", "nonvar(X)", 1},
                                   {"q_atom(X)", "atom(X)", 1},
                                   {"q_number(X)", "number(X)", 1},
                                   {"q_integer(X)", "integer(X)", 1},
                                   {"q_atomic(X)", "atomic(X)", 1},
                                   {"q_compound(X)", "compound(X)", 1},
                                   {"q_callable(X)", "callable(X)", 1},
                                   {"q_unify(X, Y)", "X = Y", 2},
                                   {"q_unify_s(X, Y)", "X = f(Y, _, a)", 2},
                                   {"q_unify_l(X, Y)", "[Y|_] = X", 2},
                                   {"q_eq(X, Y)", "X == Y", 2},
                                   {"q_neq(X, Y)", "X \\== Y", 2},
                                   {"q_eq_s(X)", "X == f(a)", 1},
                                   {"q_arg(N, X, Y)", "arg(N, X, Y)", 3},
                                   {"q_arg_s(N, X)", "arg(N, X, g(_))", 3},
                                   {"q_functor(X, F, N)", "functor(X, F, N)", 4}};
  static const std::vector<std::string> ns = {
      "0", "1", "2", "3", "-1", "a", "_", "N0", "1152921504606846976", "1.0"};
  static const std::vector<std::string> fs = {"f",   "g",    "[]", "a",    "1",
                                              "2.5", "f(x)", "_",  "'b c'"};
  int checked = 0;
  for (int round = 0; round < 300; ++round) {
    // Some of A, B, C bound before the goal (to terms over the others: bound chains).
    std::string setup = "Vs = [A, B, C, X, Y, N, F, N0], ";
    if (rng() % 2) setup += "A = " + quick_term(rng, 2) + ", ";
    if (rng() % 3 == 0) setup += "B = C, ";
    std::string x = quick_term(rng, 3), y = quick_term(rng, 3);
    std::string n = ns[rng() % ns.size()], f = fs[rng() % fs.size()];
    for (const Case& c : cases) {
      std::string bind = setup + "X = " + x + ", Y = " + y + ", N = " + n + ", F = " + f + ", ";
      // The answer, then the terms after the goal is undone by backtracking.
      auto goal = [&](const std::string& g) {
        return bind + "(" + g + " -> R = yes ; R = no), ((" + g + ", fail) ; true), canon(Vs-R)";
      };
      std::string fast = solutions(e, goal(c.fast));
      std::string slow = solutions(e, goal(std::string("call((") + c.slow + "))"));
      INFO(c.fast << " with " << bind);
      CHECK(fast == slow);
      ++checked;
    }
  }
  CHECK(checked == 300 * static_cast<int>(cases.size()));
  CHECK(holds(e, "q_const"));
  // Golden answers of the quick modes.
  CHECK(solutions(e, "q_unify_s(X, 1), X = f(_, Z, _), var(Z)") != "");
  CHECK(solutions(e, "q_functor(T, g, 2), T = g(P, Q), P \\== Q") != "");
  CHECK(solutions(e, "q_functor(g(a, b), F, N)") == "{F=g;N=2;}");
  CHECK(solutions(e, "q_arg(2, g(a, b), A)") == "{A=b;}");
  CHECK(solutions(e, "q_arg(3, g(a, b), _)") == "");
  CHECK(solutions(e, "q_atomic(X)") == "");
  CHECK(solutions(e, "X = 2.5, q_number(X), q_atomic(X)") == "{X=2.5;}");
  CHECK(solutions(e, "q_integer(1152921504606846976)") == "{}");
  // Errors come from the builtin, with its name.
  CHECK(solutions(e, "q_arg(-1, f(a), _)").find("not_less_than_zero") != std::string::npos);
  CHECK(solutions(e, "q_functor(_, _, 1)").find("not sufficiently instantiated") !=
        std::string::npos);
}

TEST_CASE("fast paths: =/2 from a body binding when the trail is full is undone on backtracking") {
  Engine e;
  load(e, "set_a(X) :- X = a.\nset_f(X) :- arg(1, f(b), X).\n");
  CHECK(run(e, "length(L, 200000), (maplist(set_a, L), fail ; true), maplist(var, L)") == "true");
  CHECK(run(e, "length(L, 200000), (maplist(set_f, L), fail ; true), maplist(var, L)") == "true");
  CHECK(run(e, "length(L, 200000), maplist(set_a, L), last(L, a)") == "true");
}
