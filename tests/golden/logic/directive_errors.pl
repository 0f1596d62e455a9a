% Directives that raise or fail are reported with their position; loading goes on (exit 2).
:- atom_length(abc, foo).
:- fail.
:- write(directive_ran), nl.
:- undefined_in_directive.
fact(ok).
main :- fact(X), write(X), nl.
