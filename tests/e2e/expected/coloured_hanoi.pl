% Coloured Towers of Hanoi (thesis §4.3): only a red disk on a larger green one. (fromto/5,
% which vision also writes, is not the thesis' rule here; `games check` tests it.)
on(A,B) :- colour(B,green), colour(A,red), greatersize(B,A).
% The state-reading rules (legal/4): the top piece to an empty pole, or a piece onto the top
% piece of a pole it may rest on (on/2). `at` and `top_at` say the same of the moved piece
% in the second rule: only a red disk rests on anything, and nothing rests on a red disk,
% so it is always on top (the tie between the two literals goes to `at` by text).
legal(A,B,C,D) :- top_at(A,B,C), empty(A,D).
legal(A,B,C,D) :- at(A,B,C), top_at(A,E,D), on(B,E).
