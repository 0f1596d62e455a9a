// The engine through its public API (engine.hpp): control constructs, errors, arithmetic,
// builtins, indexing on a large table, the logical update view, local clauses, engines on
// one shared program in two threads, and robustness — million-element lists, deep
// recursion and every kind of per-query limit.
#include <doctest/doctest.h>

#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "onlooker/logic/engine.hpp"
#include "onlooker/logic/reader.hpp"
#include "onlooker/logic/writer.hpp"

#include "helpers.hpp"

using namespace onlooker::logic;
using namespace onlooker::logic::test;

namespace {

// The goal parsed into an arena, for prove/count_solutions.
struct Goal {
  ast::Arena arena;
  ast::NodeId root = 0;
};
Goal parse(Engine& e, std::string_view text) {
  Goal g;
  Diagnostics d;
  auto t = read_one(text, g.arena, e.program().ops(), d);
  REQUIRE(t);
  g.root = t->term;
  return g;
}

struct Outcomes {
  Outcome outcome;
  std::string resource;
  std::string text;
};
// Runs `goal` to its first solution under `lim`.
Outcomes run_limited(Engine& e, std::string_view goal, const Limits& lim) {
  Query q = e.query(goal, lim);
  bool ok = q.next();
  Outcomes r{q.outcome(), q.resource_exceeded(), ok ? "" : q.error_text()};
  return r;
}

}  // namespace

TEST_CASE("engine: cut inside if-then-else cuts the clause; the condition is opaque") {
  Engine e;
  load(e, R"(
    c(X, R) :- ( X = 1 -> !, R = one ; R = other ).
    c(_, fallback).
    first_member(X, L) :- ( member(X, L), ! -> true ; X = none ).
    sign(X, S) :- ( X > 0 -> S = pos ; X < 0 -> S = neg ; S = zero ).
    soft(X) :- ( member(X, [a, b]) *-> true ; X = none ).
  )");
  CHECK(all(e, "c(1, R)", "R") == "one");
  CHECK(all(e, "c(2, R)", "R") == "other,fallback");
  CHECK(all(e, "first_member(X, [p, q, r])", "X") == "p");
  CHECK(all(e, "first_member(X, [])", "X") == "none");
  CHECK(all(e, "member(X, [-3, 0, 5]), sign(X, S)", "S") == "neg,zero,pos");
  CHECK(all(e, "( fail -> X = a ; X = b )", "X") == "b");
  CHECK(all(e, "( true -> fail ; X = b )", "X") == "");
  CHECK(all(e, "( member(X, [1, 2, 3]) -> true )", "X") == "1");
  CHECK(all(e, "( fail -> true )", "X") == "");
}

// A clause without variables has no environment; its body goals are still called.
TEST_CASE("engine: clauses without variables call their body goals") {
  Engine e;
  load(e, R"(
    q(_).
    p1 :- q(x).
    p2 :- atom(x).
    p3 :- fail ; true.
    p4 :- throw(ball).
    p5 :- format(atom(_), "~w", [x]).
  )");
  CHECK(holds(e, "p1"));
  CHECK(holds(e, "p2"));
  CHECK(holds(e, "p3"));
  CHECK(first(e, "catch(p4, B, true)", "B") == "ball");
  CHECK(holds(e, "p5"));
}

TEST_CASE("engine: negation as failure leaves no bindings") {
  Engine e;
  CHECK(holds(e, "\\+ member(4, [1, 2, 3])"));
  CHECK_FALSE(holds(e, "\\+ member(2, [1, 2, 3])"));
  CHECK(first(e, "\\+ \\+ X = 1", "X").rfind("_", 0) == 0);
  CHECK(first(e, "\\+ (X = 1, X = 2), Y = ok", "Y") == "ok");
}

TEST_CASE("engine: call/N — closures with extra arguments, cut local to the call") {
  Engine e;
  load(e, R"(
    d(X) :- call((member(X, [1, 2, 3]), !)).
    d(4).
    g(X) :- member(X, [1, 2]), call(!).
    h(X) :- G = !, member(X, [1, 2]), G.
    add(X, Y, Z) :- Z is X + Y.
  )");
  CHECK(all(e, "d(X)", "X") == "1,4");
  CHECK(all(e, "g(X)", "X") == "1,2");
  CHECK(all(e, "h(X)", "X") == "1,2");
  CHECK(first(e, "call(add(1), 2, X)", "X") == "3");
  CHECK(first(e, "call(append([1]), [2], L)", "L") == "[1,2]");
  CHECK(first(e, "G = add(10, 5), call(G, X)", "X") == "15");
  CHECK(all(e, "call(member, X, [a, b])", "X") == "a,b");
  CHECK(first(e, "maplist(add(1), [1, 2, 3], L)", "L") == "[2,3,4]");
  CHECK(iso_error(e, "call(_)") == "instantiation_error");
  CHECK(iso_error(e, "call(1)") == "type_error(callable,1)");
  CHECK(iso_error(e, "call((true, 1))") == "type_error(callable,(true,1))");
}

