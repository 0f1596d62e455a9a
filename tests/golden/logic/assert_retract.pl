% The dynamic database: assert[az], retract, retractall, abolish, clause.
:- dynamic fact/1, counter/1.
counter(0).

bump :- retract(counter(N)), N1 is N + 1, assertz(counter(N1)).

main :-
    assertz(fact(b)), asserta(fact(a)), assertz(fact(c)),
    findall(X, fact(X), L1), write(L1), nl,
    retract(fact(b)),
    findall(X, fact(X), L2), write(L2), nl,
    bump, bump, bump, counter(C), write(counter = C), nl,
    assertz((double(X, Y) :- Y is X * 2)),
    double(21, D), write(D), nl,
    clause(double(P, Q), Body), P = p, Q = q, write(Body), nl,
    retractall(fact(_)),
    ( fact(_) -> write(still) ; write(empty) ), nl,
    abolish(double/2),
    catch(double(1, _), error(E, _), (write(E), nl)),
    ( retract(fact(zzz)) -> true ; write(no_such_fact) ), nl.
