% A tail-recursive counting loop to 10^7: one arithmetic step, one deterministic call and
% one first-argument choice per iteration. Run by bench_prolog --swi-bench beside SWI's
% suite (top/0 once per iteration of the driver), on our engine and on swipl.

top :- count(0, 10000000).

count(N, N) :- !.
count(I, N) :- I1 is I + 1, count(I1, N).
