% catch/3 and throw/1 with user balls and ISO error terms.
try(G) :- catch(G, Ball, (print_ball(Ball), fail)), !, write(ok(G)), nl.
try(_).
print_ball(error(E, _)) :- !, writeq(error(E)), nl.
print_ball(B) :- writeq(ball(B)), nl.

main :-
    try(throw(custom(1))),
    try(X is 1 / 0),
    try(X is a + 1),
    try(atom_length(X, _)),
    try(atom_length(f(x), _)),
    try(arg(a, f(x), _)),
    try(functor(_, foo, -1)),
    try(undefined_thing(1, 2)),
    try(atom_codes(_, _)),
    try(call(1)),
    try(number_codes(_, "12a")),
    try(succ_or_fail),
    try(catch(throw(inner), outer, true)),
    try(X = 1),
    write(X), nl.
succ_or_fail :- fail.
