// Term operations on the heap: construction, unification, standard order, copying to and
// from stored form, conversion to and from parse-time terms, and ISO error terms.
//
// Every walk over a term is iterative (explicit work stacks): terms such as million-element
// lists must not overflow the C++ stack.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_set>

#include "engine/machine.hpp"
#include "engine/work_stack.hpp"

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

// Cycle-safe walks. A FUN header's top bits are free (arities stay below 2^21), so a walker
// over one term marks the compounds it has entered there and clears every mark on every
// exit path. Walks over two terms (unify, compare, variant) run plainly for the first
// kPlainSteps compound pairs, which is all that ordinary terms need, and only then switch
// to a mode that remembers the pairs already taken: a rational tree or a heavily shared
// term then costs time linear in its distinct compounds instead of never ending.
constexpr Cell kGrey = Cell(1) << 63;   // entered, arguments being walked
constexpr Cell kBlack = Cell(1) << 62;  // walked completely
constexpr Cell kTarget = Cell(1) << 61; // a cycle comes back to it (to_ast)
constexpr Cell kMarks = kGrey | kBlack | kTarget;
constexpr size_t kPlainSteps = 1 << 12;

struct FunMarks {
  std::vector<Cell*> cells;
  void mark(Cell* p, Cell bits) {
    if (!(p[0] & kMarks)) cells.push_back(p);
    p[0] |= bits;
  }
  ~FunMarks() {
    for (Cell* p : cells) p[0] &= ~kMarks;
  }
};

// Heap compounds already copied by store (sharing-preserving mode): the header holds
// kGrey | offset of the copy; the original header is the copy's first cell.
// store_impl's marks: its records count against the memory cap (they grow with the term).
struct StoredVars {
  explicit StoredVars(MemoryBudget* b) : cells(b) {}
  BoundedStack<Cell*> cells;
  ~StoredVars() {
    for (Cell* p : cells) *p = make_ref(p);
  }
};

template <typename Cells>
struct StoredMarks {
  explicit StoredMarks(MemoryBudget* b) : cells(b) {}
  BoundedStack<Cell*> cells;
  const Cells* out = nullptr;
  ~StoredMarks() {
    for (Cell* p : cells) p[0] = (*out)[(p[0] & ~kGrey) >> 3];
  }
};

struct PtrPairHash {
  size_t operator()(const std::pair<Cell*, Cell*>& p) const {
    uint64_t a = reinterpret_cast<uintptr_t>(p.first), b = reinterpret_cast<uintptr_t>(p.second);
    return static_cast<size_t>((a * 0x9E3779B97F4A7C15ull) ^ (b + (b >> 17)));
  }
};
using PairSet = std::unordered_set<std::pair<Cell*, Cell*>, PtrPairHash>;

// Walks a term depth-first marking compounds grey while their arguments are walked and
// black after; calls on_back(p) for a compound reached again while grey (a cycle).
template <typename F>
void walk_cycles(Cell t, FunMarks& marks, F&& on_back) {
  t = deref(t);
  if (tag_of(t) != kStr) return;
  struct Entered {
    Cell* p;
    uint32_t i, n;
  };
  std::vector<Entered> stack;
  auto enter = [&](Cell* p) {
    Cell h = p[0];
    if (h & kBlack) return;
    if (h & kGrey) {
      on_back(p);
      return;
    }
    marks.mark(p, kGrey);
    stack.push_back({p, 1, arity_of(h & ~kMarks)});
  };
  enter(ptr_of(t));
  while (!stack.empty()) {
    Entered& e = stack.back();
    if (e.i > e.n) {
      e.p[0] = (e.p[0] & ~kGrey) | kBlack;
      stack.pop_back();
      continue;
    }
    Cell a = deref(e.p[e.i++]);
    if (tag_of(a) == kStr) enter(ptr_of(a));
  }
}
}  // namespace

