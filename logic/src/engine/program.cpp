// The clause database: predicates, compiled clauses, generations (the logical update
// view), and lazily built argument indexes.
#include <algorithm>
#include <unordered_set>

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

ProgramImpl::~ProgramImpl() {
  for (auto& p : owned_preds_)
    for (int64_t i = p->clauses.begin(); i < p->clauses.end(); ++i) delete p->clauses.at(i);
  for (Clause* c : retired_) delete c;
}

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
  if (front) maybe_compact(p);  // a retracted front is dropped before a new one hides it
  c->pred = p;
  c->id = next_clause_id.fetch_add(1);
  c->born = generation_.fetch_add(1) + 1;
  Clause* raw = c.release();
  ClauseStore& st = p->clauses;
  if (front) {
    raw->pos = st.push_front(raw);
    st.skip = raw->pos;
  } else {
    raw->pos = st.push_back(raw);
  }
  for (int arg = 0; arg < Predicate::kIndexedArgs; ++arg) {
    ArgIndex* ix = p->index[arg].load(std::memory_order_relaxed);
    if (!ix) continue;
    Cell key = arg == 0 ? raw->key0 : clause_arg_key(raw, arg);
    PosList& list = key ? ix->by_key.get(key) : ix->vars;
    if (front) list.skip = list.push_front(raw->pos); else list.push_back(raw->pos);
  }
  p->live++;
  p->defined = true;
  if (!loading_system) user_clause_count++;
  clause_by_id_.emplace(raw->id, raw);
  maybe_compact(p);
}

namespace {
// Moves `list.skip` past the retracted clauses at its front.
template <typename List, typename At>
void advance_skip(List& list, At clause_at) {
  while (list.skip < list.end() && clause_at(list.at(list.skip))->erased()) ++list.skip;
}
}  // namespace

void ProgramImpl::erase(Clause* c) {
  if (c->erased()) return;
  c->died = generation_.fetch_add(1) + 1;
  Predicate* p = c->pred;
  p->live--;
  p->dead++;
  if (!p->system && user_clause_count) user_clause_count--;
  clause_by_id_.erase(c->id);
  ClauseStore& st = p->clauses;
  if (st.skip == c->pos) advance_skip(st, [](Clause* x) { return x; });
  for (int arg = 0; arg < Predicate::kIndexedArgs; ++arg) {
    ArgIndex* ix = p->index[arg].load(std::memory_order_relaxed);
    if (!ix) continue;
    Cell key = arg == 0 ? c->key0 : clause_arg_key(c, arg);
    PosList* list = &ix->vars;
    if (key) {
      list = ix->by_key.find(key);
      if (!list) continue;
    }
    if (list->skip < list->end() && list->at(list->skip) == c->pos)
      advance_skip(*list, [&](int64_t pos) { return st.at(pos); });
  }
}

void ProgramImpl::wipe(Predicate* p) {
  for (int64_t i = p->clauses.begin(); i < p->clauses.end(); ++i) erase(p->clauses.at(i));
  maybe_compact(p);
}

namespace {
// The predicates ISO/IEC 13211-1 (with its corrigenda) defines: a user may not redefine
// them even where this engine writes them in Prolog (bagof/3, setof/3, once/1, ...).
bool iso_predicate(Functor f) {
  static const char* const kIso[] = {
      "!/0", ",/2", "->/2", ";/2", "</2", "=/2", "=../2", "=:=/2", "=</2", "==/2", "=\\=/2",
      ">/2", ">=/2", "@</2", "@=</2", "@>/2", "@>=/2", "\\+/1", "\\=/2", "\\==/2",
      "abolish/1", "acyclic_term/1", "arg/3", "asserta/1", "assertz/1", "at_end_of_stream/0",
      "at_end_of_stream/1", "atom/1", "atom_chars/2", "atom_codes/2", "atom_concat/3",
      "atom_length/2", "atomic/1", "bagof/3", "call/1", "call/2", "call/3", "call/4",
      "call/5", "call/6", "call/7", "call/8", "callable/1", "catch/3", "char_code/2",
      "char_conversion/2", "clause/2", "close/1", "close/2", "compare/3", "compound/1",
      "copy_term/2", "current_char_conversion/2", "current_input/1", "current_op/3",
      "current_output/1", "current_predicate/1", "current_prolog_flag/2", "fail/0",
      "false/0", "findall/3", "float/1", "flush_output/0", "flush_output/1", "functor/3",
      "get_byte/1", "get_byte/2", "get_char/1", "get_char/2", "get_code/1", "get_code/2",
      "ground/1", "halt/0", "halt/1", "integer/1", "is/2", "keysort/2", "nl/0", "nl/1",
      "nonvar/1", "number/1", "number_chars/2", "number_codes/2", "once/1", "op/3",
      "open/3", "open/4", "peek_byte/1", "peek_byte/2", "peek_char/1", "peek_char/2",
      "peek_code/1", "peek_code/2", "put_byte/1", "put_byte/2", "put_char/1", "put_char/2",
      "put_code/1", "put_code/2", "read/1", "read/2", "read_term/2", "read_term/3",
      "repeat/0", "retract/1", "retractall/1", "set_input/1", "set_output/1",
      "set_prolog_flag/2", "set_stream_position/2", "setof/3", "sort/2", "stream_property/2",
      "sub_atom/5", "subsumes_term/2", "term_variables/2", "throw/1", "true/0",
      "unify_with_occurs_check/2", "var/1", "write/1", "write/2", "write_canonical/1",
      "write_canonical/2", "write_term/2", "write_term/3", "writeq/1", "writeq/2"};
  std::string key = std::string(atom_name(functor_name(f))) + "/" + std::to_string(functor_arity(f));
  for (const char* k : kIso)
    if (key == k) return true;
  return false;
}
}  // namespace