TEST_CASE("engine: catch/throw with ISO error terms") {
  Engine e;
  load(e, R"(
    thrower :- N = 42, throw(my_ball(N)).
    inner(R) :- catch(thrower, other, R = wrong).
    undo(X) :- catch((X = bound, throw(t)), t, true).
  )");
  CHECK(first(e, "catch(thrower, my_ball(N), true)", "N") == "42");
  CHECK(first(e, "catch(inner(R), my_ball(_), R = outer)", "R") == "outer");
  CHECK(first(e, "undo(X)", "X").rfind("_", 0) == 0);  // bindings undone by the throw
  CHECK(first(e, "catch(throw(a), B, true)", "B") == "a");
  CHECK(first(e, "catch(true, _, fail), X = after", "X") == "after");
  CHECK(all(e, "catch(member(X, [1, 2]), _, true)", "X") == "1,2");  // transparent to backtracking
  CHECK(iso_error(e, "undefined_pred_xyz") == "existence_error(procedure,undefined_pred_xyz/0)");
  CHECK(iso_error(e, "atom_length(_, _)") == "instantiation_error");
  CHECK(iso_error(e, "atom_length(f(x), _)") == "type_error(atom,f(x))");
  CHECK(iso_error(e, "arg(x, f(a), _)") == "type_error(integer,x)");
  CHECK(iso_error(e, "functor(_, _, _)") == "instantiation_error");
  CHECK(iso_error(e, "atom_codes(_, _)") == "instantiation_error");
  CHECK(iso_error(e, "throw(_)") == "instantiation_error");
  // An uncaught error ends the query with Outcome::Error and the ball's text.
  Query q = e.query("thrower");
  CHECK_FALSE(q.next());
  CHECK(q.outcome() == Outcome::Error);
  CHECK(text_of(q.error(), e) == "my_ball(42)");
}

TEST_CASE("engine: findall, bagof and setof, with ^ and free variables") {
  Engine e;
  load(e, R"(
    p(1, a). p(2, b). p(3, a). p(4, c). p(3, a).
  )");
  CHECK(first(e, "findall(X, member(X, [c, a, b, a]), L)", "L") == "[c,a,b,a]");
  CHECK(first(e, "findall(X, fail, L)", "L") == "[]");
  CHECK(first(e, "findall(X-Y, (member(X, [1, 2]), member(Y, [x])), L)", "L") == "[1-x,2-x]");
  CHECK_FALSE(holds(e, "bagof(X, fail, _)"));
  CHECK_FALSE(holds(e, "setof(X, fail, _)"));
  CHECK(all(e, "bagof(X, p(X, Y), L)", "L") == "[1,3,3],[2],[4]");
  CHECK(all(e, "bagof(X, p(X, Y), L)", "Y") == "a,b,c");
  CHECK(all(e, "setof(X, p(X, Y), L)", "L") == "[1,3],[2],[4]");
  CHECK(first(e, "bagof(X, Y^p(X, Y), L)", "L") == "[1,2,3,4,3]");
  CHECK(first(e, "setof(X, Y^p(X, Y), L)", "L") == "[1,2,3,4]");
  CHECK(first(e, "setof(Y-X, p(X, Y), L)", "L") == "[a-1,a-3,b-2,c-4]");
  CHECK(first(e, "setof(Y, X^p(X, Y), L)", "L") == "[a,b,c]");
  CHECK(first(e, "findall(X, (member(X, [3, 1, 2]), X > 1), L)", "L") == "[3,2]");
  CHECK(first(e, "aggregate_all(count, p(_, a), N)", "N") == "3");
  CHECK(holds(e, "forall(member(X, [1, 2, 3]), X > 0)"));
  CHECK_FALSE(holds(e, "forall(member(X, [1, 2, 3]), X > 1)"));
  CHECK(iso_error(e, "findall(X, G, L)") == "instantiation_error");
}

TEST_CASE("engine: integer and float arithmetic") {
  Engine e;
  auto is = [&](std::string expr) { return first(e, "X is " + expr, "X"); };
  CHECK(is("1 + 2 * 3") == "7");
  CHECK(is("7 // 2") == "3");
  CHECK(is("-7 // 2") == "-3");  // toward zero
  CHECK(is("7 mod -2") == "-1");
  CHECK(is("-7 mod 2") == "1");
  CHECK(is("-7 rem 2") == "-1");
  CHECK(is("div(-7, 2)") == "-4");
  CHECK(is("2 ** 10") == "1024");
  CHECK(is("2 ^ 10") == "1024");
  CHECK(is("2.0 * 3") == "6.0");
  CHECK(is("sqrt(16)") == "4.0");
  CHECK(is("7 / 2.0") == "3.5");
  CHECK(is("5 /\\ 3") == "1");
  CHECK(is("5 \\/ 3") == "7");
  CHECK(is("5 xor 3") == "6");
  CHECK(is("\\ 5") == "-6");
  CHECK(is("1 << 10") == "1024");
  CHECK(is("-16 >> 2") == "-4");
  CHECK(is("abs(-3)") == "3");
  CHECK(is("sign(-3)") == "-1");
  CHECK(is("min(2, 3)") == "2");
  CHECK(is("max(2, 3)") == "3");
  CHECK(is("truncate(3.7)") == "3");
  CHECK(is("round(2.5)") == "3");
  CHECK(is("ceiling(2.1)") == "3");
  CHECK(is("floor(-2.1)") == "-3");
  CHECK(is("integer(2.5)") == "3");
  CHECK(is("float_integer_part(3.7)") == "3.0");
  CHECK(is("gcd(12, 18)") == "6");
  CHECK(is("msb(1024)") == "10");
  CHECK(is("pi") == "3.141592653589793");
  // Values past the 61-bit small-integer range are boxed, not truncated.
  CHECK(is("1152921504606846975 + 1") == "1152921504606846976");
  CHECK(is("-1152921504606846976 - 1") == "-1152921504606846977");
  CHECK(is("9223372036854775807") == "9223372036854775807");
  CHECK(is("9223372036854775806 + 1") == "9223372036854775807");
  CHECK(is("-9223372036854775807 - 1") == "-9223372036854775808");
  CHECK(holds(e, "1 =:= 1.0"));
  CHECK(holds(e, "1 < 2, 2 =< 2, 3 > 2.5, 3 >= 3, 1 =\\= 2"));
  CHECK_FALSE(holds(e, "2 < 1"));
  CHECK(iso_error(e, "X is 1 + a") == "type_error(evaluable,a/0)");
  CHECK(iso_error(e, "X is foo(1)") == "type_error(evaluable,foo/1)");
  CHECK(iso_error(e, "X is Y + 1") == "instantiation_error");
  CHECK(iso_error(e, "X is 1 / 0") == "evaluation_error(zero_divisor)");
  CHECK(iso_error(e, "X is 1 // 0") == "evaluation_error(zero_divisor)");
  CHECK(iso_error(e, "X is 1 mod 0") == "evaluation_error(zero_divisor)");
  CHECK(iso_error(e, "X is 1.5 mod 2") == "type_error(integer,1.5)");
  CHECK(iso_error(e, "1 < a") == "type_error(evaluable,a/0)");
}