// Depth-first, left to right; past kPlainSteps compounds each is entered once (marked).
// Variables found are marked too (bound to a VAR cell) until the walk ends.
void Machine::term_vars(Cell t, std::vector<Cell>& out, bool stop_at_first) {
  MarkedVars vars;
  FunMarks marks;
  std::vector<Cell> todo{t};
  size_t steps = 0;
  while (!todo.empty()) {
    Cell x = deref(todo.back());
    todo.pop_back();
    if (tag_of(x) == kRef) {
      out.push_back(x);
      if (stop_at_first) break;
      *ptr_of(x) = make_var(0);
      vars.cells.push_back(ptr_of(x));
    } else if (tag_of(x) == kStr) {
      Cell* p = ptr_of(x);
      if (++steps > kPlainSteps) {
        if (p[0] & kGrey) continue;
        marks.mark(p, kGrey);
      }
      for (uint32_t i = arity_of(p[0] & ~kMarks); i > 0; --i) todo.push_back(p[i]);
    }
  }
  charge(steps >> 10);
}

bool Machine::is_acyclic(Cell t) {
  Cell d = deref(t);
  if (tag_of(d) != kStr) return true;
  // A cycle runs through compound arguments: a compound whose arguments, and their
  // arguments, are not compounds has none (most facts: no allocation for the walk).
  auto flat = [](const Cell* p) {
    for (uint32_t i = arity_of(p[0]); i > 0; --i)
      if (tag_of(deref(p[i])) == kStr) return false;
    return true;
  };
  const Cell* p = ptr_of(d);
  bool shallow = true;
  for (uint32_t i = arity_of(p[0]); i > 0 && shallow; --i) {
    Cell a = deref(p[i]);
    if (tag_of(a) == kStr) shallow = flat(ptr_of(a));
  }
  if (shallow) return true;
  FunMarks marks;
  bool cyclic = false;
  walk_cycles(d, marks, [&](Cell*) { cyclic = true; });
  return !cyclic;
}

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
  // Fast paths: variables and atomic terms need no work stack. The binding is bind()'s, with
  // a full trail handed to a call that returns the answer (no stack frame here).
  a = deref(a);
  b = deref(b);
  if (a == b) return true;
  Cell* var;
  Cell value;
  if (tag_of(a) == kRef) {
    bool b_younger = tag_of(b) == kRef && ptr_of(b) > ptr_of(a);
    var = b_younger ? ptr_of(b) : ptr_of(a);
    value = b_younger ? a : b;
  } else if (tag_of(b) == kRef) {
    var = ptr_of(b);
    value = a;
  } else if (tag_of(a) != kStr || tag_of(b) != kStr) {
    if (tag_of(a) != tag_of(b)) return false;
    if (tag_of(a) == kFlt || tag_of(a) == kBig) return *ptr_of(a) == *ptr_of(b);
    return false;
  } else {
    return unify_args(ptr_of(a), ptr_of(b), false);
  }
  *var = value;
  if (var < hb_) {
    if (trail_.full()) [[unlikely]]
      return trail_grown(var);
    trail_.push_unchecked(var);
  }
  return true;
}

bool Machine::trail_grown(Cell* var) {
  grow_trail(var);
  trail_.push_unchecked(var);
  return true;
}

