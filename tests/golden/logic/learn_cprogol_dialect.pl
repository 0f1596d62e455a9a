% CProgol 4.4's dialect: `?` directives, a conjunction of settings, set(h, 10000000), `not`
% as a prefix operator in a mode, several clauses on a line, a consult list naming the file
% that holds the examples, settings and a constraint head mode ilp learn does not use.
:- set(i,2), set(c,3)?
:- set(h,10000000)?
:- set(posonly)?
:- set(verbose,1)?
:- modeh(1,class(+animal,#class))?
:- modeb(1,has_covering(+animal,#covering))?
:- modeb(1,not has_milk(+animal))?
:- modeh(1,false)?
animal(dog).  animal(cat).  animal(trout).  animal(eel).  animal(eagle).  animal(ostrich).
class(mammal).  class(fish).  class(bird).
covering(hair).  covering(scales).  covering(none).  covering(feathers).
has_covering(dog,hair). has_covering(cat,hair). has_covering(trout,scales).
has_covering(eel,none). has_covering(eagle,feathers). has_covering(ostrich,feathers).
has_milk(dog).  has_milk(cat).
:- [learn_cprogol_data/examples]?
