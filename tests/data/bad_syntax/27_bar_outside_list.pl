p(a | b).
