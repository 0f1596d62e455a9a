% Directives of files written for SWI-Prolog: modules are not supported (one namespace, a
% warning), libraries the engine provides load silently, unknown ones warn with file and
% line, and loading goes on (exit code 0).
:- module(compat_directives, [main/0]).
:- use_module(library(lists)).
:- use_module(library(apply), [maplist/3, foldl/4]).
:- ensure_loaded(library(ordsets)).
:- use_module(library(pairs)).
:- use_module(library(no_such_library)).
:- table path/2.
:- multifile hook/1.
:- discontiguous piece/1.
:- dynamic counter/1.
:- meta_predicate twice(0).
:- set_prolog_flag(double_quotes, codes).
:- style_check(-singleton).
:- initialization(write_loaded).

piece(a).
write_loaded :- write(initialization_ran), nl.
piece(b).
twice(G) :- call(G), call(G).
main :-
    findall(P, piece(P), Ps), write(Ps), nl,
    ( hook(_) -> true ; write(no_hooks), nl ),
    X = "ab", write(X), nl,
    list_to_ord_set([c, a, b, a], S), write(S), nl,
    twice(write(hi)), nl.
