% kb/rules/chess.pl — the true rules of the knights-and-bishops board game (thesis §4.3):
% squares are pos(Row, Col) as in kb/games.pl (square(L, Row, Col) names them); a knight
% jumps (1,2) or (2,1); a bishop slides diagonally over empty squares; the target square
% must be empty (no captures). There is no goal: the game is free play.
% Self-contained; state terms as in kb/rules/hanoi.pl (each stack holds at most one piece).
%   move(Kind, pos(R1,C1), pos(R2,C2))   the thesis' piece moves (on an empty board)
%   legal(State, P, F, T)                 P may move from square F to square T in State
%   goal(State)                           never true (free play)

xdiff(X1, X2, D) :- D is abs(X1 - X2).
ydiff(Y1, Y2, D) :- D is abs(Y1 - Y2).

% As the thesis learned them (A,C rows; B,D columns), plus "a bishop moves at all".
move(bishop, pos(A, B), pos(C, D)) :- xdiff(B, D, E), ydiff(A, C, E), E > 0.
move(knight, pos(A, B), pos(C, D)) :- xdiff(B, D, 1), ydiff(A, C, 2).
move(knight, pos(A, B), pos(C, D)) :- xdiff(B, D, 2), ydiff(A, C, 1).

legal(State, P, F, T) :-
    member(place(F, [P]), State), kind(P, K),
    square(F, R1, C1),
    member(place(T, []), State), square(T, R2, C2),
    move(K, pos(R1, C1), pos(R2, C2)),
    path_clear(K, State, R1, C1, R2, C2).

path_clear(knight, _, _, _, _, _).
path_clear(bishop, State, R1, C1, R2, C2) :-
    step(R1, R2, DR), step(C1, C2, DC),
    R is R1 + DR, C is C1 + DC,
    clear_until(State, R, C, R2, C2, DR, DC).

step(A, B, 1) :- B > A.
step(A, B, -1) :- B < A.

% Every square strictly between the start and (R2, C2) is empty.
clear_until(_, R, C, R, C, _, _).
clear_until(State, R, C, R2, C2, DR, DC) :-
    R =\= R2,
    square(L, R, C), member(place(L, []), State),
    Rn is R + DR, Cn is C + DC,
    clear_until(State, Rn, Cn, R2, C2, DR, DC).

goal(_) :- fail.