TEST_CASE("engine: 64-bit integer overflow raises evaluation_error(int_overflow)") {
  Engine e;
  CHECK(iso_error(e, "X is 9223372036854775807 + 1") == "evaluation_error(int_overflow)");
  CHECK(iso_error(e, "X is -9223372036854775807 - 2") == "evaluation_error(int_overflow)");
  CHECK(iso_error(e, "X is 4611686018427387904 * 2") == "evaluation_error(int_overflow)");
  CHECK(iso_error(e, "X is 3037000500 * 3037000500") == "evaluation_error(int_overflow)");
  CHECK(iso_error(e, "X is 2 ** 64") == "evaluation_error(int_overflow)");
  CHECK(iso_error(e, "X is -(-9223372036854775807 - 1)") == "evaluation_error(int_overflow)");
  CHECK(iso_error(e, "X is abs(-9223372036854775807 - 1)") == "evaluation_error(int_overflow)");
  CHECK(iso_error(e, "X is (-9223372036854775807 - 1) // -1") == "evaluation_error(int_overflow)");
  CHECK(iso_error(e, "X is 1 << 64") == "evaluation_error(int_overflow)");
  // Just inside the range is fine.
  CHECK(iso_error(e, "X is 3037000499 * 3037000499") == "none");
}

TEST_CASE("engine: term inspection, copying and standard order") {
  Engine e;
  CHECK(first(e, "functor(foo(a, b), N, A), X = N/A", "X") == "foo/2");
  CHECK(first(e, "functor(T, pt, 3)", "T").rfind("pt(_", 0) == 0);
  CHECK(first(e, "functor(T, abc, 0)", "T") == "abc");
  CHECK(first(e, "arg(2, f(a, b, c), X)", "X") == "b");
  CHECK_FALSE(holds(e, "arg(0, f(a), _)"));
  CHECK_FALSE(holds(e, "arg(3, f(a, b), _)"));
  CHECK(first(e, "f(a, B) =.. L", "L").rfind("[f,a,_", 0) == 0);
  CHECK(first(e, "T =.. [g, 1, 2]", "T") == "g(1,2)");
  CHECK(first(e, "copy_term(f(X, Y, X), C), C = f(1, 2, Z)", "Z") == "1");
  CHECK(first(e, "copy_term(f(X, Y, X), C), X = 5", "C").find("5") == std::string::npos);
  CHECK(first(e, "compare(O, 1, a)", "O") == "<");
  CHECK(first(e, "compare(O, f(b), f(a))", "O") == ">");
  CHECK(first(e, "compare(O, g(1), g(1))", "O") == "=");
  CHECK(first(e, "msort([b, 1, a, 2.0, f(x), \"s\", Z, g(a, b)], L), L = [V|R]", "R") ==
        "[1,2.0,a,b,f(x),[115],g(a,b)]");
  CHECK(holds(e, "X == X, X \\== Y, a @< b, 1 @< a, f(a) @> a, f(a, a) @> f(b)"));
  CHECK(holds(e, "1.0 @< 1"));  // float before int when equal
  CHECK(first(e, "sort([c, a, b, a], L)", "L") == "[a,b,c]");
  CHECK(first(e, "msort([c, a, b, a], L)", "L") == "[a,a,b,c]");
  CHECK(first(e, "keysort([b-1, a-2, b-0, a-1], L)", "L") == "[a-2,a-1,b-1,b-0]");
  CHECK(first(e, "sort(0, @>=, [1, 3, 2, 3], L)", "L") == "[3,3,2,1]");
  CHECK(holds(e, "var(_), nonvar(a), atom(a), \\+ atom(1), number(1.5), integer(3), float(1.0)"));
  CHECK(holds(e, "atomic(a), atomic(1), \\+ atomic(f(x)), compound(f(x)), callable(a), is_list([1])"));
  CHECK_FALSE(holds(e, "is_list([1|_])"));
  CHECK(holds(e, "ground(f(a)), \\+ ground(f(_))"));
}

