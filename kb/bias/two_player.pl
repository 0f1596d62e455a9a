% kb/bias/two_player.pl — the learning bias for a two-player game on a grid (tic-tac-toe,
% hexapawn, Connect Four): what `ilp learn` may hypothesise about the moves and the ends of
% the games it saw. A clause set names it (`:- ensure_loaded(grid).` then
% `:- ensure_loaded(bias/two_player).`, as `games traces` writes); the predicates come from
% kb/games.pl and kb/grid.pl. Nothing here is one game's rule.
%
% Targets (positive examples only):
%   legal(State, Piece, From, To)   Piece was moved from From to To in State
%   wins(State, Player)             a game ended in State, won by Player
%   draw(State)                     a game ended in State, drawn
% Types: state (state/1), piece (piece/1), player (player/1), loc (the board's places, pos(R,C),
% and the places off the board: supplies and put-aside places).

:- op(500, fy, #).   % as CProgol and Aleph declare it, for #type places
:- dynamic piece/1, player/1, state/1, x/1, y/1, supply/2, aside/2.

loc(L) :- place(L).
loc(L) :- supply(L, _).
loc(L) :- aside(L, _).

:- modeh(*, legal(+state, +piece, +loc, +loc)).
:- modeh(*, wins(+state, +player)).
:- modeh(*, draw(+state)).

% The moves: a piece of the player to move (own/3), where it comes from (a supply or the
% board), what stands at the target (empty, occupied, the other player's), where the target
% lies from the source or from a neighbour (as the mover sees it: ahead/4, sideways/3; on the
% grid: step/4, row/2).
:- modeb(1, own(+state, +piece, +loc)).
:- modeb(1, supply(+loc, -player)).
:- modeb(1, empty(+state, +loc)).
:- modeb(1, occupied(+state, +loc)).
:- modeb(1, foe_at(+state, +loc)).
:- modeb(1, ahead(+state, +loc, +loc, #int)).
:- modeb(1, sideways(+loc, +loc, #int)).
:- modeb(1, row(+loc, #int)).
:- modeb(*, step(+loc, -loc, #int, #int)).
% The ends: k of a player's pieces in a line, a piece of theirs on a row counted from their
% side, a full board, the other player left without a move (stuck/2 calls legal/4, so wins/2
% is learned after it).
:- modeb(*, in_line(+state, +player, #int)).
:- modeb(*, at(+state, -piece, -loc)).
:- modeb(1, owner(+piece, -player)).
:- modeb(1, rank(+player, +loc, #int)).
:- modeb(1, full(+state)).
:- modeb(1, opponent(+player, -player)).
:- modeb(1, stuck(+state, +player)).

:- determination(legal/4, own/3).
:- determination(legal/4, supply/2).
:- determination(legal/4, empty/2).
:- determination(legal/4, occupied/2).
:- determination(legal/4, foe_at/2).
:- determination(legal/4, ahead/4).
:- determination(legal/4, sideways/3).
:- determination(legal/4, row/2).
:- determination(legal/4, step/4).
:- determination(wins/2, in_line/3).
:- determination(wins/2, at/3).
:- determination(wins/2, owner/2).
:- determination(wins/2, rank/3).
:- determination(wins/2, opponent/2).
:- determination(wins/2, stuck/2).
:- determination(draw/1, full/1).
:- determination(draw/1, in_line/3).

% The longest rule: a placement on a square whose neighbour below is taken (own/3, supply/2,
% empty/2, step/4, occupied/2): six literals, head included.
:- set(clauselength, 6).
% in_line/3 walks every run of a full board: more than the default 400 inferences a proof.
:- set(resolutions, 20000).
