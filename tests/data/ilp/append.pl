% append/3 from examples, as CProgol learns it: a base case with [] in the head and a
% recursive clause that takes the head of the first list across. append/3 is also a
% library predicate: a target is always the user's, so the library's definition plays no
% part (the examples and the clauses learned so far say what append/3 is).
%     append([],A,A).
%     append([A|B],C,[A|D]) :- append(B,C,D).
:- modeh(1, append([], +list, -list)).
:- modeh(1, append([+any|+list], +list, [-any|-list])).
:- modeb(1, append(+list, +list, -list)).

list([]).
any(X) :- member(X, [1,2,3,4,5]).

append([], [], []).
append([], [1], [1]).
append([], [2,3], [2,3]).
append([1], [], [1]).
append([1,2], [3], [1,2,3]).
append([2,3], [4], [2,3,4]).
append([3], [4], [3,4]).
append([4], [5], [4,5]).
append([1,2,3], [4,5], [1,2,3,4,5]).
append([2,3], [4,5], [2,3,4,5]).
append([3], [4,5], [3,4,5]).
append([4,5], [], [4,5]).
append([5], [], [5]).
append([2], [3], [2,3]).
append([], [3], [3]).
append([], [4], [4]).
append([], [4,5], [4,5]).
append([], [5], [5]).
append([5], [1], [5,1]).

:- append([1], [2], [2,1]).
:- append([], [1], []).
:- append([1,2], [3], [1,3]).
:- append([1], [], []).
