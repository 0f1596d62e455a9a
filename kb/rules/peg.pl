% kb/rules/peg.pl — the true rules of 1D peg solitaire (frogs and toads; thesis §4.2): blue
% pegs start on the left and move right, red pegs start on the right and move left; a peg
% steps one place into the empty hole or jumps over one peg into it. Locations are numbered
% along the board by project/2 (as in kb/games.pl). Self-contained; state terms as in
% kb/rules/hanoi.pl (each stack here holds at most one peg).
%   move(P, From, To)        the thesis' move/3: P may go From -> To (ignoring occupancy)
%   legal(State, P, F, T)    the move is legal in State
%   goal(State)              reds on the left, blues on the right, the hole in the middle

% diff(X1, X2, D): D = number(X1) - number(X2).
diff(X1, X2, D) :- project(X1, N1), project(X2, N2), D is N1 - N2.

% The four rules the thesis learned (blue moves up the numbering, red down).
move(A, B, C) :- diff(B, C, -1), colour(A, blue).
move(A, B, C) :- diff(B, C, -2), colour(A, blue).
move(A, B, C) :- diff(B, C, 1), colour(A, red).
move(A, B, C) :- diff(B, C, 2), colour(A, red).

legal(State, P, F, T) :-
    member(place(F, [P]), State),
    member(place(T, []), State),
    move(P, F, T),
    over_a_peg(State, F, T).

% A step needs nothing; a jump goes over the peg between.
over_a_peg(_, F, T) :- diff(F, T, D), D * D =:= 1.
over_a_peg(State, F, T) :-
    diff(F, T, D), D * D =:= 4,
    project(F, NF), project(T, NT), NM is (NF + NT) // 2,
    project(M, NM), member(place(M, [_]), State).

goal(State) :- \+ misplaced(State).
misplaced(State) :- member(place(L, [P]), State), project(L, N), hole(H), colour(P, red), N > H.
misplaced(State) :- member(place(L, [P]), State), project(L, N), hole(H), colour(P, blue), N < H.
misplaced(State) :- member(place(L, [_]), State), project(L, N), hole(N).
% The middle location (where the hole starts and ends).
hole(H) :- findall(N, project(_, N), Ns), length(Ns, K), H is (K + 1) // 2.
