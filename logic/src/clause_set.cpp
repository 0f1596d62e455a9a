// Clause sets: the Progol-convention .pl reader and printer and the versioned JSON codec
// (schema in docs/clause-sets.md).
//
// JSON is parsed with nlohmann_json (its parser is iterative); terms are decoded with a
// depth bound and encoded by an explicit-stack writer, so neither direction recurses on
// long lists or deep terms. Errors name the JSON path of the offending value.
#include "onlooker/logic/clause_set.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <nlohmann/json.hpp>
#include <unordered_map>
#include <unordered_set>

#include "onlooker/logic/reader.hpp"
#include "onlooker/logic/writer.hpp"

namespace onlooker::logic {
namespace {

using json = nlohmann::json;

constexpr uint32_t kMaxJsonDepth = 10000;
constexpr const char* kFormat = "onlooker-clauses";
constexpr int64_t kVersion = 1;

struct PredKey {
  Atom name;
  uint32_t arity;
  bool operator==(const PredKey& o) const { return name == o.name && arity == o.arity; }
};
struct PredKeyHash {
  size_t operator()(const PredKey& k) const { return (size_t(k.name.id) << 8) ^ k.arity; }
};

std::optional<PredKey> pred_of(const ast::Arena& a, ast::NodeId id) {
  const ast::Node& n = a.node(id);
  if (n.kind == ast::Kind::Atom) return PredKey{n.atom, 0};
  if (n.kind == ast::Kind::Compound) return PredKey{n.atom, n.arity};
  return std::nullopt;
}

bool is_neck(const ast::Arena& a, ast::NodeId id, uint32_t arity) {
  const ast::Node& n = a.node(id);
  return n.kind == ast::Kind::Compound && n.atom == atoms::neck && n.arity == arity;
}

bool is_var_name(std::string_view s) {
  if (s.empty()) return false;
  unsigned char c = static_cast<unsigned char>(s[0]);
  if (!(c == '_' || (c >= 'A' && c <= 'Z'))) return false;
  for (unsigned char ch : s)
    if (!(ch == '_' || (ch >= 'A' && ch <= 'Z') || (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9')))
      return false;
  return true;
}

// Output names for the variables of one clause: the arena's name when it is a valid,
// unambiguous variable name; `_` for nameless variables that occur once; otherwise a
// generated `_G<n>`. Keeps sharing and distinctness exactly.
class VarNamer {
 public:
  void build(const ast::Arena& a, ast::NodeId root) {
    names_.clear();
    std::unordered_map<uint32_t, uint32_t> count;
    std::vector<ast::NodeId> todo{root};
    std::vector<uint32_t> order;
    while (!todo.empty()) {
      ast::NodeId id = todo.back();
      todo.pop_back();
      const ast::Node& n = a.node(id);
      if (n.kind == ast::Kind::Var) {
        if (count[n.var]++ == 0) order.push_back(n.var);
      } else if (n.kind == ast::Kind::Compound) {
        for (uint32_t i = n.arity; i-- > 0;) todo.push_back(a.arg(id, i));
      }
    }
    std::unordered_set<std::string> used;
    for (uint32_t v : order) {
      const std::string& nm = a.var_name(v);
      if (is_var_name(nm) && nm != "_" && !used.count(nm)) used.insert(nm);
    }
    std::unordered_set<std::string> taken;
    for (uint32_t v : order) {
      const std::string& nm = a.var_name(v);
      std::string out;
      if (is_var_name(nm) && nm != "_" && !taken.count(nm)) {
        out = nm;
      } else if (count[v] == 1 && (nm.empty() || nm == "_" || !is_var_name(nm))) {
        out = "_";
      } else {
        for (uint32_t k = v;; ++k) {
          out = "_G" + std::to_string(k);
          if (!used.count(out) && !taken.count(out)) break;
        }
      }
      if (out != "_") taken.insert(out);
      names_[v] = out;
    }
  }
  const std::string& name(uint32_t v) const { return names_.at(v); }

 private:
  std::unordered_map<uint32_t, std::string> names_;
};

// A copy of `id` whose variables carry the names chosen by `namer`, for printing.
ast::NodeId copy_renamed(const ast::Arena& from, ast::NodeId root, const VarNamer& namer,
                         ast::Arena& to) {
  std::unordered_map<uint32_t, uint32_t> map;
  struct Item {
    ast::NodeId src;
    bool expanded;
  };
  std::vector<Item> stack{{root, false}};
  std::vector<ast::NodeId> results;
  while (!stack.empty()) {
    Item it = stack.back();
    stack.pop_back();
    const ast::Node& n = from.node(it.src);
    switch (n.kind) {
      case ast::Kind::Var: {
        const std::string& nm = namer.name(n.var);
        if (nm == "_") {
          results.push_back(to.new_var("_", n.pos));
        } else if (auto f = map.find(n.var); f != map.end()) {
          results.push_back(to.var(f->second, n.pos));
        } else {
          ast::NodeId v = to.new_var(nm, n.pos);
          map[n.var] = to.node(v).var;
          results.push_back(v);
        }
        continue;
      }
      case ast::Kind::Atom: results.push_back(to.atom(n.atom, n.pos)); continue;
      case ast::Kind::Int: results.push_back(to.integer(n.integer, n.pos)); continue;
      case ast::Kind::Float: results.push_back(to.real(n.real, n.pos)); continue;
      case ast::Kind::Compound: break;
    }
    if (!it.expanded) {
      stack.push_back({it.src, true});
      for (uint32_t i = n.arity; i-- > 0;) stack.push_back({from.arg(it.src, i), false});
      continue;
    }
    size_t base = results.size() - n.arity;
    std::vector<ast::NodeId> args(results.begin() + static_cast<std::ptrdiff_t>(base), results.end());
    results.resize(base);
    results.push_back(to.compound(n.atom, args, n.pos));
  }
  return results.back();
}

// ---------------------------------------------------------------------------------------
// Prolog text

struct ModeInfo {
  bool ok = false;
  bool head = false;
  int64_t recall = 1;
  ast::NodeId atom = 0;
};

Location loc_of(const std::string& file, SourcePos p) { return Location{file, p.line, p.col}; }

bool op_priority_above(const ast::Arena& a, ast::NodeId id, const OperatorTable& ops, uint16_t max) {
  const ast::Node& n = a.node(id);
  if (n.kind == ast::Kind::Compound) {
    if (n.arity == 2 && n.atom != atoms::bar) {
      if (auto d = ops.infix(n.atom); d && d->priority > max) return true;
    }
    if (n.arity == 1) {
      if (auto d = ops.prefix(n.atom); d && d->priority > max) return true;
      if (auto d = ops.postfix(n.atom); d && d->priority > max) return true;
    }
  }
  if (n.kind == ast::Kind::Atom && ops.is_op(n.atom)) {
    auto p = ops.prefix(n.atom), i = ops.infix(n.atom), s = ops.postfix(n.atom);
    uint16_t m = std::max({p ? p->priority : 0, i ? i->priority : 0, s ? s->priority : 0});
    return m > max;
  }
  return false;
}

// writeq text of `id` as an operand at priority 1199 (bracketed when stronger).
std::string text_at(const ast::Arena& a, ast::NodeId id, const OperatorTable& ops, uint16_t max) {
  WriteOptions q;
  q.quoted = true;
  q.anonymous_as_underscore = true;
  std::string s = term_to_string(a, id, ops, q);
  if (op_priority_above(a, id, ops, max)) return "(" + s + ")";
  return s;
}
std::string text_at_1199(const ast::Arena& a, ast::NodeId id, const OperatorTable& ops) {
  return text_at(a, id, ops, 1199);
}

// A rule body, one goal of the top-level conjunction per line.
std::string body_text(const ast::Arena& a, ast::NodeId b, const OperatorTable& ops) {
  std::string s;
  while (a.kind(b) == ast::Kind::Compound && a.name(b) == atoms::comma && a.node(b).arity == 2) {
    s += text_at(a, a.arg(b, 0), ops, 999);
    s += ",\n    ";
    b = a.arg(b, 1);
  }
  s += text_at(a, b, ops, 999);
  return s;
}

void end_clause(std::string& out, char end = '.') {
  // A final symbol character would glue onto the end `.`.
  if (!out.empty() && std::strchr("+-*/\\^<>=~:.?@#&$", out.back())) out += ' ';
  out += end;
  out += '\n';
}

}  // namespace

ClauseSet clause_set_from_prolog(std::string_view text, const std::string& file_name,
                                 const OperatorTable& base_ops, Diagnostics& diags) {
  ClauseSet set;
  ast::Arena& A = set.arena;
  OperatorTable ops = base_ops;  // op/3 directives in the file apply to what follows
  ReaderFlags flags;
  flags.progol_queries = true;
  Reader reader(text, file_name, ops, flags);

  struct Pending {
    enum Kind { Fact, Rule, NegCandidate, BgFact } kind;
    ast::NodeId term;
    SourcePos pos;
  };
  std::vector<Pending> pending;
  std::unordered_set<PredKey, PredKeyHash> heads;
  static const Atom a_modeh = intern("modeh"), a_modeb = intern("modeb"),
                    a_determination = intern("determination"), a_set = intern("set"),
                    a_op = intern("op"), a_example = intern("example"), a_pos = intern("pos"),
                    a_neg = intern("neg"), a_background = intern("background");

  auto apply_op = [&](ast::NodeId goal) {
    // op(P, T, Name) or op(P, T, [Names]) — only well-formed ones; others are recorded only.
    ast::NodeId p = A.arg(goal, 0), t = A.arg(goal, 1), n = A.arg(goal, 2);
    if (A.kind(p) != ast::Kind::Int || A.kind(t) != ast::Kind::Atom) return;
    int64_t pri = A.node(p).integer;
    auto type = op_type_from_name(atom_name(A.name(t)));
    if (!type || pri < 0 || pri > 1200) return;
    std::vector<ast::NodeId> names;
    if (A.kind(n) == ast::Kind::Atom && A.name(n) != atoms::nil) names.push_back(n);
    while (A.is_compound(n, ".", 2)) {
      names.push_back(A.arg(n, 0));
      n = A.arg(n, 1);
    }
    for (ast::NodeId x : names)
      if (A.kind(x) == ast::Kind::Atom && A.name(x) != atoms::comma)
        ops.add(A.name(x), static_cast<uint16_t>(pri), *type);
  };

  // Aleph's single-file sections (:- begin_bg. ... :- end_bg., :- begin_in_pos. ...,
  // :- begin_in_neg. ...): what a section holds is background, positives or negatives
  // whatever its predicate, so a negative is never taken for a positive.
  enum class Section { None, Bg, Pos, Neg };
  Section section = Section::None;
  SourcePos section_start{};
  static const Atom a_begin_bg = intern("begin_bg"), a_end_bg = intern("end_bg"),
                    a_begin_pos = intern("begin_in_pos"), a_end_pos = intern("end_in_pos"),
                    a_begin_neg = intern("begin_in_neg"), a_end_neg = intern("end_in_neg"),
                    a_aleph_set = intern("aleph_set"), a_mode = intern("mode"),
                    a_aleph = intern("aleph"), a_use_module = intern("use_module"),
                    a_if = intern("if"), a_elif = intern("elif"), a_else = intern("else"),
                    a_endif = intern("endif");
  auto section_name = [](Section s) {
    return s == Section::Bg ? "begin_bg" : s == Section::Pos ? "begin_in_pos" : "begin_in_neg";
  };

  // Conditional compilation (:- if(C). ... :- elif(C). ... :- else. ... :- endif.), with
  // conditions decided while reading: true, fail/false, \+, ',', ';', and
  // current_predicate(Name/Arity) for what this file defined above. Anything else is false,
  // with a warning (Aleph's examples guard SWI-Prolog's rendering directives this way).
  struct Cond {
    bool parent_active, active, taken;
    bool seen_else = false;
  };
  std::vector<Cond> conds;
  std::unordered_set<PredKey, PredKeyHash> defined_here;
  auto active = [&] { return conds.empty() || conds.back().active; };
  auto eval_cond = [&](ast::NodeId c, SourcePos where) {
    // Iterative evaluation over an explicit stack (conditions are small, but no recursion).
    struct Item { ast::NodeId t; bool expanded; };
    std::vector<Item> st{{c, false}};
    std::vector<bool> vals;
    while (!st.empty()) {
      Item it = st.back();
      st.pop_back();
      ast::NodeId t = it.t;
      bool conj = A.is_compound(t, ",", 2), disj = A.is_compound(t, ";", 2);
      bool neg = A.is_compound(t, "\\+", 1) || A.is_compound(t, "not", 1);
      if (conj || disj || neg) {
        if (!it.expanded) {
          st.push_back({t, true});
          for (uint32_t k = A.node(t).arity; k-- > 0;) st.push_back({A.arg(t, k), false});
          continue;
        }
        if (neg) {
          vals.back() = !vals.back();
        } else {
          bool y = vals.back();
          vals.pop_back();
          bool x = vals.back();
          vals.back() = conj ? (x && y) : (x || y);
        }
        continue;
      }
      if (A.is_atom(t, intern("true")) || A.is_atom(t, intern("otherwise"))) {
        vals.push_back(true);
      } else if (A.is_atom(t, intern("fail")) || A.is_atom(t, intern("false"))) {
        vals.push_back(false);
      } else if (A.is_compound(t, "current_predicate", 1) &&
                 A.is_compound(A.arg(t, 0), "/", 2) &&
                 A.kind(A.arg(A.arg(t, 0), 0)) == ast::Kind::Atom &&
                 A.kind(A.arg(A.arg(t, 0), 1)) == ast::Kind::Int) {
        ast::NodeId pi = A.arg(t, 0);
        PredKey k{A.name(A.arg(pi, 0)), static_cast<uint32_t>(A.node(A.arg(pi, 1)).integer)};
        vals.push_back(defined_here.count(k) > 0);
      } else {
        WriteOptions q;
        q.quoted = true;
        diags.warning(loc_of(file_name, where),
                      "condition " + term_to_string(A, t, ops, q) +
                          " of a conditional directive is not decided when reading; taken as false");
        vals.push_back(false);
      }
    }
    return !vals.empty() && vals.back();
  };
  // Returns true when the directive `goal` was a conditional-compilation directive.
  auto conditional = [&](ast::NodeId goal, SourcePos where) {
    const ast::Node& g = A.node(goal);
    Atom name = g.kind == ast::Kind::Compound || g.kind == ast::Kind::Atom ? g.atom : Atom{};
    uint32_t ar = g.kind == ast::Kind::Compound ? g.arity : 0;
    if (name == a_if && ar == 1) {
      bool parent = active();
      bool v = parent && eval_cond(A.arg(goal, 0), where);
      conds.push_back({parent, v, v});
      return true;
    }
    if ((name == a_elif && ar == 1) || (name == a_else && ar == 0) || (name == a_endif && ar == 0)) {
      if (conds.empty() || (name != a_endif && conds.back().seen_else)) {
        diags.error(loc_of(file_name, where), std::string(atom_name(name)) +
                                                  (conds.empty() ? " without a matching if" : " after else"));
        return true;
      }
      Cond& c = conds.back();
      if (name == a_endif) {
        conds.pop_back();
      } else if (name == a_else) {
        c.seen_else = true;
        c.active = c.parent_active && !c.taken;
        c.taken = true;
      } else {
        bool v = c.parent_active && !c.taken && eval_cond(A.arg(goal, 0), where);
        c.active = v;
        c.taken = c.taken || v;
      }
      return true;
    }
    return false;
  };

  // Directives the learner reads itself; their conjunctions (CProgol's
  // `:- set(i,2), set(c,2)?`) are split into single directives.
  auto learner_goal = [&](ast::NodeId goal) {
    const ast::Node& g = A.node(goal);
    if (g.kind != ast::Kind::Compound) return false;
    Atom n = g.atom;
    return ((n == a_modeh || n == a_modeb || n == a_mode || n == a_determination ||
             n == a_aleph_set) && g.arity == 2) ||
           (n == a_set && (g.arity == 1 || g.arity == 2));
  };

  auto add_mode = [&](ast::NodeId goal, Atom gname, SourcePos where) {
    ast::NodeId r = A.arg(goal, 0);
    ast::NodeId tmpl = A.arg(goal, 1);
    ModeDecl m;
    m.head = gname == a_modeh || gname == a_mode;
    m.atom = tmpl;
    m.pos = where;
    if (A.is_atom(r, atoms::star)) {
      m.recall = -1;
    } else if (A.kind(r) == ast::Kind::Int && A.node(r).integer >= 1) {
      m.recall = A.node(r).integer;
    } else {
      diags.error(loc_of(file_name, A.node(r).pos.line ? A.node(r).pos : where),
                  std::string(atom_name(gname)) + ": recall must be a positive integer or `*`",
                  {});
      return;
    }
    if (A.kind(tmpl) != ast::Kind::Atom && A.kind(tmpl) != ast::Kind::Compound) {
      diags.error(loc_of(file_name, where),
                  std::string(atom_name(gname)) + ": the template must be an atom or compound term");
      return;
    }
    if (m.head && gname != a_mode) heads.insert(*pred_of(A, tmpl));
    set.modes.push_back(m);
    if (gname == a_mode) {  // Aleph's mode/2: the same declaration for head and body
      set.aleph_syntax = true;
      set.modes.back().aleph_mode = true;
      m.head = false;
      m.aleph_mode = true;
      set.modes.push_back(m);
    }
  };

  ReadTerm rt;
  for (;;) {
    ReadStatus st = reader.next(A, rt, diags);
    if (st == ReadStatus::End) break;
    if (st == ReadStatus::Error) continue;
    ast::NodeId t = rt.term;
    bool directive = rt.ended_with_question || is_neck(A, t, 1) ||
                     A.is_compound(t, "?-", 1);
    if (directive) {
      ast::NodeId goal0 = (is_neck(A, t, 1) || A.is_compound(t, "?-", 1)) ? A.arg(t, 0) : t;
      if (conditional(goal0, rt.start)) continue;
    }
    if (!active()) continue;
    if (!directive) {
      bool rule = is_neck(A, t, 2) || A.is_compound(t, "-->", 2);
      if (auto k = pred_of(A, rule ? A.arg(t, 0) : t)) {
        if (A.is_compound(t, "-->", 2)) k->arity += 2;
        defined_here.insert(*k);
      }
      if (section == Section::Pos || section == Section::Neg) {
        if (rule) {
          diags.error(loc_of(file_name, rt.start),
                      std::string("an example must be a fact; a rule cannot stand in the ") +
                          section_name(section) + " section");
          continue;
        }
        (section == Section::Pos ? set.positives : set.negatives).push_back(t);
        continue;
      }
      if (section == Section::Bg) {
        pending.push_back({Pending::BgFact, t, rt.start});
      } else {
        pending.push_back({rule ? Pending::Rule : Pending::Fact, t, rt.start});
      }
      continue;
    }
    ast::NodeId goal = (is_neck(A, t, 1) || A.is_compound(t, "?-", 1)) ? A.arg(t, 0) : t;
    // Aleph's sections.
    {
      const ast::Node& g = A.node(goal);
      if (g.kind == ast::Kind::Atom) {
        Section opens = g.atom == a_begin_bg ? Section::Bg
                        : g.atom == a_begin_pos ? Section::Pos
                        : g.atom == a_begin_neg ? Section::Neg
                                                : Section::None;
        Section closes = g.atom == a_end_bg ? Section::Bg
                         : g.atom == a_end_pos ? Section::Pos
                         : g.atom == a_end_neg ? Section::Neg
                                               : Section::None;
        if (opens != Section::None) {
          if (section != Section::None)
            diags.warning(loc_of(file_name, rt.start),
                          std::string(atom_name(g.atom)) + " inside the " + section_name(section) +
                              " section that began at line " + std::to_string(section_start.line) +
                              "; that section ends here");
          section = opens;
          section_start = rt.start;
          set.aleph_syntax = true;
          continue;
        }
        if (closes != Section::None) {
          if (section != closes)
            diags.warning(loc_of(file_name, rt.start),
                          std::string(atom_name(g.atom)) + " does not close an open " +
                              section_name(closes) + " section");
          section = Section::None;
          continue;
        }
      }
    }
    // A conjunction of learner directives: each conjunct on its own.
    std::vector<ast::NodeId> goals;
    {
      std::vector<ast::NodeId> parts;
      ast::NodeId g = goal;
      while (A.is_compound(g, ",", 2)) {
        parts.push_back(A.arg(g, 0));
        g = A.arg(g, 1);
      }
      parts.push_back(g);
      bool split = parts.size() > 1 && std::any_of(parts.begin(), parts.end(), learner_goal);
      if (split) goals = parts;
      else goals.push_back(goal);
    }
    for (ast::NodeId goal : goals) {
    const ast::Node& g = A.node(goal);
    Atom gname = g.kind == ast::Kind::Compound || g.kind == ast::Kind::Atom ? g.atom : Atom{};
    uint32_t gar = g.kind == ast::Kind::Compound ? g.arity : 0;
    if ((gname == a_modeh || gname == a_modeb || gname == a_mode) && gar == 2) {
      add_mode(goal, gname, rt.start);
      continue;
    }
    if (gname == a_determination && gar == 2) {
      bool ok = true;
      for (uint32_t i = 0; i < 2; ++i) {
        ast::NodeId pi = A.arg(goal, i);
        if (!(A.is_compound(pi, "/", 2) && A.kind(A.arg(pi, 0)) == ast::Kind::Atom &&
              A.kind(A.arg(pi, 1)) == ast::Kind::Int && A.node(A.arg(pi, 1)).integer >= 0))
          ok = false;
      }
      if (!ok) {
        diags.error(loc_of(file_name, rt.start),
                    "determination/2 expects two Name/Arity indicators");
        continue;
      }
      set.determinations.push_back(goal);
      continue;
    }
    if ((gname == a_set || gname == a_aleph_set) && gar == 2 &&
        A.kind(A.arg(goal, 0)) == ast::Kind::Atom) {
      if (gname == a_aleph_set) set.aleph_syntax = true;
      set.settings.emplace_back(std::string(atom_name(A.name(A.arg(goal, 0)))), A.arg(goal, 1));
      continue;
    }
    if (gname == a_example && gar == 2 &&
        (A.is_atom(A.arg(goal, 0), a_pos) || A.is_atom(A.arg(goal, 0), a_neg))) {
      (A.is_atom(A.arg(goal, 0), a_pos) ? set.positives : set.negatives).push_back(A.arg(goal, 1));
      continue;
    }
    if (gname == a_background && gar == 1) {
      set.background.push_back(A.arg(goal, 0));
      set.background_pos.push_back(rt.start);
      continue;
    }
    if (gname == a_op && gar == 3) apply_op(goal);
    if (!rt.ended_with_question && is_neck(A, t, 1) && goals.size() == 1) {
      pending.push_back({Pending::NegCandidate, goal, rt.start});
      continue;
    }
    if ((gname == a_aleph && gar == 0) ||
        (gname == a_use_module && gar >= 1 && A.is_compound(A.arg(goal, 0), "library", 1) &&
         A.is_atom(A.arg(A.arg(goal, 0), 0), a_aleph)))
      set.aleph_syntax = true;
    set.directives.push_back(goal);
    }
  }
  if (section != Section::None)
    diags.warning(loc_of(file_name, section_start),
                  std::string("the ") + section_name(section) + " section is not closed");
  if (!conds.empty()) diags.error(loc_of(file_name, rt.start), "if/1 without a matching endif");

  // Classify now that every modeh is known (a mode may follow its examples).
  // Explicitly tagged examples (example/2, background/1) were placed above; keep the file
  // order within each list by merging pending items in order.
  std::vector<ast::NodeId> bg, pos_ex, neg_ex, dirs;
  std::vector<SourcePos> bg_pos;
  for (const Pending& p : pending) {
    auto k = pred_of(A, p.term);
    bool is_head = k && heads.count(*k);
    switch (p.kind) {
      case Pending::Fact:
        if (is_head) {
          pos_ex.push_back(p.term);
        } else {
          bg.push_back(p.term);
          bg_pos.push_back(p.pos);
        }
        break;
      case Pending::Rule:
      case Pending::BgFact:
        bg.push_back(p.term);
        bg_pos.push_back(p.pos);
        break;
      case Pending::NegCandidate:
        if (is_head) neg_ex.push_back(p.term);
        else dirs.push_back(p.term);
        break;
    }
  }
  // Tagged items are printed after untagged ones by clause_set_to_prolog, so appending them
  // after the classified ones reproduces the printed order.
  bg.insert(bg.end(), set.background.begin(), set.background.end());
  bg_pos.insert(bg_pos.end(), set.background_pos.begin(), set.background_pos.end());
  pos_ex.insert(pos_ex.end(), set.positives.begin(), set.positives.end());
  neg_ex.insert(neg_ex.end(), set.negatives.begin(), set.negatives.end());
  // Plain directives keep their relative order: those classified late came from `:- G.`,
  // the others from `?` endings and known directive forms; merge by source position.
  std::vector<ast::NodeId> all_dirs = set.directives;
  all_dirs.insert(all_dirs.end(), dirs.begin(), dirs.end());
  std::stable_sort(all_dirs.begin(), all_dirs.end(), [&](ast::NodeId x, ast::NodeId y) {
    SourcePos a = A.node(x).pos, b = A.node(y).pos;
    return a.line != b.line ? a.line < b.line : a.col < b.col;
  });
  set.background = std::move(bg);
  set.background_pos = std::move(bg_pos);
  set.positives = std::move(pos_ex);
  set.negatives = std::move(neg_ex);
  set.directives = std::move(all_dirs);
  return set;
}

std::string clause_set_to_prolog(const ClauseSet& set, const OperatorTable& ops) {
  const ast::Arena& A = set.arena;
  std::string out;
  std::unordered_set<PredKey, PredKeyHash> heads;
  for (const ModeDecl& m : set.modes)
    if (m.head && !m.aleph_mode)
      if (auto k = pred_of(A, m.atom)) heads.insert(*k);
  WriteOptions q;
  q.quoted = true;
  q.anonymous_as_underscore = true;
  VarNamer namer;

  auto emit_term = [&](ast::NodeId id, const char* prefix, bool as_directive_goal) {
    namer.build(A, id);
    ast::Arena scratch;
    ast::NodeId c = copy_renamed(A, id, namer, scratch);
    out += prefix;
    if (as_directive_goal) {
      out += text_at_1199(scratch, c, ops);
    } else if (is_neck(scratch, c, 2)) {
      out += text_at_1199(scratch, scratch.arg(c, 0), ops);
      out += " :-\n    ";
      out += body_text(scratch, scratch.arg(c, 1), ops);
    } else {
      out += term_to_string(scratch, c, ops, q);
    }
    end_clause(out);
  };
  auto wrap = [&](const char* name, std::initializer_list<ast::NodeId> args, const ast::Arena& src,
                  const char* prefix) {
    // Builds name(args...) over copies of args and prints it as a directive.
    ast::Arena tmp;
    std::vector<int64_t> vm;
    std::vector<ast::NodeId> a;
    for (ast::NodeId x : args) a.push_back(tmp.import(src, x, vm));
    ast::NodeId t = tmp.compound(intern(name), a);
    namer.build(tmp, t);
    ast::Arena scratch;
    ast::NodeId c = copy_renamed(tmp, t, namer, scratch);
    out += prefix;
    out += term_to_string(scratch, c, ops, q);
    end_clause(out);
  };

  for (const auto& [name, value] : set.settings) {
    ast::Arena tmp;
    ast::NodeId n = tmp.atom(name);
    std::vector<int64_t> vm;
    ast::NodeId v = tmp.import(A, value, vm);
    wrap("set", {n, v}, tmp, ":- ");
  }
  for (const ModeDecl& m : set.modes) {
    if (m.aleph_mode && !m.head) continue;  // written once, as the mode/2 it came from
    ast::Arena tmp;
    ast::NodeId r = m.recall < 0 ? tmp.atom(atoms::star) : tmp.integer(m.recall);
    std::vector<int64_t> vm;
    ast::NodeId t = tmp.import(A, m.atom, vm);
    wrap(m.aleph_mode ? "mode" : m.head ? "modeh" : "modeb", {r, t}, tmp, ":- ");
  }
  for (ast::NodeId d : set.determinations) {
    if (A.kind(d) == ast::Kind::Compound && A.node(d).arity == 2)
      wrap("determination", {A.arg(d, 0), A.arg(d, 1)}, A, ":- ");
  }
  for (ast::NodeId d : set.directives) {
    auto k = pred_of(A, d);
    if (k && heads.count(*k)) {
      // `:- G.` would read back as a negative example; CProgol's `?` keeps it a directive.
      namer.build(A, d);
      ast::Arena scratch;
      ast::NodeId c = copy_renamed(A, d, namer, scratch);
      out += ":- ";
      out += text_at_1199(scratch, c, ops);
      end_clause(out, '?');
      continue;
    }
    emit_term(d, ":- ", true);
  }
  if (!set.background.empty()) out += "\n";
  std::vector<ast::NodeId> tagged_bg;
  for (ast::NodeId c : set.background) {
    auto k = pred_of(A, c);
    bool looks_like_example = !is_neck(A, c, 2) && !A.is_compound(c, "-->", 2) &&
                              (!k || heads.count(*k) || is_neck(A, c, 1) ||
                               A.is_compound(c, "?-", 1));
    if (looks_like_example) {
      tagged_bg.push_back(c);
      continue;
    }
    emit_term(c, "", false);
  }
  std::vector<ast::NodeId> tagged_pos, tagged_neg;
  if (!set.positives.empty()) out += "\n";
  for (ast::NodeId e : set.positives) {
    auto k = pred_of(A, e);
    if (!k || !heads.count(*k) || is_neck(A, e, 2) || is_neck(A, e, 1) ||
        A.is_compound(e, "?-", 1) || A.is_compound(e, "-->", 2)) {
      tagged_pos.push_back(e);
      continue;
    }
    emit_term(e, "", false);
  }
  if (!set.negatives.empty()) out += "\n";
  for (ast::NodeId e : set.negatives) {
    auto k = pred_of(A, e);
    if (!k || !heads.count(*k)) {
      tagged_neg.push_back(e);
      continue;
    }
    emit_term(e, ":- ", true);
  }
  // Items the Progol conventions cannot express, tagged explicitly (read back above).
  for (ast::NodeId c : tagged_bg) wrap("background", {c}, A, ":- ");
  for (ast::NodeId e : tagged_pos) {
    ast::Arena tmp;
    ast::NodeId tag = tmp.atom("pos");
    std::vector<int64_t> vm;
    ast::NodeId x = tmp.import(A, e, vm);
    wrap("example", {tag, x}, tmp, ":- ");
  }
  for (ast::NodeId e : tagged_neg) {
    ast::Arena tmp;
    ast::NodeId tag = tmp.atom("neg");
    std::vector<int64_t> vm;
    ast::NodeId x = tmp.import(A, e, vm);
    wrap("example", {tag, x}, tmp, ":- ");
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// JSON

namespace {

void json_string(std::string& out, std::string_view s) {
  out += '"';
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      default:
        if (c < 0x20) {
          static const char* hex = "0123456789abcdef";
          out += "\\u00";
          out += hex[c >> 4];
          out += hex[c & 15];
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  out += '"';
}

// Compact JSON for one term, by explicit stack.
void json_term(std::string& out, const ast::Arena& a, ast::NodeId root, const VarNamer& namer) {
  struct Item {
    bool text;
    ast::NodeId id;
    const char* s;
  };
  std::vector<Item> stack{{false, root, nullptr}};
  std::vector<ast::NodeId> items;
  while (!stack.empty()) {
    Item it = stack.back();
    stack.pop_back();
    if (it.text) {
      out += it.s;
      continue;
    }
    const ast::Node& n = a.node(it.id);
    switch (n.kind) {
      case ast::Kind::Atom: json_string(out, atom_name(n.atom)); continue;
      case ast::Kind::Int: out += std::to_string(n.integer); continue;
      case ast::Kind::Float:
        if (std::isfinite(n.real)) {
          out += format_float(n.real);
        } else {
          out += "{\"float\":";
          out += std::isnan(n.real) ? "\"nan\"" : n.real > 0 ? "\"inf\"" : "\"-inf\"";
          out += "}";
        }
        continue;
      case ast::Kind::Var:
        out += "{\"var\":";
        json_string(out, namer.name(n.var));
        out += "}";
        continue;
      case ast::Kind::Compound: break;
    }
    if (n.atom == atoms::dot && n.arity == 2) {
      items.clear();
      ast::NodeId t = it.id;
      while (a.kind(t) == ast::Kind::Compound && a.name(t) == atoms::dot && a.node(t).arity == 2) {
        items.push_back(a.arg(t, 0));
        t = a.arg(t, 1);
      }
      out += "{\"list\":[";
      if (a.is_atom(t, atoms::nil)) {
        stack.push_back({true, 0, "]}"});
      } else {
        stack.push_back({true, 0, "}"});
        stack.push_back({false, t, nullptr});
        stack.push_back({true, 0, "],\"tail\":"});
      }
      for (size_t i = items.size(); i-- > 0;) {
        stack.push_back({false, items[i], nullptr});
        if (i > 0) stack.push_back({true, 0, ","});
      }
      continue;
    }
    out += "{\"f\":";
    json_string(out, atom_name(n.atom));
    out += ",\"args\":[";
    stack.push_back({true, 0, "]}"});
    for (uint32_t i = n.arity; i-- > 0;) {
      stack.push_back({false, a.arg(it.id, i), nullptr});
      if (i > 0) stack.push_back({true, 0, ","});
    }
  }
}

// A clause: a fact is its term; `H :- B` is {"head": H, "body": [goals of B]}.
void json_clause(std::string& out, const ast::Arena& a, ast::NodeId c, VarNamer& namer) {
  namer.build(a, c);
  if (!is_neck(a, c, 2)) {
    json_term(out, a, c, namer);
    return;
  }
  out += "{\"head\":";
  json_term(out, a, a.arg(c, 0), namer);
  out += ",\"body\":[";
  ast::NodeId b = a.arg(c, 1);
  bool first = true;
  while (a.kind(b) == ast::Kind::Compound && a.name(b) == atoms::comma && a.node(b).arity == 2) {
    if (!first) out += ',';
    json_term(out, a, a.arg(b, 0), namer);
    first = false;
    b = a.arg(b, 1);
  }
  if (!first) out += ',';
  json_term(out, a, b, namer);
  out += "]}";
}

struct Path {
  const Path* parent = nullptr;
  const char* key = nullptr;  // object key, or nullptr for an array index
  size_t index = 0;
  static constexpr size_t kShownSteps = 8;  // at each end of a long path
  std::string str() const {  // iterative: paths can be thousands of steps long
    std::vector<const Path*> steps;
    for (const Path* p = this; p; p = p->parent) steps.push_back(p);
    std::string s;
    for (size_t i = steps.size(); i-- > 0;) {
      const Path* p = steps[i];
      // A deep path prints its first and last steps only.
      size_t from_start = steps.size() - 1 - i;
      if (steps.size() > 2 * kShownSteps + 1 && from_start == kShownSteps) {
        s += "...(" + std::to_string(steps.size() - 2 * kShownSteps) + " more steps)...";
        i = kShownSteps;
        continue;
      }
      if (p->key) {
        if (!s.empty()) s += '.';
        s += p->key;
      } else {
        s += '[' + std::to_string(p->index) + ']';
      }
    }
    return s;
  }
};

struct DecodeError {
  std::string path;
  std::string message;
};

[[noreturn]] void fail_at(const Path& p, std::string msg) { throw DecodeError{p.str(), std::move(msg)}; }

const char* json_kind(const json& j) {
  switch (j.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    case json::value_t::number_float: return "a float";
    default: return "an integer";
  }
}

class TermDecoder {
 public:
  explicit TermDecoder(ast::Arena& a) : a_(a) {}
  void new_clause() { vars_.clear(); }

  ast::NodeId term(const json& j, const Path& p, uint32_t depth = 0) {
    if (depth > kMaxJsonDepth || stack_exhausted()) fail_at(p, "term too deeply nested");
    switch (j.type()) {
      case json::value_t::string: return a_.atom(intern(j.get_ref<const std::string&>()));
      case json::value_t::number_integer: return a_.integer(j.get<int64_t>());
      case json::value_t::number_unsigned: {
        uint64_t u = j.get<uint64_t>();
        if (u > static_cast<uint64_t>(std::numeric_limits<int64_t>::max()))
          fail_at(p, "integer too large (terms hold 64-bit integers)");
        return a_.integer(static_cast<int64_t>(u));
      }
      case json::value_t::number_float: return a_.real(j.get<double>());
      case json::value_t::object: break;
      default:
        fail_at(p, std::string("expected a term (string, number or object), found ") + json_kind(j));
    }
    if (j.size() == 1 && j.contains("var")) {
      const json& v = j["var"];
      Path vp{&p, "var"};
      if (!v.is_string()) fail_at(vp, "a variable name must be a string");
      const std::string& name = v.get_ref<const std::string&>();
      if (!is_var_name(name))
        fail_at(vp, "`" + name + "` is not a variable name (capital letter or _ first)");
      if (name == "_") return a_.new_var("_");
      auto it = vars_.find(name);
      if (it != vars_.end()) return a_.var(it->second);
      ast::NodeId id = a_.new_var(name);
      vars_.emplace(name, a_.node(id).var);
      return id;
    }
    if (j.size() == 1 && j.contains("float")) {
      const json& v = j["float"];
      Path vp{&p, "float"};
      if (v == "inf") return a_.real(std::numeric_limits<double>::infinity());
      if (v == "-inf") return a_.real(-std::numeric_limits<double>::infinity());
      if (v == "nan") return a_.real(std::numeric_limits<double>::quiet_NaN());
      fail_at(vp, "expected \"inf\", \"-inf\" or \"nan\"");
    }
    if (j.contains("f")) {
      for (auto it = j.begin(); it != j.end(); ++it)
        if (it.key() != "f" && it.key() != "args")
          fail_at(p, "unexpected key \"" + it.key() + "\" in a compound term");
      const json& f = j["f"];
      if (!f.is_string()) fail_at(Path{&p, "f"}, "the functor name must be a string");
      Path ap{&p, "args"};
      if (!j.contains("args")) fail_at(p, "a compound term needs \"args\"");
      const json& args = j["args"];
      if (!args.is_array() || args.empty())
        fail_at(ap, "\"args\" must be a non-empty array (write an atom as a plain string)");
      std::vector<ast::NodeId> ids;
      ids.reserve(args.size());
      for (size_t i = 0; i < args.size(); ++i) ids.push_back(term(args[i], Path{&ap, nullptr, i}, depth + 1));
      return a_.compound(intern(f.get_ref<const std::string&>()), ids);
    }
    if (j.contains("list")) {
      for (auto it = j.begin(); it != j.end(); ++it)
        if (it.key() != "list" && it.key() != "tail")
          fail_at(p, "unexpected key \"" + it.key() + "\" in a list");
      const json& items = j["list"];
      Path lp{&p, "list"};
      if (!items.is_array()) fail_at(lp, "\"list\" must be an array");
      std::vector<ast::NodeId> ids;
      ids.reserve(items.size());
      for (size_t i = 0; i < items.size(); ++i) ids.push_back(term(items[i], Path{&lp, nullptr, i}, depth + 1));
      ast::NodeId tail = j.contains("tail") ? term(j["tail"], Path{&p, "tail"}, depth + 1)
                                            : a_.atom(atoms::nil);
      if (ids.empty()) {
        if (j.contains("tail")) fail_at(lp, "a list with a \"tail\" needs at least one item");
        return tail;
      }
      return a_.list(ids, tail);
    }
    fail_at(p, "expected a term object with \"var\", \"f\"+\"args\", \"list\" or \"float\"");
  }

  ast::NodeId clause(const json& j, const Path& p) {
    new_clause();
    if (j.is_object() && j.contains("head")) {
      for (auto it = j.begin(); it != j.end(); ++it)
        if (it.key() != "head" && it.key() != "body")
          fail_at(p, "unexpected key \"" + it.key() + "\" in a rule");
      ast::NodeId h = term(j["head"], Path{&p, "head"});
      Path bp{&p, "body"};
      if (!j.contains("body")) fail_at(p, "a rule needs a \"body\" (write a fact as a plain term)");
      const json& body = j["body"];
      if (!body.is_array() || body.empty()) fail_at(bp, "\"body\" must be a non-empty array of goals");
      std::vector<ast::NodeId> goals;
      for (size_t i = 0; i < body.size(); ++i) goals.push_back(term(body[i], Path{&bp, nullptr, i}));
      ast::NodeId b = goals.back();
      for (size_t i = goals.size() - 1; i-- > 0;) {
        ast::NodeId pair[2] = {goals[i], b};
        b = a_.compound(atoms::comma, pair);
      }
      ast::NodeId hb[2] = {h, b};
      return a_.compound(atoms::neck, hb);
    }
    return term(j, p);
  }

 private:
  ast::Arena& a_;
  std::unordered_map<std::string, uint32_t> vars_;
};

}  // namespace

ClauseSet clause_set_from_json(std::string_view text, const std::string& file_name,
                               Diagnostics& diags) {
  ClauseSet set;
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    // Line and column of the byte where parsing failed.
    size_t byte = e.byte == 0 ? 0 : e.byte - 1;
    uint32_t line = 1, col = 1;
    size_t line_start = 0;
    for (size_t i = 0; i < byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        col = 1;
        line_start = i + 1;
      } else {
        ++col;
      }
    }
    std::string what = e.what();
    // Drop "[json.exception.parse_error.101] parse error at line L, column C: ".
    size_t k = what.find(": ");
    std::string msg = k != std::string::npos ? what.substr(k + 2) : what;
    size_t le = text.find('\n', line_start);
    std::string src(text.substr(line_start, le == std::string_view::npos ? std::string_view::npos : le - line_start));
    if (src.size() > 200) src.clear();
    diags.error(Location{file_name, line, col}, "JSON syntax error: " + msg, src);
    return set;
  }
  Location at{file_name, 0, 0};
  if (!doc.is_object()) {
    diags.error(at, std::string("the top level must be a JSON object, found ") + json_kind(doc));
    return set;
  }
  if (!doc.contains("format") || doc["format"] != kFormat) {
    diags.error(at, std::string("format: expected \"") + kFormat + "\"" +
                        (doc.contains("format") ? ", found " + doc["format"].dump() : " (key missing)"));
    return set;
  }
  if (!doc.contains("version") || !doc["version"].is_number_integer() || doc["version"] != kVersion) {
    diags.error(at, "version: unsupported version " +
                        (doc.contains("version") ? doc["version"].dump() : std::string("(missing)")) +
                        "; this build reads version 1");
    return set;
  }
  static const char* known[] = {"format", "version", "background", "positive", "negative",
                                "modes", "determinations", "settings", "directives"};
  for (auto it = doc.begin(); it != doc.end(); ++it) {
    bool ok = false;
    for (const char* k : known) ok = ok || it.key() == k;
    if (!ok) diags.warning(at, "unknown key \"" + it.key() + "\" ignored");
  }
  TermDecoder dec(set.arena);
  auto section = [&](const char* key, auto&& each) {
    if (!doc.contains(key)) return;
    const json& arr = doc[key];
    Path p{nullptr, key};
    if (!arr.is_array()) {
      diags.error(at, p.str() + ": expected an array, found " + json_kind(arr));
      return;
    }
    for (size_t i = 0; i < arr.size(); ++i) {
      Path ip{&p, nullptr, i};
      try {
        dec.new_clause();
        each(arr[i], ip);
      } catch (const DecodeError& e) {
        diags.error(at, e.path + ": " + e.message);
      }
    }
  };
  section("settings", [&](const json& j, const Path& p) {
    if (!j.is_object() || !j.contains("name") || !j.contains("value"))
      fail_at(p, "a setting is {\"name\": NAME, \"value\": TERM}");
    if (!j["name"].is_string()) fail_at(Path{&p, "name"}, "the setting name must be a string");
    for (auto it = j.begin(); it != j.end(); ++it)
      if (it.key() != "name" && it.key() != "value") fail_at(p, "unexpected key \"" + it.key() + "\"");
    ast::NodeId v = dec.term(j["value"], Path{&p, "value"});
    set.settings.emplace_back(j["name"].get<std::string>(), v);
  });
  section("modes", [&](const json& j, const Path& p) {
    if (!j.is_object() || !j.contains("kind") || !j.contains("atom"))
      fail_at(p, "a mode is {\"kind\": \"modeh\"|\"modeb\", \"recall\": N|\"*\", \"atom\": TERM}");
    for (auto it = j.begin(); it != j.end(); ++it)
      if (it.key() != "kind" && it.key() != "recall" && it.key() != "atom")
        fail_at(p, "unexpected key \"" + it.key() + "\"");
    ModeDecl m;
    const json& k = j["kind"];
    if (k == "modeh") m.head = true;
    else if (k == "modeb") m.head = false;
    else fail_at(Path{&p, "kind"}, "expected \"modeh\" or \"modeb\"");
    if (j.contains("recall")) {
      const json& r = j["recall"];
      if (r == "*") m.recall = -1;
      else if (r.is_number_integer() && r.get<int64_t>() >= 1) m.recall = r.get<int64_t>();
      else fail_at(Path{&p, "recall"}, "expected a positive integer or \"*\"");
    }
    m.atom = dec.term(j["atom"], Path{&p, "atom"});
    ast::Kind kk = set.arena.kind(m.atom);
    if (kk != ast::Kind::Atom && kk != ast::Kind::Compound)
      fail_at(Path{&p, "atom"}, "a mode template must be an atom or compound term");
    set.modes.push_back(m);
  });
  section("determinations", [&](const json& j, const Path& p) {
    if (!j.is_object() || !j.contains("target") || !j.contains("body"))
      fail_at(p, "a determination is {\"target\": {\"name\":N,\"arity\":A}, \"body\": {...}}");
    ast::NodeId pis[2];
    const char* keys[2] = {"target", "body"};
    for (int i = 0; i < 2; ++i) {
      Path kp{&p, keys[i]};
      const json& pi = j[keys[i]];
      if (!pi.is_object() || !pi.contains("name") || !pi.contains("arity") || !pi["name"].is_string() ||
          !pi["arity"].is_number_integer() || pi["arity"].get<int64_t>() < 0 || pi.size() != 2)
        fail_at(kp, "expected {\"name\": STRING, \"arity\": N}");
      ast::NodeId na[2] = {set.arena.atom(intern(pi["name"].get<std::string>())),
                           set.arena.integer(pi["arity"].get<int64_t>())};
      pis[i] = set.arena.compound(atoms::slash, na);
    }
    for (auto it = j.begin(); it != j.end(); ++it)
      if (it.key() != "target" && it.key() != "body") fail_at(p, "unexpected key \"" + it.key() + "\"");
    set.determinations.push_back(set.arena.compound(intern("determination"), pis));
  });
  section("directives", [&](const json& j, const Path& p) { set.directives.push_back(dec.term(j, p)); });
  section("background", [&](const json& j, const Path& p) {
    set.background.push_back(dec.clause(j, p));
    set.background_pos.push_back(SourcePos{});
  });
  section("positive", [&](const json& j, const Path& p) { set.positives.push_back(dec.term(j, p)); });
  section("negative", [&](const json& j, const Path& p) { set.negatives.push_back(dec.term(j, p)); });
  return set;
}

std::string clause_set_to_json(const ClauseSet& set) {
  const ast::Arena& A = set.arena;
  VarNamer namer;
  std::string out = "{\n  \"format\": \"onlooker-clauses\",\n  \"version\": 1";
  auto open = [&](const char* key, size_t n) {
    out += ",\n  \"";
    out += key;
    out += n ? "\": [\n" : "\": [";
  };
  auto close = [&](size_t n) { out += n ? "\n  ]" : "]"; };
  auto sep = [&](size_t i) { out += i ? ",\n    " : "    "; };

  open("settings", set.settings.size());
  for (size_t i = 0; i < set.settings.size(); ++i) {
    sep(i);
    out += "{\"name\": ";
    json_string(out, set.settings[i].first);
    out += ", \"value\": ";
    namer.build(A, set.settings[i].second);
    json_term(out, A, set.settings[i].second, namer);
    out += "}";
  }
  close(set.settings.size());
  open("modes", set.modes.size());
  for (size_t i = 0; i < set.modes.size(); ++i) {
    const ModeDecl& m = set.modes[i];
    sep(i);
    out += m.head ? "{\"kind\": \"modeh\", \"recall\": " : "{\"kind\": \"modeb\", \"recall\": ";
    out += m.recall < 0 ? std::string("\"*\"") : std::to_string(m.recall);
    out += ", \"atom\": ";
    namer.build(A, m.atom);
    json_term(out, A, m.atom, namer);
    out += "}";
  }
  close(set.modes.size());
  open("determinations", set.determinations.size());
  size_t nd = 0;
  for (ast::NodeId d : set.determinations) {
    if (!(A.kind(d) == ast::Kind::Compound && A.node(d).arity == 2)) continue;
    sep(nd++);
    out += "{";
    for (uint32_t k = 0; k < 2; ++k) {
      ast::NodeId pi = A.arg(d, k);
      out += k ? ", \"body\": " : "\"target\": ";
      if (A.is_compound(pi, "/", 2) && A.kind(A.arg(pi, 0)) == ast::Kind::Atom &&
          A.kind(A.arg(pi, 1)) == ast::Kind::Int) {
        out += "{\"name\": ";
        json_string(out, atom_name(A.name(A.arg(pi, 0))));
        out += ", \"arity\": " + std::to_string(A.node(A.arg(pi, 1)).integer) + "}";
      } else {
        out += "{\"name\": \"\", \"arity\": 0}";
      }
    }
    out += "}";
  }
  close(nd);
  open("directives", set.directives.size());
  for (size_t i = 0; i < set.directives.size(); ++i) {
    sep(i);
    namer.build(A, set.directives[i]);
    json_term(out, A, set.directives[i], namer);
  }
  close(set.directives.size());
  open("background", set.background.size());
  for (size_t i = 0; i < set.background.size(); ++i) {
    sep(i);
    json_clause(out, A, set.background[i], namer);
  }
  close(set.background.size());
  open("positive", set.positives.size());
  for (size_t i = 0; i < set.positives.size(); ++i) {
    sep(i);
    namer.build(A, set.positives[i]);
    json_term(out, A, set.positives[i], namer);
  }
  close(set.positives.size());
  open("negative", set.negatives.size());
  for (size_t i = 0; i < set.negatives.size(); ++i) {
    sep(i);
    namer.build(A, set.negatives[i]);
    json_term(out, A, set.negatives[i], namer);
  }
  close(set.negatives.size());
  out += "\n}\n";
  return out;
}

}  // namespace onlooker::logic
