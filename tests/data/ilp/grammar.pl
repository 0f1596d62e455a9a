% A small grammar learned one nonterminal at a time (after CProgol's grammar example):
% np/2 and vp/2 are learned first because s/2's body modes name them, then each
% learned definition is background for the next. Difference lists of words.
%     np(A,B) :- det(A,C), noun(C,B).
%     vp(A,B) :- verb(A,C), np(C,B).
%     s(A,B) :- np(A,C), vp(C,B).
:- modeh(1, s(+wlist, -wlist)).
:- modeh(1, np(+wlist, -wlist)).
:- modeh(1, vp(+wlist, -wlist)).
:- modeb(1, det(+wlist, -wlist)).
:- modeb(1, noun(+wlist, -wlist)).
:- modeb(1, verb(+wlist, -wlist)).
:- modeb(1, np(+wlist, -wlist)).
:- modeb(1, vp(+wlist, -wlist)).
:- determination(s/2, np/2).
:- determination(s/2, vp/2).
:- determination(np/2, det/2).
:- determination(np/2, noun/2).
:- determination(vp/2, verb/2).
:- determination(vp/2, np/2).
det([the|T], T). det([a|T], T).
noun([dog|T], T). noun([cat|T], T). noun([man|T], T).
verb([sees|T], T). verb([bites|T], T). verb([likes|T], T).
s([the,dog,bites,a,man], []).
s([a,cat,sees,the,dog], []).
s([the,man,likes,the,cat], []).
s([a,dog,likes,a,cat], []).
:- s([the,dog,a,man], []).
:- s([dog,bites,a,man], []).
:- s([the,dog,bites], []).
np([the,dog], []). np([a,cat], []). np([the,man,sees], [sees]). np([a,dog,bites,a,man], [bites,a,man]).
:- np([dog], []).
:- np([the], []).
vp([sees,the,dog], []). vp([bites,a,man], []). vp([likes,a,cat,today], [today]).
:- vp([sees], []).
:- vp([the,dog], []).
