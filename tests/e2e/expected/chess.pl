% Knights and bishops on a 2D board (thesis §4.3), with `games render chess`'s default
% pieces: vision names pieces, not kinds, so each piece's rule is keyed by its colour
% (knights orange and yellow, bishops violet (vision: purple) and blue); squares are pos(Row,Col).
move(A,pos(B,C),pos(D,E)) :- colour(A,orange), xdiff(C,E,1), ydiff(B,D,2).
move(A,pos(B,C),pos(D,E)) :- colour(A,orange), xdiff(C,E,2), ydiff(B,D,1).
move(A,pos(B,C),pos(D,E)) :- colour(A,yellow), xdiff(C,E,1), ydiff(B,D,2).
move(A,pos(B,C),pos(D,E)) :- colour(A,yellow), xdiff(C,E,2), ydiff(B,D,1).
move(A,pos(B,C),pos(D,E)) :- colour(A,purple), xdiff(C,E,F), ydiff(B,D,F).
move(A,pos(B,C),pos(D,E)) :- colour(A,blue), xdiff(C,E,F), ydiff(B,D,F).
