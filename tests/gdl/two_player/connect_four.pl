% Connect Four as `ilp learn` learns it from `games traces connect-four --columns 4 --rows 4
% --games 10 --seed 1` (kb/grid.pl, kb/bias/two_player.pl; tests/games/two_player_pipeline.sh
% checks it still does); it holds on 7x6 as well.
legal(A,B,C,D) :- own(A,B,C), supply(C,E), empty(A,D), row(D,1).
legal(A,B,C,D) :- own(A,B,C), supply(C,E), empty(A,D), step(D,F,-1,0), occupied(A,F).
wins(A,B) :- in_line(A,B,4).
draw(A) :- full(A).
