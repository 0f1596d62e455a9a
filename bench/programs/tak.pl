% Takeuchi's function tak(18, 12, 6) — deep recursion with integer arithmetic
% (after E. Tick's Prolog version of R. P. Gabriel's Lisp benchmark; like it, the
% second clause tests X > Y instead of the first clause cutting).
% Entry points: verify/0 checks the answer, top/0 computes it once, bench(N) N times.

tak(X, Y, Z, A) :-
    X =< Y,
    Z = A.
tak(X, Y, Z, A) :-
    X > Y,
    X1 is X - 1,
    tak(X1, Y, Z, A1),
    Y1 is Y - 1,
    tak(Y1, Z, X, A2),
    Z1 is Z - 1,
    tak(Z1, X, Y, A3),
    tak(A1, A2, A3, A).

top :- tak(18, 12, 6, _).

bench(N) :- between(1, N, _), top, fail.
bench(_).

% verify/0: the workload computes the right answer (checked before timing).
verify :- tak(18, 12, 6, A), A == 7.
