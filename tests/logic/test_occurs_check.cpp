// The occurs_check flag reaches head unification: a call unifies its arguments with a
// clause head as `=/2` unifies the goal with a renamed copy of the head, under each value of
// the flag (true: fail where a variable would be bound to a term containing it; error: raise
// error(occurs_check(Var, Term), _)). Random head/goal pairs against `=/2`, then the cases
// head unification takes different paths for: an argument's first occurrence, a second
// occurrence, a compound built for an unbound argument, nesting, later arguments, lists, and
// a head nested past the depth where unification of the rest is left to the general path.
#include <doctest/doctest.h>

#include <random>
#include <string>
#include <vector>

#include "onlooker/logic/engine.hpp"

#include "helpers.hpp"

using namespace onlooker::logic;
using namespace onlooker::logic::test;

namespace {

// A random term over the variables `vars`, the atom a, f/1, g/2 and lists, at most `depth`
// deep; variables are likely, so that many pairs unify and some only without the check.
std::string random_term(std::mt19937_64& rng, const std::vector<std::string>& vars, int depth) {
  int pick = static_cast<int>(rng() % (depth > 0 ? 7 : 4));
  switch (pick) {
    case 0:
    case 1:
    case 2:
      return vars[rng() % vars.size()];
    case 3:
      return "a";
    case 4:
      return "f(" + random_term(rng, vars, depth - 1) + ")";
    case 5:
      return "g(" + random_term(rng, vars, depth - 1) + ", " + random_term(rng, vars, depth - 1) +
             ")";
    default:
      return "[" + random_term(rng, vars, depth - 1) + "|" + random_term(rng, vars, depth - 1) +
             "]";
  }
}

std::string args_of(std::mt19937_64& rng, const std::vector<std::string>& vars, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += (i ? ", " : "") + random_term(rng, vars, 2);
  return out;
}

// The goal's answer as text: "false", the kind of error it raised, or its variables with
// numbered names (so that the texts of two runs compare).
std::string outcome(Engine& e, const std::string& goal, const std::string& flag) {
  std::string g = "set_prolog_flag(occurs_check, " + flag + "), catch((" + goal +
                  ", copy_term([A, B, C], Out), numbervars(Out, 0, _)), error(Err, _), "
                  "(Err = occurs_check(_, _) -> Out = occurs_check ; Out = Err))";
  return first(e, g, "Out");
}

// The name/arity of the E of the error(E, _) that `goal` raises ("none" when it raises
// nothing); the culprit of an occurs_check error is cyclic-free but has fresh variables.
std::string error_of(Engine& e, const std::string& goal) {
  return first(e,
               "catch((" + goal +
                   "), error(Err, _), true), "
                   "(var(Err) -> K = none ; functor(Err, N, Ar), K = N/Ar)",
               "K");
}

}  // namespace

TEST_CASE("occurs check: a call unifies with the head as =/2 does, random pairs") {
  std::mt19937_64 rng(20261221);
  const std::vector<std::string> head_vars = {"X", "Y", "Z"};
  const std::vector<std::string> goal_vars = {"A", "B", "C"};
  constexpr int kPairs = 600;
  std::string program;
  std::vector<std::string> heads, goals;
  for (int i = 0; i < kPairs; ++i) {
    int n = 1 + static_cast<int>(rng() % 3);
    heads.push_back("h" + std::to_string(i) + "(" + args_of(rng, head_vars, n) + ")");
    goals.push_back("h" + std::to_string(i) + "(" + args_of(rng, goal_vars, n) + ")");
    // Half the clauses have a body: the head is unified the same way either way.
    program += heads.back() + (i % 2 ? " :- true.\n" : ".\n");
  }
  Engine e;
  load(e, program);
  int refused = 0;  // pairs that unify only without the occurs check
  for (int i = 0; i < kPairs; ++i) {
    // The head's variables are the clause's own: =/2 gets a renamed copy of it.
    std::string head = "_H = (" + heads[i] + "), copy_term(_H, _R), " + goals[i] + " = _R";
    for (std::string flag : {"true", "error"}) {
      std::string via_eq = outcome(e, head, flag);
      std::string via_call = outcome(e, goals[i], flag);
      INFO("clause " << heads[i] << ", goal " << goals[i] << ", occurs_check=" << flag);
      CHECK(via_call == via_eq);
      if (flag == "true" && via_eq == "<fail>" &&
          run(e, "set_prolog_flag(occurs_check, false), " + goals[i]) == "true")
        ++refused;
    }
  }
  // A guard on the sample (deterministic for the seed): it must exercise the check, with at
  // least one pair in fifty that only the occurs check refuses.
  INFO("pairs refused by the occurs check alone: " << refused);
  CHECK(refused * 50 >= kPairs);
}

