p :- X(a).
