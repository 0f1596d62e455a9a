p(a, b.
q.