TEST_CASE("occurs check: head unification cases") {
  Engine e;
  load(e, R"(
    p(X, f(X)).
    twice(X, X).
    later(a, b, X, g(b, X)).
    nested(X, g(a, f(f(X)))).
    list(X, [a, b|X]).
    list_head([H|T], T).
    bound_first(f(X), X).
    inner(g(X, f(X)), X).
    built_first([g(Y)|Y], Y).
    body(X, f(X)) :- true.
  )");
  // Without the flag the cyclic answers are made, as SWI-Prolog makes them.
  CHECK(run(e, "p(A, A)") == "true");
  CHECK(run(e, "list_head(L, L)") == "true");
  const char* refused[] = {
      "p(A, A)",            // the output compound for an unbound argument
      "twice(A, f(A))",     // a second occurrence
      "twice(f(A), A)",     // the same, the other way round
      "later(a, b, A, A)",  // in a later argument
      "nested(A, A)",       // nested in the built compound
      "list(L, L)",         // through a list tail
      "list_head(L, L)",    // the list's tail met again in the second argument
      "bound_first(A, A)",  // a compound built first, its variable met second
      "inner(g(A, B), B)",  // inside a compound argument matched against the call's
      "inner(g(A, A), _)",  // the same, the cycle through the call's own compound
      "built_first(A, A)",  // a variable first met inside a compound built for A
      "body(A, A)",         // a clause with a body
      "p(A, B), A = B",     // =/2 after the call
  };
  for (const char* goal : refused) {
    INFO(goal);
    CHECK(run(e, std::string("set_prolog_flag(occurs_check, true), ") + goal) == "false");
    CHECK(error_of(e, std::string("set_prolog_flag(occurs_check, error), ") + goal) ==
          "occurs_check/2");
  }
  // What unifies without a cycle still does.
  CHECK(first(e, "set_prolog_flag(occurs_check, true), p(a, B)", "B") == "f(a)");
  CHECK(run(e, "set_prolog_flag(occurs_check, true), list(L, M), M = [a, b|T], T == L") == "true");
  CHECK(run(e, "set_prolog_flag(occurs_check, true), list_head(L, []), L = [H], var(H)") == "true");
  CHECK(run(e, "set_prolog_flag(occurs_check, true), twice(f(A), f(A))") == "true");
  CHECK(run(e, "set_prolog_flag(occurs_check, true), inner(g(A, B), C), C == A") == "true");
  // The error's culprit: the variable and the term that contains it.
  CHECK(run(e,
            "set_prolog_flag(occurs_check, error), "
            "catch(p(A, A), error(occurs_check(V, T), _), true), T == f(V)") == "true");
}

TEST_CASE("occurs check: =/2 and the flag's values") {
  Engine e;
  CHECK(first(e, "current_prolog_flag(occurs_check, V)", "V") == "false");
  CHECK(first(e, "set_prolog_flag(occurs_check, error), current_prolog_flag(occurs_check, V)",
              "V") == "error");
  CHECK(error_of(e, "X = f(X)") == "occurs_check/2");
  CHECK(error_of(e, "f(X, Y) = f(Y, g(X))") == "occurs_check/2");
  CHECK(run(e, "catch(X = f(X), error(occurs_check(V, T), _), true), T = f(W), V == W") == "true");
  // unify_with_occurs_check/2 fails whatever the flag.
  CHECK(run(e, "unify_with_occurs_check(X, f(X))") == "false");
  CHECK(run(e, "set_prolog_flag(occurs_check, true), X = f(X)") == "false");
  CHECK(iso_error(e, "set_prolog_flag(occurs_check, maybe)") ==
        "domain_error(flag_value,occurs_check+maybe)");
  CHECK(run(e, "set_prolog_flag(occurs_check, error), unify_with_occurs_check(X, f(X))") ==
        "false");
  CHECK(run(e, "set_prolog_flag(occurs_check, false), X = f(X)") == "true");
}

TEST_CASE("occurs check: the flag set by a directive holds in later queries") {
  Engine e;
  load(e, R"(
    :- set_prolog_flag(occurs_check, true).
    p(X, f(X)).
  )");
  CHECK(run(e, "p(A, A)") == "false");
  CHECK(run(e, "set_prolog_flag(occurs_check, false)") == "true");
  CHECK(run(e, "p(A, A)") == "true");
}

TEST_CASE("occurs check: a head nested deeper than head unification recurses") {
  // Past its recursion budget head unification builds the rest of the head and unifies it
  // with the general unification: the flag must hold there too.
  constexpr int kDepth = 400;
  std::string head = "X", goal = "f(A)";
  for (int i = 0; i < kDepth; ++i) {
    head = "g(" + head + ", z)";
    goal = "g(" + goal + ", z)";
  }
  Engine e;
  load(e, "deep(X, " + head + ").\n");
  CHECK(run(e, "deep(A, " + goal + ")") == "true");
  CHECK(run(e, "set_prolog_flag(occurs_check, true), deep(A, " + goal + ")") == "false");
  CHECK(error_of(e, "set_prolog_flag(occurs_check, error), deep(A, " + goal + ")") ==
        "occurs_check/2");
  CHECK(run(e, "set_prolog_flag(occurs_check, true), deep(B, " + goal + ")") == "true");
}

