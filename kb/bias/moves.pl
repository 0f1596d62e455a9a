% kb/bias/moves.pl — the learning bias for a game whose pieces were never seen on other
% pieces (peg solitaire, chess pieces): where a piece may go does not depend on what it
% lands on, so the state-reading legal/4 may build on the learned state-free move/3 (where
% the piece may go) and add what the state says (the piece stands there, the target is
% empty, nothing is in the way). A clause set names it after its board's bias
% (`:- ensure_loaded(bias/board_1d).` then `:- ensure_loaded(bias/moves).`); move/3 is then
% learned before legal/4, which calls it.
%
% Why not for stacks games: there any piece may go from any place to any other, so move/3
% has no rule (the empty body is never learned from positives alone, docs/learner.md) and its
% learned clauses are special cases of the few moves seen; legal/4 built on them would only
% allow those. Stacks games use the learned on/2 instead (kb/bias/stacks.pl).

:- modeb(1, move(+piece, +loc, +loc)).                         % 1-D boards
:- modeb(1, move(+piece, pos(+row, +col), pos(+row, +col))).   % 2-D boards
:- determination(legal/4, move/3).

% The state-reading rule is move/3 plus three conditions on the state (at/3, empty/2,
% path_clear/3): five literals, head included.
:- set(clauselength, 5).
