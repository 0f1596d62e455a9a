% initialization(main, main): main runs once the file is loaded, then the program halts
% (exit 0), so the -g goal never runs.
:- initialization(main, main).
main :- write(main_ran), nl.
