% Symbolic differentiation (after D. H. D. Warren's deriv benchmarks): the derivative
% of a product (ops8), of ten nested logs (log10) and of ten nested quotients
% (divide10), with respect to x.
% Entry points: verify/0 checks the answer, top/0 runs the three once, bench(N) N times.

top :- ops8, log10, divide10.

ops8 :- d((x+1)*((x^2+2)*(x^3+3)), x, _).
log10 :- d(log(log(log(log(log(log(log(log(log(log(x)))))))))), x, _).
divide10 :- d(((((((((x/x)/x)/x)/x)/x)/x)/x)/x)/x, x, _).

% d(Expr, X, DExpr): DExpr is d Expr / d X, unsimplified.
d(U+V, X, DU+DV) :- !, d(U, X, DU), d(V, X, DV).
d(U-V, X, DU-DV) :- !, d(U, X, DU), d(V, X, DV).
d(U*V, X, DU*V+U*DV) :- !, d(U, X, DU), d(V, X, DV).
d(U/V, X, (DU*V-U*DV)/(V^2)) :- !, d(U, X, DU), d(V, X, DV).
d(U^N, X, DU*N*(U^N1)) :- !, integer(N), N1 is N - 1, d(U, X, DU).
d(-U, X, -DU) :- !, d(U, X, DU).
d(exp(U), X, exp(U)*DU) :- !, d(U, X, DU).
d(log(U), X, DU/U) :- !, d(U, X, DU).
d(X, X, 1) :- !.
d(_, _, 0).

bench(N) :- between(1, N, _), top, fail.
bench(_).

% verify/0: the workload computes the right answer (checked before timing).
verify :- d(x^2*x, x, D), D == 1*2*x^1*x+x^2*1, d(log(x)/x, x, Q), Q == (1/x*x-log(x)*1)/x^2.
