% `ilp learn FILE FOLDER/`: an error naming the folder and suggesting its clauses.json.
:- modeh(1, p(+t)).
p(a).
