% All 92 solutions of the 8-queens problem by incremental generate-and-test
% (the Sterling & Shapiro formulation used by the classic benchmark suites).
% Entry points: verify/0 checks the answer, top/0 enumerates every solution once, bench(N) does so N times.

queens(N, Qs) :-
    upto(1, N, Ns),
    place(Ns, [], Qs).

place([], Qs, Qs).
place(Unplaced, Safe, Qs) :-
    pick(Unplaced, Rest, Q),
    safe(Safe, Q, 1),
    place(Rest, [Q|Safe], Qs).

% safe(Placed, Q, D): Q attacks none of Placed diagonally; D is the column distance.
safe([], _, _) :- !.
safe([Y|Ys], X, D) :-
    X =\= Y + D,
    X =\= Y - D,
    D1 is D + 1,
    safe(Ys, X, D1).

pick([X|Xs], Xs, X).
pick([Y|Ys], [Y|Zs], X) :- pick(Ys, Zs, X).

upto(N, N, [N]) :- !.
upto(M, N, [M|Ns]) :-
    M < N,
    M1 is M + 1,
    upto(M1, N, Ns).

top :- queens(8, _), fail.
top.

bench(N) :- between(1, N, _), top, fail.
bench(_).

% verify/0: the workload computes the right answer (checked before timing).
verify :- findall(Qs, queens(8, Qs), All), length(All, 92), All = [[4,2,7,3,6,8,5,1]|_].
