% Cryptomultiplication (after P. Van Roy's benchmark): find the digits of
%       OEE
%    x   EE
%    ------
%      EOEE
%      EOE
%    ------
%      OOEE        where E is an even digit and O an odd one,
% with digit lists least significant digit first.
% Entry points: verify/0 checks the answer, top/0 finds the answer once, bench(N) N times.

top :-
    odd(A), even(B), even(C),
    even(E),
    times([C,B,A], E, [I,H,G,F|X]),
    lead_even(F), odd(G), even(H), even(I), zeros(X),
    lead_even(D),
    times([C,B,A], D, [L,K,J|Y]),
    lead_even(J), odd(K), even(L), zeros(Y),
    plus_digits([I,H,G,F], [0,L,K,J], [P,O,N,M|Z]),
    odd(M), odd(N), even(O), even(P), zeros(Z).

% plus_digits(As, Bs, Cs): Cs is the digit list of As + Bs.
plus_digits(As, Bs, Cs) :- plus_digits(As, Bs, 0, Cs).

plus_digits([A|As], [B|Bs], Carry, [C|Cs]) :- !,
    S is A + B + Carry,
    C is S mod 10,
    Carry1 is S // 10,
    plus_digits(As, Bs, Carry1, Cs).
plus_digits([], Bs, 0, Bs) :- !.
plus_digits(As, [], 0, As) :- !.
plus_digits([], [B|Bs], Carry, [C|Cs]) :- !,
    S is B + Carry,
    Carry1 is S // 10,
    C is S mod 10,
    plus_digits([], Bs, Carry1, Cs).
plus_digits([A|As], [], Carry, [C|Cs]) :- !,
    S is A + Carry,
    Carry1 is S // 10,
    C is S mod 10,
    plus_digits([], As, Carry1, Cs).
plus_digits([], [], Carry, [Carry]).

% times(As, D, Bs): Bs is the digit list of As * D for a digit D.
times(As, D, Bs) :- times(As, D, 0, Bs).

times([A|As], D, Carry, [B|Bs]) :-
    P is A * D + Carry,
    B is P mod 10,
    Carry1 is P // 10,
    times(As, D, Carry1, Bs).
times([], _, Carry, [C, Cend]) :-
    C is Carry mod 10,
    Cend is Carry // 10.

zeros([]).
zeros([0|Ds]) :- zeros(Ds).

odd(1). odd(3). odd(5). odd(7). odd(9).
even(0). even(2). even(4). even(6). even(8).
lead_even(2). lead_even(4). lead_even(6). lead_even(8).

bench(N) :- between(1, N, _), top, fail.
bench(_).

% verify/0: the workload computes the right answer (checked before timing).
verify :- findall(x, top, L), length(L, 1).
