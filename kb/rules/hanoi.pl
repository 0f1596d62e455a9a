% kb/rules/hanoi.pl — the true rules of the Towers of Hanoi, in the thesis' vocabulary
% (§3.3, §4.1). Self-contained: consult it with the facts of one game (games/prolog.hpp
% prolog_facts: piece/1, size/2, colour/2, shape/2, kind/2, project/2), not with
% kb/games.pl (whose top/2 and greatersize/2 it repeats).
%
% A state is [place(L1, Stack1), ...], each stack a list of pieces from bottom to top.
%   on(A, B)                    piece A may rest on piece B
%   fromto(F, Before, P, T, After)  P moves from place F (whose stack was Before) to place
%                               T (whose stack is After afterwards) — the thesis' fromto/5
%   legal(State, P, F, T)       moving P from F to T is legal in State
%   goal(State)                 the whole tower is on the last place

% No disk may be placed on a smaller disk (thesis: on(A,B) :- greatersize(B,A)).
on(A, B) :- greatersize(B, A).
greatersize(A, B) :- piece(A), piece(B), size(A, SA), size(B, SB), SA > SB.

% top(P, L): P is the last element of the bottom-to-top list L.
top(P, [P]).
top(P, [_|T]) :- top(P, T).
% without_top(L, R): R is L without its last element.
without_top([_], []).
without_top([X|T], [X|R]) :- T = [_|_], without_top(T, R).

% may_place(P, Stack): P may be put on top of Stack.
may_place(_, []).
may_place(P, S) :- top(B, S), on(P, B).

% The moved piece is on top before and after (thesis: fromto(A,B,C,D,E) :- top(C,B),
% top(C,E)), and the stack it lands on allows it.
fromto(F, Before, P, T, After) :-
    F \== T, top(P, Before), top(P, After), without_top(After, Rest), may_place(P, Rest).

legal(State, P, F, T) :-
    member(place(F, SF), State), top(P, SF),
    member(place(T, ST), State), F \== T,
    may_place(P, ST).

goal(State) :-
    last_place(State, place(_, S)), \+ (piece(P), \+ member(P, S)).
last_place([X], X).
last_place([_|T], X) :- last_place(T, X).
