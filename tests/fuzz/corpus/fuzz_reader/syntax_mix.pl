p(X) :- X = [1, 2.0, 'a b' | T], \+ q(X), !, ( a -> b ; c ).
q(-1, - 1, 1.0e10, "ab", `cd`, f(-), 0'a, 0''', [], '[]', {x, y}, 0x1F, 0b101, 0o7).
:- op(700, xfx, likes).
mary likes wine.
a:-b|c.
'\x41\\n'(z). /* c */ x :- - (-(1)), a- -1, 1.5E-3.
