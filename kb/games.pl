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
