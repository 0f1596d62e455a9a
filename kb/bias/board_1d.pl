% kb/bias/board_1d.pl — the learning bias for a game on a 1-D board (peg solitaire, and the
% poles of Towers of Hanoi): what `ilp learn` may hypothesise about the moves `vision
% extract` saw. A clause set names it (`:- ensure_loaded(bias/board_1d).`) when vision
% found a board with one axis of places; the predicates the modes name come from
% kb/games.pl, which is loaded first (`ilp learn kb/games.pl obs/clauses.json`).
%
% Types: piece (piece/1, one fact per piece), loc (a place number along the board, x/1),
% stack (stack/1: the stacks, bottom to top, that vision saw a move start from or make),
% state (state/1: the states vision saw, each described by at/4 facts; kb/games.pl).
% Places are numbers 1, 2, ... from one end of the board.

:- op(500, fy, #).   % as CProgol and Aleph declare it, for #type places
:- dynamic piece/1, x/1, stack/1, state/1.

loc(L) :- x(L).

% move(Piece, From, To) and fromto(From, StackBefore, Piece, To, StackAfter) (thesis §3.3.2).
:- modeh(*, move(+piece, +loc, +loc)).
:- modeh(*, fromto(+loc, +stack, +piece, +loc, +stack)).

:- modeb(1, colour(+piece, #colour)).
:- modeb(*, greatersize(+piece, +piece)).
:- modeb(*, greaterheight(+piece, +piece)).
:- modeb(1, diff(+loc, +loc, #int)).
:- modeb(1, top(+piece, +stack)).
:- modeb(1, bottom(+piece, +stack)).

% legal(State, Piece, From, To): Piece was moved from From to To in State — the legal moves
% as a function of the state (docs/clause-sets.md), read through kb/games.pl's state
% predicates (on a 1-D board the places between two places are those of the row between them).
:- modeh(*, legal(+state, +piece, +loc, +loc)).
:- modeb(1, at(+state, +piece, +loc)).
:- modeb(1, top_at(+state, +piece, +loc)).
:- modeb(1, top_at(+state, -piece, +loc)).
:- modeb(1, empty(+state, +loc)).
:- modeb(1, occupied(+state, +loc)).
:- modeb(1, path_clear(+state, +loc, +loc)).
:- modeb(1, adjacent(+loc, +loc)).

% Which body predicates each target may use: bias/targets.pl for any board, and this
% board's coordinate differences.
:- ensure_loaded(targets).
:- determination(move/3, diff/3).
:- determination(legal/4, diff/3).
