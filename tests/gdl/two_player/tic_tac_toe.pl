% Tic-tac-toe as `ilp learn` learns it from `games traces tic-tac-toe --games 2 --seed 1`
% (kb/grid.pl, kb/bias/two_player.pl; tests/games/two_player_pipeline.sh checks it still does).
legal(A,B,C,D) :- own(A,B,C), supply(C,E), empty(A,D).
wins(A,B) :- in_line(A,B,3).
draw(A) :- full(A).
