% Goal of 3-disk Hanoi learned by least general generalisation (:- lgg(goal/1).) from
% two optimal games, one ending on place 3, one on place 2; every other state negative.
:- modeh(1, goal(+state)).
:- modeb(*, at(+state, -piece, #loc, #level)).
:- modeb(*, empty(+state, #loc)).
:- modeb(1, colour(+piece, #colour)).
:- modeb(*, greatersize(+piece, +piece)).
:- lgg(goal/1).
state(s0).
at(s0,c,1,1).
at(s0,b,1,2).
at(s0,a,1,3).
empty(s0,2).
empty(s0,3).
state(s1).
at(s1,c,1,1).
at(s1,b,1,2).
empty(s1,2).
at(s1,a,3,1).
state(s2).
at(s2,c,1,1).
at(s2,b,2,1).
at(s2,a,3,1).
state(s3).
at(s3,c,1,1).
at(s3,b,2,1).
at(s3,a,2,2).
empty(s3,3).
state(s4).
empty(s4,1).
at(s4,b,2,1).
at(s4,a,2,2).
at(s4,c,3,1).
state(s5).
at(s5,a,1,1).
at(s5,b,2,1).
at(s5,c,3,1).
state(s6).
at(s6,a,1,1).
empty(s6,2).
at(s6,c,3,1).
at(s6,b,3,2).
state(s7).
empty(s7,1).
empty(s7,2).
at(s7,c,3,1).
at(s7,b,3,2).
at(s7,a,3,3).
colour(a,red).
colour(b,green).
colour(c,blue).
greatersize(c,b). greatersize(c,a). greatersize(b,a).
goal(s7).
:- goal(s0).
:- goal(s1).
:- goal(s2).
:- goal(s3).
:- goal(s4).
:- goal(s5).
:- goal(s6).

state(t0).
at(t0,z,1,1).
at(t0,y,1,2).
at(t0,x,1,3).
empty(t0,2).
empty(t0,3).
state(t1).
at(t1,z,1,1).
at(t1,y,1,2).
at(t1,x,2,1).
empty(t1,3).
state(t2).
at(t2,z,1,1).
at(t2,x,2,1).
at(t2,y,3,1).
state(t3).
at(t3,z,1,1).
empty(t3,2).
at(t3,y,3,1).
at(t3,x,3,2).
state(t4).
empty(t4,1).
at(t4,z,2,1).
at(t4,y,3,1).
at(t4,x,3,2).
state(t5).
at(t5,x,1,1).
at(t5,z,2,1).
at(t5,y,3,1).
state(t6).
at(t6,x,1,1).
at(t6,z,2,1).
at(t6,y,2,2).
empty(t6,3).
state(t7).
empty(t7,1).
at(t7,z,2,1).
at(t7,y,2,2).
at(t7,x,2,3).
empty(t7,3).
colour(x,red).
colour(y,green).
colour(z,blue).
greatersize(z,y). greatersize(z,x). greatersize(y,x).
goal(t7).
:- goal(t0).
:- goal(t1).
:- goal(t2).
:- goal(t3).
:- goal(t4).
:- goal(t5).
:- goal(t6).

