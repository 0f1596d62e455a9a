% Coloured Towers of Hanoi (thesis §4.3): only a red disk on a larger green one. (fromto/5,
% which vision also writes, is not the thesis' rule here; `games check` tests it.)
on(A,B) :- colour(B,green), colour(A,red), greatersize(B,A).
