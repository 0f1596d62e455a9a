p('a\qb').
