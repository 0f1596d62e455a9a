% kb/family.pl — the family example of thesis §1.7.1, with the negative examples the rule
% needs (Progol's `:- Atom.` form). `ilp learn kb/family.pl` learns
%   daughter(A,B) :- parent(B,A), female(A).

:- op(500, fy, #).   % as CProgol and Aleph declare it, for #type places

:- modeh(1, daughter(+person, +person)).
:- modeb(*, parent(+person, -person)).
:- modeb(*, parent(-person, +person)).
:- modeb(1, female(+person)).
:- modeb(1, male(+person)).

person(h). person(m). person(t). person(g). person(e). person(n).

parent(h, m). parent(h, t). parent(g, m). parent(t, e). parent(n, e).
female(h). female(m). female(n). female(e).
male(t). male(g).

daughter(m, h).
daughter(e, t).

:- daughter(t, h).      % t is h's son
:- daughter(h, m).      % the wrong way round
:- daughter(n, e).
:- daughter(g, m).
