// Unification, the standard order and sorting. Two compounds are unified with their argument
// pairs of variables, bound-variable chains and constants settled in one loop and their
// compound argument pairs handed to the general (cycle-safe) walk:
// - random pairs of compounds of arity 1 to 6 (constants of every kind, variables bound to
//   one another before the unification, nested compounds and lists anywhere) give the same
//   answer as a unifier written in Prolog from var/1, ==/2, functor/3 and arg/3;
// - under occurs_check=true, =/2 on the same pairs answers as unify_with_occurs_check/2
//   (the general walk with the check), and under error it raises where that fails; the
//   check reaches compound arguments in the first, a middle and the last position;
// - rational trees met in the first, a middle or the last argument end;
// - a binding made when the trail is full is undone on backtracking;
// - compare/3, ==/2, @</2 and msort/2 on random pairs order as a comparison written in
//   Prolog (compare/3 only on arguments that are not both compounds);
// - msort/2, sort/2 and keysort/2 on random lists of 0 to 40 elements give a stable
//   insertion sort's answer.
#include <doctest/doctest.h>

#include <random>
#include <string>
#include <vector>

#include "onlooker/logic/engine.hpp"

#include "helpers.hpp"

using namespace onlooker::logic;
using namespace onlooker::logic::test;

namespace {

// u/2 binds only unbound variables (=/2 on a variable is not the path under test) and
// compares constants with ==/2. It throws `cyclic` instead of building a rational tree, on
// which its walk would not end: such pairs are left out of the comparison.
const char* kReference = R"(
  u(X, Y) :- X == Y, !.
  u(X, Y) :- var(X), !, bind(X, Y).
  u(X, Y) :- var(Y), !, bind(Y, X).
  u(X, Y) :- atomic(X), !, X == Y.
  u(X, Y) :- compound(Y), functor(X, F, N), functor(Y, F, N), u_args(1, N, X, Y).
  u_args(I, N, _, _) :- I > N, !.
  u_args(I, N, X, Y) :- arg(I, X, A), arg(I, Y, B), u(A, B), I1 is I + 1, u_args(I1, N, X, Y).
  bind(V, T) :- V = T, (acyclic_term(V) -> true ; throw(cyclic)).
)";

// One argument: a variable of `vars` (likely), a constant of each kind, or a nested term.
std::string random_arg(std::mt19937_64& rng, const std::vector<std::string>& vars, int depth) {
  static const std::vector<std::string> constants = {
      "a", "b", "1", "2", "1.5", "-0.0", "9223372036854775807", "[]", "'A b'"};
  int pick = static_cast<int>(rng() % (depth > 0 ? 10 : 7));
  if (pick < 5) return vars[rng() % vars.size()];
  if (pick < 7) return constants[rng() % constants.size()];
  if (pick == 7) return "f(" + random_arg(rng, vars, depth - 1) + ")";
  if (pick == 8)
    return "g(" + random_arg(rng, vars, depth - 1) + ", " + random_arg(rng, vars, depth - 1) + ")";
  return "[" + random_arg(rng, vars, depth - 1) + "|" + random_arg(rng, vars, depth - 1) + "]";
}

std::string random_compound(std::mt19937_64& rng, const std::vector<std::string>& vars, int arity) {
  std::string out = "h(";
  for (int i = 0; i < arity; ++i) out += (i ? ", " : "") + random_arg(rng, vars, 2);
  return out + ")";
}

// The variables renamed with a suffix, so that one text gives two independent copies
// (variables are single capitals here; quoted atoms are kept as they are).
std::string renamed(const std::string& text, const std::string& suffix) {
  std::string out;
  bool quoted = false;
  for (char c : text) {
    out.push_back(c);
    if (c == '\'') quoted = !quoted;
    if (!quoted && c >= 'A' && c <= 'Z') out.append(suffix);
  }
  return out;
}

struct Pair {
  std::string pre;  // bindings between the variables made before the unification
  std::string left, right;
};

Pair random_pair(std::mt19937_64& rng, const std::vector<std::string>& vars) {
  Pair p;
  int arity = 1 + static_cast<int>(rng() % 6);
  p.left = random_compound(rng, vars, arity);
  // Mostly the same name and arity, so that the arguments are reached.
  p.right = random_compound(rng, vars, rng() % 8 == 0 ? 1 + static_cast<int>(rng() % 6) : arity);
  // Chains of bound variables: V1 = V2, and some ending in a constant.
  int links = static_cast<int>(rng() % 4);
  for (int i = 0; i < links; ++i) {
    std::string a = vars[rng() % vars.size()], b = vars[rng() % vars.size()];
    p.pre += a + " = " + (rng() % 4 == 0 ? std::string("a") : b) + ", ";
  }
  return p;
}

}  // namespace

