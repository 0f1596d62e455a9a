% initialization(main, main) when main raises: the error, and exit code 1.
:- initialization(go, main).
go :- X is foo + 1, write(X), nl.
main :- write(not_reached), nl.
