% halt/1 ends the run with its exit code, after flushing output.
main :- write(stopping), nl, halt(3), write(never), nl.
