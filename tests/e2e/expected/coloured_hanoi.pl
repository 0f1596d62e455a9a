% Coloured Towers of Hanoi (thesis §4.3): only a red disk on a larger green one; the moved
% piece is on top before and after (fromto/5, as in Hanoi).
on(A,B) :- colour(B,green), colour(A,red), greatersize(B,A).
fromto(A,B,C,D,E) :- top(C,B), top(C,E).
