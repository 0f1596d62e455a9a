% kb/peg.pl — 1D peg solitaire (thesis §4.2). Five holes l1..l5 in a row, blue pegs p1 and
% p2 start on the left, red pegs p3 and p4 on the right; a peg steps into the empty hole
% next to it or jumps over one peg into it. move(Peg, From, To) are the observed moves.
% `ilp learn kb/peg.pl` learns, from positives alone, the four rules
%   move(A,B,C) :- diff(B,C,-1), colour(A,blue).     move(A,B,C) :- diff(B,C,-2), colour(A,blue).
%   move(A,B,C) :- diff(B,C,1), colour(A,red).       move(A,B,C) :- diff(B,C,2), colour(A,red).
% (The thesis prints the holes as 11..15; its text calls them l1..l5.)

:- op(500, fy, #).   % as CProgol and Aleph declare it, for #type places

:- modeh(*, move(+peg, +hole, +hole)).
:- modeb(1, diff(+hole, +hole, #int)).
:- modeb(1, colour(+peg, #colour)).

% --- types ------------------------------------------------------------------------------
peg(p1). peg(p2). peg(p3). peg(p4).
hole(l1). hole(l2). hole(l3). hole(l4). hole(l5).
colour(red). colour(blue). colour(yellow). colour(green).

% --- background knowledge (from kb/games.pl) ------------------------------------------------
project(l1, 1). project(l2, 2). project(l3, 3). project(l4, 4). project(l5, 5).
diff(X1, X2, D) :- project(X1, N1), project(X2, N2), D is N1 - N2.

% --- classifiers -------------------------------------------------------------------------
colour(p1, blue). colour(p2, blue). colour(p3, red). colour(p4, red).

% --- observations (§4.2.1) -------------------------------------------------------------
move(p1, l1, l2). move(p1, l1, l3). move(p1, l2, l4). move(p1, l2, l3).
move(p1, l3, l4). move(p1, l3, l5). move(p1, l4, l5).
move(p2, l2, l3). move(p2, l2, l4). move(p2, l3, l4). move(p2, l3, l5). move(p2, l4, l5).
move(p3, l4, l3). move(p3, l4, l2). move(p3, l3, l1). move(p3, l3, l2). move(p3, l2, l1).
move(p4, l2, l1). move(p4, l3, l1). move(p4, l3, l2). move(p4, l4, l3). move(p4, l4, l2).
move(p4, l5, l3). move(p4, l5, l4).
