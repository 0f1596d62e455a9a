% Driver for SWI-Prolog's benchmark suite (github:SWI-Prolog/bench, programs/*.pl; not part
% of this repository), loaded by `bench_prolog --swi-bench DIR` into our engine and into
% swipl alike, beside one program of the suite. Each program defines top/0; this file runs
% it N times as the suite's run.pl does: N calls of \+ \+ top (every call's bindings and
% terms are undone before the next), minus the same loop over a goal that does nothing.
% Only standard builtins are used (and a CPU clock each system has), so the same file runs
% on both systems.
%
% One difference from run.pl: the loop is failure-driven (between/3 ... fail) where run.pl
% counts down N in a deterministic recursion. Both cost the same per iteration and the
% empty loop is subtracted either way, but without a garbage collector (ours, today) the
% countdown leaves each iteration's N - 1 and environment on the heap, so the peak memory
% would be the driver's rather than the program's. The count program of the table shows
% that cost of a deterministic loop on its own.

% ob_bench(+Clock, +N, +Repeats, +Budget) checks that top/0 succeeds (timing that first
% call), then times both loops Repeats times and prints
%     ob_result(Iterations, TopSeconds, EmptySeconds)
% the least CPU time of each loop. Iterations is N, or fewer when Budget > 0 and Repeats
% runs of N iterations would take more than Budget CPU seconds (the harness then runs the
% other system with that count). Clock names the CPU clock: `cputime`
% (the `cputime` arithmetic function) or `process_cputime` (SWI's statistics/2 key, user +
% system time). If top/0 fails or raises, it prints ob_failed(Reason) and fails.

ob_bench(Clock, N0, Repeats, Budget) :-
    ob_clock(Clock, T0),
    findall(C, ob_check(C), [Check]),    % findall/3 undoes top's terms afterwards
    ob_clock(Clock, T1),
    (   Check == ok
    ->  true
    ;   writeq(ob_failed(Check)), nl, fail
    ),
    First is T1 - T0,
    ob_iterations(Clock, First, N0, Repeats, Budget, N),
    ob_best(Clock, top, N, Repeats, Top),
    ob_best(Clock, ob_nothing, N, Repeats, Empty),
    writeq(ob_result(N, Top, Empty)), nl.

ob_check(Check) :-
    catch(( top -> Check = ok ; Check = failed ), Error, Check = raised(Error)).

% ob_iterations(+Clock, +First, +N0, +Repeats, +Budget, -N): N0, or fewer iterations when
% Repeats runs of N0 would take more than Budget seconds. The first call's time alone can
% be far above a warm call's, so a slow-looking program is timed again over 1, 2, 4, ...
% iterations until that takes 0.2 s or reaches N0.
ob_iterations(_, First, N0, Repeats, Budget, N0) :-
    ( Budget =< 0 ; First * N0 * Repeats =< Budget ), !.
ob_iterations(Clock, _, N0, Repeats, Budget, N) :-
    ob_probe(Clock, 1, N0, PerCall),
    (   PerCall * N0 * Repeats =< Budget
    ->  N = N0
    ;   N is max(1, floor(Budget / (PerCall * Repeats)))
    ).

ob_probe(Clock, K, N0, PerCall) :-
    ob_clock(Clock, T0),
    ob_ntimes(top, K),
    ob_clock(Clock, T1),
    T is T1 - T0,
    (   ( T >= 0.2 ; K >= N0 )
    ->  PerCall is T / K
    ;   K2 is 2 * K,
        ob_probe(Clock, K2, N0, PerCall)
    ).

% ob_best(+Clock, +Goal, +N, +Repeats, -Least): the least CPU seconds of Repeats runs of the
% N-times loop over Goal. findall/3 backtracks between the runs, so each starts afresh.
ob_best(Clock, Goal, N, Repeats, Least) :-
    findall(T, ( between(1, Repeats, _),
                 ob_clock(Clock, T0),
                 ob_ntimes(Goal, N),
                 ob_clock(Clock, T1),
                 T is T1 - T0 ),
            [T|Ts]),
    ob_least(Ts, T, Least).

ob_least([], M, M).
ob_least([X|Xs], M0, M) :-
    (   X < M0 -> ob_least(Xs, X, M) ; ob_least(Xs, M0, M) ).

ob_clock(cputime, T) :-
    T is cputime.
ob_clock(process_cputime, T) :-
    statistics(process_cputime, T).

% The loop: N calls of Goal, each in \+ \+, failure-driven (see the head of this file).
ob_ntimes(Goal, N) :-
    (   between(1, N, _),
        \+ \+ call(Goal),
        fail
    ;   true
    ).

ob_nothing.
