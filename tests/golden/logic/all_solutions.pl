% --all prints every solution's bindings as the top level does; false. when none.
colour(red). colour(green). colour(blue).
pair(X, Y) :- colour(X), colour(Y), X @< Y.
main.