bool ProgramImpl::yield_to_user(Predicate* p) {
  if (!p->system || loading_system) return true;
  if (p->builtin || iso_predicate(p->functor)) return false;
  wipe(p);
  p->system = false;
  p->dynamic = false;
  p->defined = false;
  return true;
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

void ProgramImpl::rebuild_index(Predicate* p, int arg) {
  auto fresh = std::make_unique<ArgIndex>();
  for (int64_t i = p->clauses.begin(); i < p->clauses.end(); ++i) {
    Clause* c = p->clauses.at(i);
    if (c->erased()) continue;
    Cell key = arg == 0 ? c->key0 : clause_arg_key(c, arg);
    (key ? fresh->by_key.get(key) : fresh->vars).push_back(i);
  }
  p->index[arg].store(fresh.get(), std::memory_order_release);
  p->owned_index[arg] = std::move(fresh);
}

const ArgIndex* ProgramImpl::index_for(Predicate* p, int arg) {
  ArgIndex* ix = p->index[arg].load(std::memory_order_acquire);
  if (ix) return ix;
  std::lock_guard lock(p->index_mutex);
  ix = p->index[arg].load(std::memory_order_acquire);
  if (ix) return ix;
  rebuild_index(p, arg);
  return p->index[arg].load(std::memory_order_acquire);
}

void ProgramImpl::open_indexed(ClauseCursor& cur, Predicate* pred, const Cell* args,
                               uint32_t arity) {
  int limit = std::min<int>(static_cast<int>(arity), Predicate::kIndexedArgs);
  for (int k = 0; k < limit; ++k) {
    Cell key = k == 0 ? cur.key : heap_index_key(args[k]);
    if (!key) continue;
    const ArgIndex* ix = index_for(pred, k);
    cur.keyed = ix->by_key.find(key);
    cur.vars = &ix->vars;
    if (cur.keyed) {
      cur.pos = std::max(cur.keyed->begin(), cur.keyed->skip);
      cur.end = cur.keyed->end();
    } else {
      cur.pos = cur.end = 0;
    }
    cur.vpos = std::max(cur.vars->begin(), cur.vars->skip);
    cur.vend = cur.vars->end();
    return;
  }
}

// ---------------------------------------------------------------------------------------
// reclaiming retracted clauses

void ProgramImpl::register_machine(Machine* m) {
  std::lock_guard lock(machines_mutex_);
  machines_.push_back(m);
}

void ProgramImpl::unregister_machine(Machine* m) {
  {
    std::lock_guard lock(machines_mutex_);
    machines_.erase(std::remove(machines_.begin(), machines_.end(), m), machines_.end());
  }
  release_retired();
}

void ProgramImpl::maybe_compact(Predicate* p) {
  // Amortised: a compaction costs O(clauses stored) and is attempted only once the
  // retracted ones are at least as many as the live ones; dropping the retracted front
  // costs what it drops.
  ClauseStore& st = p->clauses;
  size_t prefix = static_cast<size_t>(st.skip - st.begin());
  bool compact_due = p->dead >= 32 && p->dead >= p->live && p->dead >= p->compact_floor;
  bool trim_due = prefix >= 16 && prefix >= p->trim_floor;
  if (!compact_due && !trim_due) return;
  bool held = false;
  size_t cps = 0;
  {
    std::lock_guard lock(machines_mutex_);
    for (Machine* m : machines_) {
      size_t n = 0;
      held = held || m->holds_cursor(p, n);
      cps += n;
      if (held) break;
    }
  }
  if (held) {
    // A running call still walks the clauses: try again when twice as many are dead, or
    // when no engine runs a query any more.
    if (compact_due) p->compact_floor = p->dead * 2;
    if (trim_due) p->trim_floor = prefix * 2;
    if (!p->compact_pending) {
      p->compact_pending = true;
      pending_.push_back(p);
    }
    return;
  }
  if (compact_due) compact(p); else trim_front(p);
  // The scan of the choicepoints is paid for by the clauses dropped: with many
  // choicepoints, wait for correspondingly more dead clauses next time.
  p->compact_floor = cps / 4;
  p->trim_floor = cps / 4;
}

void ProgramImpl::drop(Clause* c) {
  if (c->goals.empty()) delete c;  // a fact: nothing but cursors ever points to it
  else retired_.push_back(c);      // a rule: frames may still run its body
}

void ProgramImpl::trim_front(Predicate* p) {
  ClauseStore& st = p->clauses;
  while (!st.empty() && st.at(st.begin())->erased()) {
    Clause* c = st.at(st.begin());
    // Its index entries are at the fronts of their lists (lists are in store order).
    for (int arg = 0; arg < Predicate::kIndexedArgs; ++arg) {
      ArgIndex* ix = p->index[arg].load(std::memory_order_relaxed);
      if (!ix) continue;
      Cell key = arg == 0 ? c->key0 : clause_arg_key(c, arg);
      PosList* list = key ? ix->by_key.find(key) : &ix->vars;
      if (!list || list->empty() || list->at(list->begin()) != c->pos) continue;
      list->pop_front();
      list->skip = std::max(list->skip, list->begin());
      if (key && list->empty()) ix->by_key.erase(key);
    }
    st.pop_front();
    p->dead--;
    drop(c);
  }
  st.skip = std::max(st.skip, st.begin());
}

void ProgramImpl::compact(Predicate* p) {
  std::vector<Clause*> keep;
  keep.reserve(p->live);
  // The new position of each stored clause (its index in `keep`), -1 for a dropped one.
  int64_t first = p->clauses.begin(), stored = p->clauses.end() - first;
  std::vector<int64_t> moved(static_cast<size_t>(stored), -1);
  for (int64_t i = first; i < p->clauses.end(); ++i) {
    Clause* c = p->clauses.at(i);
    if (c->erased()) {
      drop(c);
      continue;
    }
    moved[static_cast<size_t>(i - first)] = static_cast<int64_t>(keep.size());
    keep.push_back(c);
  }
  p->clauses.clear();
  p->clauses.reserve_back(keep.size());
  for (Clause* c : keep) c->pos = p->clauses.push_back(c);
  p->clauses.skip = 0;
  p->dead = 0;
  p->compact_floor = 0;
  p->trim_floor = 0;
  // The indexes are renumbered in place rather than rebuilt: a rebuild allocates two blocks
  // for every distinct key (a list and its storage), which made most of the cost of
  // compacting a predicate with a key per clause.
  auto renumber = [&](PosList& list) {
    list.retain([&](int64_t& pos) {
      int64_t at = pos - first;
      if (at < 0 || at >= stored) return false;
      pos = moved[static_cast<size_t>(at)];
      return pos >= 0;
    });
    list.skip = 0;
    return !list.empty();
  };
  for (int arg = 0; arg < Predicate::kIndexedArgs; ++arg) {
    ArgIndex* ix = p->index[arg].load(std::memory_order_relaxed);
    if (!ix) continue;
    ix->by_key.retain(renumber);
    renumber(ix->vars);
  }
  ++compactions_;
}

void ProgramImpl::query_opened() {
  std::lock_guard lock(machines_mutex_);
  ++open_queries_;
}

void ProgramImpl::query_closed() {
  std::lock_guard lock(machines_mutex_);
  if (open_queries_) --open_queries_;
  if (!open_queries_) idle_cleanup();
}

void ProgramImpl::release_retired() {
  std::lock_guard lock(machines_mutex_);
  if (!open_queries_) idle_cleanup();
}

void ProgramImpl::idle_cleanup() {
  // No query is open (and none can open meanwhile: machines_mutex_ is held), so no
  // cursor exists and no frame runs a clause body.
  if (retired_.empty() && pending_.empty()) return;
  for (Machine* m : machines_)
    if (m->running()) return;  // a consult's directive: not a query, but running
  std::vector<Predicate*> pending;
  pending.swap(pending_);
  for (Predicate* p : pending) {
    p->compact_pending = false;
    if (p->dead) compact(p);
  }
  for (Clause* c : retired_) delete c;
  retired_.clear();
}

ProgramImpl::Stats ProgramImpl::stats() const {
  Stats s;
  for (auto& p : owned_preds_) {
    s.live += p->live;
    s.stored += p->clauses.size();
  }
  s.retired = retired_.size();
  s.compactions = compactions_;
  return s;
}

ClauseCursor& Machine::redo_cursor() { return cps_.back().cur; }

bool Machine::holds_cursor(const Predicate* p, size_t& cps) const {
  cps = cps_.size();
  for (const ChoicePoint& cp : cps_)
    if (cp.cur.pred == p) return true;
  return false;
}

// ---------------------------------------------------------------------------------------
// compiling a clause

namespace {

// ISO 7.6.2: a variable in a control position of a body stands for call(V). Post-order
// over the control constructs on a work stack (bodies may be a million goals deep);
// only what changes is rebuilt.
Cell wrap_body_vars(Machine& m, Cell body) {
  Cell b0 = deref(body);
  if (tag_of(b0) != kRef && (tag_of(b0) != kStr || !is_control_functor(*ptr_of(b0))))
    return b0;  // one goal, not a variable (facts and most clauses): nothing to wrap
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
      } else if (tag_of(b) != kStr || !is_control_functor(*ptr_of(b))) {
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
  if (Cell b = deref(body); tag_of(b) != kStr || is_control_functor(*ptr_of(b))) {
    // (A single goal that is a compound needs no walk: facts and most asserted clauses.)
    std::vector<Cell> todo{body};
    while (!todo.empty()) {
      Cell g = deref(todo.back());
      todo.pop_back();
      Tag tg = tag_of(g);
      if (tg == kRef || tg == kAtm) continue;
      if (tg != kStr) m.type_error("callable", body);
      Cell fun = *ptr_of(g);
      if (is_control_functor(fun)) {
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
  c->neck_cut = !c->goals.empty() && c->goals[0] == make_atom(atoms::cut);
  mark_first_occurrences(m, head, c.get());
  compile_head_code(c.get());
  compile_body_code(m.prog(), c.get(), m.prog().compile_bodies);
  return c;
}

void mark_first_occurrences(Machine& m, Cell heap_head, Clause* c) {
  // Walks the head in the order Machine::unify_head_arg and build_stored meet its cells
  // (arguments left to right, a compound argument's arguments left to right, deeper
  // subterms depth first): a variable met first at depth 0 or 1 is marked, every other
  // one is initialised. The stored head and the heap head it was stored from have the same
  // shape; a deeper subterm's variables are found on the heap by Machine::term_vars.
  if (c->nvars == 0) return;
  uint8_t small[64] = {};  // most clauses: no allocation for the analysis
  std::vector<uint8_t> large;
  if (c->nvars > 64) large.assign(c->nvars, 0);
  uint8_t* seen = c->nvars > 64 ? large.data() : small;
  std::vector<Cell> marked;  // the copy, made at the first mark
  std::unordered_set<Cell> deep_vars;  // heap variables met in a deeper subterm
  std::vector<Cell> found;
  auto first = [&](size_t at, Cell heap_var) {
    uint64_t n = payload(c->cells[at]);
    if (seen[n]) return;
    if (!deep_vars.empty() && deep_vars.count(deref(heap_var))) {
      seen[n] = 1;  // met before, deeper: not marked
      return;
    }
    seen[n] = 2;  // marked: takes its value here
    if (marked.empty()) marked = c->cells;
    marked[at] = (n << 3) | kFirst;
  };
  auto deep = [&](Cell heap_sub) {  // every variable of a deeper subterm: met, not marked
    found.clear();
    m.term_vars(heap_sub, found);
    deep_vars.insert(found.begin(), found.end());
  };
  Cell hh = deref(heap_head);
  if (tag_of(c->head) == kStr) {
    size_t hp = payload(c->head);
    uint32_t arity = arity_of(c->cells[hp]);
    const Cell* ha = ptr_of(hh);
    for (uint32_t i = 1; i <= arity; ++i) {
      Cell t = c->cells[hp + i];
      if (tag_of(t) == kVar) {
        first(hp + i, ha[i]);
      } else if (tag_of(t) == kStr) {
        size_t tp = payload(t);
        const Cell* hs = ptr_of(deref(ha[i]));
        for (uint32_t j = 1; j <= arity_of(c->cells[tp]); ++j) {
          Cell s = c->cells[tp + j];
          if (tag_of(s) == kVar) first(tp + j, hs[j]);
          else if (tag_of(s) == kStr) deep(hs[j]);
        }
      }
    }
  }
  c->hcells = std::move(marked);
  c->init_vars.clear();
  for (uint32_t n = 0; n < c->nvars; ++n)
    if (seen[n] != 2) c->init_vars.push_back(n);
}

}  // namespace onlooker::logic::engine
