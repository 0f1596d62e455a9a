// A learned theory as Game Description Language (KIF syntax, as general game players read
// it): the learned clauses translated term by term, the background they use (kb/games.pl's
// state predicates as GDL rules, the rest as ground facts computed by the engine over the
// game's constants), and role/init/legal/next/goal/terminal. A state-reading legal/4 gives
// legal itself; older theories get the state-free export built on the move generator
// LearnedRules uses (docs/e2e.md, "GDL").
#include <algorithm>
#include <cctype>
#include <map>
#include <optional>
#include <set>

#include "onlooker/games/play.hpp"
#include "onlooker/games/theory.hpp"
#include "onlooker/logic/files.hpp"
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
  for (char c : s)
    out += std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ? c : '_';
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
      case Kind::Int:
        return std::to_string(n.integer);
      case Kind::Float:
        return std::to_string(n.real);
      case Kind::Atom:
        return std::string(lg::atom_name(n.atom)) == "[]" ? "nil" : symbol(lg::atom_name(n.atom));
      case Kind::Compound:
        break;
    }
    const std::string name(lg::atom_name(n.atom));
    if ((name == "." || name == "[|]") && n.arity == 2)
      return "(cons " + term(a.arg(t, 0)) + " " + term(a.arg(t, 1)) + ")";
    if (name == "\\==" && n.arity == 2)
      return "(distinct " + term(a.arg(t, 0)) + " " + term(a.arg(t, 1)) + ")";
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
  if (n.kind == Kind::Atom || n.kind == Kind::Compound)
    out.insert({std::string(lg::atom_name(n.atom)), n.arity});
}

// The constants background predicates are asked about: the pieces, the places and the
// numbers of the board's coordinates.
std::vector<std::string> universe_of(const Game& g, LearnedRules& rules) {
  std::vector<std::string> universe;
  std::set<std::string> seen;
  auto add = [&](const std::string& s) {
    if (seen.insert(s).second) universe.push_back(s);
  };
  for (size_t i = 0; i < g.pieces().size(); ++i) add(rules.piece_name(static_cast<int>(i)));
  for (size_t i = 0; i < g.places().size(); ++i) add(rules.place_term(static_cast<int>(i)));
  for (const Place& p : g.places()) {
    add(std::to_string(p.gx ? p.gx : 1));
    if (p.gy) add(std::to_string(p.gy));
  }
  return universe;
}

// Every background predicate in `preds` as ground facts, proved by the engine with every
// argument but the last taken from the game's constants (the last one computed): GDL has
// no arithmetic, and the board is finite.
std::string ground_facts(const Game& g, LearnedRules& rules,
                         const std::vector<std::pair<std::string, uint32_t>>& preds) {
  const std::vector<std::string> universe = universe_of(g, rules);
  std::string out;
  for (const auto& [name, arity] : preds) {
    if (arity == 0) continue;
    std::set<std::string> facts;
    std::vector<size_t> idx(arity - 1, 0);
    while (true) {
      std::string goal = name + "(";
      for (uint32_t i = 0; i + 1 < arity; ++i) goal += universe[idx[i]] + ",";
      goal += "_)";
      for (const auto& s : rules.solutions(goal)) facts.insert(kif_of_text(s));
      size_t i = 0;
      while (i < idx.size() && ++idx[i] == universe.size()) idx[i++] = 0;
      if (i == idx.size()) break;
    }
    for (const auto& f : facts) out += f + "\n";
  }
  return out;
}

