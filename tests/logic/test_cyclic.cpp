// Never a crash, never a hang: cyclic terms (rational trees) and very deep terms through
// every builtin and engine walk — unification, comparison, copying, findall, assert,
// arithmetic, type tests, lists, sorting, writing — and the limits stopping long builtins.
#include <doctest/doctest.h>

#include <sstream>
#include <string>

#include "onlooker/logic/engine.hpp"
#include "onlooker/logic/writer.hpp"

#include "helpers.hpp"

using namespace onlooker::logic;
using namespace onlooker::logic::test;

namespace {

// F(A) for an error(F(A, ...), _) the goal raises, whatever the culprit (it may be cyclic).
std::string error_kind(Engine& e, const std::string& goal) {
  return first(e, "catch((" + goal + "), error(Err, _), true), nonvar(Err), Err =.. [F, A|_], K =.. [F, A]",
               "K");
}

Limits small_limits() {
  Limits l;
  l.inferences = 2'000'000;
  l.seconds = 20;  // only a backstop: the cases below end by themselves or by inferences
  return l;
}

}  // namespace

TEST_CASE("cyclic: unification, == and compare/3 terminate on rational trees") {
  Engine e;
  CHECK(run(e, "X = f(X), Y = f(Y), X = Y") == "true");
  CHECK(run(e, "X = f(X), Y = f(f(Y)), X = Y") == "true");
  CHECK(run(e, "X = f(X), Y = f(Y), X == Y") == "true");
  CHECK(run(e, "X = f(X), Y = f(f(Y)), X == Y") == "true");
  CHECK(run(e, "X = f(X, a), Y = f(Y, b), X = Y") == "false");
  CHECK(run(e, "X = f(X, a), Y = f(Y, b), X \\== Y") == "true");
  CHECK(first(e, "X = f(X, a), Y = f(Y, b), compare(O, X, Y)", "O") == "<");
  CHECK(first(e, "X = f(X, b), Y = f(Y, a), compare(O, X, Y)", "O") == ">");
  CHECK(first(e, "X = [a|X], Y = [a, a|Y], compare(O, X, Y)", "O") == "=");
  CHECK(run(e, "X = f(X), X @< g") == "false");
  CHECK(run(e, "X = f(X), Y = f(Y), X =@= Y") == "true");
  CHECK(run(e, "X = f(X, _), Y = f(Y, _), X =@= Y") == "true");
  CHECK(run(e, "X = f(X), unify_with_occurs_check(X, f(X))") == "true");
  CHECK(run(e, "X = f(X), Y = f(Z), unify_with_occurs_check(X, Y), Z == X") == "true");
  CHECK(run(e, "unify_with_occurs_check(X, f(X))") == "false");
  CHECK(run(e, "X = f(X), X \\= f(f(X))") == "false");
  // A cyclic term with unbound variables inside binds them.
  CHECK(first(e, "X = g(X, A), Y = g(Y, 1), X = Y", "A") == "1");
}

TEST_CASE("cyclic: type tests and term inspection terminate") {
  Engine e;
  CHECK(run(e, "X = [a|X], ground(X)") == "true");
  CHECK(run(e, "X = [A|X], ground(X)") == "false");
  CHECK(run(e, "X = f(X), acyclic_term(X)") == "false");
  CHECK(run(e, "X = f(Y), acyclic_term(X)") == "true");
  CHECK(run(e, "X = f(X), cyclic_term(X)") == "true");
  CHECK(run(e, "X = g(A, B), Y = h(X, X, X), acyclic_term(Y)") == "true");
  CHECK(first(e, "X = [a, Z, b|X], term_variables(X, Vs), length(Vs, N)", "N") == "1");
  CHECK(first(e, "X = f(X, A, g(B, A)), term_variables(X, Vs), Vs = [P, Q], P == A, Q == B, N = ok",
              "N") == "ok");
  CHECK(first(e, "X = f(X), functor(X, N, A), T = N/A", "T") == "f/1");
  CHECK(first(e, "X = f(X), numbervars(X, 0, E)", "E") == "0");
}

TEST_CASE("cyclic: lists raise type_error(list, _) where SWI-Prolog does") {
  Engine e;
  CHECK(error_kind(e, "X = [a|X], length(X, N)") == "type_error(list)");
  CHECK(error_kind(e, "X = [a|X], length(X, 3)") == "type_error(list)");
  CHECK(error_kind(e, "X = [a, b|X], msort(X, _)") == "type_error(list)");
  CHECK(error_kind(e, "X = [a|X], sort(X, _)") == "type_error(list)");
  CHECK(error_kind(e, "X = [a-1|X], keysort(X, _)") == "type_error(list)");
  CHECK(error_kind(e, "X = [0'a|X], atom_codes(_, X)") == "type_error(list)");
  CHECK(error_kind(e, "X = [a|X], atomic_list_concat(X, _)") == "type_error(list)");
  CHECK(run(e, "X = [a|X], is_list(X)") == "false");
  CHECK(run(e, "X = [a|X], findall(x, true, X)") != "true");
}

