p :- foo (a, b).
