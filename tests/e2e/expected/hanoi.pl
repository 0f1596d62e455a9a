% Towers of Hanoi (thesis §4.1), in the vocabulary `vision extract` writes.
on(A,B) :- greatersize(B,A).
fromto(A,B,C,D,E) :- top(C,B), top(C,E).
% The state-reading rules (legal/4 over the state vision saw; docs/clause-sets.md): the top
% piece of the place it leaves, to an empty place or onto a larger piece.
legal(A,B,C,D) :- top_at(A,B,C), empty(A,D).
legal(A,B,C,D) :- top_at(A,B,C), top_at(A,E,D), greatersize(E,B).
