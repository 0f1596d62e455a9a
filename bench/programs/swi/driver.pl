% Driver for SWI-Prolog's benchmark suite (github:SWI-Prolog/bench, programs/*.pl; not part
% of this repository), loaded by `bench_prolog --swi-bench DIR` into our engine and into
% swipl alike, beside one program of the suite. Each program defines top/0; this file runs
% it N times the way the suite's run.pl does: a loop of N calls of \+ \+ top (every call's
% bindings and terms are undone before the next), minus the same loop over a goal that does
% nothing. Only standard builtins are used (and a CPU clock each system has), so the same
% file runs on both systems.
%
% ob_bench(+Clock, +N, +Repeats, +Budget) checks that top/0 succeeds (timing that first
% call), then times both loops Repeats times and prints
%     ob_result(Iterations, TopSeconds, EmptySeconds)
% the least CPU time of each loop. Iterations is N, or fewer when Budget > 0 and the first
% call says that Repeats runs of N iterations would take more than Budget CPU seconds (the
% harness then runs the other system with that count). Clock names the CPU clock: `cputime`
% (the `cputime` arithmetic function) or `process_cputime` (SWI's statistics/2 key, user +
% system time). If top/0 fails or raises, it prints ob_failed(Reason) and fails.

ob_bench(Clock, N0, Repeats, Budget) :-
    ob_clock(Clock, T0),
    catch(( top -> Check = ok ; Check = failed ), Error, Check = raised(Error)),
    ob_clock(Clock, T1),
    (   Check == ok
    ->  true
    ;   writeq(ob_failed(Check)), nl, fail
    ),
    First is T1 - T0,
    (   Budget > 0, First * N0 * Repeats > Budget
    ->  N is max(1, floor(Budget / (First * Repeats)))
    ;   N = N0
    ),
    ob_best(Clock, top, N, Repeats, Top),
    ob_best(Clock, ob_nothing, N, Repeats, Empty),
    writeq(ob_result(N, Top, Empty)), nl.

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

% The loop of run.pl: deterministic, each call of Goal in \+ \+.
ob_ntimes(_, N) :-
    N =:= 0, !.
ob_ntimes(Goal, N) :-
    ob_not_not(Goal), !,
    N1 is N - 1,
    ob_ntimes(Goal, N1).

ob_not_not(Goal) :-
    ob_not(Goal), !, fail.
ob_not_not(_).

ob_not(Goal) :-
    call(Goal), !, fail.
ob_not(_).

ob_nothing.
