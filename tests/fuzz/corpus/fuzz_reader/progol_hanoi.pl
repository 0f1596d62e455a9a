% Hanoi-like
:- set(noise, 0)?
:- set(c, 3).
:- modeh(1, on(+disc, +disc))?
:- modeb(*, greatersize(+disc, -disc)).
:- determination(on/2, greatersize/2).
:- dynamic seen/1.
greatersize(b, a).
greatersize(c, b).
greatersize(X, Y) :- bigger(X, Z), greatersize(Z, Y).
on(a, b).
on(b, c).
:- on(c, a).
p(X) :- X = [1, 2.0, 'a b' | _], \+ q(X), !, ( a -> b ; c ).
q(-1, - 1, 1.0e10, "ab", f(-), 0'a, [], '[]', {x, y}).