// The state-free export: legal from the learned on/2, fromto/5, move/3 over (stack Place
// List) fluents, with the model's filter (a top piece to another place) written in.
std::string state_free_gdl(const std::string& theory_path, const Arena& a,
                           const std::vector<lg::ReadTerm>& terms, const Game* g,
                           LearnedRules* rules) {
  const Kif k{a};
  std::set<std::pair<std::string, uint32_t>> defined, used;
  std::string out = ";; GDL (KIF) from the learned theory " + theory_path + "\n";
  out +=
      ";; The state-free export: legal is the learned move rules behind the game model's filter\n";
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
    out +=
        ";; (the theory's state-reading legal/4 is not exported: legal below is built from its\n"
        ";; state-free rules)\n";
  if (rules &&
      !rules->reads_state()) {  // the move predicates the generator uses (TheorySources::use)
    const auto used_preds = rules->move_predicates();
    auto uses = [&](const char* p) {
      return std::find(used_preds.begin(), used_preds.end(), p) != used_preds.end();
    };
    has_on = uses("on/2");
    has_fromto = uses("fromto/5");
    has_move = uses("move/3");
  }
  if (!has_on && !has_fromto && !has_move)
    throw GameError(theory_path + ": the theory defines none of on/2, fromto/5, move/3");
  used.insert({"top", 2});

  out += "\n;; --- list background (kb/games.pl), recursive over cons terms\n";
  out +=
      "(<= (top ?p (cons ?p nil)) (piece ?p))\n(<= (top ?p (cons ?h ?t)) (piece ?h) (top ?p ?t))\n";
  out += "(<= (bottom ?p (cons ?p ?t)) (piece ?p))\n";
  out +=
      "(<= (snoc nil ?x (cons ?x nil)) (piece ?x))\n"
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

  out += "\n;; --- the game's constants\n(role player)\n";
  for (size_t i = 0; i < g->pieces().size(); ++i)
    if (g->pieces()[i].movable)
      out += "(piece " + symbol(rules->piece_name(static_cast<int>(i))) + ")\n";
  for (size_t i = 0; i < g->places().size(); ++i)
    out += "(place " + kif_of_text(rules->place_term(static_cast<int>(i))) + ")\n";
  for (size_t i = 0; i < g->pieces().size(); ++i)
    if (g->pieces()[i].movable)
      out += "(kind " + symbol(rules->piece_name(static_cast<int>(i))) + " " +
             symbol(g->pieces()[i].kind) + ")\n";

  out += "\n;; --- background facts, ground over the game (computed with kb/games.pl)\n";
  out += ground_facts(*g, *rules, ground);

  out += "\n;; --- play: a top piece moves to another place, as the learned rules allow\n";
  out += "(<= (lands ?p nil) (piece ?p))\n";
  if (has_on) out += "(<= (lands ?p ?st) (top ?b ?st) (on ?p ?b))\n";
  out +=
      "(<= (legal player (move ?p ?f ?t))\n    (true (stack ?f ?sf)) (snoc ?rf ?p ?sf)\n"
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
  out +=
      "(<= (next (stack ?f ?rf)) (does player (move ?p ?f ?t)) (true (stack ?f ?sf)) (snoc ?rf ?p "
      "?sf))\n"
      "(<= (next (stack ?t ?sta)) (does player (move ?p ?f ?t)) (true (stack ?t ?st)) (snoc ?st ?p "
      "?sta))\n"
      "(<= (next (stack ?l ?s)) (true (stack ?l ?s)) (does player (move ?p ?f ?t))\n"
      "    (distinct ?l ?f) (distinct ?l ?t))\n";

  auto stack_kif = [&](const std::vector<int>& st) {
    std::string s = "nil";
    for (auto it = st.rbegin(); it != st.rend(); ++it)
      s = "(cons " + symbol(rules->piece_name(*it)) + " " + s + ")";
    return s;
  };
  out += "\n;; --- the game's start";
  const State s0 = g->start();
  out += "\n";
  for (size_t i = 0; i < s0.places.size(); ++i)
    out += "(init (stack " + kif_of_text(rules->place_term(static_cast<int>(i))) + " " +
           stack_kif(s0.places[i]) + "))\n";
  if (g->has_goal()) {
    if (const auto sol = solve_optimal(*g)) {
      State s = s0;
      for (const Move& m : *sol) s = g->apply(s, m);
      out +=
          ";; the goal state (the model's; the learned rules do not include a goal)\n(<= terminal";
      for (size_t i = 0; i < s.places.size(); ++i)
        out += "\n    (true (stack " + kif_of_text(rules->place_term(static_cast<int>(i))) + " " +
               stack_kif(s.places[i]) + "))";
      out += ")\n(<= (goal player 100) terminal)\n(<= (goal player 0) (not terminal))\n";
    }
  } else {
    out += ";; free play: no terminal state\n(goal player 0)\n";
  }
  return out;
}

// --- the state-reading export -------------------------------------------------------------

// kb/games.pl's predicates that read a state (always their first argument).
bool kb_state_predicate(const std::string& name, uint32_t arity) {
  static const std::set<std::pair<std::string, uint32_t>> preds = {
      {"state", 1},    {"at", 4},    {"at", 3},        {"top_at", 3},
      {"occupied", 2}, {"empty", 2}, {"path_clear", 3}};
  return preds.count({name, arity}) > 0;
}

using Indicator = std::pair<std::string, uint32_t>;

// kb/grid.pl's predicates that read a state (two-player games; the state is their first
// argument): each has a GDL definition in two_player_gdl's table.
bool grid_state_predicate(const std::string& name, uint32_t arity) {
  static const std::set<Indicator> preds = {{"turn", 2},  {"own", 3},   {"foe_at", 2},
                                            {"holds", 3}, {"ahead", 4}, {"in_line", 3},
                                            {"stuck", 2}, {"full", 1}};
  return preds.count({name, arity}) > 0;
}

Indicator indicator_of(const Arena& a, NodeId t) {
  const auto& n = a.node(t);
  if (n.kind != Kind::Atom && n.kind != Kind::Compound) return {"", 0};
  return {std::string(lg::atom_name(n.atom)), n.arity};
}

bool mentions_var(const Arena& a, NodeId t, uint32_t var) {
  const auto& n = a.node(t);
  if (n.kind == Kind::Var) return n.var == var;
  if (n.kind != Kind::Compound) return false;
  for (NodeId x : a.args(t))
    if (mentions_var(a, x, var)) return true;
  return false;
}

void conjuncts(const Arena& a, NodeId t, std::vector<NodeId>& out) {
  if (a.is_compound(t, ",", 2)) {
    conjuncts(a, a.arg(t, 0), out);
    conjuncts(a, a.arg(t, 1), out);
  } else if (!(a.kind(t) == Kind::Atom && std::string(lg::atom_name(a.name(t))) == "true")) {
    out.push_back(t);
  }
}

