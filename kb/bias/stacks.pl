% kb/bias/stacks.pl — the learning bias for a stacks game (Towers of Hanoi): pieces were
% seen resting on other pieces, so on(Upper, Lower) is a target. A clause set names it
% before its board's bias (`:- ensure_loaded(bias/stacks).` then
% `:- ensure_loaded(bias/board_1d).`), so on/2 is learned first, as the thesis does.

:- dynamic piece/1.

:- modeh(*, on(+piece, +piece)).

% The learned on/2 may be used by legal/4 (the top piece of the target place); on/2 itself
% keeps the thesis' vocabulary (no recursion).
:- modeb(*, on(+piece, +piece)).
:- determination(on/2, colour/2).
:- determination(on/2, greatersize/2).
:- determination(on/2, greaterheight/2).
:- determination(legal/4, on/2).
