% Naive reverse of a 30-element list (after D. H. D. Warren's classic benchmark).
% One call of nrev30/0 performs 496 logical inferences: 31 calls of nrev/2 and
% 465 calls of app/3 (1+2+...+30), which is what LIPS figures count.
% Entry points: verify/0 checks the answer, top/0 runs the workload once, bench(N) runs it N times.

nrev30 :-
    nrev([1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,
          16,17,18,19,20,21,22,23,24,25,26,27,28,29,30], _).

nrev([], []).
nrev([H|T], R) :-
    nrev(T, RT),
    app(RT, [H], R).

app([], L, L).
app([H|T], L, [H|R]) :-
    app(T, L, R).

top :- nrev30.

bench(N) :- between(1, N, _), top, fail.
bench(_).

% verify/0: the workload computes the right answer (checked before timing).
verify :- numlist(1, 30, L), nrev(L, R), reverse(L, R).
