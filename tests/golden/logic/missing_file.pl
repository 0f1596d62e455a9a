% Consulting a file that does not exist: a diagnostic naming it, exit code 2.
main :- write(main_ran), nl.
