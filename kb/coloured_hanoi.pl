% kb/coloured_hanoi.pl — the coloured Towers of Hanoi variant (thesis §4.3): besides the
% size rule, a red piece may only go on a green one. Shapes are given as distractors.
% `ilp learn kb/coloured_hanoi.pl` learns, from positives alone,
%   on(A,B) :- colour(A,red), colour(B,green), greatersize(B,A).
% (the thesis' rule with its literals in another order; its printed version swaps the two
% colours, contradicting its own description of the game.)

:- op(500, fy, #).   % as CProgol and Aleph declare it, for #type places

:- modeh(*, on(+piece, +piece)).
:- modeb(1, colour(+piece, #colour)).
:- modeb(1, shape(+piece, #shape)).
:- modeb(1, greatersize(+piece, +piece)).

% --- types ------------------------------------------------------------------------------
piece(r1). piece(r3). piece(r5). piece(r7).
piece(g2). piece(g4). piece(g6). piece(g8).
piece(y1). piece(y2). piece(b6). piece(b9).
colour(red). colour(green). colour(yellow). colour(blue).
shape(cylinder). shape(cube). shape(sphere).

% --- background knowledge (from kb/games.pl) ------------------------------------------------
greatersize(A, B) :- piece(A), piece(B), size(A, SA), size(B, SB), SA > SB.

% --- classifiers: reds and greens interleave in size, so colour alone is not the rule ---
colour(r1, red). colour(r3, red). colour(r5, red). colour(r7, red).
colour(g2, green). colour(g4, green). colour(g6, green). colour(g8, green).
colour(y1, yellow). colour(y2, yellow). colour(b6, blue). colour(b9, blue).
size(r1, 1). size(r3, 3). size(r5, 5). size(r7, 7).
size(g2, 2). size(g4, 4). size(g6, 6). size(g8, 8).
size(y1, 1). size(y2, 2). size(b6, 6). size(b9, 9).
shape(r1, cylinder). shape(r3, cube). shape(r5, cylinder). shape(r7, cube).
shape(g2, cube). shape(g4, cylinder). shape(g6, cube). shape(g8, cylinder).
shape(y1, sphere). shape(y2, cube). shape(b6, sphere). shape(b9, cylinder).

% --- observations: every red piece seen on every larger green one ----------------------
on(r1, g2). on(r1, g4). on(r1, g6). on(r1, g8).
on(r3, g4). on(r3, g6). on(r3, g8).
on(r5, g6). on(r5, g8).
on(r7, g8).
