ok(1).
ok(2).

   bad(1 2).
