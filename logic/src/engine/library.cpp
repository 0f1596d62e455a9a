// The system library, written in Prolog and loaded into every Program at start-up:
// lists, control helpers, bagof/setof, DCG translation, portray_clause/listing, and
// no-op declarations for Progol/Aleph directives so learning files load in `ilp run`.
#include "engine/machine.hpp"

namespace onlooker::logic::engine {

std::string_view system_library_text() {
  static const char* text = R"PL(
% --- control
once(G) :- call(G), !.
ignore(G) :- (call(G) -> true ; true).
forall(C, A) :- \+ (call(C), \+ call(A)).
repeat.
repeat :- repeat.

% --- lists
append([], L, L).
append([H|T], L, [H|R]) :- append(T, L, R).
append([], []).
append([L|Ls], As) :- append(L, Ws, As), append(Ls, Ws).
member(X, [X|_]).
member(X, [_|T]) :- member(X, T).
memberchk(X, L) :- member(X, L), !.
reverse(L, R) :- '$reverse'(L, [], R).
'$reverse'([], A, A).
'$reverse'([H|T], A, R) :- '$reverse'(T, [H|A], R).
nth0(I, L, E) :- integer(I), !, I >= 0, '$nth'(I, L, E).
nth0(I, L, E) :- var(I), '$nth_gen'(L, E, 0, I).
nth1(I, L, E) :- integer(I), !, I >= 1, I0 is I - 1, '$nth'(I0, L, E).
nth1(I, L, E) :- var(I), '$nth_gen'(L, E, 1, I).
'$nth'(0, [E|_], E) :- !.
'$nth'(I, [_|T], E) :- I1 is I - 1, '$nth'(I1, T, E).
'$nth_gen'([E|_], E, B, B).
'$nth_gen'([_|T], E, B0, B) :- B1 is B0 + 1, '$nth_gen'(T, E, B1, B).
last([X|Xs], L) :- '$last'(Xs, X, L).
'$last'([], L, L).
'$last'([X|Xs], _, L) :- '$last'(Xs, X, L).
sum_list(L, S) :- '$sum_list'(L, 0, S).
'$sum_list'([], S, S).
'$sum_list'([X|Xs], A, S) :- A1 is A + X, '$sum_list'(Xs, A1, S).
sumlist(L, S) :- sum_list(L, S).
max_list([H|T], M) :- '$max_list'(T, H, M).
'$max_list'([], M, M).
'$max_list'([H|T], A, M) :- (H > A -> A1 = H ; A1 = A), '$max_list'(T, A1, M).
min_list([H|T], M) :- '$min_list'(T, H, M).
'$min_list'([], M, M).
'$min_list'([H|T], A, M) :- (H < A -> A1 = H ; A1 = A), '$min_list'(T, A1, M).
max_member(M, L) :- '$max_member'(L, M).
'$max_member'([H|T], M) :- '$max_member_'(T, H, M).
'$max_member_'([], M, M).
'$max_member_'([H|T], A, M) :- (H @> A -> A1 = H ; A1 = A), '$max_member_'(T, A1, M).
min_member(M, L) :- '$min_member'(L, M).
'$min_member'([H|T], M) :- '$min_member_'(T, H, M).
'$min_member_'([], M, M).
'$min_member_'([H|T], A, M) :- (H @< A -> A1 = H ; A1 = A), '$min_member_'(T, A1, M).
numlist(L, H, []) :- L > H, !.
numlist(L, H, [L|T]) :- L1 is L + 1, numlist(L1, H, T).
select(X, [X|T], T).
select(X, [H|T], [H|R]) :- select(X, T, R).
selectchk(X, L, R) :- select(X, L, R), !.
select(X, Xs, Y, Ys) :- '$select4'(Xs, X, Y, Ys).
'$select4'([X|T], X, Y, [Y|T]).
'$select4'([H|T], X, Y, [H|T2]) :- '$select4'(T, X, Y, T2).
exclude(_, [], []).
exclude(P, [H|T], R) :- (call(P, H) -> R = R1 ; R = [H|R1]), exclude(P, T, R1).
include(_, [], []).
include(P, [H|T], R) :- (call(P, H) -> R = [H|R1] ; R = R1), include(P, T, R1).
partition(_, [], [], []).
partition(P, [H|T], I, E) :-
    (call(P, H) -> I = [H|I1], E = E1 ; I = I1, E = [H|E1]), partition(P, T, I1, E1).
delete([], _, []).
delete([H|T], X, R) :- (H \= X -> R = [H|R1] ; R = R1), delete(T, X, R1).
subtract([], _, []).
subtract([H|T], L, R) :- (memberchk(H, L) -> R = R1 ; R = [H|R1]), subtract(T, L, R1).
intersection([], _, []).
intersection([H|T], L, R) :- (memberchk(H, L) -> R = [H|R1] ; R = R1), intersection(T, L, R1).
union([], L, L).
union([H|T], L, R) :- (memberchk(H, L) -> R = R1 ; R = [H|R1]), union(T, L, R1).
list_to_set(L, S) :- '$list_to_set'(L, [], S).
'$list_to_set'([], _, []).
'$list_to_set'([H|T], Seen, R) :-
    (memberchk(H, Seen) -> R = R1 ; R = [H|R1]), '$list_to_set'(T, [H|Seen], R1).
permutation([], []).
permutation(L, [H|T]) :- select(H, L, R), permutation(R, T).
flatten(L, F) :- '$flatten'(L, [], F0), !, F = F0.
'$flatten'(V, T, [V|T]) :- var(V), !.
'$flatten'([], T, T) :- !.
'$flatten'([H|Rest], T, F) :- !, '$flatten'(H, F1, F), '$flatten'(Rest, T, F1).
'$flatten'(A, T, [A|T]).
exclude_one(_, [], []).
sort(L, S, _) :- sort(L, S).
predsort(P, L, Sorted) :- length(L, N), (N < 2 -> '$predsort_small'(P, L, Sorted) ; '$predsort'(P, N, L, _, Sorted1), Sorted = Sorted1).
'$predsort_small'(_, L, L).
'$predsort'(P, 2, [X1,X2|L], L, R) :- !, call(P, Delta, X1, X2), '$sort2'(Delta, X1, X2, R).
'$predsort'(_, 1, [X|L], L, [X]) :- !.
'$predsort'(_, 0, L, L, []) :- !.
'$predsort'(P, N, L1, L3, R) :-
    N1 is N // 2, plus(N1, N2, N), '$predsort'(P, N1, L1, L2, R1), '$predsort'(P, N2, L2, L3, R2),
    '$predmerge'(P, R1, R2, R).
'$sort2'(<, X1, X2, [X1,X2]).
'$sort2'(=, X1, _, [X1]).
'$sort2'(>, X1, X2, [X2,X1]).
'$predmerge'(_, [], R, R) :- !.
'$predmerge'(_, R, [], R) :- !.
'$predmerge'(P, [H1|T1], [H2|T2], Result) :-
    call(P, Delta, H1, H2), !, '$predmerge_'(Delta, P, H1, H2, T1, T2, Result).
'$predmerge_'(<, P, H1, H2, T1, T2, [H1|R]) :- '$predmerge'(P, T1, [H2|T2], R).
'$predmerge_'(=, P, H1, _, T1, T2, [H1|R]) :- '$predmerge'(P, T1, T2, R).
'$predmerge_'(>, P, H1, H2, T1, T2, [H2|R]) :- '$predmerge'(P, [H1|T1], T2, R).
pairs_keys_values([], [], []).
pairs_keys_values([K-V|T], [K|Ks], [V|Vs]) :- pairs_keys_values(T, Ks, Vs).
pairs_keys([], []).
pairs_keys([K-_|T], [K|Ks]) :- pairs_keys(T, Ks).
pairs_values([], []).
pairs_values([_-V|T], [V|Vs]) :- pairs_values(T, Vs).
maplist(_, []).
maplist(P, [A|As]) :- call(P, A), maplist(P, As).
maplist(_, [], []).
maplist(P, [A|As], [B|Bs]) :- call(P, A, B), maplist(P, As, Bs).
maplist(_, [], [], []).
maplist(P, [A|As], [B|Bs], [C|Cs]) :- call(P, A, B, C), maplist(P, As, Bs, Cs).
maplist(_, [], [], [], []).
maplist(P, [A|As], [B|Bs], [C|Cs], [D|Ds]) :- call(P, A, B, C, D), maplist(P, As, Bs, Cs, Ds).
foldl(G, L, V0, V) :- '$foldl'(L, G, V0, V).
'$foldl'([], _, V, V).
'$foldl'([X|Xs], G, V0, V) :- call(G, X, V0, V1), '$foldl'(Xs, G, V1, V).
foldl(G, L1, L2, V0, V) :- '$foldl'(L1, L2, G, V0, V).
'$foldl'([], [], _, V, V).
'$foldl'([X|Xs], [Y|Ys], G, V0, V) :- call(G, X, Y, V0, V1), '$foldl'(Xs, Ys, G, V1, V).
exclude_duplicates(L, S) :- list_to_set(L, S).

% --- all-solutions
'$partial_list'(L) :- var(L), !.
'$partial_list'([]) :- !.
'$partial_list'([_|T]) :- !, '$partial_list'(T).
'$partial_list'(L) :- throw(error(type_error(list, L), _)).
'$strip_carets'(G, G, []) :- var(G), !.
'$strip_carets'(V^G, G1, [V|B]) :- !, '$strip_carets'(G, G1, B).
'$strip_carets'(G, G, []).
'$var_memberchk'(V, [W|Ws]) :- (V == W -> true ; '$var_memberchk'(V, Ws)).
'$vars_subtract'([], _, []).
'$vars_subtract'([V|Vs], Ex, R) :-
    ('$var_memberchk'(V, Ex) -> R = R1 ; R = [V|R1]), '$vars_subtract'(Vs, Ex, R1).
bagof(T, G, L) :-
    '$partial_list'(L),
    '$strip_carets'(G, G1, Bound),
    (var(G1) -> throw(error(instantiation_error, _)) ; true),
    (callable(G1) -> true ; throw(error(type_error(callable, G), _))),
    term_variables(T+Bound, TV),
    term_variables(G1, GV),
    '$vars_subtract'(GV, TV, Free),
    (Free == []
    -> findall(T, G1, L0), L0 \== [], L = L0
    ;  W =.. ['$w'|Free],
       findall(W-T, G1, Pairs), Pairs \== [],
       '$bagof_groups'(Pairs, Groups),
       member(W-L, Groups)).
'$bagof_groups'(Pairs, Groups) :- keysort(Pairs, Sorted), '$group_witness'(Sorted, Groups).
'$group_witness'([], []).
'$group_witness'([W-T|Rest], [W-[T|Ts]|Gs]) :-
    '$same_witness'(Rest, W, Ts, Others), '$group_witness'(Others, Gs).
'$same_witness'([], _, [], []).
'$same_witness'([W2-T|Rest], W, [T|Ts], Others) :- W2 =@= W, !, W2 = W, '$same_witness'(Rest, W, Ts, Others).
'$same_witness'([P|Rest], W, Ts, [P|Others]) :- '$same_witness'(Rest, W, Ts, Others).
setof(T, G, S) :- '$partial_list'(S), bagof(T, G, L), sort(L, S).
aggregate_all(count, G, C) :- !, findall(x, G, L), length(L, C).
aggregate_all(sum(E), G, S) :- !, findall(E, G, L), sum_list(L, S).
aggregate_all(max(E), G, M) :- !, findall(E, G, L), L \== [], max_list(L, M).
aggregate_all(min(E), G, M) :- !, findall(E, G, L), L \== [], min_list(L, M).
aggregate_all(bag(E), G, L) :- !, findall(E, G, L).
aggregate_all(set(E), G, S) :- !, findall(E, G, L), sort(L, S).

% --- terms
numbervars(T, S, E) :- term_variables(T, Vs), '$numbervars'(Vs, S, E).
'$numbervars'([], N, N).
'$numbervars'(['$VAR'(N)|Vs], N, E) :- N1 is N + 1, '$numbervars'(Vs, N1, E).

% --- DCG
'$dcg_rule'((H, PB --> B), (H1 :- B1)) :- !,
    '$dcg_head'(H), '$dcg_pushback'(PB),
    '$dcg_nonterminal'(H, S0, S, H1), '$dcg_body'(B, S0, S1, B0),
    append(PB, S1, L), B1 = (B0, S = L).
'$dcg_rule'((H --> B), (H1 :- B1)) :-
    '$dcg_head'(H), '$dcg_nonterminal'(H, S0, S, H1), '$dcg_body'(B, S0, S, B1).
'$dcg_head'(H) :- var(H), !, throw(error(instantiation_error, _)).
'$dcg_head'(H) :- callable(H), !.
'$dcg_head'(H) :- throw(error(type_error(callable, H), _)).
'$dcg_pushback'(PB) :- is_list(PB), !.
'$dcg_pushback'(PB) :- '$partial_list'(PB), throw(error(instantiation_error, _)).
'$dcg_pushback'(PB) :- throw(error(type_error(list, PB), _)).
'$dcg_body'(V, S0, S, phrase(V, S0, S)) :- var(V), !.
'$dcg_body'((A, B), S0, S, (A1, B1)) :- !, '$dcg_body'(A, S0, S1, A1), '$dcg_body'(B, S1, S, B1).
'$dcg_body'((A ; B), S0, S, (A1 ; B1)) :- !, '$dcg_body'(A, S0, S, A1), '$dcg_body'(B, S0, S, B1).
'$dcg_body'((A -> B), S0, S, (A1 -> B1)) :- !, '$dcg_body'(A, S0, S1, A1), '$dcg_body'(B, S1, S, B1).
'$dcg_body'(\+ A, S0, S, (\+ A1, S0 = S)) :- !, '$dcg_body'(A, S0, _, A1).
'$dcg_body'({G}, S0, S, (G, S0 = S)) :- !.
'$dcg_body'(!, S0, S, (!, S0 = S)) :- !.
'$dcg_body'([], S0, S, S0 = S) :- !.
'$dcg_body'(L, S0, S, S0 = L2) :- is_list(L), !, append(L, S, L2).
'$dcg_body'(call(G), S0, S, call(G, S0, S)) :- !.
'$dcg_body'(NT, S0, S, G) :- '$dcg_nonterminal'(NT, S0, S, G).
'$dcg_nonterminal'(NT, S0, S, G) :-
    '$dcg_head'(NT), NT =.. L, append(L, [S0, S], L2), G =.. L2.
phrase(G, L) :- phrase(G, L, []).
phrase(G, L, R) :- '$dcg_body'(G, S0, S, Goal), S0 = L, S = R, call(Goal).

% --- printing clauses
portray_clause(C) :- \+ \+ (copy_term(C, C2), numbervars(C2, 0, _), '$portray_clause'(C2)).
'$portray_clause'((H :- B)) :- B \== true, !,
    writeq(H), write(' :-'), nl, '$portray_body'(B), write('.'), nl.
'$portray_clause'(H) :- writeq(H), write('.'), nl.
'$portray_body'((A, B)) :- !, '$portray_body'(A), write(','), nl, '$portray_body'(B).
'$portray_body'(G) :- write('    '), write_term(G, [quoted(true), numbervars(true)]).
listing(Name/Arity) :- !, functor(H, Name, Arity),
    forall(clause(H, B), portray_clause((H :- B))).
listing(Name) :- forall((current_predicate(Name/A)), listing(Name/A)).

% --- Progol / Aleph directives: accepted so that learning files consult cleanly
modeh(_, _).
modeb(_, _).
determination(_, _).
set(_, _).
)PL";
  return text;
}

}  // namespace onlooker::logic::engine
