% An error nobody catches ends the goal: printed on stderr, exit code 1.
step(X) :- Y is X + foo, write(Y), nl.
main :- write(before), nl, step(1), write(not_reached), nl.
