% Tic-tac-toe wrong on purpose: legal/4 without supply/2, so a player may also move one of
% their pieces already on the board to an empty square.
legal(A,B,C,D) :- own(A,B,C), empty(A,D).
wins(A,B) :- in_line(A,B,3).
draw(A) :- full(A).
