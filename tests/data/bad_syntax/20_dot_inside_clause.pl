p :- q.r.
