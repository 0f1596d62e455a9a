// The builtin table, the control constructs' entries, argument-check helpers, and the
// term builtins: type tests, unification and comparison, term construction and
// inspection, sorting, between/length.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <mutex>

#include "engine/builtins.hpp"

namespace onlooker::logic::engine {

// ---------------------------------------------------------------------------------------
// the table

const std::vector<BuiltinDef>& builtin_table() {
  static const std::vector<BuiltinDef> table = [] {
    std::vector<BuiltinDef> t;
    register_control_builtins(t);
    register_term_builtins(t);
    register_arith_builtins(t);
    register_atom_builtins(t);
    register_db_builtins(t);
    register_io_builtins(t);
    register_stream_builtins(t);
    register_compat_builtins(t);
    return t;
  }();
  return table;
}

void register_control_builtins(std::vector<BuiltinDef>& t) {
  auto ctl = [&](const char* name, uint32_t arity, Control c, const char* mode, const char* doc) {
    t.push_back({name, arity, nullptr, nullptr, c, mode, doc});
  };
  ctl(",", 2, Control::Conj, "+callable, +callable", "Conjunction.");
  ctl("true", 0, Control::True, "", "Succeeds.");
  ctl("fail", 0, Control::Fail, "", "Fails.");
  ctl("false", 0, Control::Fail, "", "Fails.");
  ctl("!", 0, Control::Cut, "", "Cut: commits to the clause and to the choices made in it.");
  ctl(";", 2, Control::Disj, "+callable, +callable", "Disjunction; (C -> T ; E) is if-then-else.");
  ctl("->", 2, Control::IfThen, "+callable, +callable", "If-then (fails when the condition fails).");
  ctl("*->", 2, Control::SoftIf, "+callable, +callable", "Soft-cut if-then.");
  ctl("\\+", 1, Control::Not, "+callable", "Negation as failure.");
  ctl("not", 1, Control::Not, "+callable", "Negation as failure (same as \\+).");
  for (uint32_t n = 1; n <= 8; ++n)
    ctl("call", n, Control::Call, "+callable, ?term...",
        "Calls the goal with extra arguments appended; opaque to cut.");
  ctl("catch", 3, Control::Catch, "+callable, ?term, +callable",
      "Runs Goal; if it throws a ball unifying with Catcher, runs Recovery.");
  ctl("findall", 3, Control::Findall, "?term, +callable, -list",
      "List of Template instances for every solution of Goal.");
  ctl("throw", 1, Control::Throw, "+term", "Raises an exception.");
}

// ---------------------------------------------------------------------------------------
// helpers

Atom need_atom(Machine& m, Cell a) {
  a = deref(a);
  if (is_var(a)) m.instantiation_error();
  if (!is_atom(a)) m.type_error("atom", a);
  return atom_of(a);
}

int64_t need_int(Machine& m, Cell a) {
  a = deref(a);
  if (is_var(a)) m.instantiation_error();
  int64_t v;
  if (!m.get_integer(a, v)) m.type_error("integer", a);
  return v;
}

int64_t need_nonneg_int(Machine& m, Cell a) {
  int64_t v = need_int(m, a);
  if (v < 0) m.domain_error("not_less_than_zero", deref(a));
  return v;
}

Cell need_callable(Machine& m, Cell a) {
  a = deref(a);
  if (is_var(a)) m.instantiation_error();
  if (!is_callable(a)) m.type_error("callable", a);
  return a;
}

Cell need_nonvar(Machine& m, Cell a) {
  a = deref(a);
  if (is_var(a)) m.instantiation_error();
  return a;
}

bool proper_list(Cell a, std::vector<Cell>* out) {
  Cell tail = for_each_list(a, [&](Cell e) {
    if (out) out->push_back(e);
  });
  return tail == kNil;
}

std::vector<Cell> need_list(Machine& m, Cell a) {
  std::vector<Cell> items;
  Cell tail = for_each_list(a, [&](Cell e) { items.push_back(e); });
  if (is_var(tail)) m.instantiation_error();
  if (tail != kNil) m.type_error("list", deref(a));
  return items;
}

void need_indicator(Machine& m, Cell a, Atom& name, int64_t& arity) {
  a = deref(a);
  if (is_var(a)) m.instantiation_error();
  if (!is_functor(a, functors::slash2)) m.type_error("predicate_indicator", a);
  Cell n = deref(arg_of(a, 1)), k = deref(arg_of(a, 2));
  if (is_var(n) || is_var(k)) m.instantiation_error();
  if (!is_atom(n)) m.type_error("atom", n);
  if (!is_int(k)) m.type_error("integer", k);
  m.get_integer(k, arity);
  if (arity < 0) m.domain_error("not_less_than_zero", k);
  name = atom_of(n);
}

// ---------------------------------------------------------------------------------------
// type tests

namespace {
bool bi_var(Machine&, Cell* a) { return is_var(deref(a[0])); }
bool bi_nonvar(Machine&, Cell* a) { return !is_var(deref(a[0])); }
bool bi_atom(Machine&, Cell* a) { return is_atom(deref(a[0])); }
bool bi_number(Machine&, Cell* a) { return is_number(deref(a[0])); }
bool bi_integer(Machine&, Cell* a) { return is_int(deref(a[0])); }
bool bi_float(Machine&, Cell* a) { return is_float(deref(a[0])); }
bool bi_atomic(Machine&, Cell* a) { return is_atomic(deref(a[0])); }
bool bi_compound(Machine&, Cell* a) { return is_compound(deref(a[0])); }
bool bi_callable(Machine&, Cell* a) { return is_callable(deref(a[0])); }
bool bi_is_list(Machine&, Cell* a) { return proper_list(a[0]); }
bool bi_ground(Machine& m, Cell* a) {
  std::vector<Cell> vars;
  m.term_vars(a[0], vars, true);
  return vars.empty();
}
bool bi_acyclic_term(Machine& m, Cell* a) { return m.is_acyclic(a[0]); }
bool bi_cyclic_term(Machine& m, Cell* a) { return !m.is_acyclic(a[0]); }

// ---------------------------------------------------------------------------------------
// unification and comparison

bool bi_unify(Machine& m, Cell* a) {
  return m.unify_flagged(a[0], a[1]);
}
bool bi_not_unify(Machine& m, Cell* a) {
  // Try, then undo: a local choicepoint-free trial using a trail mark.
  return !m.unify_probe(a[0], a[1]);
}
bool bi_unify_oc(Machine& m, Cell* a) { return m.unify_occurs_check(a[0], a[1]); }
bool bi_eq(Machine& m, Cell* a) { return m.compare(a[0], a[1]) == 0; }
bool bi_neq(Machine& m, Cell* a) { return m.compare(a[0], a[1]) != 0; }
bool bi_lt(Machine& m, Cell* a) { return m.compare(a[0], a[1]) < 0; }
bool bi_gt(Machine& m, Cell* a) { return m.compare(a[0], a[1]) > 0; }
bool bi_le(Machine& m, Cell* a) { return m.compare(a[0], a[1]) <= 0; }
bool bi_ge(Machine& m, Cell* a) { return m.compare(a[0], a[1]) >= 0; }
bool bi_compare(Machine& m, Cell* a) {
  Cell o = deref(a[0]);
  if (!is_var(o)) {
    if (!is_atom(o)) m.type_error("atom", o);
    std::string_view n = atom_name(atom_of(o));
    if (n != "<" && n != ">" && n != "=") m.domain_error("order", o);
  }
  static const Cell lt = make_atom(intern("<")), gt = make_atom(intern(">"));
  int c = m.compare(a[1], a[2]);
  return m.unify(o, c < 0 ? lt : (c > 0 ? gt : make_atom(atoms::eq)));
}
bool bi_variant(Machine& m, Cell* a) { return m.variant(a[0], a[1]); }

// ---------------------------------------------------------------------------------------
// term construction and inspection

// intern_functor() takes the tables' lock; a term built by functor/3 or =../2 in a loop asks
// for the same few functors again and again. Functors are process-wide and never removed, so
// a remembered answer stays right; each thread has its own table (no lock, no race).
Functor cached_functor(Atom name, uint32_t arity) {
  struct Entry {
    uint32_t name = UINT32_MAX, arity = 0;
    Functor f{};
  };
  thread_local std::array<Entry, 256> cache;
  Entry& e = cache[(name.id * 0x9E3779B1u + arity) >> 24];
  if (e.name != name.id || e.arity != arity) e = {name.id, arity, intern_functor(name, arity)};
  return e.f;
}

bool bi_functor(Machine& m, Cell* a) {
  Cell t = deref(a[0]);
  if (!is_var(t)) {
    if (is_compound(t)) {
      Functor f = compound_functor(t);
      return m.unify(a[1], make_atom(functor_name(f))) &&
             m.unify(a[2], make_small(functor_arity(f)));
    }
    return m.unify(a[1], t) && m.unify(a[2], make_small(0));
  }
  Cell name = deref(a[1]);
  Cell n = deref(a[2]);
  if (is_var(name) || is_var(n)) m.instantiation_error();
  if (!is_int(n)) m.type_error("integer", n);
  int64_t arity;
  m.get_integer(n, arity);
  if (arity < 0) m.domain_error("not_less_than_zero", n);
  if (arity == 0) {
    if (!is_atomic(name)) m.type_error("atomic", name);
    return m.unify(t, name);
  }
  if (is_compound(name)) m.type_error("atomic", name);
  if (!is_atom(name)) m.type_error("atom", name);
  if (arity > kMaxArity) m.representation_error("max_arity");
  Cell* p = m.alloc(static_cast<size_t>(arity) + 1);
  p[0] = make_fun(cached_functor(atom_of(name), static_cast<uint32_t>(arity)),
                  static_cast<uint32_t>(arity));
  for (int64_t i = 1; i <= arity; ++i) p[i] = make_ref(p + i);
  return m.unify(t, make_str(p));
}

// Deterministic: N must be bound (ISO; SWI enumerates), so no choicepoint is ever needed.
bool bi_arg(Machine& m, Cell* a) {
  Cell n = deref(a[0]);
  Cell t = deref(a[1]);
  if (tag_of(n) == kInt && is_compound(t)) {  // the usual call: a small N, a compound
    int64_t i = small_value(n);
    if (i < 1 || i > compound_arity(t)) {
      if (i < 0) m.domain_error("not_less_than_zero", n);
      return false;
    }
    return m.unify_flagged(a[2], arg_of(t, static_cast<uint32_t>(i)));
  }
  if (is_var(t)) m.instantiation_error();
  if (!is_compound(t)) m.type_error("compound", t);
  if (is_var(n)) m.instantiation_error();
  if (!is_int(n)) m.type_error("integer", n);
  int64_t i;
  m.get_integer(n, i);
  if (i < 0) m.domain_error("not_less_than_zero", n);
  if (i < 1 || i > compound_arity(t)) return false;
  return m.unify_flagged(a[2], arg_of(t, static_cast<uint32_t>(i)));
}

// Both ways without a vector beside the terms: the list is built in place, and a list to
// compose is walked twice (its length first, then the arguments into the compound).
bool bi_univ(Machine& m, Cell* a) {
  Cell t = deref(a[0]);
  if (!is_var(t)) {
    if (is_compound(t)) {
      Cell name = make_atom(functor_name(compound_functor(t)));
      return m.unify(a[1], m.build_list(compound_arity(t) + 1, kNil, [&](size_t i, Cell*) {
        return i == 0 ? name : arg_of(t, static_cast<uint32_t>(i));
      }));
    }
    return m.unify(a[1], m.build_list(1, kNil, [&](size_t, Cell*) { return t; }));
  }
  size_t n = 0;
  Cell head = 0;
  Cell tail = for_each_list(a[1], [&](Cell e) {
    if (n++ == 0) head = e;
  });
  if (is_var(tail)) m.instantiation_error();
  if (tail != kNil) m.type_error("list", deref(a[1]));
  if (n == 0) m.domain_error("non_empty_list", kNil);
  if (is_var(head)) m.instantiation_error();
  if (n == 1) {
    if (is_compound(head)) m.type_error("atomic", head);
    return m.unify(t, head);
  }
  if (is_compound(head)) m.type_error("atomic", head);
  if (!is_atom(head)) m.type_error("atom", head);
  if (n - 1 > kMaxArity) m.representation_error("max_arity");
  uint32_t arity = static_cast<uint32_t>(n - 1);
  Cell* p = m.alloc(n);
  p[0] = make_fun(cached_functor(atom_of(head), arity), arity);
  size_t i = 0;
  for_each_list(a[1], [&](Cell e) {
    if (i > 0) p[i] = e;
    ++i;
  });
  return m.unify(t, make_str(p));
}

bool bi_copy_term(Machine& m, Cell* a) { return m.unify(a[1], m.copy_term(a[0])); }

bool bi_term_variables(Machine& m, Cell* a) {
  std::vector<Cell> vars;
  m.term_vars(a[0], vars);
  return m.unify(a[1], m.make_list(vars, kNil));
}

// ---------------------------------------------------------------------------------------
// sorting

// One vector of key and element pairs, sized by a first walk of the list: no allocation but
// that one for a list of up to 16 elements (a stable insertion sort), one more beyond
// (std::stable_sort's buffer).
bool sort_impl(Machine& m, Cell in, Cell out, bool dedup, bool by_key, bool descending = false) {
  size_t n = 0;
  Cell tail = for_each_list(in, [&](Cell) { ++n; });
  if (is_var(tail)) m.instantiation_error();
  if (tail != kNil) m.type_error("list", deref(in));
  // The output must be a partial list (ISO type check).
  Cell out_tail = for_each_list(out, [](Cell) {});
  if (!is_var(out_tail) && out_tail != kNil) m.type_error("list", deref(out));
  struct Item {
    Cell key, item;
  };
  std::vector<Item> items;
  items.reserve(n);
  for_each_list(in, [&](Cell e) {
    if (!by_key) {
      items.push_back({e, e});
      return;
    }
    if (is_var(e)) m.instantiation_error();
    if (!is_functor(e, functors::minus2)) m.type_error("pair", e);
    items.push_back({arg_of(e, 1), e});
  });
  uint64_t comparisons = 0;
  auto before = [&](const Item& x, const Item& y) {
    if ((++comparisons & 4095) == 0) m.charge_checked(16);
    int c = m.compare(x.key, y.key);
    return descending ? c > 0 : c < 0;
  };
  if (n <= 16) {
    for (size_t i = 1; i < n; ++i) {
      Item t = items[i];
      size_t j = i;
      for (; j > 0 && before(t, items[j - 1]); --j) items[j] = items[j - 1];
      items[j] = t;
    }
  } else {
    std::stable_sort(items.begin(), items.end(), before);
  }
  size_t kept = 0;
  for (size_t i = 0; i < n; ++i) {
    if (dedup && kept > 0 && m.compare(items[kept - 1].item, items[i].item) == 0) continue;
    items[kept++] = items[i];
  }
  return m.unify(out, m.build_list(kept, kNil, [&](size_t i, Cell*) { return items[i].item; }));
}
bool bi_msort(Machine& m, Cell* a) { return sort_impl(m, a[0], a[1], false, false); }
bool bi_sort(Machine& m, Cell* a) { return sort_impl(m, a[0], a[1], true, false); }
bool bi_keysort(Machine& m, Cell* a) { return sort_impl(m, a[0], a[1], false, true); }
bool bi_sort4(Machine& m, Cell* a) {
  int64_t key = need_nonneg_int(m, a[0]);
  std::string_view order = atom_name(need_atom(m, a[1]));
  std::vector<Cell> items = need_list(m, a[2]);
  std::vector<Cell> keys(items.size());
  for (size_t i = 0; i < items.size(); ++i) {
    Cell e = deref(items[i]);
    if (key == 0) {
      keys[i] = e;
    } else {
      if (!is_compound(e) || compound_arity(e) < key) m.type_error("compound", e);
      keys[i] = arg_of(e, static_cast<uint32_t>(key));
    }
  }
  bool desc = order == "@>" || order == "@>=";
  bool dedup = order == "@<" || order == "@>";
  if (!desc && !dedup && order != "@=<") m.domain_error("order", deref(a[1]));
  std::vector<size_t> idx(items.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  uint64_t comparisons = 0;
  std::stable_sort(idx.begin(), idx.end(), [&](size_t x, size_t y) {
    if ((++comparisons & 4095) == 0) m.charge_checked(16);
    int c = m.compare(keys[x], keys[y]);
    return desc ? c > 0 : c < 0;
  });
  std::vector<Cell> sorted;
  Cell last = 0;
  bool have = false;
  for (size_t i : idx) {
    if (dedup && have && m.compare(last, keys[i]) == 0) continue;
    sorted.push_back(items[i]);
    last = keys[i];
    have = true;
  }
  return m.unify(a[3], m.make_list(sorted, kNil));
}

// ---------------------------------------------------------------------------------------
// between/3, length/2, succ/2, plus/3

int bi_between(Machine& m, Cell* a, uint64_t& state) {
  int64_t lo = need_int(m, a[0]);
  Cell hi_c = deref(a[1]);
  int64_t hi;
  if (is_var(hi_c)) m.instantiation_error();
  if (is_atom(hi_c) && (atom_name(atom_of(hi_c)) == "inf" || atom_name(atom_of(hi_c)) == "infinite")) {
    hi = INT64_MAX;
  } else {
    hi = need_int(m, hi_c);
  }
  Cell x = deref(a[2]);
  if (!is_var(x)) {
    if (!is_int(x)) m.type_error("integer", x);
    int64_t v;
    m.get_integer(x, v);
    return v >= lo && v <= hi ? kLast : kFail;
  }
  int64_t v = lo + static_cast<int64_t>(state);
  if (v > hi || v < lo) return kFail;
  m.bind(ptr_of(x), m.make_integer(v));
  if (v == hi) return kLast;
  state++;
  return kMore;
}

int bi_length(Machine& m, Cell* a, uint64_t& state) {
  // Count the list's cells up to its tail.
  int64_t n = 0;
  Cell l = for_each_list(a[0], [&](Cell) { ++n; });
  if (is_functor(l, functors::dot2)) m.type_error("list", deref(a[0]));  // cyclic
  m.charge(static_cast<uint64_t>(n) >> 8);
  Cell len = deref(a[1]);
  if (!is_var(len)) {
    if (!is_int(len)) m.type_error("integer", len);
    int64_t want;
    m.get_integer(len, want);
    if (want < 0) m.domain_error("not_less_than_zero", len);
    if (l == kNil) return want == n ? kLast : kFail;
    if (!is_var(l)) return kFail;
    if (want < n) return kFail;
    m.charge_checked(static_cast<uint64_t>(want - n) >> 4);
    // The list's cells at once, each element a fresh variable in its cons cell.
    Cell fresh = m.build_list(static_cast<size_t>(want - n), kNil,
                              [](size_t, Cell* slot) { return make_ref(slot); });
    return m.unify(l, fresh) ? kLast : kFail;
  }
  if (l == kNil) return m.unify(len, make_small(n)) ? kLast : kFail;
  if (!is_var(l)) return kFail;  // not a list
  if (ptr_of(l) == ptr_of(len)) m.resource_error("memory");  // length(L, L)
  // Partial list with unbound length: enumerate longer and longer lists.
  int64_t extra = static_cast<int64_t>(state);
  m.charge(static_cast<uint64_t>(extra));
  std::vector<Cell> fresh;
  for (int64_t i = 0; i < extra; ++i) fresh.push_back(m.new_var());
  m.unify(l, m.make_list(fresh, kNil));
  m.unify(len, m.make_integer(n + extra));
  state++;
  return kMore;
}

bool bi_succ(Machine& m, Cell* a) {
  Cell x = deref(a[0]), y = deref(a[1]);
  if (!is_var(x)) {
    int64_t v = need_nonneg_int(m, x);
    if (!is_var(y)) need_nonneg_int(m, y);
    if (v == INT64_MAX) m.evaluation_error("int_overflow");
    return m.unify(y, m.make_integer(v + 1));
  }
  if (is_var(y)) m.instantiation_error();
  int64_t w = need_nonneg_int(m, y);
  if (w == 0) return false;
  return m.unify(x, m.make_integer(w - 1));
}

bool bi_plus(Machine& m, Cell* a) {
  Cell x = deref(a[0]), y = deref(a[1]), z = deref(a[2]);
  int64_t r;
  if (!is_var(x) && !is_var(y)) {
    if (__builtin_add_overflow(need_int(m, x), need_int(m, y), &r)) m.evaluation_error("int_overflow");
    return m.unify(z, m.make_integer(r));
  }
  if (!is_var(x) && !is_var(z)) {
    if (__builtin_sub_overflow(need_int(m, z), need_int(m, x), &r)) m.evaluation_error("int_overflow");
    return m.unify(y, m.make_integer(r));
  }
  if (!is_var(y) && !is_var(z)) {
    if (__builtin_sub_overflow(need_int(m, z), need_int(m, y), &r)) m.evaluation_error("int_overflow");
    return m.unify(x, m.make_integer(r));
  }
  m.instantiation_error();
}

bool bi_halt0(Machine& m, Cell*) { throw HaltRequest{0}; (void)m; }
bool bi_halt1(Machine& m, Cell* a) { throw HaltRequest{static_cast<int>(need_int(m, a[0]))}; }

}  // namespace

namespace {
// A stored body argument as call_goal's argument loading makes it (Machine::load_arg: a
// clause variable's cell, an atom or small integer itself, anything else built on the heap).
inline Cell quick_load(Machine& m, const Cell* base, Cell s, Cell* env) {
  if (tag_of(s) == kVar) return env[payload(s)];
  if (tag_of(s) == kAtm || tag_of(s) == kInt) [[likely]]
    return s;
  return m.load(base, s, env);
}
// A stored argument that needs no building (a clause variable, an atom, a small integer),
// dereferenced; 0 (no valid cell) for anything else.
inline Cell quick_plain(Cell s, Cell* env) {
  if (tag_of(s) == kVar) return deref(env[payload(s)]);
  if (tag_of(s) == kAtm || tag_of(s) == kInt) return s;
  return 0;
}
// Machine::unify with its variable cases inline: the same binding (a variable with a
// non-variable, or the younger of two variables with the older) and the same trailing.
inline bool quick_unify_cells(Machine& m, Cell a, Cell b) {
  a = deref(a);
  b = deref(b);
  if (a == b) return true;
  if (tag_of(a) == kRef) {
    if (tag_of(b) == kRef && ptr_of(b) > ptr_of(a))
      m.bind(ptr_of(b), a);
    else
      m.bind(ptr_of(a), b);
    return true;
  }
  if (tag_of(b) == kRef) {
    m.bind(ptr_of(b), a);
    return true;
  }
  return m.unify(a, b);
}
}  // namespace

bool Machine::quick_unify(const Cell* base, const Cell* sub, Cell* env, bool& result) {
  if (occurs_checking()) return false;
  Cell x = quick_load(*this, base, sub[0], env);
  Cell y = quick_load(*this, base, sub[1], env);
  result = quick_unify_cells(*this, x, y);
  return true;
}

// What the general path would do for these goals (load the arguments, call the builtin),
// done from the stored arguments: the same loads in the same order, the same unify/compare
// calls, so answers, bindings and heap layout are the same. Modes that can raise an error
// (arg/3 with a negative or unbound N, functor/3's checks) and the occurs_check flag go to
// the general path, which raises with the builtin's context.
bool Machine::quick_builtin(const BuiltinDef* b, const Cell* base, const Cell* sub, Cell* env,
                            bool& result) {
  switch (b->arith) {
    case kQuickIdentical:
    case kQuickNotIdentical: {
      Cell x = quick_load(*this, base, sub[0], env);
      Cell y = quick_load(*this, base, sub[1], env);
      result = (compare(x, y) == 0) == (b->arith == kQuickIdentical);
      return true;
    }
    case kQuickArg: {
      Cell n = quick_plain(sub[0], env), t = quick_plain(sub[1], env);
      if (tag_of(n) != kInt || tag_of(t) != kStr || n == 0 || t == 0 || occurs_checking())
        return false;
      int64_t i = small_value(n);
      if (i < 0) return false;  // domain_error: the general path raises it
      if (i < 1 || i > compound_arity(t)) {
        result = false;
        return true;
      }
      result = quick_unify_cells(*this, quick_load(*this, base, sub[2], env),
                                 arg_of(t, static_cast<uint32_t>(i)));
      return true;
    }
    case kQuickFunctor: {
      Cell t = quick_plain(sub[0], env);
      if (t == 0) return false;
      if (tag_of(t) == kStr) {
        Cell name = quick_plain(sub[1], env), arity = quick_plain(sub[2], env);
        if (name == 0 || arity == 0) return false;
        result = quick_unify_cells(*this, name, make_atom(functor_name(compound_functor(t)))) &&
                 quick_unify_cells(*this, arity, make_small(compound_arity(t)));
        return true;
      }
      if (tag_of(t) != kRef) return false;
      // Building: an atom and a small integer from 1 to the maximum arity.
      Cell name = quick_plain(sub[1], env), n = quick_plain(sub[2], env);
      if (tag_of(name) != kAtm || tag_of(n) != kInt || name == 0 || n == 0) return false;
      int64_t arity = small_value(n);
      if (arity < 1 || arity > kMaxArity) return false;
      Cell* p = alloc(static_cast<size_t>(arity) + 1);
      p[0] = make_fun(cached_functor(atom_of(name), static_cast<uint32_t>(arity)),
                      static_cast<uint32_t>(arity));
      for (int64_t i = 1; i <= arity; ++i) p[i] = make_ref(p + i);
      result = quick_unify_cells(*this, t, make_str(p));
      return true;
    }
    default:
      return false;
  }
}

void register_term_builtins(std::vector<BuiltinDef>& t) {
  auto det = [&](const char* name, uint32_t arity, DetFn fn, const char* mode, const char* doc) {
    t.push_back({name, arity, fn, nullptr, Control::None, mode, doc});
  };
  auto nondet = [&](const char* name, uint32_t arity, NondetFn fn, const char* mode,
                    const char* doc) {
    t.push_back({name, arity, nullptr, fn, Control::None, mode, doc});
  };
  det("var", 1, bi_var, "@term", "True if the argument is an unbound variable.");
  det("nonvar", 1, bi_nonvar, "@term", "True if the argument is not a variable.");
  det("atom", 1, bi_atom, "@term", "True for atoms.");
  det("number", 1, bi_number, "@term", "True for integers and floats.");
  det("integer", 1, bi_integer, "@term", "True for integers.");
  det("float", 1, bi_float, "@term", "True for floats.");
  det("atomic", 1, bi_atomic, "@term", "True for atoms and numbers.");
  det("compound", 1, bi_compound, "@term", "True for compound terms.");
  det("callable", 1, bi_callable, "@term", "True for atoms and compound terms.");
  det("is_list", 1, bi_is_list, "@term", "True for proper lists.");
  det("ground", 1, bi_ground, "@term", "True if the term has no variables.");
  det("acyclic_term", 1, bi_acyclic_term, "@term", "True if the term is finite (not a rational tree).");
  det("cyclic_term", 1, bi_cyclic_term, "@term", "True if the term is a rational tree (has a cycle).");
  det("=", 2, bi_unify, "?term, ?term", "Unification (occurs check per the occurs_check flag).");
  det("\\=", 2, bi_not_unify, "?term, ?term", "True if the terms do not unify.");
  det("unify_with_occurs_check", 2, bi_unify_oc, "?term, ?term", "Unification with occurs check.");
  det("==", 2, bi_eq, "@term, @term", "Identical in the standard order.");
  det("\\==", 2, bi_neq, "@term, @term", "Not identical.");
  det("@<", 2, bi_lt, "@term, @term", "Standard order: before.");
  det("@>", 2, bi_gt, "@term, @term", "Standard order: after.");
  det("@=<", 2, bi_le, "@term, @term", "Standard order: not after.");
  det("@>=", 2, bi_ge, "@term, @term", "Standard order: not before.");
  det("compare", 3, bi_compare, "?atom, @term, @term", "Order is <, = or >.");
  det("=@=", 2, bi_variant, "@term, @term", "The terms are variants of each other.");
  det("functor", 3, bi_functor, "?term, ?atomic, ?integer", "Name and arity of a term, or a new term.");
  det("arg", 3, bi_arg, "+integer, +compound, ?term", "The N-th argument of a compound term.");
  det("=..", 2, bi_univ, "?term, ?list", "Term to and from [Name|Args].");
  det("copy_term", 2, bi_copy_term, "+term, -term", "A copy with fresh variables.");
  det("term_variables", 2, bi_term_variables, "@term, -list", "Variables in depth-first order.");
  det("msort", 2, bi_msort, "+list, -list", "Sorts by standard order, keeping duplicates.");
  det("sort", 2, bi_sort, "+list, -list", "Sorts by standard order, removing duplicates.");
  det("sort", 4, bi_sort4, "+integer, +atom, +list, -list", "sort(Key, Order, List, Sorted) as SWI.");
  det("keysort", 2, bi_keysort, "+list, -list", "Stable sort of K-V pairs by key.");
  nondet("between", 3, bi_between, "+integer, +integer, ?integer", "Low =< X =< High (High may be inf).");
  nondet("length", 2, bi_length, "?list, ?integer", "Length of a list; enumerates lists when both unbound.");
  det("succ", 2, bi_succ, "?integer, ?integer", "Successor of a natural number.");
  det("plus", 3, bi_plus, "?integer, ?integer, ?integer", "X + Y = Z with any two known.");
  det("halt", 0, bi_halt0, "", "Stops the program (exit code 0).");
  det("halt", 1, bi_halt1, "+integer", "Stops the program with an exit code.");
  // Run from a clause body's stored arguments in their usual modes (Machine::quick_builtin).
  struct Quick {
    const char* name;
    uint32_t arity;
    uint8_t kind;
  };
  const Quick quick[] = {{"=", 2, kQuickUnify},           {"var", 1, kQuickVar},
                         {"nonvar", 1, kQuickNonvar},     {"atom", 1, kQuickAtom},
                         {"number", 1, kQuickNumber},     {"integer", 1, kQuickInteger},
                         {"atomic", 1, kQuickAtomic},     {"compound", 1, kQuickCompound},
                         {"callable", 1, kQuickCallable}, {"==", 2, kQuickIdentical},
                         {"\\==", 2, kQuickNotIdentical}, {"arg", 3, kQuickArg},
                         {"functor", 3, kQuickFunctor}};
  for (BuiltinDef& d : t)
    for (const Quick& q : quick)
      if (d.det && d.arity == q.arity && std::string_view(d.name) == q.name) d.arith = q.kind;
}

}  // namespace onlooker::logic::engine
