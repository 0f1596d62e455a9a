% DCG rules translated at consult time and run through phrase/2,3.
greeting --> [hello], name.
name --> [world].
name --> [prolog].

digits([D|T]) --> digit(D), digits(T).
digits([D]) --> digit(D).
digit(D) --> [D], { D >= 0'0, D =< 0'9 }.

number(N) --> digits(Ds), { number_codes(N, Ds) }.

expr(V) --> term(T), expr_rest(T, V).
expr_rest(Acc, V) --> "+", !, term(T), { A1 is Acc + T }, expr_rest(A1, V).
expr_rest(Acc, V) --> "-", !, term(T), { A1 is Acc - T }, expr_rest(A1, V).
expr_rest(V, V) --> [].
term(V) --> number(V).

anbn --> [].
anbn --> [a], anbn, [b].

main :-
    ( phrase(greeting, [hello, world]) -> write(yes) ; write(no) ), nl,
    ( phrase(greeting, [hello, there]) -> write(yes) ; write(no) ), nl,
    findall(N, phrase(greeting, [hello, N]), Ns), write(Ns), nl,
    atom_codes('12+30-2', Cs), phrase(expr(V), Cs), write(V), nl,
    phrase(digits(Ds), `123abc`, Rest), atom_codes(A, Ds), atom_codes(R, Rest),
    write(A/R), nl,
    ( phrase(anbn, [a, a, b, b]) -> write(balanced) ; write(unbalanced) ), nl,
    ( phrase(anbn, [a, b, b]) -> write(balanced) ; write(unbalanced) ), nl.