// Two compounds, argument by argument, with no work stack and no cycle bookkeeping: an
// argument pair of variables, bound chains or constants is settled here. A pair of compounds
// is handed to unify_work, which walks it with the cycle-safe machinery; that is one level
// of C++ calls, and this loop is bounded by the arity, so a cyclic term still ends.
bool Machine::unify_args(Cell* px, Cell* py, bool occurs_check) {
  if (px == py) return true;
  if (px[0] != py[0]) return false;
  uint32_t n = arity_of(px[0]);
  for (uint32_t i = 1; i <= n; ++i) {
    Cell u = px[i], v = py[i];
    if (u == v) continue;
    u = deref(u);
    v = deref(v);
    if (u == v) continue;
    Tag tu = tag_of(u), tv = tag_of(v);
    if (tu == kRef) {
      if (tv == kRef) {
        if (ptr_of(v) > ptr_of(u))
          bind(ptr_of(v), u);  // younger points to older
        else
          bind(ptr_of(u), v);
        continue;
      }
      // A constant contains no variable; a compound may (the occurs check's walk).
      if (tv == kStr && occurs_check) {
        if (!unify_work(u, v, true)) return false;
      } else {
        bind(ptr_of(u), v);
      }
      continue;
    }
    if (tv == kRef) {
      if (tu == kStr && occurs_check) {
        if (!unify_work(u, v, true)) return false;
      } else {
        bind(ptr_of(v), u);
      }
      continue;
    }
    if (tu != tv) return false;
    if (tu == kStr) {
      if (i == n) return unify_work(u, v, occurs_check);  // a list's tail: no return here
      if (!unify_work(u, v, occurs_check)) return false;
      continue;
    }
    if (tu == kAtm || tu == kInt || *ptr_of(u) != *ptr_of(v)) return false;
  }
  return true;
}

bool Machine::unify_head_pair(Cell a, Cell b) {
  // unify() with the occurs check where the flag asks for it (=/2's path under the flag).
  return occurs_checking() ? unify_checked(a, b, occurs_mode_) : unify(a, b);
}

bool Machine::unify_checked(Cell a, Cell b, OccursCheck oc) {
  if (oc == OccursCheck::False) return unify_work(a, b, false);
  occurs_refused_ = {};
  a = deref(a);
  b = deref(b);
  bool ok = tag_of(a) == kStr && tag_of(b) == kStr ? unify_args(ptr_of(a), ptr_of(b), true)
                                                   : unify_work(a, b, true);
  if (ok) return true;
  if (occurs_refused_.first && oc == OccursCheck::Error)
    occurs_check_error(occurs_refused_.first, occurs_refused_.second);
  return false;
}

// The general case. Plain for the first kPlainSteps compound pairs; then a compound's
// header is forwarded to the compound it is being unified with (and put back at the end),
// so meeting the pair again — a rational tree, or a shared subterm — costs nothing.
bool Machine::unify_work(Cell a, Cell b, bool occurs_check) {
  // One pair at a time: a compound's first arguments are unified next without going through
  // the work stack, the others wait there (identical cells are not pushed).
  size_t base = work_.size();
  size_t steps = 0;
  std::vector<std::pair<Cell*, Cell>> linked;
  bool ok = true;
  for (;;) {
    Cell x = deref(a), y = deref(b);
    if (x != y) {
      Tag tx = tag_of(x), ty = tag_of(y);
      if (tx == kRef) {
        if (ty == kRef) {
          if (ptr_of(y) > ptr_of(x)) bind(ptr_of(y), x);  // younger points to older
          else bind(ptr_of(x), y);
        } else if (occurs_check && occurs_in(ptr_of(x), y)) {
          ok = false;
          occurs_refused_ = {x, y};
          break;
        } else {
          bind(ptr_of(x), y);
        }
      } else if (ty == kRef) {
        if (occurs_check && occurs_in(ptr_of(y), x)) {
          ok = false;
          occurs_refused_ = {y, x};
          break;
        }
        bind(ptr_of(y), x);
      } else if (tx != ty) {
        ok = false;
        break;
      } else if (tx == kStr) {
        Cell* px = ptr_of(x);
        Cell* py = ptr_of(y);
        bool same = false;
        if (++steps > kPlainSteps) {
          while (tag_of(px[0]) == kRef) px = ptr_of(px[0]);
          while (tag_of(py[0]) == kRef) py = ptr_of(py[0]);
          if (px == py) {
            same = true;
          } else if (px[0] != py[0]) {
            ok = false;
            break;
          } else {
            linked.emplace_back(px, px[0]);
            px[0] = make_ref(py);
          }
        } else if (px[0] != py[0]) {
          ok = false;
          break;
        }
        if (!same) {
          uint32_t n = arity_of(py[0]);
          bool clash = false;
          for (uint32_t i = n; i > 1; --i) {
            if (px[i] == py[i]) continue;
            if (!occurs_check) {
              // Arguments that are variables or atoms are unified here; only compound
              // (and boxed number) pairs wait on the work stack.
              Cell u = deref(px[i]), v = deref(py[i]);
              if (u == v) continue;
              Tag tu = tag_of(u), tv = tag_of(v);
              if (tu == kRef) {
                if (tv == kRef && ptr_of(v) > ptr_of(u)) bind(ptr_of(v), u);
                else bind(ptr_of(u), v);
                continue;
              }
              if (tv == kRef) {
                bind(ptr_of(v), u);
                continue;
              }
              if ((tu == kAtm || tu == kInt) && (tv == kAtm || tv == kInt)) {
                clash = true;  // two different constants
                break;
              }
            }
            work_.emplace_back(px[i], py[i]);
          }
          if (clash) {
            ok = false;
            break;
          }
          a = px[1];
          b = py[1];
          continue;
        }
      } else if (!((tx == kFlt || tx == kBig) && *ptr_of(x) == *ptr_of(y))) {
        ok = false;
        break;
      }
    }
    if (work_.size() == base) break;
    a = work_.back().first;
    b = work_.back().second;
    work_.pop_back();
  }
  for (size_t i = linked.size(); i > 0; --i) linked[i - 1].first[0] = linked[i - 1].second;
  if (!ok) work_.resize(base);
  inferences_ += steps >> 10;  // big unifications count as work
  return ok;
}