// Learned clauses over states as GDL rules: the state argument (legal/4's first, goal/1's,
// and that of every predicate that passes it on to kb/games.pl's state predicates) is
// dropped, and the state predicates become relations over the current state's fluents.
struct StateKif {
  const Arena& a;
  std::set<Indicator> reads_state;  // theory predicates whose first argument is a state
  std::string where;                // the theory's file, for messages
  bool two_player = false;          // kb/grid.pl's state predicates too; wins/2, draw/1 heads
  Kif k{a};

  // A background predicate that reads the state given as its first argument.
  bool state_background(const Indicator& ind) const {
    return kb_state_predicate(ind.first, ind.second) ||
           (two_player && grid_state_predicate(ind.first, ind.second));
  }
  // A head whose first argument is the state (besides the learned predicates that pass it on).
  bool state_head(const Indicator& ind) const {
    return ind == Indicator{"legal", 4} || ind == Indicator{"goal", 1} ||
           (two_player && (ind == Indicator{"wins", 2} || ind == Indicator{"draw", 1}));
  }

  // The state variable of a clause head, or nullopt when the head takes no state.
  std::optional<uint32_t> state_var(NodeId h) const {
    const Indicator ind = indicator_of(a, h);
    const bool takes = state_head(ind) || reads_state.count(ind);
    if (!takes) return std::nullopt;
    const NodeId s = a.arg(h, 0);
    if (a.kind(s) != Kind::Var)
      throw GameError(
          where + ": " + ind.first + "/" + std::to_string(ind.second) +
          " names a state in its first argument; a constant there cannot be translated to GDL");
    return a.node(s).var;
  }

  std::string args_from(NodeId t, uint32_t first) const {
    std::string out;
    for (uint32_t i = first; i < a.node(t).arity; ++i) {
      out += ' ';
      out += k.term(a.arg(t, i));
    }
    return out;
  }

  std::string head(NodeId h) const {
    const Indicator ind = indicator_of(a, h);
    if (ind == Indicator{"legal", 4})
      return two_player ? "(legal_move" + args_from(h, 1) + ")"
                        : "(legal player (move_piece" + args_from(h, 1) + "))";
    if (ind == Indicator{"goal", 1}) return "goal_reached";
    if (reads_state.count(ind) || state_head(ind))
      return ind.second == 1 ? symbol(ind.first) : "(" + symbol(ind.first) + args_from(h, 1) + ")";
    return k.term(h);
  }

  // One body literal; `negated` under \+. Empty: the literal is dropped (state(S)).
  std::string literal(NodeId t, std::optional<uint32_t> s, bool negated = false) const {
    if (a.is_compound(t, "\\+", 1)) {
      if (negated) return "(not " + literal(a.arg(t, 0), s, true) + ")";
      return literal(a.arg(t, 0), s, true);
    }
    const Indicator ind = indicator_of(a, t);
    const bool state_arg =
        s && ind.second >= 1 && a.kind(a.arg(t, 0)) == Kind::Var && a.node(a.arg(t, 0)).var == *s;
    auto neg = [&](const std::string& x) { return negated ? "(not " + x + ")" : x; };
    if (state_arg && (state_background(ind) || reads_state.count(ind))) {
      for (uint32_t i = 1; i < ind.second; ++i)
        if (mentions_var(a, a.arg(t, i), *s))
          throw GameError(where + ": the state is used as a value in " + k.term(t) +
                          "; not translatable to GDL");
      if (ind == Indicator{"state", 1}) {
        if (negated) throw GameError(where + ": \\+ state(S) cannot be translated to GDL");
        return "";
      }
      if (ind == Indicator{"at", 4}) return neg("(true (at" + args_from(t, 1) + "))");
      if (ind == Indicator{"turn", 2}) return neg("(true (control" + args_from(t, 1) + "))");
      if (ind == Indicator{"at", 3}) return neg("(stands" + args_from(t, 1) + ")");
      // path_clear(S, A, B) is \+ blocked(A, B): written so, a bottom-up reasoner grounds it
      // only for the places the rule's other literals name.
      if (ind == Indicator{"path_clear", 3})
        return negated ? "(blocked" + args_from(t, 1) + ")"
                       : "(not (blocked" + args_from(t, 1) + "))";
      if (ind.second == 1) return neg(symbol(ind.first));
      return neg("(" + symbol(ind.first) + args_from(t, 1) + ")");
    }
    if (s && mentions_var(a, t, *s))
      throw GameError(
          where + ": the state reaches " + k.term(t) +
          ", which is not one of kb/games.pl's state predicates (state/1, at/3, at/4, top_at/3, "
          "occupied/2, empty/2, path_clear/3)" +
          std::string(two_player ? " or kb/grid.pl's (turn/2, own/3, foe_at/2, holds/3, ahead/4, "
                                   "in_line/3, stuck/2, full/1)"
                                 : "") +
          " or a rule that passes it on to them");
    return neg(k.term(t));
  }

  std::string clause(NodeId c) const {
    const NodeId h = a.is_compound(c, ":-", 2) ? a.arg(c, 0) : c;
    const auto s = state_var(h);
    std::vector<NodeId> body;
    if (a.is_compound(c, ":-", 2)) conjuncts(a, a.arg(c, 1), body);
    std::vector<std::string> lits;
    for (NodeId b : body)
      if (std::string l = literal(b, s); !l.empty()) lits.push_back(l);
    if (lits.empty()) return head(h);
    std::string out = "(<= " + head(h);
    for (const auto& l : lits) out += "\n    " + l;
    return out + ")";
  }
};

