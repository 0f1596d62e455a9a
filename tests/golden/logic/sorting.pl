% sort/2, msort/2, keysort/2, sort/4 and setof/3 in the standard order of terms.
main :-
    L = [b, 3, f(a), a, 1.0, "s", g(a, b), 3, f(b), -1, [x], []],
    msort(L, M), print(M), nl,
    sort(L, S), print(S), nl,
    keysort([b-1, a-2, c-0, a-1], K), print(K), nl,
    sort(0, @>=, [1, 3, 2, 3], D), print(D), nl,
    sort(1, @<, [f(2, a), f(1, b), f(2, c)], S1), print(S1), nl,
    setof(X-Y, member(X-Y, [z-1, a-2, m-3, a-1]), Set), print(Set), nl,
    write(done), nl.