TEST_CASE("cyclic: copy_term, findall and throw keep the cycles") {
  Engine e;
  CHECK(run(e, "X = f(X), copy_term(X, Y), Y = f(Z), Z == Y") == "true");
  CHECK(run(e, "X = f(X, A), copy_term(X, Y), Y = f(Z, B), Z == Y, var(B), B \\== A") == "true");
  CHECK(run(e, "X = f(X), findall(X, true, [Y]), Y = f(Z), Z == Y") == "true");
  CHECK(run(e, "X = [1, 2|X], findall(X-N, member(N, [1, 2]), L), L = [A-1, B-2], A == B") ==
        "true");
  CHECK(run(e, "X = f(X), catch(throw(X), B, true), B = f(C), C == B") == "true");
  CHECK(first(e, "X = f(X), setof(X, true, L), length(L, N)", "N") == "1");
  // Shared (not cyclic) subterms stay shared and equal after a copy.
  CHECK(run(e, "A = g(1, 2), T = f(A, A, A), copy_term(T, C), C == T") == "true");
}

TEST_CASE("cyclic: assert of a cyclic term raises representation_error(cyclic_term)") {
  Engine e;
  load(e, ":- dynamic(p/1).\n");
  CHECK(iso_error(e, "X = f(X), assertz(p(X))") == "representation_error(cyclic_term)");
  CHECK(iso_error(e, "X = f(X), asserta(p(X))") == "representation_error(cyclic_term)");
  CHECK(iso_error(e, "B = (true, B), assertz((p(1) :- B))") == "representation_error(cyclic_term)");
  CHECK(run(e, "p(_)") == "false");
}

TEST_CASE("cyclic: a cycle at any depth is found (acyclic_term/1, assertz/1)") {
  // Terms whose arguments and their arguments hold no compound are acyclic without a walk;
  // a cycle through the first, second or a deeper level of arguments is still found.
  Engine e;
  load(e, ":- dynamic(p/1).\n");
  CHECK(run(e, "acyclic_term(f(g(A, b), c, h(1)))") == "true");
  CHECK(run(e, "X = f(a, X), acyclic_term(X)") == "false");
  CHECK(run(e, "X = g(h(X)), acyclic_term(X)") == "false");
  CHECK(run(e, "X = g(b, h(c, k(X))), acyclic_term(X)") == "false");
  CHECK(run(e, "X = g(h(k(X))), acyclic_term(f(X))") == "false");
  CHECK(iso_error(e, "X = g(h(X)), assertz(p(X))") == "representation_error(cyclic_term)");
  CHECK(iso_error(e, "X = g(h(k(X))), assertz(p(f(X)))") == "representation_error(cyclic_term)");
  CHECK(run(e, "assertz(p(f(g(A, b)))), p(f(g(x, B))), B == b") == "true");
}

TEST_CASE("cyclic: arithmetic on a cyclic expression raises; ** of integers as SWI-Prolog") {
  Engine e;
  CHECK(error_kind(e, "X = X + 1, Y is X") == "type_error(expression)");
  CHECK(error_kind(e, "X = 1 - X, X > 0") == "type_error(expression)");
  CHECK(first(e, "X is 2 ** -1", "X") == "0.5");
  CHECK(first(e, "X is -2 ** -1", "X") == "-0.5");
  CHECK(first(e, "X is 2 ** 3", "X") == "8");
  CHECK(first(e, "X is 1 ** -5", "X") == "1");
  CHECK(first(e, "X is -1 ** -3", "X") == "-1");
  CHECK(iso_error(e, "X is 0 ** -1") == "evaluation_error(zero_divisor)");
  CHECK(error_kind(e, "X is 2 ^ -1") == "type_error(float)");  // ^ stays ISO
  CHECK(first(e, "X is 2 ^ 10", "X") == "1024");
}

TEST_CASE("cyclic: write, print and format show SWI-Prolog's @(Term, Substitutions)") {
  Engine e;
  CHECK(first(e, "X = f(X), format(atom(A), \"~w\", [X])", "A") == "'@(_S1,[_S1=f(_S1)])'");
  CHECK(first(e, "X = [a|X], format(atom(A), \"~p\", [X])", "A") ==
        "'@(_S1,[_S1=[a|_S1]])'");
  CHECK(first(e, "X = f(X), format(atom(A), \"~q\", [g(X, X)])", "A") ==
        "'@(g(_S1,_S1),[_S1=f(_S1)])'");
  CHECK(first(e, "X = f(X), format(atom(A), \"~w ~q ~p\", [X, X, X])", "A") ==
        "'@(_S1,[_S1=f(_S1)]) @(_S1,[_S1=f(_S1)]) @(_S1,[_S1=f(_S1)])'");
  CHECK(first(e, "X = f(X), term_to_atom(X, A)", "A") == "'@(_S1,[_S1=f(_S1)])'");
  // An answer binding through the API is a finite term too.
  CHECK(first(e, "X = f(X)", "X") == "@(_S1,[_S1=f(_S1)])");
  // An uncaught error with a cyclic culprit has a text.
  CHECK(run(e, "X = X + 1, Y is X").rfind("<error: ", 0) == 0);
}

