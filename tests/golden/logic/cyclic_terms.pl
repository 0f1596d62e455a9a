% Cyclic terms (rational trees) and deep terms through the CLI: every goal ends, with the
% answer SWI-Prolog gives (cyclic terms print as @(Term, [_S1 = ...])).
try(G) :- catch((G -> R = yes ; R = no), error(E, _), R = error(E)), !, report(R).
report(error(E)) :- !, E =.. [F|_], write(error(F)), nl.
report(R) :- write(R), nl.

sum_expr(0, 0) :- !.
sum_expr(N, E+N) :- N1 is N-1, sum_expr(N1, E).

:- dynamic(p/1).

main :-
    try((sum_expr(60000, E), V is E, write(V), nl)),
    try((X1 = X1 + 1, _ is X1)),
    try((X2 = f(X2), Y2 = f(Y2), X2 = Y2)),
    try((X3 = f(X3), Y3 = f(f(Y3)), X3 == Y3)),
    try((X4 = f(X4, a), Y4 = f(Y4, b), compare(O4, X4, Y4), write(O4), nl)),
    try((X5 = [a|X5], copy_term(X5, C5), C5 = [_|T5], T5 == C5)),
    try((X6 = [a|X6], findall(X6, true, [F6]), F6 == X6)),
    try((X7 = [a|X7], ground(X7))),
    try((X8 = [a, V8|X8], term_variables(X8, Vs8), Vs8 == [V8])),
    try((X9 = [a|X9], assertz(p(X9)))),
    try((X10 = [a|X10], write(X10), nl)),
    try((X11 = f(X11), print(g(X11, X11)), nl)),
    try((X12 = f(X12), format("~w ~q~n", [X12, X12]))),
    try((X13 = [a|X13], length(X13, _))),
    try((X14 = [b, a|X14], msort(X14, _))),
    try((X15 = f(X15), acyclic_term(X15))),
    try((X16 = f(X16), cyclic_term(X16))),
    try((X17 is 2 ** -1, write(X17), nl)),
    try((_ is 2 ^ -1)).
