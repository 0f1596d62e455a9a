// The clause database: predicates, compiled clauses, generations (the logical update
// view), and lazily built argument indexes.
#include <algorithm>

#include "engine/machine.hpp"

namespace onlooker::logic::engine {

ProgramImpl::ProgramImpl() {
  for (const BuiltinDef& b : builtin_table()) {
    Predicate* p = get_or_create(intern_functor(intern(b.name), b.arity));
    p->builtin = &b;
    p->defined = true;
    p->system = true;
  }
}

ProgramImpl::~ProgramImpl() = default;

Predicate* ProgramImpl::get_or_create(Functor f) {
  if (Predicate* p = lookup(f)) return p;
  auto p = std::make_unique<Predicate>();
  p->functor = f;
  Predicate* raw = p.get();
  owned_preds_.push_back(std::move(p));
  if (by_functor_.size() <= f.id) by_functor_.resize(f.id + 1 + f.id / 2, nullptr);
  by_functor_[f.id] = raw;
  if (functor_arity(f) == 0) {
    Atom a = functor_name(f);
    if (by_atom_.size() <= a.id) by_atom_.resize(a.id + 1 + a.id / 2, nullptr);
    by_atom_[a.id] = raw;
  }
  predicates_in_order.push_back(raw);
  return raw;
}

void ProgramImpl::add(std::unique_ptr<Clause> c, bool front) {
  Predicate* p = get_or_create(functor_of_head(c.get()));
  c->pred = p;
  c->id = next_clause_id.fetch_add(1);
  c->born = generation_.fetch_add(1) + 1;
  Clause* raw = c.get();
  if (front) p->clauses.push_front(raw); else p->clauses.push_back(raw);
  p->live++;
  p->mod_count++;
  p->calls_since_mod.store(0, std::memory_order_relaxed);
  p->defined = true;
  if (!loading_system) user_clause_count++;
  clause_by_id_.emplace(raw->id, raw);
  owned_clauses_.push_back(std::move(c));
}

void ProgramImpl::erase(Clause* c) {
  if (c->erased()) return;
  c->died = generation_.fetch_add(1) + 1;
  Predicate* p = c->pred;
  p->live--;
  p->mod_count++;
  p->calls_since_mod.store(0, std::memory_order_relaxed);
  if (!p->system && user_clause_count) user_clause_count--;
  clause_by_id_.erase(c->id);
}

void ProgramImpl::wipe(Predicate* p) {
  for (int64_t i = p->clauses.begin(); i < p->clauses.end(); ++i) erase(p->clauses.at(i));
}

Clause* ProgramImpl::by_id(uint64_t id) const {
  auto it = clause_by_id_.find(id);
  return it == clause_by_id_.end() ? nullptr : it->second;
}

Functor ProgramImpl::functor_of_head(const Clause* c) {
  Cell h = c->head;
  if (tag_of(h) == kAtm) return intern_functor(atom_of(h), 0);
  return functor_of(c->cells[payload(h)]);
}

namespace {
/// The index key of stored argument `a` of a clause (0 for a variable).
Cell stored_key(const Clause* c, Cell a) {
  switch (tag_of(a)) {
    case kAtm: case kInt: return a;
    case kStr: return c->cells[payload(a)];
    case kFlt: case kBig: return (c->cells[payload(a)] & ~kTagMask) | tag_of(a);
    default: return 0;
  }
}
}  // namespace

Cell clause_arg_key(const Clause* c, int arg) {
  if (tag_of(c->head) != kStr) return 0;
  const Cell* hp = c->cells.data() + payload(c->head);
  if (static_cast<uint32_t>(arg) >= arity_of(hp[0])) return 0;
  return stored_key(c, hp[1 + arg]);
}

const ArgIndex* ProgramImpl::index_for(Predicate* p, int arg) {
  ArgIndex* ix = p->index[arg].load(std::memory_order_acquire);
  if (ix && ix->built_at == p->mod_count) return ix;
  // A predicate that is changing all the time is scanned, not re-indexed at every call.
  if (p->dynamic && p->calls_since_mod.fetch_add(1, std::memory_order_relaxed) < 16) return nullptr;
  std::lock_guard lock(p->index_mutex);
  ix = p->index[arg].load(std::memory_order_acquire);
  if (ix && ix->built_at == p->mod_count) return ix;
  auto fresh = std::make_unique<ArgIndex>();
  fresh->built_at = p->mod_count;
  std::vector<std::pair<int64_t, Cell>> entries;
  for (int64_t i = p->clauses.begin(); i < p->clauses.end(); ++i) {
    Clause* c = p->clauses.at(i);
    if (c->erased()) continue;
    entries.emplace_back(i, clause_arg_key(c, arg));
  }
  for (auto& [pos, key] : entries)
    if (key) fresh->by_key.try_emplace(key);
  for (auto& [pos, key] : entries) {
    if (key) {
      fresh->by_key[key].push_back(pos);
    } else {
      fresh->var_only.push_back(pos);
      for (auto& [k, list] : fresh->by_key) list.push_back(pos);
    }
  }
  ix = fresh.get();
  p->indexes.push_back(std::move(fresh));
  p->index[arg].store(ix, std::memory_order_release);
  return ix;
}

// ---------------------------------------------------------------------------------------
// compiling a clause

namespace {
bool is_control(Cell fun) {
  return fun == make_fun(functors::comma2, 2) || fun == make_fun(functors::semicolon2, 2) ||
         fun == make_fun(functors::arrow2, 2) || fun == make_fun(functors::soft_arrow2, 2);
}

// ISO 7.6.2: a variable in a control position of a body stands for call(V). Post-order
// over the control constructs on a work stack (bodies may be a million goals deep);
// only what changes is rebuilt.
Cell wrap_body_vars(Machine& m, Cell body) {
  struct Item {
    Cell t;
    bool built;  // arguments done: rebuild from the two results on `out`
  };
  std::vector<Item> todo{{body, false}};
  std::vector<Cell> out;
  while (!todo.empty()) {
    Item it = todo.back();
    todo.pop_back();
    Cell b = deref(it.t);
    if (!it.built) {
      if (tag_of(b) == kRef) {
        Cell arg[1] = {b};
        out.push_back(m.make_compound(functors::call1, arg));
      } else if (tag_of(b) != kStr || !is_control(*ptr_of(b))) {
        out.push_back(b);
      } else {
        todo.push_back({b, true});
        todo.push_back({ptr_of(b)[2], false});
        todo.push_back({ptr_of(b)[1], false});
      }
      continue;
    }
    Cell* p = ptr_of(b);
    Cell r = out.back();
    out.pop_back();
    Cell l = out.back();
    out.pop_back();
    if (l == p[1] && r == p[2]) {
      out.push_back(b);
    } else {
      Cell args[2] = {l, r};
      out.push_back(m.make_compound(functor_of(p[0]), args));
    }
  }
  return out.back();
}
}  // namespace

std::unique_ptr<Clause> compile_clause(Machine& m, Cell term, bool local) {
  if (!m.is_acyclic(term)) m.representation_error("cyclic_term");  // as SWI-Prolog
  Cell t = deref(term);
  Cell head = t, body = kTrue;
  if (tag_of(t) == kStr && *ptr_of(t) == make_fun(functors::neck2, 2)) {
    head = deref(ptr_of(t)[1]);
    body = deref(ptr_of(t)[2]);
  }
  if (tag_of(head) == kRef) m.instantiation_error();
  if (tag_of(head) != kAtm && tag_of(head) != kStr) m.type_error("callable", head);
  Functor f = tag_of(head) == kAtm ? intern_functor(atom_of(head), 0) : functor_of(*ptr_of(head));
  if (Predicate* p = m.prog().lookup(f); p && p->builtin)
    m.permission_error("modify", "static_procedure", m.indicator(f));
  // The body must be callable in every control position.
  {
    std::vector<Cell> todo{body};
    while (!todo.empty()) {
      Cell g = deref(todo.back());
      todo.pop_back();
      Tag tg = tag_of(g);
      if (tg == kRef || tg == kAtm) continue;
      if (tg != kStr) m.type_error("callable", body);
      Cell fun = *ptr_of(g);
      if (fun == make_fun(functors::comma2, 2) || fun == make_fun(functors::semicolon2, 2) ||
          fun == make_fun(functors::arrow2, 2) || fun == make_fun(functors::soft_arrow2, 2)) {
        todo.push_back(ptr_of(g)[1]);
        todo.push_back(ptr_of(g)[2]);
      }
    }
  }
  body = wrap_body_vars(m, body);
  auto c = std::make_unique<Clause>();
  c->local = local;
  // Store head and body in one pass so they share variable numbers.
  Cell pair[2] = {head, body};
  Cell whole = m.make_compound(functors::neck2, pair);
  Cell root = m.store_append(whole, c->cells, c->nvars);
  const Cell* rp = c->cells.data() + payload(root);
  c->head = rp[1];
  c->body = rp[2];
  // Flatten the body's top-level conjunction into goals.
  if (c->body != kTrue) {
    std::vector<Cell> todo{c->body};
    while (!todo.empty()) {
      Cell g = todo.back();
      todo.pop_back();
      if (tag_of(g) == kStr && c->cells[payload(g)] == make_fun(functors::comma2, 2)) {
        todo.push_back(c->cells[payload(g) + 2]);
        todo.push_back(c->cells[payload(g) + 1]);
      } else {
        c->goals.push_back(g);
      }
    }
  }
  c->key0 = clause_arg_key(c.get(), 0);
  return c;
}

}  // namespace onlooker::logic::engine