TEST_CASE("engine: atom, number and character conversion") {
  Engine e;
  CHECK(first(e, "atom_codes(abc, L)", "L") == "[97,98,99]");
  CHECK(first(e, "atom_codes(A, [0'h, 0'i])", "A") == "hi");
  CHECK(first(e, "atom_chars(abc, L)", "L") == "[a,b,c]");
  CHECK(first(e, "atom_chars(A, [x, y])", "A") == "xy");
  CHECK(first(e, "atom_length(hello, N)", "N") == "5");
  CHECK(first(e, "atom_length('', N)", "N") == "0");
  CHECK(first(e, "atom_concat(abc, def, A)", "A") == "abcdef");
  CHECK(all(e, "atom_concat(X, Y, ab)", "X") == "'',a,ab");
  CHECK(first(e, "atom_concat(X, def, abcdef)", "X") == "abc");
  CHECK(first(e, "sub_atom(hello, 1, 3, A, S)", "S") == "ell");
  CHECK(all(e, "sub_atom(abab, B, 2, _, ab)", "B") == "0,2");
  CHECK(first(e, "sub_atom(hello, B, _, 0, lo)", "B") == "3");
  CHECK(first(e, "number_codes(N, \"42\")", "N") == "42");
  CHECK(first(e, "number_codes(3.5, L)", "L") == "[51,46,53]");
  CHECK(first(e, "char_code(C, 0'a)", "C") == "a");
  CHECK(first(e, "char_code(b, X)", "X") == "98");
  CHECK(first(e, "atom_number('12', N)", "N") == "12");
  CHECK(first(e, "atom_number('0x1f', N)", "N") == "31");
  CHECK(first(e, "atom_number('2.5e1', N)", "N") == "25.0");
  CHECK_FALSE(holds(e, "atom_number(foo, _)"));
  CHECK(first(e, "number_codes(N, \" 7\")", "N") == "7");
  CHECK(iso_error(e, "number_codes(N, \"3x\")") == "syntax_error(illegal_number)");
  CHECK(first(e, "upcase_atom('hi there', U)", "U") == "'HI THERE'");
  CHECK(first(e, "term_to_atom(f(x, 'b c'), A)", "A") == "'f(x,\\'b c\\')'");
}

TEST_CASE("engine: between, length and the list library") {
  Engine e;
  load(e, "big(X) :- X > 2.\nplus_acc(X, A0, A) :- A is A0 + X.\n");
  CHECK(all(e, "between(1, 3, X)", "X") == "1,2,3");
  CHECK(all(e, "between(3, 1, X)", "X") == "");
  CHECK(first(e, "between(1, inf, X), X > 4", "X") == "5");
  CHECK(holds(e, "between(1, 3, 3)"));
  CHECK(first(e, "length([a, b, c], N)", "N") == "3");
  CHECK(first(e, "length(L, 2)", "L").rfind("[_", 0) == 0);
  CHECK(all(e, "length(L, N), N >= 2, !", "N") == "2");
  CHECK(iso_error(e, "length(L, -1)") == "domain_error(not_less_than_zero,-1)");
  CHECK(all(e, "member(X, [a, b, c])", "X") == "a,b,c");
  CHECK(holds(e, "memberchk(b, [a, b, c])"));
  CHECK(all(e, "append(X, Y, [1, 2])", "X") == "[],[1],[1,2]");
  CHECK(first(e, "append([1], [2, 3], L)", "L") == "[1,2,3]");
  CHECK(first(e, "reverse([1, 2, 3], L)", "L") == "[3,2,1]");
  CHECK(first(e, "nth0(1, [a, b, c], X)", "X") == "b");
  CHECK(first(e, "nth1(1, [a, b, c], X)", "X") == "a");
  CHECK(all(e, "nth1(I, [a, b], _)", "I") == "1,2");
  CHECK(first(e, "last([1, 2, 3], X)", "X") == "3");
  CHECK(first(e, "sum_list([1, 2, 3.5], S)", "S") == "6.5");
  CHECK(first(e, "max_list([3, 1, 4, 1], M)", "M") == "4");
  CHECK(first(e, "min_list([3, 1, 4, 1], M)", "M") == "1");
  CHECK(first(e, "numlist(1, 5, L)", "L") == "[1,2,3,4,5]");
  CHECK(all(e, "select(X, [a, b], R)", "R") == "[b],[a]");
  CHECK(first(e, "exclude(big, [1, 2, 3, 4], L)", "L") == "[1,2]");
  CHECK(first(e, "include(big, [1, 2, 3, 4], L)", "L") == "[3,4]");
  CHECK(first(e, "list_to_set([a, b, a, c, b], L)", "L") == "[a,b,c]");
  CHECK(first(e, "sumlist([1, 2], S)", "S") == "3");
  CHECK(first(e, "foldl(plus_acc, [1, 2, 3], 0, S)", "S") == "6");
  CHECK(first(e, "delete([a, b, a, c], a, L)", "L") == "[b,c]");
  CHECK(first(e, "subtract([a, b, c], [b], L)", "L") == "[a,c]");
  CHECK(first(e, "exclude(==(a), [a, b, a], L)", "L") == "[b]");
  CHECK(first(e, "permutation([1, 2, 3], P), P = [3|_]", "P") == "[3,1,2]");
}

