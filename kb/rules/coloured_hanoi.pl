% kb/rules/coloured_hanoi.pl — the true rules of the coloured Towers of Hanoi (thesis §4.3):
% a piece may only be put on another if it is a red disk on a larger green one; any disk
% may go on an empty pole. Distractors (kind(P, distractor)) stand beside the poles and never
% move. Self-contained; vocabulary and state terms as in kb/rules/hanoi.pl.
%   goal(State): each pole holds what the pole to its left held at the start, the first is
%   empty (the start is given as start(State) by whoever checks a goal).

on(A, B) :- colour(B, green), colour(A, red), greatersize(B, A).
greatersize(A, B) :- piece(A), piece(B), size(A, SA), size(B, SB), SA > SB.

top(P, [P]).
top(P, [_|T]) :- top(P, T).
without_top([_], []).
without_top([X|T], [X|R]) :- T = [_|_], without_top(T, R).

may_place(_, []).
may_place(P, S) :- top(B, S), on(P, B).

fromto(F, Before, P, T, After) :-
    F \== T, top(P, Before), top(P, After), without_top(After, Rest), may_place(P, Rest).

legal(State, P, F, T) :-
    member(place(F, SF), State), top(P, SF),
    member(place(T, ST), State), F \== T,
    may_place(P, ST).

goal(State) :-
    start(Start), shifted(Start, State).
% shifted(Start, State): State = [place(_,[]) | Start's stacks, the last one dropped].
shifted(Start, [place(_, []) | Rest]) :- same_stacks_but_last(Start, Rest).
same_stacks_but_last([_], []).
same_stacks_but_last([place(_, S)|T], [place(_, S)|R]) :- T = [_|_], same_stacks_but_last(T, R).
