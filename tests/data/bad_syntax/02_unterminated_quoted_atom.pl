p(a).
q('abc).
r.
