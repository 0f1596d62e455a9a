% A looping goal stopped by --inferences: a clean resource error, exit code 1.
p :- p.
main :- write(start), nl, p.
