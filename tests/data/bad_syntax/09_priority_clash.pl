p :- a = b = c.
