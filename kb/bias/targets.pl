% kb/bias/targets.pl — which body predicates each target may use on any board (loaded by
% kb/bias/board_1d.pl and kb/bias/board_2d.pl, which add their coordinate differences:
% diff/3; xdiff/3, ydiff/3). The state-free targets keep the thesis' vocabulary; the
% state-reading legal(State, Piece, From, To) has it and kb/games.pl's state predicates.

:- determination(move/3, colour/2).
:- determination(move/3, greatersize/2).
:- determination(move/3, greaterheight/2).
:- determination(fromto/5, colour/2).
:- determination(fromto/5, greatersize/2).
:- determination(fromto/5, greaterheight/2).
:- determination(fromto/5, top/2).
:- determination(fromto/5, bottom/2).
:- determination(legal/4, colour/2).
:- determination(legal/4, greatersize/2).
:- determination(legal/4, greaterheight/2).
:- determination(legal/4, at/3).
:- determination(legal/4, top_at/3).
:- determination(legal/4, empty/2).
:- determination(legal/4, occupied/2).
:- determination(legal/4, path_clear/3).
:- determination(legal/4, adjacent/2).