bool Machine::head_bind_checked(Cell* var, Cell t) {
  t = deref(t);
  if (tag_of(t) == kRef) {
    // Two variables: no cycle (and the younger is bound, as unify() does).
    if (ptr_of(t) == var) return true;
    if (ptr_of(t) > var)
      bind(ptr_of(t), make_ref(var));
    else
      bind(var, t);
    return true;
  }
  if (occurs_in(var, t)) {
    if (occurs_mode_ == OccursCheck::Error) occurs_check_error(make_ref(var), t);
    return false;
  }
  bind(var, t);
  return true;
}

bool Machine::unify_probe(Cell a, Cell b) {
  Cell* saved_hb = hb_;
  hb_ = h_;  // trail every binding so that all can be undone
  size_t mark = trail_.size();
  bool ok = unify(a, b);
  undo_bindings_to(mark);
  hb_ = saved_hb;
  return ok;
}

bool Machine::unify_pairs_flagged(const Cell* a, const Cell* b, size_t n, bool keep) {
  struct Restore {
    Cell*& hb;
    Cell* saved;
    ~Restore() { hb = saved; }
  } restore{hb_, hb_};
  hb_ = h_;  // trail every binding so that all can be undone
  size_t mark = trail_.size();
  bool ok = true;
  for (size_t i = 0; ok && i < n; ++i) ok = unify_flagged(a[i], b[i]);
  if (!ok || !keep) undo_bindings_to(mark);
  return ok;
}

bool Machine::occurs_in(Cell* var, Cell term) {
  // Past kPlainSteps compounds, each is walked once (cyclic and shared terms). A header
  // forwarded by a unification in progress leads to the real one; the arguments are the
  // compound's own.
  std::vector<Cell> todo{term};
  std::unordered_set<Cell*> seen;
  size_t steps = 0;
  while (!todo.empty()) {
    Cell t = deref(todo.back());
    todo.pop_back();
    if (tag_of(t) == kRef) {
      if (ptr_of(t) == var) return true;
    } else if (tag_of(t) == kStr) {
      Cell* p = ptr_of(t);
      if (++steps > kPlainSteps && !seen.insert(p).second) continue;
      Cell h = p[0];
      while (tag_of(h) == kRef) h = *ptr_of(h);
      for (uint32_t i = arity_of(h); i > 0; --i) todo.push_back(p[i]);
    }
  }
  return false;
}

bool Machine::unify_occurs_check(Cell a, Cell b) { return unify_work(a, b, true); }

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