TEST_CASE("cyclic: the hanging and crashing probes end") {
  Engine e;
  load(e, "sum_expr(0, 0) :- !.\nsum_expr(N, E+N) :- N1 is N-1, sum_expr(N1, E).\n");
  CHECK(first(e, "sum_expr(60000, E), V is E", "V", small_limits()) == "1800030000");
  CHECK(first(e, "sum_expr(60000, E), F = E, E == F, compare(O, E, F)", "O", small_limits()) == "=");
  // A control structure that contains itself: checked in finite time, runs until a limit.
  Limits l;
  l.inferences = 100'000;
  Query q = e.query("G = (true, G), call(G)", l);
  CHECK_FALSE(q.next());
  CHECK(q.resource_exceeded() == "inferences");
  // A Prolog loop over a cyclic list stops at the limit.
  Query q2 = e.query("X = [1|X], sum_list(X, S)", l);
  CHECK_FALSE(q2.next());
  CHECK(q2.resource_exceeded() == "inferences");
}

TEST_CASE("deep: a million-deep term through every walk") {
  Engine e;
  load(e, R"(
    deep(0, T, T) :- !.
    deep(N, A, T) :- N1 is N - 1, deep(N1, f(A), T).
    left(0, T, T) :- !.
    left(N, A, T) :- N1 is N - 1, left(N1, A + 1, T).
    conj(0, true) :- !.
    conj(N, (true, B)) :- N1 is N - 1, conj(N1, B).
    lconj(0, true) :- !.
    lconj(N, (B, true)) :- N1 is N - 1, lconj(N1, B).
    :- dynamic(stored/1).
    :- dynamic(q/0).
    :- dynamic(q2/0).
    :- dynamic(q3/0).
  )");
  Limits l;
  l.inferences = 20'000'000;
  l.seconds = 60;
  CHECK(first(e, "left(1000000, 0, T), X is T", "X", l) == "1000000");
  CHECK(first(e, "left(1000000, 0, T), X is T - T + 1", "X", l) == "1");
  CHECK(run(e, "deep(1000000, a, T), deep(1000000, a, U), T == U, T = U, compare(=, T, U)", l) ==
        "true");
  CHECK(run(e, "deep(1000000, a, T), copy_term(T, C), C == T, T =@= C", l) == "true");
  CHECK(run(e, "deep(1000000, _, T), copy_term(T, C), C \\== T, T =@= C", l) == "true");
  CHECK(run(e, "deep(1000000, a, T), ground(T), acyclic_term(T)", l) == "true");
  CHECK(first(e, "deep(1000000, V, T), term_variables(T, Vs), length(Vs, N)", "N", l) == "1");
  CHECK(run(e, "deep(1000000, a, T), findall(T, true, [C]), C == T", l) == "true");
  CHECK(run(e, "deep(1000000, a, T), assertz(stored(T)), stored(S), S == T", l) == "true");
  CHECK(run(e, "left(1000000, 0, T), assertz(stored(T)), stored(S), S == T", l) == "true");
  CHECK(first(e, "deep(1000000, a, T), format(atom(A), \"~w\", [T]), atom_length(A, N)", "N",
              l) == "3000001");
  CHECK(first(e, "left(200000, 0, T), format(atom(A), \"~w\", [T]), atom_length(A, N)", "N",
              l) == "400001");
  CHECK(run(e, "deep(1000000, a, T), catch(throw(T), B, true), B == T", l) == "true");
  // Bodies a million goals deep, nested either way, are asserted and run.
  CHECK(run(e, "conj(1000000, B), assertz((q :- B)), q", l) == "true");
  CHECK(run(e, "lconj(1000000, B), assertz((q2 :- B)), q2", l) == "true");
  CHECK(iso_error(e, "lconj(1000, B), assertz((q3 :- X, B)), q3") == "instantiation_error");
}

TEST_CASE("limits: long builtins count their work and the limits stop them") {
  Engine e;
  load(e, R"(
    share(0, T, T) :- !.
    share(N, A, T) :- N1 is N - 1, share(N1, A + A, T).
  )");
  // 2^60 additions over a small shared expression: only the limit ends it.
  Limits l;
  l.inferences = 200'000;
  Query q = e.query("share(60, 1, T), X is T", l);
  CHECK_FALSE(q.next());
  CHECK(q.resource_exceeded() == "inferences");
  // Building a long list is charged.
  Query q2 = e.query("length(L, 20000000)", l);
  CHECK_FALSE(q2.next());
  CHECK(q2.resource_exceeded() == "inferences");
  // A shared term is copied, compared and printed in time linear in its distinct parts.
  Limits big;
  big.inferences = 5'000'000;
  CHECK(run(e, "share(60, 1, T), copy_term(T, C), C == T, findall(T, true, [F]), F = T", big) ==
        "true");
  // write of a term that unfolds to 2^60 nodes stops at a size bound.
  CHECK(run(e, "share(60, 1, T), format(atom(A), \"~w\", [T]), atom_length(A, N), N > 1000",
            big) == "true");
}
