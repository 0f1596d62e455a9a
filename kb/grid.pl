% kb/grid.pl — background shared by two-player games on a grid of places (tic-tac-toe,
% hexapawn, Connect Four): whose pieces stand where, the grid's coordinates and neighbours,
% lines of k places, and directions as a player sees them. Nothing here is one game's rule.
% Loaded after kb/games.pl (place/1, at/3, top_at/3, empty/2, occupied/2, place_coords/3).
%
% What a two-player recording says besides kb/games.pl's facts (`games traces` writes them
% from a model; docs/two-player.md):
%   player(P).              the players, in turn order
%   owner(Piece, P).        the player a piece belongs to
%   turn(S, P).             in state S it is P's turn
%   supply(L, P).           off-board place L holds P's pieces waiting to be placed
%   aside(L, P).            off-board place L holds the pieces P captured
%   home_row(P, R).         the board row P's pieces start on (games that start with pieces
%                           on the board); rows are counted from there as P sees them

:- dynamic player/1, owner/2, turn/2, supply/2, aside/2, home_row/2, legal/4.

% opponent(A, B): A and B are different players.
opponent(A, B) :- player(A), player(B), A \== B.

% own(S, P, L): P, a piece of the player to move in S, is the top piece at place L.
own(S, P, L) :- turn(S, Pl), top_at(S, P, L), owner(P, Pl).
% foe_at(S, L): the top piece at board place L belongs to a player other than the one to move.
foe_at(S, L) :- turn(S, Pl), place(L), top_at(S, P, L), owner(P, O), O \== Pl.
% holds(S, Pl, L): the top piece at board place L belongs to Pl.
holds(S, Pl, L) :- place(L), top_at(S, P, L), owner(P, Pl).

% row(L, R), col(L, C): the coordinates of board place L (2-D boards: pos(R, C)).
row(L, R) :- place(L), place_coords(L, R, _).
col(L, C) :- place(L), place_coords(L, _, C).
% step(L, M, DR, DC): M is the board place next to L at row + DR, column + DC.
step(L, M, DR, DC) :-
    place(L), place_coords(L, R, C), unit(DR), unit(DC), \+ (DR =:= 0, DC =:= 0),
    R1 is R + DR, C1 is C + DC, M = pos(R1, C1), place(M).
unit(-1).
unit(0).
unit(1).

% rank(Pl, L, N): board place L lies on the N-th row from Pl's home row (1: the home row).
rank(Pl, L, N) :- home_row(Pl, H), place(L), place_coords(L, R, _), N is abs(R - H) + 1.
% ahead(S, F, T, N): board place T lies N rows further from the home row of the player to
% move in S than F does (N < 0: back toward it).
ahead(S, F, T, N) :- turn(S, Pl), rank(Pl, F, NF), rank(Pl, T, NT), N is NT - NF.
% sideways(F, T, D): board places F and T are D columns apart.
sideways(F, T, D) :- col(F, CF), col(T, CT), D is abs(CT - CF).

% in_line(S, Pl, K): Pl's pieces fill K consecutive board places of one row, column or
% diagonal in S (K >= 1; a longer run holds every shorter one).
in_line(S, Pl, K) :-
    player(Pl), holds(S, Pl, pos(R, C)), line_direction(DR, DC),
    R0 is R - DR, C0 is C - DC, \+ holds(S, Pl, pos(R0, C0)),
    run_length(S, Pl, R, C, DR, DC, N), between(1, N, K).
line_direction(0, 1).
line_direction(1, 0).
line_direction(1, 1).
line_direction(1, -1).
% run_length(S, Pl, R, C, DR, DC, N): N of Pl's pieces in a row from (R, C) on, step (DR, DC).
run_length(S, Pl, R, C, DR, DC, N) :-
    (   holds(S, Pl, pos(R, C))
    ->  R1 is R + DR, C1 is C + DC, run_length(S, Pl, R1, C1, DR, DC, N0), N is N0 + 1
    ;   N = 0
    ).

% stuck(S, Pl): Pl is to move in S and has no legal move (by the legal/4 in use: the learned
% one when a theory is checked or learned after legal/4).
stuck(S, Pl) :- turn(S, Pl), \+ legal(S, _, _, _).

% full(S): no board place is empty in S.
full(S) :- \+ empty(S, _).
