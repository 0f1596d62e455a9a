% `ilp run -g main prog.pl`: -g takes one goal; prog.pl is consulted, then main runs.
main :- write(consulted_and_ran), nl.