TEST_CASE("occurs check: clause/2, retract/1 and arg/3 unify as =/2 does, random pairs") {
  // The stored clause q(H) (H: three arguments over X, Y, Z, renamed apart from the goal's
  // A, B, C), the goal's arguments G: clause(q(G), true) and retract(q(G)) must give what
  // q(G) = q(H) gives with H's variables fresh, and arg(1, f(T), U) what T = U gives, under
  // each value.
  std::mt19937_64 rng(20261221);
  const std::vector<std::string> clause_vars = {"X", "Y", "Z"}, goal_vars = {"A", "B", "C"};
  Engine e;
  load(e, ":- dynamic(q/3).");
  int clause_differ = 0, arg_differ = 0;  // pairs whose outcome depends on the flag
  for (int i = 0; i < 150; ++i) {
    const std::string h = args_of(rng, clause_vars, 3), g = args_of(rng, goal_vars, 3);
    const std::string t = random_term(rng, goal_vars, 2), u = random_term(rng, goal_vars, 2);
    CAPTURE(h);
    CAPTURE(g);
    CAPTURE(t);
    CAPTURE(u);
    std::string plain, plain_arg;
    for (const char* flag : {"false", "true", "error"}) {
      CAPTURE(flag);
      const std::string store = "retractall(q(_, _, _)), assertz(q(" + h + ")), ";
      const std::string want = outcome(e, store + "q(" + g + ") = q(" + h + ")", flag);
      CHECK(outcome(e, store + "clause(q(" + g + "), true)", flag) == want);
      CHECK(outcome(e, store + "retract(q(" + g + "))", flag) == want);
      const std::string want_arg = outcome(e, t + " = " + u, flag);
      CHECK(outcome(e, "arg(1, f(" + t + "), " + u + ")", flag) == want_arg);
      if (std::string(flag) == "false") {
        plain = want;
        plain_arg = want_arg;
      } else {
        clause_differ += want != plain;
        arg_differ += want_arg != plain_arg;
      }
    }
  }
  // The pairs exercise the check, not only plain unification.
  CHECK(clause_differ > 10);
  CHECK(arg_differ > 10);
}

TEST_CASE("occurs check: clause/2, retract/1, retractall/1 and arg/3 cases") {
  Engine e;
  load(e, ":- dynamic(p/2).");
  const std::string store = "retractall(p(_, _)), assertz(p(X, f(X))), ";
  // A head that only unifies by binding a variable to a term containing it.
  CHECK(run(e, "set_prolog_flag(occurs_check, true), " + store + "clause(p(A, A), true)") ==
        "false");
  CHECK(run(e, "set_prolog_flag(occurs_check, false), " + store + "clause(p(A, A), true)") ==
        "true");
  CHECK(error_of(e, "set_prolog_flag(occurs_check, error), " + store + "clause(p(A, A), _)") ==
        "occurs_check/2");
  CHECK(run(e, "set_prolog_flag(occurs_check, true), " + store + "retract(p(A, A))") == "false");
  CHECK(run(e, "set_prolog_flag(occurs_check, true), " + store + "\\+ retract(p(A, A)), p(_, _)") ==
        "true");
  CHECK(error_of(e, "set_prolog_flag(occurs_check, error), " + store + "retract(p(A, A))") ==
        "occurs_check/2");
  // retractall/1 removes only what unifies under the flag.
  CHECK(run(e, "set_prolog_flag(occurs_check, true), " + store + "retractall(p(A, A)), p(_, _)") ==
        "true");
  CHECK(run(e, "set_prolog_flag(occurs_check, false), " + store +
                   "retractall(p(A, A)), \\+ p(_, _)") == "true");
  // Head and body together: the body's binding makes the head's check fail.
  load(e, ":- dynamic(r/1).");
  CHECK(run(e,
            "set_prolog_flag(occurs_check, true), retractall(r(_)), assertz((r(X) :- s(X))), "
            "clause(r(A), s(f(A)))") == "false");
  // arg/3.
  CHECK(run(e, "set_prolog_flag(occurs_check, true), arg(1, f(A), g(A))") == "false");
  CHECK(run(e, "set_prolog_flag(occurs_check, false), arg(1, f(A), g(A))") == "true");
  CHECK(error_of(e, "set_prolog_flag(occurs_check, error), arg(1, f(A), g(A))") ==
        "occurs_check/2");
  CHECK(run(e, "set_prolog_flag(occurs_check, true), arg(2, g(a, B), f(C)), B == f(C)") == "true");
}
