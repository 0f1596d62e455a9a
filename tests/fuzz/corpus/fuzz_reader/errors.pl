bad(1 2).
worse(].
'unterminated
