% read_term/3 from a data file (read_term.data): variable names, operators, end_of_file.
main :-
    open('read_term.data', read, S),
    read_all(S),
    close(S).

read_all(S) :-
    catch(read_term(S, T, [variable_names(Vs)]), error(E, _), (T = '$error'(E), Vs = [])),
    (   T == end_of_file
    ->  write(end), nl
    ;   T = '$error'(E)
    ->  write(caught(E)), nl, read_all(S)
    ;   \+ \+ ( name_vars(Vs), writeq(T), write('   '), writeq(Vs) ), nl,
        read_all(S)
    ).

% Binds each variable to its name, so that the output does not depend on variable numbering.
name_vars([]).
name_vars([Name = Var|Vs]) :- Var = Name, name_vars(Vs).
