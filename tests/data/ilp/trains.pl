% Michalski's ten trains (R. S. Michalski and J. B. Larson, 1977; the East-West
% challenge): five travel east, five west. Which trains go east? The expected rule is
% "a train with a short closed car":
%     eastbound(A) :- has_car(A,B), short(B), closed(B).
% The cars are written out here as one table, one fact a car, in the encoding Aleph's
% trains example uses (roofs other than none and jagged count as closed); the predicates
% the modes name are read off the table.
%
% car(Train, Car, Length, Shape, Walls, Roof, Wheels, Loads)
car(east1, car_11, long,  rectangle, single, none,   2, [rectangle-3]).
car(east1, car_12, short, rectangle, single, flat,   2, [triangle-1]).
car(east1, car_13, long,  rectangle, single, none,   3, [hexagon-1]).
car(east1, car_14, short, rectangle, single, none,   2, [circle-1]).
car(east2, car_21, short, u_shaped,  single, none,   2, [triangle-1]).
car(east2, car_22, short, u_shaped,  single, none,   2, [rectangle-1]).
car(east2, car_23, short, rectangle, single, flat,   2, [circle-2]).
car(east3, car_31, short, rectangle, single, none,   2, [circle-1]).
car(east3, car_32, short, hexagon,   single, flat,   2, [triangle-1]).
car(east3, car_33, long,  rectangle, single, flat,   3, [triangle-1]).
car(east4, car_41, short, u_shaped,  single, none,   2, [triangle-1]).
car(east4, car_42, short, rectangle, double, none,   2, [triangle-1]).
car(east4, car_43, short, elipse,    single, flat,   2, [rectangle-1]).
car(east4, car_44, short, rectangle, single, none,   2, [rectangle-1]).
car(east5, car_51, short, rectangle, double, none,   2, [triangle-1]).
car(east5, car_52, short, rectangle, single, flat,   3, [rectangle-1]).
car(east5, car_53, short, rectangle, single, flat,   2, [circle-1]).
car(west6, car_61, long,  rectangle, single, flat,   2, [circle-3]).
car(west6, car_62, short, rectangle, single, none,   2, [triangle-1]).
car(west7, car_71, short, rectangle, double, none,   2, [circle-1]).
car(west7, car_72, short, u_shaped,  single, none,   2, [triangle-1]).
car(west7, car_73, long,  rectangle, single, jagged, 2, [nil-0]).
car(west8, car_81, long,  rectangle, single, flat,   3, [rectangle-1]).
car(west8, car_82, short, u_shaped,  single, none,   2, [circle-1]).
car(west9, car_91, short, u_shaped,  single, none,   2, [circle-1]).
car(west9, car_92, long,  rectangle, single, jagged, 2, [rectangle-1]).
car(west9, car_93, short, rectangle, single, none,   2, [rectangle-1, circle-1]).
car(west9, car_94, short, u_shaped,  single, none,   2, []).
car(west10, car_101, short, u_shaped,  single, none, 2, [rectangle-1]).
car(west10, car_102, long,  rectangle, single, none, 2, [rectangle-2]).

:- set(i, 2).

:- modeh(1, eastbound(+train)).
:- modeb(1, short(+car)).
:- modeb(1, closed(+car)).
:- modeb(1, long(+car)).
:- modeb(1, open_car(+car)).
:- modeb(1, double(+car)).
:- modeb(1, jagged(+car)).
:- modeb(1, shape(+car, #shape)).
:- modeb(1, load(+car, #shape, #int)).
:- modeb(1, wheels(+car, #int)).
:- modeb(*, has_car(+train, -car)).

% types
train(T) :- member(T, [east1, east2, east3, east4, east5, west6, west7, west8, west9, west10]).
car(C) :- car(_, C, _, _, _, _, _, _).
shape(S) :- member(S, [elipse, hexagon, rectangle, u_shaped, triangle, circle, nil]).

% the predicates of the modes
has_car(T, C) :- car(T, C, _, _, _, _, _, _).
short(C) :- car(_, C, short, _, _, _, _, _).
long(C) :- car(_, C, long, _, _, _, _, _).
closed(C) :- car(_, C, _, _, _, Roof, _, _), Roof \== none, Roof \== jagged.
open_car(C) :- car(_, C, _, _, _, none, _, _).
jagged(C) :- car(_, C, _, _, _, jagged, _, _).
double(C) :- car(_, C, _, _, double, _, _, _).
shape(C, S) :- car(_, C, _, S, _, _, _, _).
wheels(C, N) :- car(_, C, _, _, _, _, N, _).
load(C, S, N) :- car(_, C, _, _, _, _, _, Loads), member(S-N, Loads).

% examples: facts of eastbound/1 are positives, :- eastbound(T) directives negatives
eastbound(east1).
eastbound(east2).
eastbound(east3).
eastbound(east4).
eastbound(east5).
:- eastbound(west6).
:- eastbound(west7).
:- eastbound(west8).
:- eastbound(west9).
:- eastbound(west10).