// The predicates a body calls (under \+ too).
void called(const Arena& a, NodeId body, std::set<Indicator>& out) {
  std::vector<NodeId> lits;
  conjuncts(a, body, lits);
  for (NodeId l : lits) {
    while (a.is_compound(l, "\\+", 1)) l = a.arg(l, 0);
    out.insert(indicator_of(a, l));
  }
}

// Fluents of a state: (at Piece Place Level), level 1 at the bottom.
std::vector<std::string> state_fluents(const State& s, const LearnedRules& rules) {
  std::vector<std::string> out;
  for (size_t i = 0; i < s.places.size(); ++i)
    for (size_t k = 0; k < s.places[i].size(); ++k)
      out.push_back("(at " + symbol(rules.piece_name(s.places[i][k])) + " " +
                    kif_of_text(rules.place_term(static_cast<int>(i))) + " " +
                    std::to_string(k + 1) + ")");
  return out;
}

// The theory's clauses by predicate, which of them read the state, and what the roots
// (legal/4, goal/1, wins/2, draw/1) need, transitively: the learned predicates to export and
// the background to give as ground facts.
struct Analysis {
  std::map<Indicator, std::vector<NodeId>> defs;
  std::vector<Indicator> order;            // of first definition
  std::set<Indicator> needed, ground_set;  // reached from the roots; static background
};

Analysis analyse(const Arena& a, const std::vector<lg::ReadTerm>& terms, StateKif& sk,
                 const std::vector<Indicator>& roots) {
  Analysis an;
  auto& defs = an.defs;
  for (const auto& t : terms) {
    if (a.is_compound(t.term, ":-", 1)) continue;
    const NodeId h = a.is_compound(t.term, ":-", 2) ? a.arg(t.term, 0) : t.term;
    const Indicator ind = indicator_of(a, h);
    if (!defs.count(ind)) an.order.push_back(ind);
    defs[ind].push_back(t.term);
  }
  // To a fixpoint: a predicate whose clause passes its first argument on to a state-reading
  // literal reads the state.
  for (bool grew = true; grew;) {
    grew = false;
    for (const auto& [ind, cls] : defs) {
      if (ind.second == 0 || sk.state_head(ind) || sk.reads_state.count(ind)) continue;
      for (NodeId c : cls) {
        if (!a.is_compound(c, ":-", 2)) continue;
        const NodeId h = a.arg(c, 0), s = a.arg(h, 0);
        if (a.kind(s) != Kind::Var) continue;
        std::vector<NodeId> body;
        conjuncts(a, a.arg(c, 1), body);
        for (NodeId l : body) {
          while (a.is_compound(l, "\\+", 1)) l = a.arg(l, 0);
          const Indicator li = indicator_of(a, l);
          if ((sk.state_background(li) || sk.reads_state.count(li) ||
               li == Indicator{"legal", 4}) &&
              a.kind(a.arg(l, 0)) == Kind::Var && a.node(a.arg(l, 0)).var == a.node(s).var) {
            sk.reads_state.insert(ind);
            grew = true;
            break;
          }
        }
        if (sk.reads_state.count(ind)) break;
      }
    }
  }
  std::vector<Indicator> to_visit = roots;
  while (!to_visit.empty()) {
    const Indicator p = to_visit.back();
    to_visit.pop_back();
    if (!an.needed.insert(p).second) continue;
    if (!defs.count(p)) continue;
    for (NodeId c : defs[p]) {
      if (!a.is_compound(c, ":-", 2)) continue;
      std::set<Indicator> calls;
      called(a, a.arg(c, 1), calls);
      for (const auto& q : calls) to_visit.push_back(q);
    }
  }
  static const std::set<std::string> kNotPredicates = {"\\==", "distinct", "true", "place", ""};
  for (const auto& p : an.needed)
    if (!defs.count(p) && !sk.state_background(p) && !kNotPredicates.count(p.first))
      an.ground_set.insert(p);
  return an;
}

// The learned clauses the roots need, as GDL, and a comment naming the ones left out.
std::string learned_rules(const Analysis& an, const StateKif& sk, const std::string& roots) {
  std::string out, skipped;
  for (const auto& ind : an.order) {
    if (!an.needed.count(ind)) {
      skipped += " " + ind.first + "/" + std::to_string(ind.second);
      continue;
    }
    for (NodeId c : an.defs.at(ind)) out += sk.clause(c) + "\n";
  }
  if (!skipped.empty()) out += ";; not used by " + roots + ", not exported:" + skipped + "\n";
  return out;
}

