% A table in the dynamic database updated in place: fill(N) asserts f(I, 0) for
% I = 1..N; upd(N) replaces every f(I, V) by f(I, V+1) with retract/1 (found by its
% first argument) and assertz/1. Quadratic in an engine whose retract scans the clauses
% or whose indexes are rebuilt after every change.
% Entry points: verify/0 checks the result, top/0 runs run(10000), bench(N) does so N
% times; run(N) and queue(N, Count) for timing by hand.

:- dynamic f/2.
:- dynamic q/2.

fill(N) :- forall(between(1, N, I), assertz(f(I, 0))).
upd(N) :- forall(between(1, N, I), (retract(f(I, V)), V1 is V + 1, assertz(f(I, V1)))).

run(N) :- retractall(f(_, _)), fill(N), upd(N), upd(N).

% A variant: a work queue. q(Seq, Item) facts, taken from the front with retract/1
% (first argument unbound), new work put at the back, urgent work at the front, and
% items looked up by their second argument.
queue(N, K) :-
    retractall(q(_, _)),
    forall(between(1, N, I), assertz(q(I, I))),
    drain(N, 0, K).
drain(N, K0, K) :-
    (   retract(q(_, X))
    ->  (   X > 0, X < N, X mod 3 =:= 0
        ->  J is X + N, assertz(q(J, J))
        ;   X > 0, X < N, X mod 5 =:= 0
        ->  J is -X, asserta(q(J, J))
        ;   true
        ),
        (   X mod 7 =:= 0, Y is X + 1, q(_, Y) -> true ; true ),
        K1 is K0 + 1,
        drain(N, K1, K)
    ;   K = K0
    ).

top :- run(10000).

bench(N) :- between(1, N, _), top, fail.
bench(_).

verify :-
    run(1000),
    findall(I-V, f(I, V), L),
    length(L, 1000),
    msort(L, L),
    forall(member(_-V, L), V == 2),
    findall(I, f(I, 2), Is), length(Is, 1000),
    \+ f(_, 1),
    queue(1000, K),
    K == 1466,
    \+ q(_, _).
