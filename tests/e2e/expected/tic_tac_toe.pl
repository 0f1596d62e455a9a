% Tic-tac-toe from one recorded game that x won (the rules `games traces` of such a game
% give, docs/two-player.md): a player places the piece they take from their supply on an
% empty square; three of their pieces in a line win. (A drawn game teaches draw/1.)
legal(A,B,C,D) :- own(A,B,C), supply(C,E), empty(A,D).
wins(A,B) :- in_line(A,B,3).