std::string state_gdl(const std::string& theory_path, const Arena& a,
                      const std::vector<lg::ReadTerm>& terms, const Game* g, LearnedRules* rules) {
  StateKif sk{a, {}, theory_path};
  const bool learned_goal = std::any_of(terms.begin(), terms.end(), [&](const lg::ReadTerm& t) {
    return !a.is_compound(t.term, ":-", 1) &&
           indicator_of(a, a.is_compound(t.term, ":-", 2) ? a.arg(t.term, 0) : t.term) ==
               Indicator{"goal", 1};
  });
  std::vector<Indicator> roots = {{"legal", 4}};
  if (learned_goal) roots.push_back({"goal", 1});
  Analysis an = analyse(a, terms, sk, roots);
  const std::set<Indicator>& needed = an.needed;
  std::set<Indicator>& ground_set = an.ground_set;
  const bool uses_path = needed.count({"path_clear", 3}) > 0;
  if (uses_path) ground_set.insert({"strictly_between", 3});

  std::string out = ";; GDL (KIF) from the learned theory " + theory_path + ": ";
  out += g ? "the game " + g->name() + " whole (role, init, legal, next, goal, terminal)\n"
           : "its rules only\n";
  out +=
      ";; legal is the theory's state-reading legal/4 (docs/e2e.md, \"GDL\").\n"
      ";; Fluents: (at Piece Place Level), level 1 at the bottom of a place's stack.\n"
      ";; The move (move_piece Piece From To): the piece leaves From and goes on top of To;\n"
      ";; every other piece stays where it is (a peg jumped over stays too).\n";
  out += "\n;; --- the learned rules (the state argument dropped: they read the current state)\n";
  out += learned_rules(an, sk, learned_goal ? "legal/4 or goal/1" : "legal/4");

  out +=
      "\n;; --- kb/games.pl's state predicates over the fluents\n"
      "(<= (stands ?p ?l) (true (at ?p ?l ?h)))\n"
      "(<= (filled ?l ?h) (true (at ?p ?l ?h)))\n"
      "(<= (top_at ?p ?l) (true (at ?p ?l ?h)) (succ ?h ?h1) (not (filled ?l ?h1)))\n"
      "(<= (occupied ?l) (true (at ?p ?l ?h)))\n"
      "(<= (empty ?l) (place ?l) (not (occupied ?l)))\n"
      ";; the number of pieces at a place\n"
      "(<= (height ?l 0) (empty ?l))\n"
      "(<= (height ?l ?h) (true (at ?p ?l ?h)) (succ ?h ?h1) (not (filled ?l ?h1)))\n";
  if (uses_path)
    out +=
        ";; path_clear(S, A, B) is (not (blocked A B))\n(<= (blocked ?a ?b) (strictly_between ?a "
        "?b ?m) (occupied ?m))\n";

  if (!g || !rules) {
    out += "\n;; --- background this theory needs (not exported without a game:";
    for (const auto& [n, ar] : ground_set) out += " " + n + "/" + std::to_string(ar);
    out += ")\n";
    return out;
  }

  out += "\n;; --- the game's constants\n(role player)\n";
  for (size_t i = 0; i < g->places().size(); ++i)
    out += "(place " + kif_of_text(rules->place_term(static_cast<int>(i))) + ")\n";
  for (size_t h = 0; h <= g->pieces().size(); ++h)
    out += "(succ " + std::to_string(h) + " " + std::to_string(h + 1) + ")\n";
  if (!ground_set.empty()) {
    out += "\n;; --- background facts, ground over the game (computed with kb/games.pl)\n";
    out += ground_facts(*g, *rules, std::vector<Indicator>(ground_set.begin(), ground_set.end()));
  }

  out +=
      "\n;; --- base and input: the fluents and moves there can be (for players that read them)\n";
  for (size_t i = 0; i < g->pieces().size(); ++i)
    if (g->pieces()[i].movable)
      out += "(movable " + symbol(rules->piece_name(static_cast<int>(i))) + ")\n";
  for (size_t h = 1; h <= g->pieces().size(); ++h) out += "(level " + std::to_string(h) + ")\n";
  out +=
      "(<= (base (at ?p ?l ?h)) (movable ?p) (place ?l) (level ?h))\n"
      "(<= (input player (move_piece ?p ?f ?t)) (movable ?p) (place ?f) (place ?t))\n";

  out +=
      "\n;; --- the move's effect\n"
      "(<= (next (at ?p ?t ?h1)) (does player (move_piece ?p ?f ?t)) (height ?t ?h) (succ ?h "
      "?h1))\n"
      "(<= (next (at ?q ?l ?h)) (true (at ?q ?l ?h)) (does player (move_piece ?p ?f ?t)) (distinct "
      "?q ?p))\n";

  out += "\n;; --- the game's start\n";
  for (const auto& f : state_fluents(g->start(), *rules)) out += "(init " + f + ")\n";

  out += "\n;; --- goal and end\n";
  if (learned_goal) {
    out += ";; the goal is the theory's goal/1 (above)\n";
  } else if (g->has_goal()) {
    // The model's goal test as the list of the reachable states it accepts.
    BreadthFirst bfs(*g, g->start(), [&](const State& s) { return g->legal_moves(s); });
    bfs.run();
    size_t n = 0;
    std::string rules_text;
    for (const State& s : bfs.states()) {
      if (!g->is_goal(s)) continue;
      ++n;
      rules_text += "(<= goal_reached";
      for (const auto& f : state_fluents(s, *rules)) rules_text += "\n    (true " + f + ")";
      rules_text += ")\n";
    }
    out += ";; the game model's goal (the theory has no goal/1): its " + std::to_string(n) +
           " reachable goal state" + (n == 1 ? "" : "s") + "\n" + rules_text;
  } else {
    out += ";; free play: the game has no goal\n";
  }
  out +=
      "(<= (goal player 100) goal_reached)\n(<= (goal player 0) (not goal_reached))\n"
      ";; the game ends at the goal, or where no move is legal\n"
      "(<= terminal goal_reached)\n(<= terminal (not any_move))\n"
      "(<= any_move (legal player ?m))\n";
  return out;
}

