% Atom, number and character conversion builtins.
main :-
    atom_codes(abc, C), write(C), nl,
    atom_chars(X1, [h, i]), write(X1), nl,
    atom_length('hello world', N), write(N), nl,
    atom_concat(foo, bar, A1), write(A1), nl,
    findall(P+S, atom_concat(P, S, abc), PS), writeq(PS), nl,
    findall(Sub, sub_atom(abc, _, 2, _, Sub), Subs), write(Subs), nl,
    sub_atom(hello, B, 2, Af, ll), write(B/Af), nl,
    number_codes(Num, "  42"), write(Num), nl,
    atom_number('3.25', F), write(F), nl,
    ( atom_number(abc, _) -> write(number) ; write(not_a_number) ), nl,
    char_code(Ch, 65), write(Ch), nl,
    upcase_atom(mIxEd, U), write(U), nl,
    atom_chars(123, Cs), writeq(Cs), nl,
    number_codes(Y, "0x1F"), write(Y), nl,
    catch(atom_length(X2, _), error(E, _), (write(E), nl)),
    var(X2),
    catch(atom_codes(_, [0'a|foo]), error(E2, _), (write(E2), nl)).