TEST_CASE("engine: assert, retract, abolish and dynamic") {
  Engine e;
  load(e, ":- dynamic counter/1.\ncounter(0).\n");
  CHECK(holds(e, "retract(counter(N)), N1 is N + 1, assertz(counter(N1))"));
  CHECK(first(e, "counter(X)", "X") == "1");
  CHECK(holds(e, "asserta(counter(first)), assertz(counter(last))"));
  CHECK(all(e, "counter(X)", "X") == "first,1,last");
  CHECK(all(e, "retract(counter(X))", "X") == "first,1,last");
  CHECK(all(e, "counter(X)", "X") == "");  // dynamic: fails, no existence error
  CHECK(holds(e, "assertz((twice(X, Y) :- Y is 2 * X))"));
  CHECK(first(e, "twice(21, Y)", "Y") == "42");
  CHECK(holds(e, "retract((twice(_, _) :- B)), B = (_ is 2 * _)"));
  CHECK_FALSE(holds(e, "clause(twice(_, _), _)"));
  CHECK(holds(e, "assertz(gone(1)), abolish(gone/1)"));
  CHECK(iso_error(e, "gone(_)") == "existence_error(procedure,gone/1)");
  CHECK(iso_error(e, "assertz(foo :- 1)") == "type_error(callable,1)");
  CHECK(iso_error(e, "assertz(atom_length(a, 1))") == "permission_error(modify,static_procedure,atom_length/2)");
  CHECK(iso_error(e, "retract(member(_, _))").rfind("permission_error(", 0) == 0);
  CHECK(holds(e, "assertz(cl(a)), clause(cl(X), true), X == a"));
}

TEST_CASE("engine: logical update view — iteration sees the clauses as at its call") {
  Engine e;
  load(e, ":- dynamic q/1.\nq(1). q(2). q(3).\n");
  // Retracting a clause not yet reached does not hide it from the running iteration.
  CHECK(first(e, "findall(X, (q(X), (X == 1 -> retract(q(2)) ; true)), L)", "L") == "[1,2,3]");
  CHECK(all(e, "q(X)", "X") == "1,3");
  // Clauses added during the iteration are not seen by it.
  CHECK(first(e, "findall(X, (q(X), assertz(q(new))), L)", "L") == "[1,3]");
  CHECK(all(e, "q(X)", "X") == "1,3,new,new");
  CHECK(holds(e, "retractall(q(new))"));
  CHECK(all(e, "q(X)", "X") == "1,3");
}

// retract/1 must not see clauses asserted after it was called (the time limit ends the
// loop it would otherwise be).
TEST_CASE("engine: retract/1 follows the logical update view") {
  Engine e;
  load(e, ":- dynamic q/1.\nq(1). q(2). q(3).\n");
  Limits lim;
  lim.seconds = 5;
  CHECK(first(e, "findall(X, (retract(q(X)), assertz(q(X))), L)", "L", lim) == "[1,2,3]");
  CHECK(all(e, "q(X)", "X") == "1,2,3");
}

TEST_CASE("engine: first-argument indexing and second-argument calls on a 10k-fact table") {
  Engine e;
  std::string text;
  for (int i = 0; i < 10000; ++i) {
    text += "t(" + std::to_string(i) + ", v" + std::to_string(i % 100) + ", k" +
            std::to_string(i) + ").\n";
  }
  text += ":- dynamic n/2.\n";
  for (int i = 0; i < 10000; ++i) text += "n(k" + std::to_string(i) + ", " + std::to_string(i) + ").\n";
  text += "s(f(1), one). s(g(1), g_one). s(f(2), two). s([], nil). s([_|_], cons). s(1.5, flt).\n";
  load(e, text);
  CHECK(first(e, "t(5000, V, K)", "K") == "k5000");
  CHECK(all(e, "t(9999, V, _)", "V") == "v99");
  CHECK_FALSE(holds(e, "t(10000, _, _)"));
  CHECK(first(e, "n(k1234, N)", "N") == "1234");
  CHECK_FALSE(holds(e, "n(nope, _)"));
  // Second argument bound, first unbound: the hundred matches, in clause order.
  CHECK(first(e, "findall(I, t(I, v42, _), L), length(L, N)", "N") == "100");
  CHECK(first(e, "findall(I, t(I, v42, _), [A, B|_])", "B") == "142");
  CHECK(first(e, "t(I, _, k777)", "I") == "777");
  CHECK(first(e, "n(K, 4321)", "K") == "k4321");
  Goal g = parse(e, "t(_, v7, _)");
  CHECK(e.count_solutions(g.arena, g.root) == 100);
  CHECK(e.count_solutions(g.arena, g.root, {}, 5) == 5);
  Goal h = parse(e, "n(_, _)");
  CHECK(e.count_solutions(h.arena, h.root) == 10000);
  // A join over the table both ways gives the same answers.
  CHECK(first(e, "findall(I, (t(I, v3, K), n(K, J), J =:= I), L), length(L, N)", "N") == "100");
  // Compound, list and float first arguments are told apart by their principal functor.
  CHECK(all(e, "s(f(X), W)", "W") == "one,two");
  CHECK(all(e, "s([a], W)", "W") == "cons");
  CHECK(all(e, "s([], W)", "W") == "nil");
  CHECK(all(e, "s(1.5, W)", "W") == "flt");
  CHECK(all(e, "s(g(_), W)", "W") == "g_one");
  // Indexing must not drop clauses added after the index was built.
  CHECK(holds(e, "assertz(n(k_late, -1))"));
  CHECK(first(e, "n(k_late, X)", "X") == "-1");
  CHECK(first(e, "n(K, -1)", "K") == "k_late");
}

