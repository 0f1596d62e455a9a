% Tic-tac-toe wrong on purpose: two in a line wins, so in some reachable states wins/2 holds
% for both players (the first in turn order has won: LearnedTurns and the GDL export agree).
legal(A,B,C,D) :- own(A,B,C), supply(C,E), empty(A,D).
wins(A,B) :- in_line(A,B,2).
draw(A) :- full(A).
