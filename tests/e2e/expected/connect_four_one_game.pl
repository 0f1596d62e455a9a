% Connect Four 5x4 from one recorded game that red won in 11 moves (seed 3; the rules
% `games traces` of that game give, docs/two-player.md): a player places the disc they take
% from their supply on an empty square with a square above it (no drop of that game reached
% the top row, so the one clause is over-special: the drop rule, row 1 or an occupied square
% below, needs more games); four of their discs in a line win.
legal(A,B,C,D) :- own(A,B,C), supply(C,E), empty(A,D), step(D,F,1,0).
wins(A,B) :- in_line(A,B,4).