TEST_CASE("engine: prove, count_solutions and program clauses through the API") {
  Engine e;
  load(e, "colour(red). colour(green). colour(blue).\n");
  Goal g = parse(e, "colour(_)");
  CHECK(e.count_solutions(g.arena, g.root) == 3);
  Goal p = parse(e, "colour(green)");
  CHECK(e.prove(p.arena, p.root) == Outcome::Success);
  Goal f = parse(e, "colour(pink)");
  CHECK(e.prove(f.arena, f.root) == Outcome::Failure);
  Goal x = parse(e, "atom_length(1, 2, 3)");
  CHECK(e.prove(x.arena, x.root) == Outcome::Error);
  CHECK(e.last_error_text().find("atom_length/3") != std::string::npos);

  Goal c = parse(e, "colour(pink)");
  ClauseId id = e.add_clause(c.arena, c.root);
  CHECK(id);
  CHECK(e.count_solutions(g.arena, g.root) == 4);
  CHECK(e.prove(f.arena, f.root) == Outcome::Success);
  CHECK(e.remove_clause(id));
  CHECK_FALSE(e.remove_clause(id));
  CHECK(e.count_solutions(g.arena, g.root) == 3);
  CHECK(e.program().clause_count() == 3);

  // Bindings of a goal given as text, writeq form.
  Query q = e.query("X = 'a b', Y = [1, 2], Z = f(_)");
  REQUIRE(q.next());
  auto b = q.bindings();
  REQUIRE(b.size() == 3);
  CHECK(b[0] == std::make_pair(std::string("X"), std::string("'a b'")));
  CHECK(b[1] == std::make_pair(std::string("Y"), std::string("[1,2]")));
  CHECK(b[2].first == "Z");
}

TEST_CASE("engine: local clauses are private to one engine and cheap to drop") {
  auto prog = std::make_shared<Program>();
  Engine a(prog), b(prog);
  load(a, "edge(1, 2). edge(2, 3).\npath(X, Y) :- edge(X, Y).\n");
  Goal rule = parse(a, "(path(X, Z) :- edge(X, Y), path(Y, Z))");
  ClauseId id = a.add_local_clause(rule.arena, rule.root);
  CHECK(id);
  CHECK(all(a, "path(1, Z)", "Z") == "2,3");
  CHECK(all(b, "path(1, Z)", "Z") == "2");  // b does not see a's clause
  Goal fact = parse(a, "edge(3, 4)");
  ClauseId id2 = a.add_local_clause(fact.arena, fact.root);
  CHECK(all(a, "path(1, Z)", "Z") == "2,3,4");
  CHECK(a.remove_local_clause(id2));
  CHECK(all(a, "path(1, Z)", "Z") == "2,3");
  CHECK(a.remove_local_clause(id));
  CHECK_FALSE(a.remove_local_clause(id));
  CHECK(all(a, "path(1, Z)", "Z") == "2");
  // Local clauses of two predicates: dropping one's leaves the other's in view.
  Goal e5 = parse(a, "edge(5, 6)");
  Goal p9 = parse(a, "path(9, 9)");
  ClauseId i5 = a.add_local_clause(e5.arena, e5.root);
  ClauseId i9 = a.add_local_clause(p9.arena, p9.root);
  CHECK(all(a, "path(X, _)", "X") == "1,2,5,9");
  CHECK(a.remove_local_clause(i5));
  CHECK(all(a, "path(X, _)", "X") == "1,2,9");
  CHECK(all(a, "edge(X, _)", "X") == "1,2");
  CHECK(a.remove_local_clause(i9));
  CHECK(all(a, "path(X, _)", "X") == "1,2");
  // Adding and removing many candidates leaves the program as it was.
  for (int i = 0; i < 1000; ++i) {
    Goal c = parse(a, "edge(" + std::to_string(i + 10) + ", x)");
    ClauseId ci = a.add_local_clause(c.arena, c.root);
    Goal cnt = parse(a, "edge(_, _)");
    REQUIRE(a.count_solutions(cnt.arena, cnt.root) == 3);
    REQUIRE(a.remove_local_clause(ci));
  }
  Goal cnt = parse(a, "edge(_, _)");
  CHECK(a.count_solutions(cnt.arena, cnt.root) == 2);
  CHECK(prog->clause_count() == 3);
}

