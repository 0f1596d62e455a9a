% kb/games.pl — background knowledge shared by every game (thesis §3.3.1).
%
% A game's observations supply the facts these rules read:
%   piece(P).            every game piece found in the first frame
%   size(P, N).          a numeric feature (also height/2, width/2 when measured)
%   colour(P, C).        the colour classifier's answer
%   shape(P, S).         the shape classifier's answer
%   project(L, N).       the number of location cluster L along the board (1D games)
% Lists of pieces at a place run bottom to top: [a,b,c,d] has a at the bottom, d on top.
% (The thesis printed top/2 and bottom/2 for the other order and recursing on the wrong
% argument; the definitions here are the corrected ones.)

:- dynamic piece/1, size/2, height/2, width/2, colour/2, shape/2, project/2.

% --- comparators for numeric features (one family per feature) -------------------------
greatersize(A, B) :- piece(A), piece(B), size(A, SA), size(B, SB), SA > SB.
smallersize(A, B) :- piece(A), piece(B), size(A, SA), size(B, SB), SA < SB.
samesize(A, B) :- piece(A), piece(B), A \== B, size(A, S), size(B, S).
greaterheight(A, B) :- piece(A), piece(B), height(A, HA), height(B, HB), HA > HB.
smallerheight(A, B) :- piece(A), piece(B), height(A, HA), height(B, HB), HA < HB.
greaterwidth(A, B) :- piece(A), piece(B), width(A, WA), width(B, WB), WA > WB.
smallerwidth(A, B) :- piece(A), piece(B), width(A, WA), width(B, WB), WA < WB.

% --- positions along a 1D board --------------------------------------------------------
% A location is a cluster name with project/2, or already a number.
position_index(L, N) :- project(L, N).
position_index(L, L) :- number(L), \+ project(L, _).

% diff(X1, X2, D): D = index(X1) - index(X2); the sign gives the direction of the move.
diff(X1, X2, D) :- position_index(X1, N1), position_index(X2, N2), D is N1 - N2.
% absdiff(X1, X2, D): how many steps apart X1 and X2 are.
absdiff(X1, X2, D) :- diff(X1, X2, D0), D is abs(D0).

% --- 2D boards: squares are pos(Row, Col) ---------------------------------------------
% xdiff/ydiff: absolute difference of column (x) and row (y) coordinates.
xdiff(X1, X2, D) :- number(X1), number(X2), D is abs(X1 - X2).
ydiff(Y1, Y2, D) :- number(Y1), number(Y2), D is abs(Y1 - Y2).

% --- stacks (bottom-to-top lists) ------------------------------------------------------
% top(P, L): P is the last element of L (the piece on top).
top(P, [P]).
top(P, [_|T]) :- top(P, T).
% bottom(P, L): P is the first element of L (the piece at the bottom).
bottom(P, [P|_]).

% --- game states (what stands where in one state of a recording) -----------------------
% A recording's states are named by state/1 (s1, s2, ... in order of first observation) and
% described by the facts vision writes for each of them:
%   at(S, P, L, H).      in state S, piece P stands at place L, H-th from the bottom (1 = bottom)
% Places are numbers 1, 2, ... along a 1D board (x/1), or squares pos(Row, Col) of a 2D board
% (Row from y/1, Col from x/1). Nothing here is one game's rule: what stands where, what is
% empty or on top, and which places lie between two others on a row, column or diagonal.
:- dynamic state/1, at/4, x/1, y/1.

% place(L): L is a place of the board.
place(L) :- \+ y(_), x(L).
place(pos(R, C)) :- y(R), x(C).

% at(S, P, L): piece P stands at place L in state S (at any height).
at(S, P, L) :- at(S, P, L, _).
% top_at(S, P, L): P is the top piece of the stack at L in S.
top_at(S, P, L) :- at(S, P, L, H), H1 is H + 1, \+ at(S, _, L, H1).
% occupied(S, L): something stands at L in S; empty(S, L): L is a place where nothing stands.
occupied(S, L) :- place(L), \+ \+ at(S, _, L, _).
empty(S, L) :- place(L), \+ at(S, _, L, _).

% place_coords(L, Row, Col): a square's row and column; a 1D place is column L of row 0.
place_coords(pos(R, C), R, C).
place_coords(L, 0, L) :- number(L).
% unit_step(D, U): U is the sign of the integer D (-1, 0 or 1).
unit_step(D, 1) :- D > 0.
unit_step(0, 0).
unit_step(D, -1) :- D < 0.
% line_step(A, B, SR, SC): A and B are different places on one row, column or diagonal, and
% (SR, SC) is the unit step from A toward B.
line_step(A, B, SR, SC) :-
    place_coords(A, RA, CA), place_coords(B, RB, CB),
    DR is RB - RA, DC is CB - CA, \+ (DR =:= 0, DC =:= 0),
    ( DR =:= 0 ; DC =:= 0 ; abs(DR) =:= abs(DC) ),
    unit_step(DR, SR), unit_step(DC, SC).
% strictly_between(A, B, M): M is a place strictly between A and B on their row, column or
% diagonal (none when A and B are not on one line, or are neighbours).
strictly_between(A, B, M) :-
    line_step(A, B, SR, SC), place_coords(A, RA, CA), place_coords(B, RB, CB),
    N is max(abs(RB - RA), abs(CB - CA)) - 1, N >= 1,
    between(1, N, K), R is RA + K * SR, C is CA + K * SC, same_kind_place(A, R, C, M).
same_kind_place(pos(_, _), R, C, pos(R, C)).
same_kind_place(L, _, C, C) :- number(L).
% path_clear(S, A, B): no piece stands at a place strictly between A and B in S (true when
% nothing lies between them: neighbours, or places on no common line).
path_clear(S, A, B) :- \+ (strictly_between(A, B, M), at(S, _, M, _)).
% adjacent(A, B): A and B are different places next to each other on a row, column or
% diagonal (1D: one apart; 2D: the eight neighbours of a square).
adjacent(A, B) :- place(A), place(B), line_step(A, B, _, _), \+ strictly_between(A, B, _).
