p([a, b.
q.
