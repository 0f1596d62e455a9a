% DCG pushback (H, PB --> B): PB is put back in front of the rest, as SWI-Prolog does.
% A grammar rule that cannot be translated is an error naming its file and line; the rest
% of the file still loads.
p(X), [a] --> [b], {X = 1}.
look_ahead(T), [T] --> [T].
q, [x, y] --> [z].
1 --> [one].
r, tail --> [r].
s(_), [c|_] --> [s].
t --> [t].
main :-
    phrase(p(X), [b, c], R), write(X-R), nl,
    phrase(look_ahead(T), [k, l], R2), write(T-R2), nl,
    phrase(q, [z], R3), write(R3), nl,
    ( phrase(t, [t]) -> write(t_loaded) ; write(t_missing) ), nl,
    catch(phrase(1, [one]), error(E, _), (write(caught(E)), nl)).