// Two dereferenced terms that are not both compounds: their order, or 0 when they are equal.
int Machine::compare_simple(Cell x, Cell y) const {
  int cx = order_class(x), cy = order_class(y);
  if (cx != cy) return cx < cy ? -1 : 1;
  switch (cx) {
    case 0:
      return x == y ? 0 : ptr_of(x) < ptr_of(y) ? -1 : 1;
    case 1: {
      bool fx = tag_of(x) == kFlt, fy = tag_of(y) == kFlt;
      if (!fx && !fy) {
        int64_t i = 0, j = 0;
        get_integer(x, i);
        get_integer(y, j);
        return i == j ? 0 : i < j ? -1 : 1;
      }
      auto as_double = [&](Cell c, bool is_float) {
        if (is_float) return float_value(c);
        int64_t v = 0;
        get_integer(c, v);
        return static_cast<double>(v);
      };
      double dx = as_double(x, fx), dy = as_double(y, fy);
      if (dx < dy) return -1;
      if (dx > dy) return 1;
      if (fx != fy) return fx ? -1 : 1;  // equal value: Float before Int
      if (fx && fy) {
        // NaN or -0.0 vs 0.0: order by bits for a total order
        Cell rx = *ptr_of(x), ry = *ptr_of(y);
        if (rx != ry) return rx < ry ? -1 : 1;
      }
      return 0;
    }
    case 3:
      return compare_atoms(atom_of(x), atom_of(y));
    default:
      return 0;  // not reached: two compounds go to compare()
  }
}

int Machine::compare(Cell a, Cell b) {
  a = deref(a);
  b = deref(b);
  if (a == b) return 0;
  if (tag_of(a) != kStr || tag_of(b) != kStr) return compare_simple(a, b);
  // Two compounds: the pairs wait on the machine's work stack above `base` (no allocation
  // for ordinary terms). Past kPlainSteps compound pairs, a compound's header is forwarded
  // to the one it is compared with, as in unify: meeting it again compares that one
  // instead. For finite terms this is exact (a compound met again was found equal to its
  // partner, or the walk would have stopped); rational trees compare in finite time.
  size_t base = work_.size();
  work_.emplace_back(a, b);
  size_t steps = 0;
  struct Linked {
    Machine& m;
    size_t base;
    size_t& steps;
    std::vector<std::pair<Cell*, Cell>> cells;
    ~Linked() {
      for (size_t i = cells.size(); i > 0; --i) cells[i - 1].first[0] = cells[i - 1].second;
      m.work_.resize(base);
      m.charge(steps >> 10);
    }
  } linked{*this, base, steps, {}};
  while (work_.size() > base) {
    auto [x, y] = work_.back();
    work_.pop_back();
    x = deref(x);
    y = deref(y);
    if (x == y) continue;
    if (tag_of(x) != kStr || tag_of(y) != kStr) {
      if (int c = compare_simple(x, y)) return c;
      continue;
    }
    Cell* px = ptr_of(x);
    Cell* py = ptr_of(y);
    if (!linked.cells.empty()) {
      while (tag_of(px[0]) == kRef) px = ptr_of(px[0]);
      while (tag_of(py[0]) == kRef) py = ptr_of(py[0]);
      if (px == py) continue;
    }
    uint32_t nx = arity_of(px[0]), ny = arity_of(py[0]);
    if (nx != ny) return nx < ny ? -1 : 1;
    if (px[0] != py[0]) {
      int c = compare_atoms(functor_name(functor_of(px[0])), functor_name(functor_of(py[0])));
      if (c) return c;
    }
    if (++steps > kPlainSteps) {
      linked.cells.emplace_back(px, px[0]);
      px[0] = make_ref(py);
    }
    for (uint32_t i = nx; i > 0; --i) work_.emplace_back(px[i], py[i]);
  }
  return 0;
}

