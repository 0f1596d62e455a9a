// Term operations on the heap: construction, unification, standard order, copying to and
// from stored form, conversion to and from parse-time terms, and ISO error terms.
//
// Every walk over a term is iterative (explicit work stacks): terms such as million-element
// lists must not overflow the C++ stack.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "engine/machine.hpp"

namespace onlooker::logic::engine {

namespace {
inline Cell fun_cell(Functor f) { return make_fun(f, functor_arity(f)); }

// Marks heap variables while a term is being stored, and unmarks them on every exit path.
struct MarkedVars {
  std::vector<Cell*> cells;
  ~MarkedVars() {
    for (Cell* p : cells) *p = make_ref(p);
  }
};
}  // namespace

// ---------------------------------------------------------------------------------------
// construction

Cell Machine::make_integer(int64_t v) {
  if (fits_small(v)) return make_small(v);
  Cell* p = alloc(1);
  *p = static_cast<Cell>(v);
  return reinterpret_cast<Cell>(p) | kBig;
}

Cell Machine::make_float(double v) {
  Cell* p = alloc(1);
  *p = double_to_raw(v);
  return reinterpret_cast<Cell>(p) | kFlt;
}

Cell Machine::make_compound(Functor f, const Cell* args) {
  uint32_t n = functor_arity(f);
  if (n == 0) return make_atom(functor_name(f));
  Cell* p = alloc(n + 1);
  p[0] = make_fun(f, n);
  for (uint32_t i = 0; i < n; ++i) p[1 + i] = args[i];
  return make_str(p);
}

Cell Machine::make_compound(const char* name, std::initializer_list<Cell> args) {
  Functor f = intern_functor(intern(name), static_cast<uint32_t>(args.size()));
  return make_compound(f, args.begin());
}

Cell Machine::make_list(const std::vector<Cell>& items, Cell tail) {
  if (items.empty()) return tail;
  Cell* p = alloc(3 * items.size());
  for (size_t i = 0; i < items.size(); ++i) {
    Cell* c = p + 3 * i;
    c[0] = kDotFun;
    c[1] = items[i];
    c[2] = i + 1 < items.size() ? make_str(c + 3) : tail;
  }
  return make_str(p);
}

bool Machine::get_integer(Cell c, int64_t& out) const {
  if (tag_of(c) == kInt) {
    out = small_value(c);
    return true;
  }
  if (tag_of(c) == kBig) {
    out = static_cast<int64_t>(*ptr_of(c));
    return true;
  }
  return false;
}

// ---------------------------------------------------------------------------------------
// unification

bool Machine::unify(Cell a, Cell b) {
  // Fast paths: variables and atomic terms need no work stack.
  a = deref(a);
  b = deref(b);
  if (a == b) return true;
  if (tag_of(a) == kRef) {
    if (tag_of(b) == kRef && ptr_of(b) > ptr_of(a)) bind(ptr_of(b), a); else bind(ptr_of(a), b);
    return true;
  }
  if (tag_of(b) == kRef) {
    bind(ptr_of(b), a);
    return true;
  }
  if (tag_of(a) != kStr || tag_of(b) != kStr) {
    if (tag_of(a) != tag_of(b)) return false;
    if (tag_of(a) == kFlt || tag_of(a) == kBig) return *ptr_of(a) == *ptr_of(b);
    return false;
  }
  size_t base = work_.size();
  work_.emplace_back(a, b);
  while (work_.size() > base) {
    auto [x, y] = work_.back();
    work_.pop_back();
    x = deref(x);
    y = deref(y);
    if (x == y) continue;
    Tag tx = tag_of(x), ty = tag_of(y);
    if (tx == kRef) {
      if (ty == kRef && ptr_of(y) > ptr_of(x)) {
        bind(ptr_of(y), x);  // younger points to older
      } else {
        bind(ptr_of(x), y);
      }
      continue;
    }
    if (ty == kRef) {
      bind(ptr_of(y), x);
      continue;
    }
    if (tx != ty) goto fail;
    switch (tx) {
      case kStr: {
        Cell* px = ptr_of(x);
        Cell* py = ptr_of(y);
        if (px[0] != py[0]) goto fail;
        uint32_t n = arity_of(px[0]);
        for (uint32_t i = n; i > 0; --i) work_.emplace_back(px[i], py[i]);
        break;
      }
      case kFlt:
      case kBig:
        if (*ptr_of(x) != *ptr_of(y)) goto fail;
        break;
      default:
        goto fail;
    }
  }
  return true;
fail:
  work_.resize(base);
  return false;
}

bool Machine::unify_probe(Cell a, Cell b) {
  Cell* saved_hb = hb_;
  hb_ = h_;  // trail every binding so that all can be undone
  size_t mark = trail_.size();
  bool ok = unify(a, b);
  for (size_t i = trail_.size(); i > mark; --i) *trail_[i - 1] = make_ref(trail_[i - 1]);
  trail_.resize(mark);
  hb_ = saved_hb;
  return ok;
}

bool Machine::occurs_in(Cell* var, Cell term) {
  std::vector<Cell> todo{term};
  while (!todo.empty()) {
    Cell t = deref(todo.back());
    todo.pop_back();
    if (tag_of(t) == kRef) {
      if (ptr_of(t) == var) return true;
    } else if (tag_of(t) == kStr) {
      Cell* p = ptr_of(t);
      for (uint32_t i = arity_of(p[0]); i > 0; --i) todo.push_back(p[i]);
    }
  }
  return false;
}

bool Machine::unify_occurs_check(Cell a, Cell b) {
  std::vector<std::pair<Cell, Cell>> todo{{a, b}};
  while (!todo.empty()) {
    auto [x, y] = todo.back();
    todo.pop_back();
    x = deref(x);
    y = deref(y);
    if (x == y) continue;
    Tag tx = tag_of(x), ty = tag_of(y);
    if (tx == kRef && ty == kRef) {
      if (ptr_of(y) > ptr_of(x)) bind(ptr_of(y), x); else bind(ptr_of(x), y);
      continue;
    }
    if (tx == kRef) {
      if (occurs_in(ptr_of(x), y)) return false;
      bind(ptr_of(x), y);
      continue;
    }
    if (ty == kRef) {
      if (occurs_in(ptr_of(y), x)) return false;
      bind(ptr_of(y), x);
      continue;
    }
    if (tx != ty) return false;
    if (tx == kStr) {
      Cell* px = ptr_of(x);
      Cell* py = ptr_of(y);
      if (px[0] != py[0]) return false;
      for (uint32_t i = arity_of(px[0]); i > 0; --i) todo.emplace_back(px[i], py[i]);
    } else if (tx == kFlt || tx == kBig) {
      if (*ptr_of(x) != *ptr_of(y)) return false;
    } else {
      return false;
    }
  }
  return true;
}

// ---------------------------------------------------------------------------------------
// standard order of terms: Var < Number < Atom < Compound

namespace {
int order_class(Cell c) {
  switch (tag_of(c)) {
    case kRef: return 0;
    case kInt: case kFlt: case kBig: return 1;
    case kAtm: return 3;
    default: return 4;
  }
}
int compare_atoms(Atom a, Atom b) {
  if (a == b) return 0;
  std::string_view x = atom_name(a), y = atom_name(b);
  int c = x.compare(y);
  return c < 0 ? -1 : (c > 0 ? 1 : 0);
}
}  // namespace

int Machine::compare(Cell a, Cell b) {
  std::vector<std::pair<Cell, Cell>> todo{{a, b}};
  while (!todo.empty()) {
    auto [x, y] = todo.back();
    todo.pop_back();
    x = deref(x);
    y = deref(y);
    if (x == y) continue;
    int cx = order_class(x), cy = order_class(y);
    if (cx != cy) return cx < cy ? -1 : 1;
    switch (cx) {
      case 0: return ptr_of(x) < ptr_of(y) ? -1 : 1;
      case 1: {
        bool fx = tag_of(x) == kFlt, fy = tag_of(y) == kFlt;
        if (!fx && !fy) {
          int64_t i = 0, j = 0;
          get_integer(x, i);
          get_integer(y, j);
          if (i != j) return i < j ? -1 : 1;
          break;
        }
        double dx, dy;
        int64_t i = 0;
        if (fx) dx = float_value(x); else { get_integer(x, i); dx = static_cast<double>(i); }
        if (fy) dy = float_value(y); else { get_integer(y, i); dy = static_cast<double>(i); }
        if (dx < dy) return -1;
        if (dx > dy) return 1;
        if (fx != fy) return fx ? -1 : 1;  // equal value: Float before Int
        if (fx && fy) {
          // NaN or -0.0 vs 0.0: order by bits for a total order
          Cell rx = *ptr_of(x), ry = *ptr_of(y);
          if (rx != ry) return rx < ry ? -1 : 1;
        }
        break;
      }
      case 3: {
        int c = compare_atoms(atom_of(x), atom_of(y));
        if (c) return c;
        break;
      }
      default: {
        Cell* px = ptr_of(x);
        Cell* py = ptr_of(y);
        uint32_t nx = arity_of(px[0]), ny = arity_of(py[0]);
        if (nx != ny) return nx < ny ? -1 : 1;
        if (px[0] != py[0]) {
          int c = compare_atoms(functor_name(functor_of(px[0])), functor_name(functor_of(py[0])));
          if (c) return c;
        }
        for (uint32_t i = nx; i > 0; --i) todo.emplace_back(px[i], py[i]);
      }
    }
  }
  return 0;
}

bool Machine::variant(Cell a, Cell b) {
  std::unordered_map<Cell*, Cell*> ab, ba;
  std::vector<std::pair<Cell, Cell>> todo{{a, b}};
  while (!todo.empty()) {
    auto [x, y] = todo.back();
    todo.pop_back();
    x = deref(x);
    y = deref(y);
    Tag tx = tag_of(x), ty = tag_of(y);
    if (tx != ty) return false;
    if (tx == kRef) {
      auto i = ab.find(ptr_of(x));
      auto j = ba.find(ptr_of(y));
      if (i == ab.end() && j == ba.end()) {
        ab[ptr_of(x)] = ptr_of(y);
        ba[ptr_of(y)] = ptr_of(x);
      } else if (i == ab.end() || j == ba.end() || i->second != ptr_of(y)) {
        return false;
      }
      continue;
    }
    if (tx == kStr) {
      Cell* px = ptr_of(x);
      Cell* py = ptr_of(y);
      if (px[0] != py[0]) return false;
      for (uint32_t k = arity_of(px[0]); k > 0; --k) todo.emplace_back(px[k], py[k]);
    } else if (tx == kFlt || tx == kBig) {
      if (*ptr_of(x) != *ptr_of(y)) return false;
    } else if (x != y) {
      return false;
    }
  }
  return true;
}

// ---------------------------------------------------------------------------------------
// stored terms

Cell Machine::store_append(Cell term, std::vector<Cell>& cells, uint32_t& nvars) {
  MarkedVars marked;
  size_t root = cells.size();
  cells.push_back(0);
  std::vector<std::pair<size_t, Cell>> todo{{root, term}};
  while (!todo.empty()) {
    auto [idx, t] = todo.back();
    todo.pop_back();
    t = deref(t);
    switch (tag_of(t)) {
      case kRef: {
        Cell* p = ptr_of(t);
        Cell v = make_var(nvars++);
        *p = v;
        marked.cells.push_back(p);
        cells[idx] = v;
        break;
      }
      case kVar: case kAtm: case kInt:
        cells[idx] = t;
        break;
      case kFlt: case kBig: {
        size_t off = cells.size();
        cells.push_back(*ptr_of(t));
        cells[idx] = make_offset(tag_of(t), off);
        break;
      }
      case kStr: {
        Cell* p = ptr_of(t);
        uint32_t n = arity_of(p[0]);
        size_t off = cells.size();
        cells.resize(off + 1 + n);
        cells[off] = p[0];
        cells[idx] = make_offset(kStr, off);
        for (uint32_t i = n; i > 0; --i) todo.emplace_back(off + i, p[i]);
        break;
      }
      default:
        cells[idx] = t;
    }
  }
  return cells[root];
}

void Machine::store(Cell term, StoredTerm& out, std::vector<Cell*>* vars) {
  out.cells.clear();
  out.nvars = 0;
  if (vars) {
    // Record the variables in numbering order before they are unmarked.
    std::vector<Cell*> found;
    std::vector<Cell> todo{term};
    std::unordered_map<Cell*, bool> seen;
    while (!todo.empty()) {
      Cell t = deref(todo.back());
      todo.pop_back();
      if (tag_of(t) == kRef) {
        if (seen.emplace(ptr_of(t), true).second) found.push_back(ptr_of(t));
      } else if (tag_of(t) == kStr) {
        Cell* p = ptr_of(t);
        for (uint32_t i = arity_of(p[0]); i > 0; --i) todo.push_back(p[i]);
      }
    }
    *vars = std::move(found);
  }
  out.root = store_append(term, out.cells, out.nvars);
}

// Recursive instantiation for the common shallow case; the last argument is a loop, so
// lists cost no stack. Past `budget` levels the iterative version takes over.
Cell Machine::load_shallow(const Cell* base, Cell s, Cell* env, int budget) {
  Cell result;
  Cell* dest = &result;
  for (;;) {
    switch (tag_of(s)) {
      case kVar: *dest = env[payload(s)]; return result;
      case kAtm: case kInt: *dest = s; return result;
      case kFlt: case kBig: {
        Cell* p = alloc(1);
        *p = base[payload(s)];
        *dest = reinterpret_cast<Cell>(p) | tag_of(s);
        return result;
      }
      case kStr: {
        const Cell* sp = base + payload(s);
        uint32_t n = arity_of(sp[0]);
        Cell* p = alloc(n + 1);
        p[0] = sp[0];
        *dest = make_str(p);
        for (uint32_t i = 1; i < n; ++i) {
          Cell a = sp[i];
          Tag at = tag_of(a);
          if (at == kVar) p[i] = env[payload(a)];
          else if (at == kAtm || at == kInt) p[i] = a;
          else p[i] = budget > 0 ? load_shallow(base, a, env, budget - 1) : load_deep(base, a, env);
        }
        dest = p + n;
        s = sp[n];
        continue;
      }
      default: *dest = s; return result;
    }
  }
}

Cell Machine::load(const Cell* base, Cell s, Cell* env) { return load_shallow(base, s, env, 32); }

Cell Machine::load_deep(const Cell* base, Cell s, Cell* env) {
  Cell result = 0;
  size_t mark = load_work_.size();
  load_work_.emplace_back(&result, s);
  while (load_work_.size() > mark) {
    auto [dest, t] = load_work_.back();
    load_work_.pop_back();
    switch (tag_of(t)) {
      case kVar:
        *dest = env[payload(t)];
        break;
      case kAtm: case kInt:
        *dest = t;
        break;
      case kFlt: case kBig: {
        Cell* p = alloc(1);
        *p = base[payload(t)];
        *dest = reinterpret_cast<Cell>(p) | tag_of(t);
        break;
      }
      case kStr: {
        const Cell* sp = base + payload(t);
        uint32_t n = arity_of(sp[0]);
        Cell* p = alloc(n + 1);
        p[0] = sp[0];
        *dest = make_str(p);
        // Atomic arguments directly; the rest through the work stack.
        for (uint32_t i = n; i > 0; --i) {
          Cell a = sp[i];
          Tag at = tag_of(a);
          if (at == kAtm || at == kInt) {
            p[i] = a;
          } else if (at == kVar) {
            p[i] = env[payload(a)];
          } else {
            load_work_.emplace_back(p + i, a);
          }
        }
        break;
      }
      default:
        *dest = t;
    }
  }
  return result;
}

Cell Machine::load(const StoredTerm& t) {
  Cell* env = t.nvars ? alloc(t.nvars) : nullptr;
  for (uint32_t i = 0; i < t.nvars; ++i) env[i] = make_ref(env + i);
  return load(t.cells.data(), t.root, env);
}

Cell Machine::copy_term(Cell t) {
  StoredTerm s;
  store(t, s);
  return load(s);
}

// ---------------------------------------------------------------------------------------
// parse-time terms

Cell Machine::from_ast(const ast::Arena& arena, ast::NodeId root, std::vector<Cell>& var_cells) {
  Cell result = 0;
  std::vector<std::pair<Cell*, ast::NodeId>> todo{{&result, root}};
  while (!todo.empty()) {
    auto [dest, id] = todo.back();
    todo.pop_back();
    const ast::Node& n = arena.node(id);
    switch (n.kind) {
      case ast::Kind::Var: {
        if (var_cells.size() <= n.var) var_cells.resize(n.var + 1, 0);
        if (!var_cells[n.var]) var_cells[n.var] = new_var();
        *dest = var_cells[n.var];
        break;
      }
      case ast::Kind::Atom: *dest = make_atom(n.atom); break;
      case ast::Kind::Int: *dest = make_integer(n.integer); break;
      case ast::Kind::Float: *dest = make_float(n.real); break;
      case ast::Kind::Compound: {
        Functor f = intern_functor(n.atom, n.arity);
        Cell* p = alloc(n.arity + 1);
        p[0] = make_fun(f, n.arity);
        for (uint32_t i = 0; i < n.arity; ++i) p[1 + i] = 0;
        *dest = make_str(p);
        auto args = arena.args(id);
        for (uint32_t i = n.arity; i > 0; --i) todo.emplace_back(p + i, args[i - 1]);
        break;
      }
    }
  }
  return result;
}

ast::NodeId Machine::to_ast(Cell root, ast::Arena& arena,
                            std::unordered_map<Cell*, uint32_t>& names) {
  struct Item {
    Cell t;
    bool expanded;
  };
  std::vector<Item> todo{{root, false}};
  std::vector<ast::NodeId> results;
  while (!todo.empty()) {
    Item it = todo.back();
    todo.pop_back();
    Cell t = deref(it.t);
    switch (tag_of(t)) {
      case kRef: {
        Cell* p = ptr_of(t);
        auto found = names.find(p);
        if (found == names.end()) {
          ast::NodeId v = arena.new_var("_G" + std::to_string(p - heap_base_));
          names.emplace(p, arena.node(v).var);
          results.push_back(v);
        } else {
          results.push_back(arena.var(found->second));
        }
        break;
      }
      case kAtm: results.push_back(arena.atom(atom_of(t))); break;
      case kInt: results.push_back(arena.integer(small_value(t))); break;
      case kBig: results.push_back(arena.integer(static_cast<int64_t>(*ptr_of(t)))); break;
      case kFlt: results.push_back(arena.real(float_value(t))); break;
      case kStr: {
        Cell* p = ptr_of(t);
        uint32_t n = arity_of(p[0]);
        if (!it.expanded) {
          todo.push_back({t, true});
          for (uint32_t i = n; i > 0; --i) todo.push_back({p[i], false});
        } else {
          size_t base = results.size() - n;
          std::vector<ast::NodeId> args(results.begin() + static_cast<std::ptrdiff_t>(base),
                                        results.end());
          results.resize(base);
          results.push_back(arena.compound(functor_name(functor_of(p[0])), args));
        }
        break;
      }
      default:
        results.push_back(arena.atom("$corrupt"));
    }
  }
  return results.back();
}

std::string Machine::format(Cell t, const WriteOptions& opts) {
  ast::Arena arena;
  std::unordered_map<Cell*, uint32_t> names;
  ast::NodeId id = to_ast(t, arena, names);
  return term_to_string(arena, id, prog_->ops, opts);
}

// ---------------------------------------------------------------------------------------
// errors

void Machine::throw_term(Cell ball) { throw PrologThrow{ball}; }

Cell Machine::indicator(Functor f) {
  Cell args[2] = {make_atom(functor_name(f)), make_small(functor_arity(f))};
  return make_compound(functors::slash2, args);
}

namespace {
[[noreturn]] void raise(Machine& m, Cell formal) {
  Cell args[2] = {formal, m.new_var()};
  m.throw_term(m.make_compound(functors::error2, args));
}
}  // namespace

void Machine::instantiation_error() { raise(*this, make_atom(intern("instantiation_error"))); }

void Machine::type_error(const char* type, Cell culprit) {
  raise(*this, make_compound("type_error", {make_atom(intern(type)), culprit}));
}

void Machine::domain_error(const char* domain, Cell culprit) {
  raise(*this, make_compound("domain_error", {make_atom(intern(domain)), culprit}));
}

void Machine::existence_error(const char* kind, Cell culprit) {
  raise(*this, make_compound("existence_error", {make_atom(intern(kind)), culprit}));
}

void Machine::permission_error(const char* action, const char* type, Cell culprit) {
  raise(*this, make_compound("permission_error",
                             {make_atom(intern(action)), make_atom(intern(type)), culprit}));
}

void Machine::representation_error(const char* what) {
  raise(*this, make_compound("representation_error", {make_atom(intern(what))}));
}

void Machine::evaluation_error(const char* what) {
  raise(*this, make_compound("evaluation_error", {make_atom(intern(what))}));
}

void Machine::resource_error(const char* what) {
  raise(*this, make_compound("resource_error", {make_atom(intern(what))}));
}

void Machine::syntax_error(const std::string& what) {
  raise(*this, make_compound("syntax_error", {make_atom(intern(what))}));
}

}  // namespace onlooker::logic::engine
