% Towers of Hanoi (thesis §4.1), in the vocabulary `vision extract` writes.
on(A,B) :- greatersize(B,A).
fromto(A,B,C,D,E) :- top(C,B), top(C,E).
