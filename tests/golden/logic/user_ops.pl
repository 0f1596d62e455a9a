% op/3 directives change both reading and writing.
:- op(700, xfx, ===>).
:- op(200, xfy, of).
:- op(900, fy, not).

rule(a ===> b).
rule(x of y of z ===> w).

main :-
    forall(rule(R), (writeq(R), nl)),
    X = (not not p), writeq(X), nl, write_canonical(X), nl,
    Y = (a of b), Y =.. L, writeq(L), nl,
    op(0, xfx, ===>),
    forall(rule(R), (writeq(R), nl)).
