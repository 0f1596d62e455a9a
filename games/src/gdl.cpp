// A learned theory as Game Description Language (KIF syntax, as general game players read
// it): the learned clauses translated term by term, the background they use (ground facts
// computed by the engine when a game is given), and role/init/legal/next/terminal/goal
// built on the same move generator LearnedRules uses (see docs/e2e.md).
#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>

#include "onlooker/games/play.hpp"
#include "onlooker/games/theory.hpp"
#include "onlooker/logic/reader.hpp"

namespace onlooker::games {

namespace lg = onlooker::logic;
using lg::ast::Arena;
using lg::ast::Kind;
using lg::ast::NodeId;

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// GDL constants are symbols: keep letters, digits and '_', anything else becomes '_'.
std::string symbol(std::string_view s) {
  std::string out;
  for (char c : s) out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ? c : '_';
  return out.empty() ? "nil_" : lower(out);
}

struct Kif {
  const Arena& a;
  std::string term(NodeId t) const {
    const auto& n = a.node(t);
    switch (n.kind) {
      case Kind::Var: {
        const std::string& nm = a.var_name(n.var);
        return "?" + (nm.empty() || nm == "_" ? "v" + std::to_string(n.var) : lower(nm));
      }
      case Kind::Int: return std::to_string(n.integer);
      case Kind::Float: return std::to_string(n.real);
      case Kind::Atom: return std::string(lg::atom_name(n.atom)) == "[]" ? "nil" : symbol(lg::atom_name(n.atom));
      case Kind::Compound: break;
    }
    const std::string name(lg::atom_name(n.atom));
    if ((name == "." || name == "[|]") && n.arity == 2) return "(cons " + term(a.arg(t, 0)) + " " + term(a.arg(t, 1)) + ")";
    if (name == "\\==" && n.arity == 2) return "(distinct " + term(a.arg(t, 0)) + " " + term(a.arg(t, 1)) + ")";
    if (name == "\\+" && n.arity == 1) return "(not " + term(a.arg(t, 0)) + ")";
    std::string out = "(" + symbol(name);
    for (NodeId x : a.args(t)) out += " " + term(x);
    return out + ")";
  }
  void body(NodeId t, std::vector<std::string>& out) const {
    if (a.is_compound(t, ",", 2)) {
      body(a.arg(t, 0), out);
      body(a.arg(t, 1), out);
    } else if (!(a.kind(t) == Kind::Atom && std::string(lg::atom_name(a.name(t))) == "true")) {
      out.push_back(term(t));
    }
  }
  std::string clause(NodeId c) const {
    if (!a.is_compound(c, ":-", 2)) return term(c);
    std::vector<std::string> lits;
    body(a.arg(c, 1), lits);
    std::string out = "(<= " + term(a.arg(c, 0));
    for (const auto& l : lits) out += "\n    " + l;
    return out + ")";
  }
};

// Prolog text of a term (pos(2,3), 4, [a,b]) as KIF, for ground facts from the engine.
std::string kif_of_text(const std::string& text) {
  Arena a;
  lg::OperatorTable ops;
  lg::Diagnostics d;
  auto t = lg::read_one(text, a, ops, d);
  if (!t) throw GameError("internal: cannot read back " + text);
  return Kif{a}.term(t->term);
}

void collect_preds(const Arena& a, NodeId t, std::set<std::pair<std::string, uint32_t>>& out) {
  if (a.is_compound(t, ",", 2) || a.is_compound(t, "\\+", 1)) {
    for (NodeId x : a.args(t)) collect_preds(a, x, out);
    return;
  }
  const auto& n = a.node(t);
  if (n.kind == Kind::Atom || n.kind == Kind::Compound) out.insert({std::string(lg::atom_name(n.atom)), n.arity});
}

}  // namespace

