% Hexapawn as `ilp learn` learns it from `games traces hexapawn --games 20 --seed 1`
% (kb/grid.pl, kb/bias/two_player.pl; tests/games/two_player_pipeline.sh checks it still does).
legal(A,B,C,D) :- own(A,B,C), empty(A,D), ahead(A,C,D,1), sideways(C,D,0).
legal(A,B,C,D) :- own(A,B,C), foe_at(A,D), ahead(A,C,D,1), sideways(C,D,1).
wins(A,B) :- at(A,C,D), owner(C,B), rank(B,D,3).
wins(A,B) :- opponent(B,C), stuck(A,C).