// --- the two-player export ---------------------------------------------------------------

// The KIF text of each argument of a Prolog term's text.
std::vector<std::string> kif_args(const std::string& text) {
  Arena a;
  lg::OperatorTable ops;
  lg::Diagnostics d;
  auto t = lg::read_one(text, a, ops, d);
  if (!t) throw GameError("internal: cannot read back " + text);
  std::vector<std::string> out;
  for (NodeId x : a.args(t->term)) out.push_back(Kif{a}.term(x));
  return out;
}

// Background predicates that do not read the state, as ground facts: each asked in the
// engine with every argument open (kb/grid.pl's enumerate the board), else as
// ground_facts does (every argument but the last from the game's constants).
std::string static_facts(const Game& g, LearnedRules& rules, const std::set<Indicator>& preds) {
  std::string out;
  for (const auto& p : preds) {
    if (p.second == 0) continue;
    std::string goal = p.first + "(";
    for (uint32_t i = 0; i < p.second; ++i) goal += i ? ",_" : "_";
    std::set<std::string> facts;
    for (const auto& sol : rules.solutions(goal + ")")) {
      const std::string f = kif_of_text(sol);
      if (f.find('?') != std::string::npos)
        throw GameError("the background proves " + sol + ", not ground: no GDL fact");
      facts.insert(f);
    }
    if (facts.empty()) {
      out += ground_facts(g, rules, {p});
      continue;
    }
    for (const auto& f : facts) out += f + "\n";
  }
  return out;
}

// kb/grid.pl's state predicates as GDL rules over (at Piece Place Level) and (control
// Player), each with the static background it needs and the grid predicates it calls.
struct GridRule {
  Indicator ind;
  const char* gdl;
  std::vector<Indicator> facts, calls;
};

const std::vector<GridRule>& grid_rules() {
  static const std::vector<GridRule> table = {
      {{"own", 3},
       "(<= (own ?p ?l) (true (control ?r)) (top_at ?p ?l) (owner ?p ?r))\n",
       {{"owner", 2}},
       {}},
      {{"foe_at", 2},
       "(<= (foe_at ?l) (true (control ?r)) (place ?l) (top_at ?p ?l) (owner ?p ?o)\n"
       "    (distinct ?o ?r))\n",
       {{"owner", 2}},
       {}},
      {{"holds", 3},
       "(<= (holds ?r ?l) (place ?l) (top_at ?p ?l) (owner ?p ?r))\n",
       {{"owner", 2}},
       {}},
      // ahead_of: kb/grid.pl's ahead/4 asked with each player to move (it reads only turn/2).
      {{"ahead", 4}, "(<= (ahead ?f ?t ?n) (true (control ?r)) (ahead_of ?r ?f ?t ?n))\n", {}, {}},
      // A run of n >= 1 of a player's pieces from ?l on in a line direction; in_line(S, Pl, K)
      // holds when some run is at least K long (a longer run holds every shorter one).
      {{"in_line", 3},
       "(<= (run ?r ?l ?dr ?dc 1) (holds ?r ?l) (line_direction ?dr ?dc))\n"
       "(<= (run ?r ?l ?dr ?dc ?n1) (holds ?r ?l) (step ?l ?m ?dr ?dc) (run ?r ?m ?dr ?dc ?n)\n"
       "    (succ ?n ?n1))\n"
       "(<= (in_line ?r ?k) (run ?r ?l ?dr ?dc ?k))\n",
       {{"step", 4}, {"line_direction", 2}},
       {{"holds", 3}}},
      // stuck/2 asks the learned legal/4, as kb/grid.pl's does.
      {{"stuck", 2},
       "(<= (stuck ?r) (true (control ?r)) (not any_learned_move))\n"
       "(<= any_learned_move (legal_move ?p ?f ?t))\n",
       {},
       {}},
      {{"full", 1}, "(<= full (not any_empty))\n(<= any_empty (empty ?l))\n", {}, {}},
  };
  return table;
}

