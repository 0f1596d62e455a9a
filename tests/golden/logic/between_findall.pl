% between/3 with findall/3, bagof/3, setof/3 (with ^), forall/2 and aggregate_all/3.
age(peter, 7). age(ann, 11). age(pat, 8). age(tom, 5). age(mike, 11).

main :-
    findall(X, between(1, 5, X), L), write(L), nl,
    findall(X-Y, (between(1, 3, X), between(X, 3, Y)), Pairs), write(Pairs), nl,
    ( bagof(X, between(5, 1, X), B) -> write(B) ; write(no_bag) ), nl,
    findall(A-Ns, bagof(N, age(N, A), Ns), Groups), write(Groups), nl,
    setof(A, N^age(N, A), Ages), write(Ages), nl,
    setof(A-N, age(N, A), ByAge), write(ByAge), nl,
    aggregate_all(count, age(_, _), Count), write(Count), nl,
    aggregate_all(sum(A), age(_, A), Sum), write(Sum), nl,
    aggregate_all(max(A), age(_, A), Max), write(Max), nl,
    ( forall(age(_, A), A > 4) -> write(all_older_than_4) ; write(some_young) ), nl,
    findall(X, (between(1, 20, X), X mod 7 =:= 0), Sevens), write(Sevens), nl.
