% Syntax errors are reported with file:line:col, the source line and a caret; the
% reader skips to the end of the bad clause and goes on (exit code 2).
good(1).
bad(X :- .
good(2).
also_bad(a b).
good(3).
main :- forall(good(X), (write(X), nl)).
