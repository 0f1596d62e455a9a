% Hexapawn wrong on purpose: the capture clause of legal/4 left out (pawns only step ahead),
% so more positions leave a player stuck.
legal(A,B,C,D) :- own(A,B,C), empty(A,D), ahead(A,C,D,1), sideways(C,D,0).
wins(A,B) :- at(A,C,D), owner(C,B), rank(B,D,3).
wins(A,B) :- opponent(B,C), stuck(A,C).
