% Hexapawn from one recorded game without a capture (seed 3: three steps, then black has no
% move and white wins; the rules `games traces` of that game give, docs/two-player.md): a
% pawn steps one row ahead, as its player sees it, in its column onto an empty square. One
% win teaches no wins/2, and a game without a capture no capture rule.
legal(A,B,C,D) :- own(A,B,C), empty(A,D), ahead(A,C,D,1), sideways(C,D,0).