std::string theory_to_gdl(const std::string& theory_path, const Game* g, LearnedRules* rules) {
  std::ifstream in(theory_path, std::ios::binary);
  if (!in) throw GameError("cannot read theory " + theory_path);
  std::ostringstream ss;
  ss << in.rdbuf();
  Arena a;
  lg::OperatorTable ops;
  lg::Diagnostics d;
  auto terms = lg::read_all(ss.str(), theory_path, a, ops, d);
  if (d.has_errors()) {
    d.sort();
    std::string msg;
    for (const auto& x : d.all()) msg += lg::format_diagnostic(x);
    throw GameError(msg);
  }
  const Kif k{a};
  std::set<std::pair<std::string, uint32_t>> defined, used;
  std::string out = ";; GDL (KIF) from the learned theory " + theory_path + "\n";
  out += ";; Lists are cons/nil terms; stacks run bottom to top.\n\n;; --- the learned rules\n";
  bool skipped_legal = false;
  for (const auto& t : terms) {
    if (a.is_compound(t.term, ":-", 1)) continue;
    const NodeId h = a.is_compound(t.term, ":-", 2) ? a.arg(t.term, 0) : t.term;
    if (std::string(lg::atom_name(a.name(h))) == "legal" && a.node(h).arity == 4) {
      // The state-reading legal/4 would clash with GDL's legal/2; not exported (yet).
      skipped_legal = true;
      continue;
    }
    defined.insert({std::string(lg::atom_name(a.name(h))), a.node(h).arity});
    if (a.is_compound(t.term, ":-", 2)) collect_preds(a, a.arg(t.term, 1), used);
    out += k.clause(t.term) + "\n";
  }
  bool has_on = defined.count({"on", 2}), has_fromto = defined.count({"fromto", 5}),
       has_move = defined.count({"move", 3});
  if (skipped_legal)
    out += ";; (the theory's state-reading legal/4 is not exported: legal below is built from its\n"
           ";; state-free rules)\n";
  if (rules && !rules->reads_state()) {  // the move predicates the generator uses (TheorySources::use)
    const auto used_preds = rules->move_predicates();
    auto uses = [&](const char* p) { return std::find(used_preds.begin(), used_preds.end(), p) != used_preds.end(); };
    has_on = uses("on/2");
    has_fromto = uses("fromto/5");
    has_move = uses("move/3");
  }
  if (!has_on && !has_fromto && !has_move)
    throw GameError(theory_path + ": the theory defines none of on/2, fromto/5, move/3");
  used.insert({"top", 2});

  out += "\n;; --- list background (kb/games.pl), recursive over cons terms\n";
  out += "(<= (top ?p (cons ?p nil)) (piece ?p))\n(<= (top ?p (cons ?h ?t)) (piece ?h) (top ?p ?t))\n";
  out += "(<= (bottom ?p (cons ?p ?t)) (piece ?p))\n";
  out += "(<= (snoc nil ?x (cons ?x nil)) (piece ?x))\n"
         "(<= (snoc (cons ?h ?t) ?x (cons ?h ?r)) (piece ?h) (snoc ?t ?x ?r))\n";

  std::vector<std::pair<std::string, uint32_t>> ground;
  for (const auto& p : used)
    if (!defined.count(p) && p.first != "top" && p.first != "bottom" && p.first != "distinct" &&
        p.first != "kind")
      ground.push_back(p);

  if (!g || !rules) {
    out += "\n;; --- background this theory needs (not exported without a game: ";
    for (const auto& [n, ar] : ground) out += n + "/" + std::to_string(ar) + " ";
    out += ")\n";
    return out;
  }

  // Ground facts: the game's pieces and places, and every background predicate the theory
  // calls, proved by the engine over the game's constants (last argument computed).
  std::vector<std::string> universe;
  std::set<std::string> uset;
  auto add_u = [&](const std::string& s) {
    if (uset.insert(s).second) universe.push_back(s);
  };
  for (size_t i = 0; i < g->pieces().size(); ++i) add_u(rules->piece_name(static_cast<int>(i)));
  for (size_t i = 0; i < g->places().size(); ++i) add_u(rules->place_term(static_cast<int>(i)));
  for (const Place& p : g->places()) {
    add_u(std::to_string(p.gx ? p.gx : 1));
    if (p.gy) add_u(std::to_string(p.gy));
  }
  out += "\n;; --- the game's constants\n(role player)\n";
  for (size_t i = 0; i < g->pieces().size(); ++i)
    if (g->pieces()[i].movable) out += "(piece " + symbol(rules->piece_name(static_cast<int>(i))) + ")\n";
  for (size_t i = 0; i < g->places().size(); ++i) out += "(place " + kif_of_text(rules->place_term(static_cast<int>(i))) + ")\n";
  for (size_t i = 0; i < g->pieces().size(); ++i)
    if (g->pieces()[i].movable)
      out += "(kind " + symbol(rules->piece_name(static_cast<int>(i))) + " " + symbol(g->pieces()[i].kind) + ")\n";

  out += "\n;; --- background facts, ground over the game (computed with kb/games.pl)\n";
  for (const auto& [name, arity] : ground) {
    if (arity == 0) continue;
    std::set<std::string> facts;
    std::vector<size_t> idx(arity - 1, 0);
    while (true) {
      std::string goal = name + "(";
      for (uint32_t i = 0; i + 1 < arity; ++i) goal += universe[idx[i]] + ",";
      goal += "_)";
      for (const auto& s : rules->solutions(goal)) facts.insert(kif_of_text(s));
      size_t i = 0;
      while (i < idx.size() && ++idx[i] == universe.size()) idx[i++] = 0;
      if (i == idx.size()) break;
    }
    for (const auto& f : facts) out += f + "\n";
  }

  out += "\n;; --- play: a top piece moves to another place, as the learned rules allow\n";
  out += "(<= (lands ?p nil) (piece ?p))\n";
  if (has_on) out += "(<= (lands ?p ?st) (top ?b ?st) (on ?p ?b))\n";
  out += "(<= (legal player (move ?p ?f ?t))\n    (true (stack ?f ?sf)) (snoc ?rf ?p ?sf)\n"
         "    (true (stack ?t ?st)) (distinct ?f ?t) (lands ?p ?st)";
  if (has_fromto) out += "\n    (snoc ?st ?p ?sta) (fromto ?f ?sf ?p ?t ?sta)";
  if (has_move) {
    bool by_kind = false;
    for (const auto& c : rules->clauses())
      for (const Piece& p : g->pieces())
        if (c.rfind("move(" + p.kind + ",", 0) == 0) by_kind = true;
    out += by_kind ? "\n    (kind ?p ?k) (move ?k ?f ?t)" : "\n    (move ?p ?f ?t)";
  }
  out += ")\n";
  out += "(<= (next (stack ?f ?rf)) (does player (move ?p ?f ?t)) (true (stack ?f ?sf)) (snoc ?rf ?p ?sf))\n"
         "(<= (next (stack ?t ?sta)) (does player (move ?p ?f ?t)) (true (stack ?t ?st)) (snoc ?st ?p ?sta))\n"
         "(<= (next (stack ?l ?s)) (true (stack ?l ?s)) (does player (move ?p ?f ?t))\n"
         "    (distinct ?l ?f) (distinct ?l ?t))\n";

  auto stack_kif = [&](const std::vector<int>& st) {
    std::string s = "nil";
    for (auto it = st.rbegin(); it != st.rend(); ++it) s = "(cons " + symbol(rules->piece_name(*it)) + " " + s + ")";
    return s;
  };
  out += "\n;; --- the game's start";
  const State s0 = g->start();
  out += "\n";
  for (size_t i = 0; i < s0.places.size(); ++i)
    out += "(init (stack " + kif_of_text(rules->place_term(static_cast<int>(i))) + " " + stack_kif(s0.places[i]) + "))\n";
  if (g->has_goal()) {
    if (const auto sol = solve_optimal(*g)) {
      State s = s0;
      for (const Move& m : *sol) s = g->apply(s, m);
      out += ";; the goal state (the model's; the learned rules do not include a goal)\n(<= terminal";
      for (size_t i = 0; i < s.places.size(); ++i)
        out += "\n    (true (stack " + kif_of_text(rules->place_term(static_cast<int>(i))) + " " + stack_kif(s.places[i]) + "))";
      out += ")\n(<= (goal player 100) terminal)\n(<= (goal player 0) (not terminal))\n";
    }
  } else {
    out += ";; free play: no terminal state\n(goal player 0)\n";
  }
  return out;
}

}  // namespace onlooker::games
