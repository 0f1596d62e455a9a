% Knights and bishops on a 2D board (thesis §4.3), with `games render chess`'s default
% pieces: vision names pieces, not kinds, so each piece's rule is keyed by its colour
% (knights orange and yellow, bishops violet (vision: purple) and blue); squares are pos(Row,Col).
move(A,pos(B,C),pos(D,E)) :- colour(A,orange), xdiff(C,E,1), ydiff(B,D,2).
move(A,pos(B,C),pos(D,E)) :- colour(A,orange), xdiff(C,E,2), ydiff(B,D,1).
move(A,pos(B,C),pos(D,E)) :- colour(A,yellow), xdiff(C,E,1), ydiff(B,D,2).
move(A,pos(B,C),pos(D,E)) :- colour(A,yellow), xdiff(C,E,2), ydiff(B,D,1).
move(A,pos(B,C),pos(D,E)) :- colour(A,purple), xdiff(C,E,F), ydiff(B,D,F).
move(A,pos(B,C),pos(D,E)) :- colour(A,blue), xdiff(C,E,F), ydiff(B,D,F).
% The state-reading rule (legal/4): a move above, by the piece standing on the square it
% leaves, to an empty square, with no piece strictly between (a bishop's diagonal is clear;
% nothing lies between the squares of a knight's jump).
legal(A,B,pos(C,D),pos(E,F)) :- at(A,B,pos(C,D)), empty(A,pos(E,F)), path_clear(A,pos(C,D),pos(E,F)), move(B,pos(C,D),pos(E,F)).
