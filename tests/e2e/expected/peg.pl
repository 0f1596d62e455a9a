% 1D peg solitaire (thesis §4.2): step or jump, direction by colour (blue moves up the
% numbering of the places, red down).
move(A,B,C) :- diff(B,C,-1), colour(A,blue).
move(A,B,C) :- diff(B,C,-2), colour(A,blue).
move(A,B,C) :- diff(B,C,1), colour(A,red).
move(A,B,C) :- diff(B,C,2), colour(A,red).
% The state-reading rule (legal/4): a move of the four above, by the peg standing at the
% place it leaves, into an empty hole.
legal(A,B,C,D) :- at(A,B,C), empty(A,D), move(B,C,D).
