% An Aleph single-file program: sections for background, positives and negatives, aleph_set/2,
% settings ilp learn does not read (warnings that name them), a determination naming an
% undefined predicate (a warning), and Aleph's own directives. The negatives stay negatives.
:- use_module(library(aleph)).
:- if(current_predicate(use_rendering/1)).
:- use_rendering(prolog).
:- endif.
:- aleph.
:- aleph_set(i, 2).
:- aleph_set(verbosity, 0).
:- aleph_set(portray_literals, true).
:- modeh(1, daughter(+person, +person)).
:- modeb(*, parent(-person, +person)).
:- modeb(1, female(+person)).
:- determination(daughter/2, parent/2).
:- determination(daughter/2, female/1).
:- determination(daughter/2, mother/2).
:- begin_bg.
person(h). person(m). person(t). person(g). person(e). person(n).
parent(h, m). parent(h, t). parent(g, m). parent(t, e). parent(n, e).
female(h). female(m). female(n). female(e).
:- end_bg.
:- begin_in_pos.
daughter(m, h).
daughter(e, t).
:- end_in_pos.
:- begin_in_neg.
daughter(t, h).
daughter(h, m).
daughter(n, e).
:- end_in_neg.
:- aleph_read_all.
:- induce.
