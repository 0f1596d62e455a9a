% The sieve of Eratosthenes on the dynamic database: the candidates 2..N are asserted
% as cand/1 facts; the first one left is retracted as the next prime P, and the
% multiples of P from P*P on are retracted one by one (found by their argument).
% Entry points: verify/0 checks the answer, top/0 sieves up to 20,000 once, bench(N)
% does so N times; primes(N, Ps) for timing by hand.

:- dynamic cand/1.

primes(N, Ps) :-
    retractall(cand(_)),
    forall(between(2, N, I), assertz(cand(I))),
    sieve(N, Ps).

sieve(N, [P|Ps]) :-
    retract(cand(P)),
    !,
    P2 is P * P,
    strike(P2, P, N),
    sieve(N, Ps).
sieve(_, []).

strike(M, _, N) :- M > N, !.
strike(M, P, N) :-
    ( retract(cand(M)) -> true ; true ),
    M1 is M + P,
    strike(M1, P, N).

top :- primes(20000, _).

bench(N) :- between(1, N, _), top, fail.
bench(_).

verify :-
    primes(100, Ps),
    length(Ps, 25),
    last(Ps, 97),
    primes(20000, Qs),
    length(Qs, 2262).
