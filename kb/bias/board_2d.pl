% kb/bias/board_2d.pl — the learning bias for a game on a 2-D board (chess pieces): what
% `ilp learn` may hypothesise about the moves `vision extract` saw. A clause set names it
% (`:- ensure_loaded(bias/board_2d).`) when vision found a board with two axes of places;
% the predicates the modes name come from kb/games.pl, which is loaded first.
%
% Types: piece (piece/1), row and col (a square is pos(Row, Col): row = the place number
% along vision's y axis, y/1; column = along its x axis, x/1), stack (stack/1: the stacks,
% bottom to top, that vision saw a move start from or make), delta (a coordinate difference),
% state (state/1: the states vision saw, each described by at/4 facts; kb/games.pl).

:- op(500, fy, #).   % as CProgol and Aleph declare it, for #type places
:- dynamic piece/1, x/1, y/1, stack/1, state/1.

row(R) :- y(R).
col(C) :- x(C).

:- modeh(*, move(+piece, pos(+row, +col), pos(+row, +col))).
:- modeh(*, fromto(pos(+row, +col), +stack, +piece, pos(+row, +col), +stack)).

:- modeb(1, colour(+piece, #colour)).
:- modeb(*, greatersize(+piece, +piece)).
:- modeb(*, greaterheight(+piece, +piece)).
:- modeb(1, xdiff(+col, +col, -delta)).
:- modeb(1, ydiff(+row, +row, -delta)).
:- modeb(1, xdiff(+col, +col, #delta)).
:- modeb(1, ydiff(+row, +row, #delta)).
:- modeb(1, top(+piece, +stack)).
:- modeb(1, bottom(+piece, +stack)).

% legal(State, Piece, From, To): Piece was moved from From to To in State — the legal moves
% as a function of the state (docs/clause-sets.md), read through kb/games.pl's state
% predicates; path_clear/3 is about the squares strictly between two squares of a row,
% column or diagonal.
:- modeh(*, legal(+state, +piece, pos(+row, +col), pos(+row, +col))).
:- modeb(1, at(+state, +piece, pos(+row, +col))).
:- modeb(1, top_at(+state, +piece, pos(+row, +col))).
:- modeb(1, empty(+state, pos(+row, +col))).
:- modeb(1, occupied(+state, pos(+row, +col))).
:- modeb(1, path_clear(+state, pos(+row, +col), pos(+row, +col))).
:- modeb(1, adjacent(pos(+row, +col), pos(+row, +col))).

% Which body predicates each target may use: bias/targets.pl for any board, and this
% board's coordinate differences.
:- ensure_loaded(targets).
:- determination(move/3, xdiff/3).
:- determination(move/3, ydiff/3).
:- determination(fromto/5, xdiff/3).
:- determination(fromto/5, ydiff/3).
:- determination(legal/4, xdiff/3).
:- determination(legal/4, ydiff/3).