TEST_CASE("unify: two compounds unify as a unifier written in Prolog, random pairs") {
  std::mt19937_64 rng(20261222);
  const std::vector<std::string> vars = {"A", "B", "C", "D", "E", "F"};
  Engine e;
  load(e, kReference);
  constexpr int kPairs = 1500;
  int compared = 0, unified = 0;
  for (int i = 0; i < kPairs; ++i) {
    Pair p = random_pair(rng, vars);
    // Two copies of the pair: X-suffixed variables for =/2, Y-suffixed for u/2.
    std::string goal =
        "(" + renamed(p.pre, "x") + renamed(p.pre, "y") +
        "true -> true ; K = pre), (nonvar(K) -> true ; "
        "(Lx = " +
        renamed(p.left, "x") + ", Rx = " + renamed(p.right, "x") +
        ", Ly = " + renamed(p.left, "y") + ", Ry = " + renamed(p.right, "y") +
        ", (Lx = Rx -> R1 = yes(Lx) ; R1 = no), "
        "catch((u(Ly, Ry) -> R2 = yes(Ly) ; R2 = no), cyclic, R2 = skip), "
        "(R2 == skip -> K = skip ; R1 =@= R2 -> K = same(R1) ; K = differ(R1, R2))))";
    std::string k = first(e, goal, "K");
    INFO("pair " << p.pre << p.left << " = " << p.right << ": " << k);
    CHECK((k == "pre" || k == "skip" || k.rfind("same(", 0) == 0));
    if (k.rfind("same(", 0) == 0) {
      ++compared;
      if (k != "same(no)") ++unified;
    }
  }
  // Guards on the sample (deterministic for the seed): most pairs are compared, and both
  // answers are frequent.
  INFO("compared " << compared << ", unified " << unified);
  CHECK(compared * 2 >= kPairs);
  CHECK(unified * 5 >= compared);
  CHECK((compared - unified) * 5 >= compared);
}

TEST_CASE(
    "unify: under the occurs_check flag, =/2 on compounds answers as "
    "unify_with_occurs_check/2") {
  std::mt19937_64 rng(20261223);
  const std::vector<std::string> vars = {"A", "B", "C"};
  Engine e;
  int refused = 0;
  constexpr int kPairs = 1000;
  for (int i = 0; i < kPairs; ++i) {
    Pair p = random_pair(rng, vars);
    std::string pre = renamed(p.pre, "x") + renamed(p.pre, "y");
    std::string terms = "Lx = " + renamed(p.left, "x") + ", Rx = " + renamed(p.right, "x") +
                        ", Ly = " + renamed(p.left, "y") + ", Ry = " + renamed(p.right, "y") + ", ";
    std::string goal = "(" + pre + "true -> true ; K = pre), (nonvar(K) -> true ; " + terms +
                       "(unify_with_occurs_check(Ly, Ry) -> R2 = yes(Ly) ; R2 = no), "
                       "set_prolog_flag(occurs_check, true), (Lx = Rx -> R1 = yes(Lx) ; R1 = no), "
                       "set_prolog_flag(occurs_check, false), "
                       "(R1 =@= R2 -> K = same(R1) ; K = differ(R1, R2)))";
    std::string k = first(e, goal, "K");
    INFO("pair " << p.pre << p.left << " = " << p.right << ": " << k);
    CHECK((k == "pre" || k.rfind("same(", 0) == 0));
    if (k != "same(no)") continue;
    // Refused: by the check alone when the plain unification succeeds; then the error
    // value raises occurs_check(_, _).
    std::string plain = "(" + renamed(p.pre, "x") + "true), " + renamed(p.left, "x") + " = " +
                        renamed(p.right, "x");
    if (run(e, plain) != "true") continue;
    ++refused;
    std::string err = first(e,
                            "set_prolog_flag(occurs_check, error), catch((" + plain +
                                "), error(Err, _), true), set_prolog_flag(occurs_check, false), "
                                "(var(Err) -> K = none ; functor(Err, N, Ar), K = N/Ar)",
                            "K");
    CHECK(err == "occurs_check/2");
  }
  INFO("pairs refused by the occurs check alone: " << refused);
  CHECK(refused * 50 >= kPairs);
}

