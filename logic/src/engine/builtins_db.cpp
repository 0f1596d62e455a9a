// Database builtins: assert/retract/abolish/clause, dynamic declarations, operators,
// flags, consult, current_predicate.
#include <algorithm>
#include <filesystem>

#include "engine/builtins.hpp"

namespace onlooker::logic::engine {

namespace {

Functor head_functor(Machine& m, Cell head) {
  head = deref(head);
  if (is_var(head)) m.instantiation_error();
  if (is_atom(head)) return intern_functor(atom_of(head), 0);
  if (is_compound(head)) return compound_functor(head);
  m.type_error("callable", head);
}

void split_clause(Machine& m, Cell term, Cell& head, Cell& body) {
  Cell t = deref(term);
  if (is_var(t)) m.instantiation_error();
  if (is_functor(t, functors::neck2)) {
    head = deref(arg_of(t, 1));
    body = deref(arg_of(t, 2));
  } else {
    head = t;
    body = kTrue;
  }
  if (is_var(head)) m.instantiation_error();
  if (!is_callable(head)) m.type_error("callable", head);
}

void assert_impl(Machine& m, Cell term, bool front) {
  Cell head, body;
  split_clause(m, term, head, body);
  Functor f = head_functor(m, head);
  Predicate* p = m.prog().lookup(f);
  if (p && !m.prog().yield_to_user(p)) m.permission_error("modify", "static_procedure", m.indicator(f));
  if (p && (p->builtin || (!p->dynamic && p->live > 0 && !m.prog().loading_system)))
    m.permission_error("modify", "static_procedure", m.indicator(f));
  auto c = compile_clause(m, term, false);
  p = m.prog().get_or_create(f);
  if (p->live == 0 && !p->defined) p->dynamic = true;
  m.prog().add(std::move(c), front);
}

bool bi_assertz(Machine& m, Cell* a) {
  assert_impl(m, a[0], false);
  return true;
}
bool bi_asserta(Machine& m, Cell* a) {
  assert_impl(m, a[0], true);
  return true;
}

// clause/2, retract/1 and retractall/1 walk the candidate clauses of the head the way a
// call does (a ClauseCursor: first-argument key, index on the first bound argument among
// the first four, the logical update view). clause/2 and retract/1 keep their cursor in
// their choicepoint, where compaction sees it; every candidate looked at is an inference.

void open_head_cursor(Machine& m, ClauseCursor& cur, Predicate* p, Cell head) {
  head = deref(head);
  if (is_compound(head))
    m.prog().open_cursor(cur, p, ptr_of(head) + 1, compound_arity(head));
  else
    m.prog().open_cursor(cur, p, nullptr, 0);
}

Cell clause_term(Machine& m, const Clause* c, Cell& head_out, Cell& body_out) {
  Cell* env = c->nvars ? m.alloc(c->nvars) : nullptr;
  for (uint32_t i = 0; i < c->nvars; ++i) env[i] = make_ref(env + i);
  head_out = m.load(c->cells.data(), c->head, env);
  body_out = m.load(c->cells.data(), c->body, env);
  Cell pair[2] = {head_out, body_out};
  return m.make_compound(functors::neck2, pair);
}

// The next clause of `cur` whose head and body unify with `head` and `body` (bound then),
// or nullptr. `live_only`: skip clauses retracted since the cursor opened.
Clause* next_matching(Machine& m, ClauseCursor& cur, Cell head, Cell body, bool live_only) {
  while (Clause* c = cur.next()) {
    m.charge(1);
    if (live_only && c->erased()) continue;
    Cell* mark = m.top();
    Cell h, b;
    clause_term(m, c, h, b);
    // As =/2 unifies (the occurs_check flag), head and body together.
    const Cell mine[2] = {head, body}, theirs[2] = {h, b};
    if (m.unify_pairs_flagged(mine, theirs, 2, true)) return c;
    m.h_ = mark;  // the copy is garbage: nothing points to it
  }
  return nullptr;
}

int bi_clause(Machine& m, Cell* a, uint64_t& state) {
  Cell head = deref(a[0]);
  Cell body = deref(a[1]);
  if (is_var(head)) m.instantiation_error();
  if (!is_callable(head)) m.type_error("callable", head);
  if (!is_var(body) && !is_callable(body)) m.type_error("callable", body);
  Functor f = head_functor(m, head);
  Predicate* p = m.prog().lookup(f);
  if (!p) return kFail;
  if (p->builtin || (p->system && !p->dynamic))
    m.permission_error("access", "private_procedure", m.indicator(f));
  ClauseCursor& cur = m.redo_cursor();
  if (!state) {
    open_head_cursor(m, cur, p, head);
    state = 1;
  }
  if (!next_matching(m, cur, head, body, false)) return kFail;
  return cur.has_next() ? kMore : kLast;
}

int bi_retract(Machine& m, Cell* a, uint64_t& state) {
  Cell head, body;
  split_clause(m, a[0], head, body);
  Functor f = head_functor(m, head);
  Predicate* p = m.prog().lookup(f);
  if (!p) return kFail;
  if (p->builtin || (p->system && !p->dynamic))
    m.permission_error("modify", "static_procedure", m.indicator(f));
  ClauseCursor& cur = m.redo_cursor();
  if (!state) {
    m.prog().maybe_compact(p);  // before this call's own cursor exists
    open_head_cursor(m, cur, p, head);
    state = 1;
  }
  Clause* c = next_matching(m, cur, head, body, true);
  if (!c) return kFail;
  m.prog().erase(c);
  return cur.has_next() ? kMore : kLast;
}

bool bi_retractall(Machine& m, Cell* a) {
  Cell head = deref(a[0]);
  Functor f = head_functor(m, head);
  Predicate* p = m.prog().lookup(f);
  if (!p) {
    p = m.prog().get_or_create(f);
    p->dynamic = true;
    p->defined = true;
    return true;
  }
  if (p->builtin || (p->system && !p->dynamic))
    m.permission_error("modify", "static_procedure", m.indicator(f));
  ClauseCursor cur;
  open_head_cursor(m, cur, p, head);
  while (Clause* c = cur.next()) {
    m.charge(1);
    if (c->erased()) continue;
    Cell* mark = m.top();
    Cell h, b;
    clause_term(m, c, h, b);
    if (m.unify_pairs_flagged(&head, &h, 1, false)) m.prog().erase(c);
    m.h_ = mark;
  }
  m.prog().maybe_compact(p);  // this call's cursor is done with
  if (p->live == 0) {
    p->dynamic = true;
    p->defined = true;
  }
  return true;
}

bool bi_abolish(Machine& m, Cell* a) {
  Cell pi = deref(a[0]);
  if (is_var(pi)) m.instantiation_error();
  if (!is_functor(pi, functors::slash2)) m.type_error("predicate_indicator", pi);
  Cell n = deref(arg_of(pi, 1)), k = deref(arg_of(pi, 2));
  if (is_var(n) || is_var(k)) m.instantiation_error();
  if (!is_atom(n)) m.type_error("atom", n);
  if (!is_int(k)) m.type_error("integer", k);
  int64_t arity;
  m.get_integer(k, arity);
  if (arity < 0) m.domain_error("not_less_than_zero", k);
  if (arity > kMaxArity) m.representation_error("max_arity");
  Functor f = intern_functor(atom_of(n), static_cast<uint32_t>(arity));
  Predicate* p = m.prog().lookup(f);
  if (!p) return true;
  if (p->builtin || p->system || (!p->dynamic && p->live > 0))
    m.permission_error("modify", "static_procedure", pi);
  m.prog().wipe(p);
  p->dynamic = false;
  p->defined = false;
  return true;
}

void declare_each(Machine& m, Cell spec, void (*fn)(Machine&, Predicate*)) {
  std::vector<Cell> todo{spec};
  while (!todo.empty()) {
    Cell s = deref(todo.back());
    todo.pop_back();
    if (is_var(s)) m.instantiation_error();
    if (is_functor(s, functors::comma2) || is_functor(s, functors::dot2)) {
      todo.push_back(arg_of(s, 2));
      todo.push_back(arg_of(s, 1));
      continue;
    }
    if (s == kNil) continue;
    Atom name;
    int64_t arity;
    need_indicator(m, s, name, arity);
    Functor f = intern_functor(name, static_cast<uint32_t>(arity));
    Predicate* p = m.prog().lookup(f);
    if (p && p->builtin) m.permission_error("modify", "static_procedure", s);
    fn(m, m.prog().get_or_create(f));
  }
}

bool bi_dynamic(Machine& m, Cell* a) {
  declare_each(m, a[0], [](Machine& m, Predicate* p) {
    // The user's dynamic predicate replaces a library one of the same name.
    if (!m.prog().yield_to_user(p)) m.permission_error("modify", "static_procedure", m.indicator(p->functor));
    p->dynamic = true;
    p->defined = true;
  });
  return true;
}

bool bi_discontiguous(Machine& m, Cell* a) {
  declare_each(m, a[0], [](Machine&, Predicate* p) { p->discontiguous = true; });
  return true;
}

// current_predicate(Name/Arity): user predicates that have clauses (ISO).
int bi_current_predicate(Machine& m, Cell* a, uint64_t& state) {
  Cell pi = deref(a[0]);
  if (!is_var(pi) && !is_functor(pi, functors::slash2)) m.type_error("predicate_indicator", pi);
  if (!is_var(pi)) {
    Cell n = deref(arg_of(pi, 1)), k = deref(arg_of(pi, 2));
    if (!is_var(n) && !is_atom(n)) m.type_error("predicate_indicator", pi);
    if (!is_var(k) && !is_int(k)) m.type_error("predicate_indicator", pi);
  }
  auto& preds = m.prog().predicates_in_order;
  for (size_t i = state; i < preds.size(); ++i) {
    Predicate* p = preds[i];
    if (p->builtin || p->system || (p->live == 0 && !p->dynamic)) continue;
    Cell ind = m.indicator(p->functor);
    if (m.unify_probe(pi, ind)) {
      m.unify(pi, ind);
      state = i + 1;
      return kMore;
    }
  }
  return kFail;
}

// predicate_property(Head, Property) for dynamic / defined / built_in / number_of_clauses.
int bi_predicate_property(Machine& m, Cell* a, uint64_t& state) {
  Cell head = deref(a[0]);
  if (is_var(head)) return kFail;
  Functor f = head_functor(m, head);
  Predicate* p = m.prog().lookup(f);
  if (!p || (!p->defined && p->live == 0)) return kFail;
  std::vector<Cell> props;
  props.push_back(make_atom(intern("defined")));
  if (p->dynamic) props.push_back(make_atom(intern("dynamic")));
  else props.push_back(make_atom(intern("static")));
  if (p->builtin || p->system) props.push_back(make_atom(intern("built_in")));
  if (!p->builtin) props.push_back(m.make_compound("number_of_clauses", {m.make_integer(static_cast<int64_t>(p->live))}));
  for (size_t i = state; i < props.size(); ++i) {
    if (m.unify_probe(a[1], props[i])) {
      m.unify(a[1], props[i]);
      state = i + 1;
      return kMore;
    }
  }
  return kFail;
}

// ---------------------------------------------------------------------------------------
// operators

bool bi_op(Machine& m, Cell* a) {
  Cell pc = deref(a[0]), tc = deref(a[1]), names = deref(a[2]);
  if (is_var(pc) || is_var(tc) || is_var(names)) m.instantiation_error();
  if (!is_int(pc)) m.type_error("integer", pc);
  int64_t pri;
  m.get_integer(pc, pri);
  if (pri < 0 || pri > 1200) m.domain_error("operator_priority", pc);
  if (!is_atom(tc)) m.type_error("atom", tc);
  auto type = op_type_from_name(atom_name(atom_of(tc)));
  if (!type) m.domain_error("operator_specifier", tc);
  std::vector<Cell> list;
  if (is_atom(names) && names != kNil) {
    list.push_back(names);
  } else {
    Cell tail = for_each_list(names, [&](Cell e) { list.push_back(e); });
    if (is_var(tail)) m.instantiation_error();
    if (tail != kNil) m.type_error("list", names);
  }
  for (Cell n : list) {
    n = deref(n);
    if (is_var(n)) m.instantiation_error();
    if (!is_atom(n)) m.type_error("atom", n);
    std::string_view s = atom_name(atom_of(n));
    if (s == ",") m.permission_error("modify", "operator", n);
    bool infix = *type == OpType::xfx || *type == OpType::xfy || *type == OpType::yfx;
    bool postfix = *type == OpType::xf || *type == OpType::yf;
    if (s == "|" && (!infix || (pri > 0 && pri < 1001))) m.permission_error("create", "operator", n);
    if ((s == "[]" || s == "{}") ) m.permission_error("create", "operator", n);
    // ISO: an atom may not be both infix and postfix.
    if (infix && m.prog().ops.postfix(atom_of(n)) && pri > 0) m.permission_error("create", "operator", n);
    if (postfix && m.prog().ops.infix(atom_of(n)) && pri > 0) m.permission_error("create", "operator", n);
  }
  for (Cell n : list) m.prog().ops.add(atom_of(deref(n)), static_cast<uint16_t>(pri), *type);
  return true;
}

int bi_current_op(Machine& m, Cell* a, uint64_t& state) {
  Cell pc = deref(a[0]), tc = deref(a[1]), nc = deref(a[2]);
  if (!is_var(pc) && (!is_int(pc) || [&] { int64_t v; m.get_integer(pc, v); return v < 0 || v > 1200; }()))
    m.domain_error("operator_priority", pc);
  if (!is_var(tc)) {
    if (!is_atom(tc) || !op_type_from_name(atom_name(atom_of(tc))))
      m.domain_error("operator_specifier", tc);
  }
  if (!is_var(nc) && !is_atom(nc)) m.type_error("atom", nc);
  auto all = m.prog().ops.all();
  for (size_t i = state; i < all.size(); ++i) {
    auto& [name, def] = all[i];
    Cell triple[3] = {make_small(def.priority), make_atom(intern(op_type_name(def.type))),
                      make_atom(name)};
    if (m.unify_probe(pc, triple[0]) && m.unify_probe(tc, triple[1]) && m.unify_probe(nc, triple[2])) {
      m.unify(pc, triple[0]);
      m.unify(tc, triple[1]);
      m.unify(nc, triple[2]);
      state = i + 1;
      return kMore;
    }
  }
  return kFail;
}

// ---------------------------------------------------------------------------------------
// flags

struct FlagInfo {
  const char* name;
  bool changeable;
};
constexpr FlagInfo kFlags[] = {
    {"bounded", false}, {"max_integer", false}, {"min_integer", false},
    {"integer_rounding_function", false}, {"char_conversion", true}, {"debug", true},
    {"max_arity", false}, {"unknown", true}, {"double_quotes", true}, {"occurs_check", true},
};

Cell flag_value(Machine& m, std::string_view name) {
  const Flags& f = m.prog().flags;
  if (name == "bounded") return make_atom(atoms::true_);
  if (name == "max_integer") return m.make_integer(INT64_MAX);
  if (name == "min_integer") return m.make_integer(INT64_MIN);
  if (name == "integer_rounding_function") return make_atom(intern("toward_zero"));
  if (name == "char_conversion") return make_atom(atoms::off);
  if (name == "debug") return make_atom(atoms::off);
  if (name == "max_arity") return m.make_integer(kMaxArity);
  if (name == "unknown")
    return make_atom(intern(f.unknown_error ? "error" : f.unknown_warning ? "warning" : "fail"));
  if (name == "double_quotes")
    return make_atom(intern(f.double_quotes == DoubleQuotes::Codes ? "codes"
                            : f.double_quotes == DoubleQuotes::Chars ? "chars" : "atom"));
  if (name == "occurs_check")
    return make_atom(intern(f.occurs_check == OccursCheck::Error  ? "error"
                            : f.occurs_check == OccursCheck::True ? "true"
                                                                  : "false"));
  return 0;
}

bool bi_set_flag(Machine& m, Cell* a) {
  Cell n = deref(a[0]), v = deref(a[1]);
  if (is_var(n) || is_var(v)) m.instantiation_error();
  if (!is_atom(n)) m.type_error("atom", n);
  std::string_view name = atom_name(atom_of(n));
  const FlagInfo* info = nullptr;
  for (const FlagInfo& fi : kFlags)
    if (name == fi.name) info = &fi;
  if (!info) m.domain_error("prolog_flag", n);
  Cell pair[2] = {n, v};
  Cell fv = m.make_compound(functors::plus2, pair);
  if (!info->changeable) m.permission_error("modify", "flag", n);
  std::string_view val = is_atom(v) ? atom_name(atom_of(v)) : "";
  Flags& f = m.prog().flags;
  if (name == "unknown") {
    if (val == "error") f.unknown_error = true;
    else if (val == "fail" || val == "warning") f.unknown_error = false;
    else m.domain_error("flag_value", fv);
    f.unknown_warning = val == "warning";
  } else if (name == "double_quotes") {
    if (val == "codes") f.double_quotes = DoubleQuotes::Codes;
    else if (val == "chars") f.double_quotes = DoubleQuotes::Chars;
    else if (val == "atom") f.double_quotes = DoubleQuotes::Atom;
    else m.domain_error("flag_value", fv);
  } else if (name == "occurs_check") {
    if (val == "true")
      f.occurs_check = OccursCheck::True;
    else if (val == "false")
      f.occurs_check = OccursCheck::False;
    else if (val == "error")
      f.occurs_check = OccursCheck::Error;
    else m.domain_error("flag_value", fv);
    m.refresh_occurs_mode();
  } else if (name == "char_conversion" || name == "debug") {
    if (val != "on" && val != "off") m.domain_error("flag_value", fv);
  }
  return true;
}

int bi_current_flag(Machine& m, Cell* a, uint64_t& state) {
  Cell n = deref(a[0]);
  if (!is_var(n) && !is_atom(n)) m.type_error("atom", n);
  if (is_atom(n)) {
    std::string_view name = atom_name(atom_of(n));
    Cell v = flag_value(m, name);
    if (!v) {
      auto it = m.prog().user_flags.find(std::string(name));
      if (it == m.prog().user_flags.end()) m.domain_error("prolog_flag", n);
      v = m.load(it->second);
    }
    return m.unify(a[1], v) ? kLast : kFail;
  }
  size_t count = sizeof(kFlags) / sizeof(kFlags[0]);
  for (size_t i = state; i < count; ++i) {
    Cell name = make_atom(intern(kFlags[i].name));
    Cell v = flag_value(m, kFlags[i].name);
    if (m.unify_probe(a[1], v)) {
      m.unify(a[0], name);
      m.unify(a[1], v);
      state = i + 1;
      return kMore;
    }
  }
  return kFail;
}

// ---------------------------------------------------------------------------------------
// consult

// A source file named by `file` (relative to the file being consulted; ".pl" added when
// only that exists); existence_error(source_sink) when there is none.
std::filesystem::path source_path(Machine& m, Cell file) {
  std::filesystem::path p(text_of(m, file, "atom"));
  if (p.is_relative() && !m.consult_dir.empty()) p = std::filesystem::path(m.consult_dir) / p;
  if (!std::filesystem::exists(p) && std::filesystem::exists(p.string() + ".pl")) p += ".pl";
  if (!std::filesystem::exists(p)) m.existence_error("source_sink", deref(file));
  return p;
}

void consult_one(Machine& m, const std::filesystem::path& p) {
  Diagnostics diags;
  m.consult_path(p.string(), diags);
  for (const Diagnostic& d : diags.all()) m.write_out(2, format_diagnostic(d));
}

bool bi_consult(Machine& m, Cell* a) {
  std::vector<Cell> files;
  Cell f = deref(a[0]);
  if (is_var(f)) m.instantiation_error();
  if (is_functor(f, functors::dot2)) files = need_list(m, f); else files.push_back(f);
  for (Cell file : files) consult_one(m, source_path(m, file));
  return true;
}

// ensure_loaded/1 and use_module/1,2 as goals, as the loader treats them as directives:
// library(Name) is there already when the engine provides it, and is reported (a
// warning) and skipped when it does not; a file is consulted unless it has been loaded.
void load_once(Machine& m, Cell spec, Cell goal) {
  Cell f = deref(spec);
  if (is_var(f)) m.instantiation_error();
  if (is_functor(f, intern_functor(intern("library"), 1))) {
    Cell lib = deref(arg_of(f, 1));
    std::string name = is_atom(lib) ? std::string(atom_name(atom_of(lib))) : m.format_q(lib);
    if (!provided_library(name)) {
      Diagnostics diags;
      diags.warning(Location{}, unprovided_library_warning(name, "goal " + m.format_q(goal)));
      m.write_out(2, format_diagnostic(diags.all().front()));
    }
    return;
  }
  std::vector<Cell> files;
  if (is_functor(f, functors::dot2)) files = need_list(m, f); else files.push_back(f);
  for (Cell file : files) {
    std::filesystem::path p = source_path(m, file);
    if (!m.prog().was_loaded(p.string())) consult_one(m, p);
  }
}

bool bi_ensure_loaded(Machine& m, Cell* a) {
  load_once(m, a[0], m.make_compound("ensure_loaded", {a[0]}));
  return true;
}

bool bi_use_module(Machine& m, Cell* a) {
  load_once(m, a[0], a[1]);
  return true;
}

}  // namespace

void register_db_builtins(std::vector<BuiltinDef>& t) {
  auto det = [&](const char* name, uint32_t arity, DetFn fn, const char* mode, const char* doc) {
    t.push_back({name, arity, fn, nullptr, Control::None, mode, doc});
  };
  auto nondet = [&](const char* name, uint32_t arity, NondetFn fn, const char* mode,
                    const char* doc) {
    t.push_back({name, arity, nullptr, fn, Control::None, mode, doc});
  };
  det("assert", 1, bi_assertz, "+clause", "Adds a clause at the end of its predicate.");
  det("assertz", 1, bi_assertz, "+clause", "Adds a clause at the end of its predicate.");
  det("asserta", 1, bi_asserta, "+clause", "Adds a clause at the start of its predicate.");
  nondet("retract", 1, bi_retract, "+clause", "Removes the first matching clause; more on backtracking.");
  det("retractall", 1, bi_retractall, "+callable", "Removes every clause whose head matches.");
  det("abolish", 1, bi_abolish, "+predicate_indicator", "Removes a dynamic predicate entirely.");
  nondet("clause", 2, bi_clause, "+callable, ?callable", "Head :- Body for each matching clause.");
  det("dynamic", 1, bi_dynamic, "+indicators", "Declares predicates dynamic (assertable, callable when empty).");
  det("discontiguous", 1, bi_discontiguous, "+indicators", "Declares predicates discontiguous.");
  nondet("current_predicate", 1, bi_current_predicate, "?predicate_indicator", "User predicates with clauses.");
  nondet("predicate_property", 2, bi_predicate_property, "+callable, ?property", "dynamic, static, built_in, defined, number_of_clauses(N).");
  det("op", 3, bi_op, "+integer, +atom, +atom_or_list", "Defines (priority 0: removes) operators.");
  nondet("current_op", 3, bi_current_op, "?integer, ?atom, ?atom", "Enumerates operator definitions.");
  det("set_prolog_flag", 2, bi_set_flag, "+atom, +term", "Sets a flag (unknown, double_quotes, occurs_check, ...).");
  nondet("current_prolog_flag", 2, bi_current_flag, "?atom, ?term", "Enumerates flags and their values.");
  det("consult", 1, bi_consult, "+file_or_list", "Loads Prolog source files.");
  det("ensure_loaded", 1, bi_ensure_loaded, "+file",
      "Loads a Prolog source file unless it is loaded; library(Name): see use_module/1.");
  det("$use_module", 2, bi_use_module, "+file, +goal",
      "ensure_loaded/1 for the goal use_module/1,2 (named in its warning).");
}

}  // namespace onlooker::logic::engine
