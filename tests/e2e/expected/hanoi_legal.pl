% Towers of Hanoi's state-reading rules alone (legal/4, as in hanoi.pl): from a few short
% random games the state-free on/2 and fromto/5 are not the thesis' (too few moves each),
% but the moves in the states they were made in are enough for these.
legal(A,B,C,D) :- top_at(A,B,C), empty(A,D).
legal(A,B,C,D) :- top_at(A,B,C), top_at(A,E,D), greatersize(E,B).
