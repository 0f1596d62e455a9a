% The zebra puzzle (five houses, fifteen clues) solved by unification and
% backtracking over list membership, as in C. Sammut's classic benchmark version.
% Entry points: verify/0 checks the answer, top/0 solves it once, bench(N) N times.

zebra(Hs) :-
    Hs = [house(_,_,_,_,_), house(_,_,_,_,_), house(_,_,_,_,_),
          house(_,_,_,_,_), house(_,_,_,_,_)],
    in(house(red, english, _, _, _), Hs),
    in(house(_, spanish, dog, _, _), Hs),
    in(house(green, _, _, coffee, _), Hs),
    in(house(_, ukrainian, _, tea, _), Hs),
    right_of(house(green,_,_,_,_), house(ivory,_,_,_,_), Hs),
    in(house(_, _, snails, _, winstons), Hs),
    in(house(yellow, _, _, _, kools), Hs),
    Hs = [_, _, house(_, _, _, milk, _), _, _],
    Hs = [house(_, norwegian, _, _, _)|_],
    beside(house(_,_,_,_,chesterfields), house(_,_,fox,_,_), Hs),
    beside(house(_,_,_,_,kools), house(_,_,horse,_,_), Hs),
    in(house(_, _, _, orange_juice, lucky_strikes), Hs),
    in(house(_, japanese, _, _, parliaments), Hs),
    beside(house(_,norwegian,_,_,_), house(blue,_,_,_,_), Hs),
    in(house(_, _, zebra, _, _), Hs),
    in(house(_, _, _, water, _), Hs).

% right_of(A, B, Hs): A is the house immediately right of B.
right_of(A, B, [B, A|_]).
right_of(A, B, [_|Hs]) :- right_of(A, B, Hs).

beside(A, B, [A, B|_]).
beside(A, B, [B, A|_]).
beside(A, B, [_|Hs]) :- beside(A, B, Hs).

in(X, [X|_]).
in(X, [_|Xs]) :- in(X, Xs).

top :- zebra(_).

bench(N) :- between(1, N, _), top, fail.
bench(_).

% verify/0: the workload computes the right answer (checked before timing).
verify :- zebra(Hs), in(house(_, japanese, zebra, _, _), Hs), in(house(_, norwegian, _, water, _), Hs).