TEST_CASE("engine: two engines query one shared program from two threads") {
  auto prog = std::make_shared<Program>();
  {
    Engine loader(prog);
    std::string text;
    for (int i = 0; i < 2000; ++i) text += "f(" + std::to_string(i) + ", " + std::to_string(i % 7) + ").\n";
    text +=
        "nrev([], []).\nnrev([H|T], R) :- nrev(T, RT), append(RT, [H], R).\n"
        "sum7(K, S) :- findall(I, f(I, K), L), sum_list(L, S).\n";
    load(loader, text);
  }
  auto worker = [&](int id, std::vector<std::string>& out) {
    Engine e(prog);
    Goal g = parse(e, "f(_, 3)");
    for (int r = 0; r < 50; ++r) {
      out.push_back(std::to_string(e.count_solutions(g.arena, g.root)));
      out.push_back(first(e, "sum7(" + std::to_string(id) + ", S)", "S"));
      out.push_back(first(e, "numlist(1, 30, L), nrev(L, R), R = [A|_]", "A"));
      // Local clauses of one engine never leak into the other.
      Goal c = parse(e, "f(local" + std::to_string(id) + ", 3)");
      ClauseId ci = e.add_local_clause(c.arena, c.root);
      out.push_back(std::to_string(e.count_solutions(g.arena, g.root)));
      e.remove_local_clause(ci);
    }
  };
  std::vector<std::string> r1, r2;
  std::thread t1(worker, 1, std::ref(r1));
  std::thread t2(worker, 2, std::ref(r2));
  t1.join();
  t2.join();
  // sum of i < 2000 with i mod 7 == k
  auto sum7 = [](int k) {
    long s = 0;
    for (int i = 0; i < 2000; ++i) if (i % 7 == k) s += i;
    return std::to_string(s);
  };
  REQUIRE(r1.size() == 200);
  REQUIRE(r2.size() == 200);
  for (size_t i = 0; i < r1.size(); i += 4) {
    CHECK(r1[i] == "286");
    CHECK(r1[i + 1] == sum7(1));
    CHECK(r1[i + 2] == "30");
    CHECK(r1[i + 3] == "287");
    CHECK(r2[i] == "286");
    CHECK(r2[i + 1] == sum7(2));
    CHECK(r2[i + 2] == "30");
    CHECK(r2[i + 3] == "287");
  }
}

TEST_CASE("engine: a 1,000,000-element list is built, reversed and measured") {
  Engine e;
  load(e, R"(
    mk(0, L, L) :- !.
    mk(N, L0, L) :- N1 is N - 1, mk(N1, [N|L0], L).
  )");
  CHECK(first(e, "numlist(1, 1000000, L), reverse(L, R), length(R, N)", "N") == "1000000");
  CHECK(first(e, "numlist(1, 1000000, L), reverse(L, [F|_])", "F") == "1000000");
  CHECK(first(e, "mk(1000000, [], L), length(L, N), last(L, X), Y = N-X", "Y") == "1000000-1000000");
  CHECK(first(e, "length(L, 1000000), length(L, N)", "N") == "1000000");
  CHECK(first(e, "numlist(1, 1000000, L), sum_list(L, S)", "S") == "500000500000");
  CHECK(first(e, "numlist(1, 1000000, L), msort(L, M), nth1(1000000, M, X)", "X") == "1000000");
  CHECK(first(e, "findall(X, between(1, 1000000, X), L), length(L, N)", "N") == "1000000");
}

TEST_CASE("engine: deep terms are unified, compared and copied without C++ recursion") {
  Engine e;
  load(e, R"(
    nest(0, a) :- !.
    nest(N, f(T)) :- N1 is N - 1, nest(N1, T).
  )");
  CHECK(holds(e, "numlist(1, 1000000, A), numlist(1, 1000000, B), A = B, A == B"));
  CHECK(holds(e, "numlist(1, 1000000, A), copy_term(A, B), A == B"));
  CHECK(holds(e, "nest(1000000, A), nest(1000000, B), A = B, A == B, compare(=, A, B)"));
  CHECK(holds(e, "nest(1000000, A), copy_term(A, B), A == B"));
  CHECK(holds(e, "nest(1000000, A), findall(A, true, [B]), A == B"));
  CHECK(holds(e, "nest(1000000, A), ground(A)"));
  CHECK(holds(e, "nest(1000000, A), assertz(deep(A)), deep(B), A == B"));
}

TEST_CASE("engine: recursion to depth 10^6, tail and non-tail, without C++ stack overflow") {
  Engine e;
  load(e, R"(
    count(N, N) :- !.
    count(I, N) :- I1 is I + 1, count(I1, N).
    down(0) :- !.
    down(N) :- N1 is N - 1, down(N1), true.
    len([], 0).
    len([_|T], N) :- len(T, M), N is M + 1.
    app([], L, L).
    app([H|T], L, [H|R]) :- app(T, L, R).
  )");
  CHECK(holds(e, "count(0, 1000000)"));
  CHECK(holds(e, "down(1000000)"));
  CHECK(first(e, "numlist(1, 1000000, L), len(L, N)", "N") == "1000000");
  CHECK(first(e, "numlist(1, 1000000, L), app(L, [x], R), last(R, X)", "X") == "x");
  // Deep recursion with choicepoints left behind at every level.
  CHECK(first(e, "numlist(1, 1000000, L), findall(X, (app(_, [X], L)), Xs), length(Xs, N)", "N") ==
        "1");
}

