% write/1, writeq/1, print/1 and write_canonical/1 on operators, quoting and lists.
show(T) :-
    write(T), write('  |  '), writeq(T), write('  |  '), print(T),
    write('  |  '), write_canonical(T), nl.

main :-
    show('hello world'),
    show([a, 'B', "str", 1.0, -2]),
    show(f(',', '|', '[]', [], '{}', {})),
    show({a, b}),
    show(1 + 2 * 3 - (4 - 5)),
    show((a :- b, c ; d -> e)),
    show(- (1)),
    show(-(-(1))),
    show(1 - -1),
    show(- a),
    show(\+ a),
    show(2 ** -1),
    show(f(a = b, (c, d))),
    show([a|b]),
    show('\n\t\'quoted\''),
    show(f('$VAR'(0), '$VAR'(25), '$VAR'(27))),
    show(p :- q),
    show(a- (b:-c)),
    show([(a, b)]),
    show(- (-)),
    show(1.0e10),
    show(0.000123),
    show(f(;)),
    show((;)).