TEST_CASE("unify: rational trees in any argument of two compounds end") {
  Engine e;
  // The cycle in the first, a middle and the last argument; equal and different.
  CHECK(run(e, "X = f(X, a, b), Y = f(Y, a, b), X = Y") == "true");
  CHECK(run(e, "X = f(X, a, b), Y = f(Y, a, c), X = Y") == "false");
  CHECK(run(e, "X = f(a, X, b), Y = f(a, Y, b), X = Y") == "true");
  CHECK(run(e, "X = f(a, X, b), Y = f(a, Y, c), X = Y") == "false");
  CHECK(run(e, "X = [a|X], Y = [a, a|Y], X = Y") == "true");
  CHECK(run(e, "X = [a|X], Y = [a, b|Y], X = Y") == "false");
  // Two cycles through different arguments, and a variable bound on the way.
  CHECK(run(e, "X = g(X, Y, V), Y = g(Y, X, 1), X = Y") == "true");
  CHECK(first(e, "X = g(h(X), W, 2), Y = g(h(Y), 1, Z), X = Y, T = W-Z", "T") == "1-2");
  // The occurs check on a cyclic term: the variable is found or the walk ends.
  CHECK(run(e, "X = f(X, A), unify_with_occurs_check(f(X, A), f(X, g(A)))") == "false");
  // (The flag is set after the cycle is made: =/2 would refuse to make it. The flag is the
  // program's: it holds in later queries.)
  CHECK(run(e,
            "set_prolog_flag(occurs_check, false), X = f(X, A), set_prolog_flag(occurs_check, "
            "true), f(X, A) = f(X, g(A))") == "false");
  CHECK(run(e,
            "set_prolog_flag(occurs_check, false), X = f(X, A), set_prolog_flag(occurs_check, "
            "true), f(X, A) = f(X, g(B))") == "true");
  CHECK(run(e,
            "set_prolog_flag(occurs_check, false), X = f(X, A), set_prolog_flag(occurs_check, "
            "true), f(A, a) = f(g(X), a)") == "false");  // A is in X
  CHECK(run(e,
            "set_prolog_flag(occurs_check, false), X = f(X, A), set_prolog_flag(occurs_check, "
            "true), f(B, a) = f(g(X), a)") == "true");
  CHECK(iso_error(e,
                  "set_prolog_flag(occurs_check, false), X = f(X, A), "
                  "set_prolog_flag(occurs_check, error), f(a, A) = f(a, g(A))")
            .rfind("occurs_check(", 0) == 0);
  run(e, "set_prolog_flag(occurs_check, false)");
}

// The standard order of two compounds from their arity, name and arguments left to right,
// with compare/3 only on the arguments that are not both compounds.
const char* kOrderReference = R"(
  ord(O, X, Y) :- compound(X), compound(Y), !,
      functor(X, F, N), functor(Y, G, M),
      ( N < M -> O = (<) ; N > M -> O = (>) ; compare(O0, F, G), O0 \== (=) -> O = O0
      ; ord_args(1, N, X, Y, O) ).
  ord(O, X, Y) :- compare(O, X, Y).
  ord_args(I, N, _, _, O) :- I > N, !, O = (=).
  ord_args(I, N, X, Y, O) :- arg(I, X, A), arg(I, Y, B), ord(O0, A, B),
      ( O0 == (=) -> I1 is I + 1, ord_args(I1, N, X, Y, O) ; O = O0 ).
  truth(G, T) :- ( call(G) -> T = t ; T = f ).
)";

TEST_CASE("compare: two compounds order as a comparison written in Prolog, random pairs") {
  std::mt19937_64 rng(20261224);
  const std::vector<std::string> vars = {"A", "B", "C"};
  Engine e;
  load(e, kOrderReference);
  constexpr int kPairs = 1500;
  int less = 0, equal = 0, greater = 0;
  for (int i = 0; i < kPairs; ++i) {
    Pair p = random_pair(rng, vars);
    // Mostly equal prefixes, so that the walk goes past the first arguments.
    std::string right = rng() % 2 ? p.left : p.right;
    if (right == p.left && rng() % 2) {
      size_t cut = right.rfind(')');
      right = right.substr(0, cut) + (right[cut - 1] == '(' ? "" : ", ") + "z)";
    }
    // ==/2, @</2 and msort/2 must agree with compare/3.
    std::string goal = "(" + p.pre + "true), L = " + p.left + ", R = " + right +
                       ", compare(O1, L, R), ord(O2, L, R), msort([R, L], S), "
                       "truth(L == R, E1), truth(O1 == (=), E2), "
                       "truth(L @< R, L1), truth(O1 == (<), L2), "
                       "( O1 \\== O2 -> K = differ(O1, O2) ; E1 \\== E2 -> K = eq"
                       " ; L1 \\== L2 -> K = lt ; O1 == (>), S \\== [R, L] -> K = msort"
                       " ; O1 \\== (>), S \\== [L, R] -> K = msort ; K = O1 )";
    std::string k = first(e, goal, "K");
    INFO("pair " << p.pre << p.left << " vs " << right << ": " << k);
    CHECK((k == "<" || k == "=" || k == ">"));
    less += k == "<";
    equal += k == "=";
    greater += k == ">";
  }
  INFO("less " << less << ", equal " << equal << ", greater " << greater);
  CHECK(less * 10 >= kPairs);
  CHECK(equal * 10 >= kPairs);
  CHECK(greater * 10 >= kPairs);
}

