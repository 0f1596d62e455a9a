% kb/bias/goal.pl — the learning bias for where a game starts and where it ends: start/1 and
% goal/1, learned from the states `vision extract` saw. A clause set names it after its
% board's bias (`:- ensure_loaded(bias/goal).`): its examples are start(First) positive and
% start(S) negative for every other state of the recording, and, unless `vision extract
% --no-goal` (free play) or the recording ends in a state seen before, goal(Last) positive and
% goal(S) negative for every other state (docs/clause-sets.md).
%
% A state is described by what stands where: at(State, Piece, Place, Level) with the place
% and level as constants (1-D boards: a place number; 2-D: pos(Row, Col)), and what tells
% the pieces apart (colour/2, greatersize/2). Both
% targets are learned by relative least general generalisation of their positives' bottom
% clauses (`:- lgg(...)`): one clause per group of positives whose lgg covers no negative, so
% one recording gives its final state's description, and the pieces are variables kept
% apart by their colours and sizes. Nothing here is one game's goal.

:- op(500, fy, #).   % as CProgol and Aleph declare it, for #type places
:- dynamic state/1, piece/1, at/4.

% The levels of a stack: 1 at the bottom, as many as the pieces (type of at/4's level).
level(H) :- at(_, _, _, H).

:- modeh(1, goal(+state)).
:- modeh(1, start(+state)).

% The empty places are not named: every piece's place is in the description, so they follow,
% and a determination is per predicate, not per mode — `empty(+state, #loc)` here would
% reach legal/4 too (which may use empty/2), giving its bottom clauses one constant literal
% per empty place (21 on chess's 5x5 board) and its search far more to try.
:- modeb(*, at(+state, -piece, #loc, #level)).                 % 1-D boards
:- modeb(*, at(+state, -piece, pos(#row, #col), #level)).      % 2-D boards
:- modeb(1, colour(+piece, #colour)).
:- modeb(*, greatersize(+piece, +piece)).

:- determination(goal/1, at/4).
:- determination(goal/1, colour/2).
:- determination(goal/1, greatersize/2).
:- determination(start/1, at/4).
:- determination(start/1, colour/2).
:- determination(start/1, greatersize/2).

:- lgg(goal/1).
:- lgg(start/1).