std::string two_player_gdl(const std::string& theory_path, const Arena& a,
                           const std::vector<lg::ReadTerm>& terms, const Game& g,
                           LearnedRules& rules) {
  StateKif sk{a, {}, theory_path};
  sk.two_player = true;
  Analysis an = analyse(a, terms, sk, {{"legal", 4}, {"wins", 2}, {"draw", 1}});
  const bool has_wins = an.defs.count({"wins", 2}) > 0, has_draw = an.defs.count({"draw", 1}) > 0;
  const auto names = g.player_names();

  std::string out = ";; GDL (KIF) from the learned theory " + theory_path + ": the game " +
                    g.name() + " whole, two roles taking turns\n";
  out +=
      ";; (docs/e2e.md, \"GDL of two-player games\"). Fluents: (at Piece Place Level), level 1 at\n"
      ";; the bottom of a place's stack, and (control Player), the player to move. The player to\n"
      ";; move does (move_piece Piece From To), as the learned legal/4 allows; the other does "
      "noop.\n"
      ";; The end: the first player (in turn order) for whom the learned wins/2 holds has won;\n"
      ";; else the learned draw/1, or no move for the player to move, is a draw.\n";
  out += "\n;; --- the learned rules (the state argument dropped: they read the current state)\n";
  out += learned_rules(an, sk, "legal/4, wins/2 or draw/1");

  // The grid predicates the learned rules reach, with those they call.
  std::set<Indicator> facts = an.ground_set;
  facts.insert({"owner", 2});
  std::string grid_text;
  bool ahead = false;
  std::set<Indicator> done;
  std::vector<Indicator> visit(an.needed.begin(), an.needed.end());
  while (!visit.empty()) {
    const Indicator p = visit.back();
    visit.pop_back();
    if (!done.insert(p).second) continue;
    for (const GridRule& r : grid_rules())
      if (r.ind == p) {
        grid_text += r.gdl;
        facts.insert(r.facts.begin(), r.facts.end());
        visit.insert(visit.end(), r.calls.begin(), r.calls.end());
        ahead = ahead || p == Indicator{"ahead", 4};
      }
  }
  out +=
      "\n;; --- kb/games.pl's and kb/grid.pl's state predicates over the fluents\n"
      "(<= (stands ?p ?l) (true (at ?p ?l ?h)))\n"
      "(<= (filled ?l ?h) (true (at ?p ?l ?h)))\n"
      "(<= (top_at ?p ?l) (true (at ?p ?l ?h)) (succ ?h ?h1) (not (filled ?l ?h1)))\n"
      "(<= (has_piece ?l) (true (at ?p ?l ?h)))\n"
      ";; occupied and empty: board places only, as kb/games.pl's place/1\n"
      "(<= (occupied ?l) (place ?l) (has_piece ?l))\n"
      "(<= (empty ?l) (place ?l) (not (has_piece ?l)))\n"
      ";; the number of pieces at any place (board, supply, put-aside)\n"
      "(<= (height ?l 0) (loc ?l) (not (has_piece ?l)))\n"
      "(<= (height ?l ?h) (true (at ?p ?l ?h)) (succ ?h ?h1) (not (filled ?l ?h1)))\n" +
      grid_text;

  out += "\n;; --- the game's constants\n";
  for (const auto& n : names) out += "(role " + symbol(n) + ")\n";
  for (size_t i = 0; i < names.size(); ++i)
    out += "(turn_after " + symbol(names[i]) + " " + symbol(names[(i + 1) % names.size()]) + ")\n";
  for (const auto& p : rules.solutions("place(_)")) out += "(" + kif_of_text(p).substr(1) + "\n";
  for (size_t i = 0; i < g.places().size(); ++i)
    out += "(loc " + kif_of_text(rules.place_term(static_cast<int>(i))) + ")\n";
  for (size_t h = 0; h <= g.pieces().size(); ++h)
    out += "(succ " + std::to_string(h) + " " + std::to_string(h + 1) + ")\n";
  bool has_aside = false;
  for (const Place& p : g.places()) has_aside = has_aside || p.role == PlaceRole::Aside;
  if (has_aside) facts.insert({"aside", 2});
  out +=
      "\n;; --- background facts, ground over the game (computed with kb/games.pl, kb/grid.pl)\n";
  out += static_facts(g, rules, facts);
  if (ahead) {
    // ahead(S, F, T, N) reads only whose turn it is in S.
    for (size_t p = 0; p < names.size(); ++p) {
      State turn = g.start();
      turn.turn = static_cast<int>(p);
      std::set<std::string> rows;
      for (const auto& sol : rules.solutions("ahead(game_state,_,_,_)", 100000, &turn)) {
        const auto args = kif_args(sol);
        rows.insert("(ahead_of " + symbol(names[p]) + " " + args.at(1) + " " + args.at(2) + " " +
                    args.at(3) + ")");
      }
      for (const auto& r : rows) out += r + "\n";
    }
  }

  out += "\n;; --- base and input: the fluents and moves there can be\n";
  for (size_t i = 0; i < g.pieces().size(); ++i)
    if (g.pieces()[i].movable)
      out += "(movable " + symbol(rules.piece_name(static_cast<int>(i))) + ")\n";
  for (size_t h = 1; h <= g.pieces().size(); ++h) out += "(level " + std::to_string(h) + ")\n";
  out +=
      "(<= (base (at ?p ?l ?h)) (movable ?p) (loc ?l) (level ?h))\n"
      "(<= (base (control ?r)) (role ?r))\n"
      "(<= (input ?r (move_piece ?p ?f ?t)) (role ?r) (movable ?p) (loc ?f) (loc ?t))\n"
      "(<= (input ?r noop) (role ?r))\n";

  out +=
      "\n;; --- legal: the learned legal/4 for the player to move, the moves a hand can make (the\n"
      ";; piece on top of its source, to another of the game's places); noop for the other\n"
      "(<= (legal ?r (move_piece ?p ?f ?t)) (true (control ?r)) (legal_move ?p ?f ?t)\n"
      "    (top_at ?p ?f) (loc ?t) (distinct ?f ?t))\n"
      "(<= (legal ?r noop) (role ?r) (not (true (control ?r))))\n";

  out +=
      "\n;; --- next: as every game model applies a move (Game::apply). The piece leaves From and\n"
      ";; goes on top of To; the turn passes on; every other piece stays.\n"
      "(<= (next (control ?o)) (true (control ?r)) (turn_after ?r ?o))\n";
  if (has_aside) {
    out +=
        ";; A move onto a board place whose top piece is another player's captures it: the taken\n"
        ";; piece goes on top of the mover's put-aside place, the moved piece takes its level.\n"
        "(<= (taken ?q) (does ?r (move_piece ?p ?f ?t)) (place ?t) (top_at ?q ?t) (owner ?p ?op)\n"
        "    (owner ?q ?oq) (distinct ?op ?oq))\n"
        "(<= capture (taken ?q))\n"
        "(<= (next (at ?p ?t ?h1)) (does ?r (move_piece ?p ?f ?t)) (not capture) (height ?t ?h)\n"
        "    (succ ?h ?h1))\n"
        "(<= (next (at ?p ?t ?h)) (does ?r (move_piece ?p ?f ?t)) (taken ?q) (true (at ?q ?t "
        "?h)))\n"
        "(<= (next (at ?q ?a ?h1)) (does ?r (move_piece ?p ?f ?t)) (taken ?q) (owner ?p ?op)\n"
        "    (aside ?a ?op) (height ?a ?h) (succ ?h ?h1))\n"
        "(<= (next (at ?q ?l ?h)) (true (at ?q ?l ?h)) (does ?r (move_piece ?p ?f ?t))\n"
        "    (distinct ?q ?p) (not (taken ?q)))\n";
  } else {
    out +=
        ";; (no put-aside places: nothing is captured)\n"
        "(<= (next (at ?p ?t ?h1)) (does ?r (move_piece ?p ?f ?t)) (height ?t ?h) (succ ?h ?h1))\n"
        "(<= (next (at ?q ?l ?h)) (true (at ?q ?l ?h)) (does ?r (move_piece ?p ?f ?t))\n"
        "    (distinct ?q ?p))\n";
  }

  out += "\n;; --- the game's start\n";
  for (const auto& f : state_fluents(g.start(), rules)) out += "(init " + f + ")\n";
  out += "(init (control " + symbol(names.at(g.start().turn)) + "))\n";

  out +=
      "\n;; --- goal and end: a win counts before a draw, the first player's before the second's\n";
  if (has_wins) {
    for (size_t i = 0; i < names.size(); ++i) {
      out += "(<= (winner " + symbol(names[i]) + ") (wins " + symbol(names[i]) + ")";
      for (size_t j = 0; j < i; ++j) out += " (not (wins " + symbol(names[j]) + "))";
      out += ")\n";
    }
    out +=
        "(<= decided (winner ?r))\n"
        "(<= (goal ?r 100) (winner ?r))\n"
        "(<= (goal ?r 0) (role ?r) (winner ?w) (distinct ?r ?w))\n"
        "(<= (goal ?r 50) (role ?r) (not decided))\n"
        "(<= terminal decided)\n";
  } else {
    out += ";; the theory defines no wins/2: no one wins\n(<= (goal ?r 50) (role ?r))\n";
  }
  if (has_draw)
    out += "(<= terminal draw)\n";
  else
    out += ";; the theory defines no draw/1\n";
  out +=
      ";; no move for the player to move: over, a draw (as the learned rules' search has it)\n"
      "(<= terminal (not any_move))\n"
      "(<= any_move (legal ?r (move_piece ?p ?f ?t)))\n";
  return out;
}

}  // namespace