TEST_CASE("unify: a binding made when the trail is full is undone on backtracking") {
  // 200,000 bindings of variables older than the choicepoint: the trail grows many times,
  // each time inside the unification that binds (=/2 called through maplist/2).
  Engine e;
  CHECK(run(e, "length(L, 200000), (maplist(=(a), L), fail ; true), maplist(var, L)") == "true");
  CHECK(run(e,
            "length(L, 200000), length(M, 200000), (maplist(=, L, M), fail ; true), "
            "maplist(var, L), maplist(var, M), term_variables(L-M, Vs), length(Vs, 400000)") ==
        "true");
}

// Sorting by the standard order, written with compare/3 on the keys: a stable insertion
// sort, and sort/2 as msort/2 without adjacent duplicates.
const char* kSortReference = R"(
  ref_msort(L, S) :- ins_sort(L, id, S).
  ref_keysort(L, S) :- ins_sort(L, key, S).
  ref_sort(L, S) :- ref_msort(L, S0), dedup(S0, S).
  ins_sort([], _, []).
  ins_sort([X|Xs], K, S) :- ins_sort(Xs, K, S0), ins(X, K, S0, S).
  ins(X, _, [], [X]).
  ins(X, K, [Y|Ys], S) :- key(K, X, Kx), key(K, Y, Ky), compare(O, Kx, Ky),
      ( O == (>) -> S = [Y|S1], ins(X, K, Ys, S1) ; S = [X, Y|Ys] ).
  key(id, X, X).
  key(key, K-_, K).
  dedup([], []).
  dedup([X], [X]) :- !.
  dedup([X, Y|T], S) :- ( X == Y -> dedup([Y|T], S) ; S = [X|S1], dedup([Y|T], S1) ).
)";

TEST_CASE("sort: msort/2, sort/2 and keysort/2 order as an insertion sort written in Prolog") {
  // Lists of 0 to 40 elements (both sides of the insertion sort's bound of 16), with
  // duplicates, variables, numbers that compare equal by value, and pairs with equal keys
  // (keysort/2 keeps their order).
  std::mt19937_64 rng(20261226);
  static const std::vector<std::string> elements = {
      "a", "b", "1", "2", "1.0", "f(A)", "f(B)", "g(1, a)", "A", "B", "[]", "\"s\"", "-1"};
  Engine e;
  load(e, kSortReference);
  for (int i = 0; i < 300; ++i) {
    size_t n = rng() % 41;
    std::string list, pairs;
    for (size_t k = 0; k < n; ++k) {
      std::string el = elements[rng() % elements.size()];
      list += (k ? ", " : "") + el;
      pairs += (k ? ", " : "") + elements[rng() % 5] + "-" + std::to_string(k);
    }
    std::string goal = "L = [" + list + "], P = [" + pairs +
                       "], msort(L, M1), ref_msort(L, M2), sort(L, S1), ref_sort(L, S2), "
                       "keysort(P, K1), ref_keysort(P, K2), "
                       "( M1 \\== M2 -> R = msort ; S1 \\== S2 -> R = sort"
                       " ; K1 \\== K2 -> R = keysort ; R = ok )";
    INFO("list [" << list << "], pairs [" << pairs << "]");
    CHECK(first(e, goal, "R") == "ok");
  }
}

TEST_CASE("unify: the occurs check reaches compound arguments at every position") {
  Engine e;
  // A variable made equal to another in an earlier argument, then met inside a compound
  // argument of the other side: first, middle and last position, and in a list's tail.
  const std::vector<std::string> refused = {
      "f(A, g(A)) = f(B, g(h(B)))",       "f(g(A), A) = f(g(h(B)), B)",
      "f(A, g(A), c) = f(B, g(h(B)), c)", "[A|g(A)] = [B|g(h(B))]",
      "f(A, [A]) = f(B, [h(B)])",         "f(A, A) = f(B, h(B))",
  };
  for (const std::string& goal : refused) {
    INFO(goal);
    CHECK(run(e, "set_prolog_flag(occurs_check, false), " + goal) == "true");
    CHECK(run(e, "set_prolog_flag(occurs_check, true), " + goal) == "false");
    CHECK(iso_error(e, "set_prolog_flag(occurs_check, error), " + goal).rfind("occurs_check(", 0) ==
          0);
  }
  CHECK(run(e, "set_prolog_flag(occurs_check, true), f(A, g(A)) = f(B, g(h(C)))") == "true");
  run(e, "set_prolog_flag(occurs_check, false)");
}
