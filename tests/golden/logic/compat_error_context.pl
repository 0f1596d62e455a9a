% Errors raised by builtins carry context(Name/Arity, _); an uncaught error names the user
% predicate (and its clause's file and line) it arose in, even inside a library predicate.
show(G) :- catch(G, error(E, C), (print(E-C), nl)).
total(L, S) :- sum_list(L, S).
main :-
    show(atom_length(X, _)),
    show(X is 1 / 0),
    show(atom_codes(_, _)),
    show(char_type(ab, alpha)),
    total([1, 2], S), write(S), nl,
    total([1, a], _).