bool Machine::variant(Cell a, Cell b) {
  std::unordered_map<Cell*, Cell*> ab, ba;
  std::vector<std::pair<Cell, Cell>> todo{{a, b}};
  PairSet seen;  // as in compare: pairs met again past kPlainSteps are not walked again
  size_t steps = 0;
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
      if (++steps > kPlainSteps && !seen.emplace(px, py).second) continue;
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

Cell Machine::store_append(Cell term, std::vector<Cell>& cells, uint32_t& nvars, bool* shared) {
  return store_impl(term, cells, nvars, shared, nullptr);
}

Cell Machine::store_append(Cell term, BoundedStack<Cell>& cells, uint32_t& nvars, bool* shared) {
  return store_impl(term, cells, nvars, shared, nullptr);
}

// Two modes. With `shared`, every heap compound is copied once: a compound met again (a
// shared subterm or a cycle) becomes a reference to its copy and *shared is set, so cyclic
// terms are copied with their cycles (copy_term, findall, throw, global variables). Without
// it (clauses), a cyclic term raises representation_error(cyclic_term), as SWI-Prolog does;
// shared subterms are copied out in full, within the heap's size.
template <typename Cells>
Cell Machine::store_impl(Cell term, Cells& cells, uint32_t& nvars, bool* shared,
                         std::vector<Cell*>* vars) {
  // (Each mark is recorded before it is made: a record refused by the cap leaves no mark.)
  MemoryBudget* budget = untracked_store_ ? nullptr : &budget_;
  StoredVars marked(budget);
  StoredMarks<Cells> copied(budget);
  copied.out = &cells;
  size_t root = cells.size();
  if (cells.empty()) cells.reserve(8);  // a small term (most facts) without regrowing from one cell
  cells.push_back(0);
  // The storage is kept from one call to the next (a clause or an answer stored per call
  // of assertz or findall).
  ReusedStack<std::pair<size_t, Cell>> reused;
  auto& stack = *reused;
  stack.emplace_back(root, term);
  size_t compounds = 0;
  size_t cap = static_cast<size_t>(heap_end_ - heap_base_);
  while (!stack.empty()) {
    auto [idx, t] = stack.back();
    stack.pop_back();
    t = deref(t);
    switch (tag_of(t)) {
      case kRef: {
        Cell* p = ptr_of(t);
        Cell v = make_var(nvars++);
        marked.cells.push_back(p);
        *p = v;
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
        Cell h = p[0];
        if (h & kGrey) {  // copied already (sharing-preserving mode)
          cells[idx] = make_offset(kStr, (h & ~kGrey) >> 3);
          *shared = true;
          break;
        }
        if (!shared && (++compounds & 4095) == 0) {
          // Only here can the copy outgrow the heap (shared subterms copied out in full);
          // with `shared` it is linear in the heap term, and never raises (handle_throw).
          if (compounds == 4096 && !is_acyclic(term)) representation_error("cyclic_term");
          if (cells.size() > cap) resource_error("memory");
          charge(4);
        }
        uint32_t n = arity_of(h);
        size_t off = cells.size();
        cells.resize(off + 1 + n);
        cells[off] = h;
        cells[idx] = make_offset(kStr, off);
        if (shared) {
          copied.cells.push_back(p);
          p[0] = kGrey | (static_cast<Cell>(off) << 3) | kFun;
        }
        for (uint32_t i = n; i > 0; --i) stack.emplace_back(off + i, p[i]);
        break;
      }
      default:
        cells[idx] = t;
    }
  }
  if (vars) vars->assign(marked.cells.begin(), marked.cells.end());
  if (shared) charge((cells.size() - root) >> 10);
  return cells[root];
}

void Machine::store(Cell term, StoredTerm& out, std::vector<Cell*>* vars) {
  out.cells.clear();
  out.nvars = 0;
  out.shared = false;
  out.root = store_impl(term, out.cells, out.nvars, &out.shared, vars);
}

Cell Machine::load_shared(const Cell* base, Cell s, Cell* env) {
  std::unordered_map<uint64_t, Cell> made;  // stored compound offset -> its heap copy
  Cell result = 0;
  std::vector<std::pair<Cell*, Cell>> todo{{&result, s}};
  while (!todo.empty()) {
    auto [dest, t] = todo.back();
    todo.pop_back();
    switch (tag_of(t)) {
      case kVar: *dest = env[payload(t)]; break;
      case kFlt: case kBig: {
        Cell* p = alloc(1);
        *p = base[payload(t)];
        *dest = reinterpret_cast<Cell>(p) | tag_of(t);
        break;
      }
      case kStr: {
        auto it = made.find(payload(t));
        if (it != made.end()) {
          *dest = it->second;
          break;
        }
        const Cell* sp = base + payload(t);
        uint32_t n = arity_of(sp[0]);
        Cell* p = alloc(n + 1);
        p[0] = sp[0];
        for (uint32_t i = 1; i <= n; ++i) p[i] = kNil;
        *dest = make_str(p);
        made.emplace(payload(t), *dest);
        for (uint32_t i = n; i > 0; --i) todo.emplace_back(p + i, sp[i]);
        break;
      }
      default: *dest = t;
    }
  }
  return result;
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
  if (t.shared) return load_shared(t.cells.data(), t.root, env);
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

// A cyclic term comes out as SWI-Prolog writes it: @(Term, [_S1 = Def, ...]), where each
// _Sk stands for a compound that a cycle returns to. The conversion is bounded by the heap
// in use, so a small term with much sharing cannot unfold without end: past the bound,
// subterms come out as '...'.
ast::NodeId Machine::to_ast(Cell root, ast::Arena& arena,
                            std::unordered_map<Cell*, uint32_t>& names) {
  std::vector<Cell*> targets;
  {
    FunMarks marks;
    walk_cycles(root, marks, [&](Cell* p) {
      if (!(p[0] & kTarget)) {
        p[0] |= kTarget;
        targets.push_back(p);
      }
    });
  }
  size_t budget = static_cast<size_t>(h_ - heap_base_) + (size_t(1) << 16);
  if (targets.empty()) return to_ast_cut(root, arena, names, nullptr, budget);
  std::unordered_map<Cell*, ast::NodeId> cut;
  for (size_t k = 0; k < targets.size(); ++k)
    cut.emplace(targets[k], arena.new_var("_S" + std::to_string(k + 1)));
  ast::NodeId body = to_ast_cut(root, arena, names, &cut, budget);
  std::vector<ast::NodeId> defs;
  for (Cell* p : targets) {
    uint32_t n = arity_of(p[0]);
    std::vector<ast::NodeId> args;
    for (uint32_t i = 1; i <= n; ++i) args.push_back(to_ast_cut(p[i], arena, names, &cut, budget));
    ast::NodeId def = arena.compound(functor_name(functor_of(p[0])), args);
    ast::NodeId eq[2] = {arena.var(arena.node(cut[p]).var), def};
    defs.push_back(arena.compound(atoms::eq, eq));
  }
  ast::NodeId list = arena.atom(atoms::nil);
  for (size_t k = defs.size(); k > 0; --k) {
    ast::NodeId cell[2] = {defs[k - 1], list};
    list = arena.compound(atoms::dot, cell);
  }
  ast::NodeId at[2] = {body, list};
  return arena.compound(intern("@"), at);
}

ast::NodeId Machine::to_ast_cut(Cell root, ast::Arena& arena,
                                std::unordered_map<Cell*, uint32_t>& names,
                                const std::unordered_map<Cell*, ast::NodeId>* cut,
                                size_t& budget) {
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
          if (cut) {
            auto c = cut->find(p);
            if (c != cut->end()) {
              results.push_back(arena.var(arena.node(c->second).var));
              break;
            }
          }
          if (budget <= n) {
            results.push_back(arena.atom(intern("...")));
            break;
          }
          budget -= n + 1;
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

void Machine::occurs_check_error(Cell var, Cell term) {
  raise(*this, make_compound("occurs_check", {var, term}));
}

void Machine::syntax_error(const std::string& what) {
  raise(*this, make_compound("syntax_error", {make_atom(intern(what))}));
}

}  // namespace onlooker::logic::engine