TEST_CASE("engine: p :- p stops at the depth and the inference limit") {
  Engine e;
  load(e, "p :- p.\nq :- q, true.\n");
  Limits depth;
  depth.depth = 10000;
  depth.seconds = 20;  // a backstop so that a broken limit cannot hang the test run
  Outcomes r = run_limited(e, "p", depth);
  CHECK(r.outcome == Outcome::Error);
  CHECK(r.resource == "depth");
  r = run_limited(e, "q", depth);
  CHECK(r.outcome == Outcome::Error);
  CHECK(r.resource == "depth");

  Limits inf;
  inf.inferences = 1000000;
  inf.seconds = 20;
  r = run_limited(e, "p", inf);
  CHECK(r.outcome == Outcome::Error);
  CHECK(r.resource == "inferences");
  CHECK(r.text.find("inferences") != std::string::npos);
  Query q = e.query("p", inf);
  CHECK_FALSE(q.next());
  CHECK(q.inferences() >= 1000000);
  q.close();

  // prove() reports the same, and the engine is fine afterwards.
  Goal g = parse(e, "p");
  CHECK(e.prove(g.arena, g.root, inf) == Outcome::Error);
  CHECK(e.last_resource_exceeded() == "inferences");
  CHECK(first(e, "X = fine", "X") == "fine");
  // The limit is an ISO resource_error that catch/3 sees.
  CHECK(first(e, "catch(p, error(resource_error(R), _), true)", "R", inf) == "inferences");
}

TEST_CASE("engine: unbounded length(L, N), fail stops at the inference or time limit") {
  Engine e;
  Limits inf;
  inf.inferences = 200000;
  inf.seconds = 20;
  Outcomes r = run_limited(e, "repeat, fail", inf);
  CHECK(r.outcome == Outcome::Error);
  CHECK(r.resource == "inferences");
  r = run_limited(e, "between(1, inf, _), fail", inf);
  CHECK(r.outcome == Outcome::Error);
  CHECK(r.resource == "inferences");

  // Only a time limit: it is the time limit that stops the enumeration.
  Limits time;
  time.seconds = 0.3;
  r = run_limited(e, "length(L, N), fail", time);
  CHECK(r.outcome == Outcome::Error);
  CHECK(r.resource == "time");
  // Also with the list growing: a runaway enumerator that keeps its solutions.
  r = run_limited(e, "length(L, N), N > 100000000", time);
  CHECK(r.outcome == Outcome::Error);
  CHECK((r.resource == "time" || r.resource == "memory"));
}

TEST_CASE("engine: the heap limit stops runaway term building with memory") {
  Engine e;
  load(e, R"(
    grow(X) :- grow(f(X, X)).
    build(L) :- build([x|L]).
    keep(N) :- numlist(1, N, _), N1 is N * 2, keep(N1).
  )");
  Limits heap;
  heap.heap_cells = uint64_t(1) << 20;  // 8 MiB
  heap.seconds = 20;
  for (const char* goal : {"grow(a)", "build([])", "keep(1000)", "numlist(1, 10000000, L)",
                           "length(L, 5000000)"}) {
    INFO(goal);
    Outcomes r = run_limited(e, goal, heap);
    CHECK(r.outcome == Outcome::Error);
    CHECK(r.resource == "memory");
  }
  // Under the limit the same programs' small cases work.
  CHECK(first(e, "numlist(1, 1000, L), length(L, N)", "N", heap) == "1000");
  CHECK(first(e, "catch(grow(a), error(resource_error(R), _), true)", "R", heap) == "memory");
}

TEST_CASE("engine: limits apply per query and reset for the next one") {
  Engine e;
  load(e, "loop :- loop.\n");
  Limits tight;
  tight.inferences = 1000;
  tight.seconds = 20;
  CHECK(run_limited(e, "loop", tight).resource == "inferences");
  // A fresh query with its own budget gets it all again.
  CHECK(first(e, "numlist(1, 200, L), length(L, N)", "N", tight) == "200");
  CHECK(run_limited(e, "loop", tight).resource == "inferences");
  Limits none;
  CHECK(first(e, "numlist(1, 100000, L), length(L, N)", "N", none) == "100000");
}

// Query::inferences() is this query's count, not the engine's running total.
TEST_CASE("engine: Query::inferences counts this query only") {
  Engine e;
  load(e, "p :- p.\n");
  Limits inf;
  inf.inferences = 1000000;
  inf.seconds = 20;
  for (int round = 0; round < 2; ++round) {
    Query q = e.query("p", inf);
    CHECK_FALSE(q.next());
    CHECK(q.resource_exceeded() == "inferences");
    CHECK(q.inferences() >= 1000000);
    CHECK(q.inferences() < 1100000);
  }
}

// Redoing length/2 counts as an inference, so the inference limit (not only a time
// limit) stops the enumeration.
TEST_CASE("engine: length(L, N), fail stops at the inference limit") {
  Engine e;
  Limits inf;
  inf.inferences = 200000;
  inf.seconds = 5;
  Outcomes r = run_limited(e, "length(L, N), fail", inf);
  CHECK(r.outcome == Outcome::Error);
  CHECK(r.resource == "inferences");
}

// findall/3 keeps its solutions outside the heap; they count against the heap limit as
// they are collected, not only when the result is copied back at the end.
TEST_CASE("engine: findall under the heap limit stops early with memory") {
  Engine e;
  Limits heap;
  heap.heap_cells = uint64_t(1) << 20;  // 8 MiB
  for (const char* goal : {"findall(X, between(1, 10000000, X), L)",
                           "findall(x, between(1, 10000000, _), L)"}) {
    INFO(goal);
    Query q = e.query(goal, heap);
    CHECK_FALSE(q.next());
    CHECK(q.outcome() == Outcome::Error);
    CHECK(q.resource_exceeded() == "memory");
    // Stopped near 2^20 cells, i.e. after at most about a million solutions of the 10^7.
    CHECK(q.inferences() < 2500000);
  }
}
