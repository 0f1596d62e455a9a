% The examples of learn_cprogol_dialect.pl, consulted by its `:- [...]?` list.
class(dog,mammal).  class(cat,mammal).
class(eagle,bird).  class(ostrich,bird).
