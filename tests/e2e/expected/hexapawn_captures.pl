% Hexapawn from one recorded game with three captures (seed 5: black wins on white's home
% row; the rule `games traces` of that game gives, docs/two-player.md). Six moves, three of
% them captures, are too few for the two true clauses: the learner covers all six with one
% over-special clause (the target square has a neighbour one row up and one column left),
% from vision's clause set as from the traces'. The traces need 10-20 games for the rules.
legal(A,B,C,D) :- own(A,B,C), ahead(A,C,D,1), step(D,E,1,-1).