std::string gdl_term(const std::string& prolog_text) {
  return kif_of_text(prolog_text);
}

std::string theory_to_gdl(const std::string& theory_path, const Game* g, LearnedRules* rules) {
  std::string text, why;
  if (!lg::read_whole_file(theory_path, text, &why))
    throw GameError("cannot read theory " + theory_path + " (" + why + ")");
  Arena a;
  lg::OperatorTable ops;
  lg::Diagnostics d;
  auto terms = lg::read_all(text, theory_path, a, ops, d);
  if (d.has_errors()) {
    d.sort();
    std::string msg;
    for (const auto& x : d.all()) msg += lg::format_diagnostic(x);
    throw GameError(msg);
  }
  bool has_legal = false;
  for (const auto& t : terms) {
    const NodeId h = a.is_compound(t.term, ":-", 2) ? a.arg(t.term, 0) : t.term;
    if (!a.is_compound(t.term, ":-", 1) && indicator_of(a, h) == Indicator{"legal", 4})
      has_legal = true;
  }
  if (g && rules && g->players() == 2) {
    if (!has_legal || !rules->reads_state())
      throw GameError(theory_path +
                      ": the GDL export of a two-player game needs the state-reading legal/4 "
                      "(as `ilp learn` learns it with kb/bias/two_player.pl)");
    return two_player_gdl(theory_path, a, terms, *g, *rules);
  }
  // legal/4 unless --use chose the state-free predicates.
  if (has_legal && (!rules || rules->reads_state()))
    return state_gdl(theory_path, a, terms, g, rules);
  return state_free_gdl(theory_path, a, terms, g, rules);
}

}  // namespace onlooker::games
