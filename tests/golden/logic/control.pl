% Cut, if-then-else, negation, once/1, ignore/1 and call/N.
t(X, R) :- ( X > 0 -> R = positive ; X < 0 -> R = negative ; R = zero ).
c(1) :- !.
c(2).
first_of(L, X) :- member(X, L), !.
opaque(X) :- call((member(X, [a, b, c]), !)).
opaque(last).
add(X, Y, Z) :- Z is X + Y.

main :-
    forall(member(V, [5, -2, 0]), (t(V, R), write(V:R), nl)),
    findall(X, c(X), Cs), write(Cs), nl,
    first_of([p, q], F), write(F), nl,
    findall(X, opaque(X), Os), write(Os), nl,
    ( \+ member(z, [a, b]) -> write(not_member) ; write(member) ), nl,
    once(member(Y, [x, y])), write(Y), nl,
    ignore(fail), write(ignored), nl,
    call(add(1), 2, S), write(S), nl,
    maplist(add(10), [1, 2, 3], Ms), write(Ms), nl,
    ( member(Z, [1, 2, 3]), Z > 1 -> write(first_gt1(Z)) ; write(none) ), nl,
    ( fail ; write(second_branch) ), nl.
