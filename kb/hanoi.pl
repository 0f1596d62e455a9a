% kb/hanoi.pl — Towers of Hanoi (thesis §4.1): the animated and the real dataset's
% observations together. `ilp learn kb/hanoi.pl` learns, from positives alone,
%   on(A,B) :- greatersize(B,A).
%   fromto(A,B,C,D,E) :- top(C,B), top(C,E).
% fromto(From, StackBefore, Piece, To, StackAfter): Piece moved from location From, whose
% pieces were StackBefore, to location To, whose pieces became StackAfter. Stacks are lists
% from bottom to top. (The thesis prints these facts as from/5 and the rule as fromTo/5.)

:- op(500, fy, #).   % as CProgol and Aleph declare it, for #type places

:- modeh(*, on(+piece, +piece)).
:- modeb(1, greatersize(+piece, +piece)).
:- modeb(1, colour(+piece, #colour)).

:- modeh(*, fromto(+loc, +stack, +piece, +loc, +stack)).
:- modeb(1, top(+piece, +stack)).
:- modeb(1, bottom(+piece, +stack)).

% --- types ------------------------------------------------------------------------------
piece(a). piece(b). piece(c). piece(d).      % animated dataset
piece(e). piece(f). piece(g). piece(h).      % real dataset
loc(l1). loc(l2). loc(l3).
colour(red). colour(green). colour(blue). colour(yellow). colour(violet). colour(orange).
% the stacks (bottom-to-top lists) seen in the observations
stack([a,b,c,d]). stack([d]). stack([a,b,c]). stack([c]). stack([c,d]). stack([a,b]).
stack([b]). stack([a,d]). stack([b,c]). stack([b,c,d]). stack([a]). stack([e,f,g,h]).
stack([h]). stack([e,f,g]). stack([g]). stack([g,h]). stack([e,f]). stack([f]).
stack([e,h]). stack([f,g]). stack([f,g,h]). stack([e]).

% --- background knowledge (from kb/games.pl) ------------------------------------------------
greatersize(A, B) :- piece(A), piece(B), size(A, SA), size(B, SB), SA > SB.
top(P, [P]).
top(P, [_|T]) :- top(P, T).
bottom(P, [P|_]).

% --- classifiers on the first frame ----------------------------------------------------
colour(a, yellow). colour(b, red). colour(c, green). colour(d, blue).
size(a, 10). size(b, 8). size(c, 4). size(d, 2).
colour(e, green). colour(f, violet). colour(g, yellow). colour(h, orange).
size(e, 30). size(f, 28). size(g, 8). size(h, 2).

% --- observations: animated dataset (§4.1.1) -----------------------------------------------
on(d, a). on(d, b). on(d, c). on(c, b). on(c, a). on(b, a).
fromto(l1, [a,b,c,d], d, l2, [d]).
fromto(l1, [a,b,c], c, l3, [c]).
fromto(l2, [d], d, l3, [c,d]).
fromto(l1, [a,b], b, l2, [b]).
fromto(l3, [c,d], d, l1, [a,d]).
fromto(l3, [c], c, l2, [b,c]).
fromto(l1, [a,d], d, l2, [b,c,d]).
fromto(l1, [a], a, l3, [a]).
fromto(l2, [b,c,d], d, l3, [a,d]).
fromto(l2, [b,c], c, l1, [c]).
fromto(l3, [a,d], d, l1, [c,d]).
fromto(l2, [b], b, l3, [a,b]).
fromto(l1, [c,d], d, l2, [d]).
fromto(l1, [c], c, l3, [a,b,c]).
fromto(l2, [d], d, l3, [a,b,c,d]).

% --- observations: real dataset (§4.1.2) ---------------------------------------------------
on(h, e). on(h, f). on(h, g). on(g, e). on(g, f). on(f, e).
fromto(l1, [e,f,g,h], h, l2, [h]).
fromto(l1, [e,f,g], g, l3, [g]).
fromto(l2, [h], h, l3, [g,h]).
fromto(l1, [e,f], f, l2, [f]).
fromto(l3, [g,h], h, l1, [e,h]).
fromto(l3, [g], g, l2, [f,g]).
fromto(l1, [e,h], h, l2, [f,g,h]).
fromto(l1, [e], e, l3, [e]).
fromto(l2, [f,g,h], h, l3, [e,h]).
fromto(l2, [f,g], g, l1, [g]).
fromto(l3, [e,h], h, l1, [g,h]).
fromto(l2, [f], f, l3, [e,f]).
fromto(l1, [g,h], h, l2, [h]).
fromto(l1, [g], g, l3, [e,f,g]).
fromto(l2, [h], h, l3, [e,f,g,h]).
