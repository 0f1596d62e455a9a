// The solver: SLD resolution as one loop over continuation frames and choicepoints.
//
// Control constructs (',', ';', '->', '*->', '\+', call/N, catch/3, findall/3, !) are
// handled here; everything else is a user predicate (clauses, with first-argument or
// first-bound-argument indexing) or a builtin from the table.
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <unordered_set>

#include "engine/machine.hpp"
#include "engine/work_stack.hpp"

namespace onlooker::logic::engine {

namespace {
constexpr size_t kDefaultReserveCells = size_t(1) << 30;  // 8 GiB of address space
constexpr size_t kErrorMargin = 1 << 16;                  // cells kept back to build errors
constexpr uint64_t kCheckEvery = 1 << 12;
constexpr size_t kDefaultCapCells = size_t(1) << 27;  // 1 GiB: the memory limit by default
}  // namespace

Machine::Machine(ProgramImpl* prog) : prog_(prog) {
  size_t cells = kDefaultReserveCells;
  void* mem = MAP_FAILED;
  while (cells >= (size_t(1) << 22)) {
    mem = mmap(nullptr, cells * sizeof(Cell), PROT_READ | PROT_WRITE,
               MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
    if (mem != MAP_FAILED) break;
    cells /= 2;
  }
  if (mem == MAP_FAILED) throw std::bad_alloc();
  heap_base_ = static_cast<Cell*>(mem);
  reserved_cells_ = cells;
  heap_reserve_end_ = heap_base_ + cells;
  default_heap_cap = std::min(kDefaultCapCells, cells / 2);
  cap_end_ = heap_end_ = heap_base_ + default_heap_cap;
  h_ = hb_ = heap_dirty_end_ = heap_base_;
  gc_next_ = heap_reserve_end_;
  frames_.reserve(1024);
  cps_.reserve(256);
  trail_.reserve(1024);
  frames_.push_back(Frame{});  // index 0 is never a live frame
  // Standard streams: 0 user_input, 1 user_output, 2 user_error.
  auto in = std::make_unique<Stream>();
  in->alias = "user_input";
  in->input = true;
  in->is_std = true;
  streams.push_back(std::move(in));
  auto out = std::make_unique<Stream>();
  out->alias = "user_output";
  out->is_std = true;
  streams.push_back(std::move(out));
  auto err = std::make_unique<Stream>();
  err->alias = "user_error";
  err->is_std = true;
  streams.push_back(std::move(err));
}

Machine::~Machine() {
  budget_.m = nullptr;  // the stacks are freed after this: nothing to update then
  munmap(heap_base_, reserved_cells_ * sizeof(Cell));
}

bool Machine::heap_room(size_t n) {
  if (static_cast<size_t>(heap_end_ - h_) >= n) return true;
  // The stacks may hold capacity beyond their sizes (left by backtracking): give it back.
  trim_stacks(true);
  return static_cast<size_t>(heap_end_ - h_) >= n;
}

void Machine::grow_trail(Cell* var) {
  try {
    trail_.reserve(trail_.size() + 1);
  } catch (...) {
    *var = make_ref(var);  // the binding would not be undone on backtracking
    throw;
  }
}

void Machine::heap_overflow(size_t) {
  // (No retry after trimming the stacks here: alloc() stays a check and a raise, which keeps
  // its callers' fast paths tight. The stacks are trimmed where slack can appear instead:
  // when a catch/3 catches, and at the periodic limit check when room runs short.)
  // Give back the margin so the error term itself can be built; restore() takes it away
  // again when the run ends.
  if (heap_end_ < heap_reserve_end_) {
    heap_end_ = std::min(heap_reserve_end_, heap_end_ + kErrorMargin);
    heap_dirty_end_ = std::max(heap_dirty_end_, heap_end_);
    resource_error("memory");
  }
  throw std::bad_alloc();
}

// ---------------------------------------------------------------------------------------
// frames and choicepoints

uint32_t Machine::push_frame(Cell goal, Cell* env, const Clause* clause, uint32_t next,
                             uint32_t cut_b, uint32_t depth, FrameKind kind, uint32_t aux) {
  frames_.push_back(Frame{goal, env, clause, next, cut_b, depth, aux, kind});
  return static_cast<uint32_t>(frames_.size() - 1);
}

void Machine::push_cp(CpKind kind, uint32_t cont) {
  ChoicePoint& cp = cps_.emplace_back(ChoicePoint::Bare{});
  cp.kind = kind;
  cp.h = h_;
  cp.trail_top = static_cast<uint32_t>(trail_.size());
  cp.frames_top = static_cast<uint32_t>(frames_.size());
  cp.args_base = static_cast<uint32_t>(args_stack_.size());
  cp.cont = cont;
  hb_ = h_;
}

void Machine::restore(const ChoicePoint& cp) {
  for (size_t i = trail_.size(); i > cp.trail_top; --i) undo_entry(trail_[i - 1]);
  trail_.resize(cp.trail_top);
  h_ = cp.h;
  frames_.resize(cp.frames_top);
}

void Machine::drop_trail(size_t mark) {
  for (size_t i = trail_.size(); i > mark; --i)
    if (reinterpret_cast<uintptr_t>(trail_[i - 1]) & 1) undo_entry(trail_[i - 1]);
  trail_.resize(mark);
}

void Machine::cut_to(uint32_t height) {
  if (cps_.size() <= height) return;
  uint32_t args_base = cps_[height].args_base;
  while (cps_.size() > height) {
    ChoicePoint& cp = cps_.back();
    if (cp.kind == CpKind::Findall) collectors_.pop_back();
    cps_.pop_back();
  }
  args_stack_.resize(args_base);
  hb_ = cps_.empty() ? heap_base_ : cps_.back().h;
}

// ---------------------------------------------------------------------------------------
// limits

void Machine::check_limits() {
  const Limits2& l = runs_.back().limits;
  next_check_ = inferences_ + kCheckEvery;
  if (l.max_inferences) {
    if (inferences_ - runs_.back().start_inferences > l.max_inferences) resource_error("inferences");
    next_check_ = std::min(next_check_, runs_.back().start_inferences + l.max_inferences + 1);
  }
  if (l.has_deadline && std::chrono::steady_clock::now() > l.deadline) resource_error("time");
  note_peak();
  // Room running short (under a quarter of the cap): give back what the stacks hold beyond
  // their sizes (left by backtracking) before the heap or a stack is refused.
  if (static_cast<size_t>(heap_end_ - h_) < static_cast<size_t>(cap_end_ - heap_base_) / 4)
    trim_stacks(false);
  if (memory_used() > static_cast<size_t>(cap_end_ - heap_base_)) resource_error("memory");
}

size_t Machine::memory_used() const {
  return static_cast<size_t>(h_ - heap_base_) + budget_.reserved / sizeof(Cell);
}

size_t Machine::stack_room() const {
  size_t cap = static_cast<size_t>(cap_end_ - heap_base_) * sizeof(Cell);
  size_t used = static_cast<size_t>(h_ - heap_base_) * sizeof(Cell) + budget_.reserved;
  return used < cap ? cap - used : 0;
}

namespace {
constexpr size_t kReleaseSlack = size_t(1) << 20;  // bytes of heap pages left resident, at most
}  // namespace

void Machine::update_heap_end() {
  size_t cap = static_cast<size_t>(cap_end_ - heap_base_);
  size_t stacks = budget_.reserved / sizeof(Cell);
  Cell* end = std::max(h_, heap_base_ + (stacks < cap ? cap - stacks : 0));
  // The heap may have touched every page below the highest end it had: once the stacks
  // take those pages' place (past a slack), give them back.
  if (end >= heap_dirty_end_) {
    heap_dirty_end_ = end;
  } else if (static_cast<size_t>(heap_dirty_end_ - end) * sizeof(Cell) > kReleaseSlack) {
    Cell* keep = heap_dirty_end_;
    heap_dirty_end_ = end;
    auto page = static_cast<uintptr_t>(sysconf(_SC_PAGESIZE));
    uintptr_t from = (reinterpret_cast<uintptr_t>(end) + page - 1) & ~(page - 1);
    uintptr_t to = (reinterpret_cast<uintptr_t>(keep) + page - 1) & ~(page - 1);
    if (to > from) madvise(reinterpret_cast<void*>(from), to - from, MADV_DONTNEED);
  }
  heap_end_ = end;
}

void Machine::trim_stacks(bool all) {
  frames_.shrink(all);
  cps_.shrink(all);
  trail_.shrink(all);
  args_stack_.shrink(all);
  for (Collector& c : collectors_) {
    c.cells.shrink(all);
    c.roots.shrink(all);
  }
}

void Machine::stack_refused() {
  // As heap_overflow: the margin lets the error term be built.
  heap_end_ = std::min(heap_reserve_end_, std::max(heap_end_, h_) + kErrorMargin);
  heap_dirty_end_ = std::max(heap_dirty_end_, heap_end_);
  resource_error("memory");
}

// ---------------------------------------------------------------------------------------
// running

void Machine::start(Cell goal, const Limits& limits) {
  Run r;
  r.limits.max_inferences = limits.inferences;
  r.limits.max_depth = limits.depth;
  if (limits.seconds > 0) {
    r.limits.has_deadline = true;
    r.limits.deadline = std::chrono::steady_clock::now() +
                        std::chrono::microseconds(static_cast<int64_t>(limits.seconds * 1e6));
  }
  uint64_t cap = limits.heap_cells ? limits.heap_cells : default_heap_cap;
  cap = std::min<uint64_t>(cap, reserved_cells_ - kErrorMargin);
  cap_end_ = heap_base_ + cap;
  update_heap_end();
  r.start_inferences = inferences_;
  next_check_ = inferences_ + 1;
  if (runs_.empty()) {
    schedule_gc(0, 0);
    last_user_ = nullptr;
    last_owner_ = nullptr;
    refresh_occurs_mode();  // a nested run keeps the outer run's (set_prolog_flag/2 updates it)
  }
  push_cp(CpKind::Barrier, 0);
  r.barrier = static_cast<uint32_t>(cps_.size() - 1);
  r.done_frame = push_frame(0, nullptr, nullptr, 0, 0, 0, FrameKind::Done);
  cont_ = push_frame(goal, nullptr, nullptr, r.done_frame, static_cast<uint32_t>(cps_.size()), 0);
  r.limits.heap_limit = cap_end_;
  runs_.push_back(r);
  set_depth_cap();
  solved_ = false;
}

Outcome Machine::resume() {
  if (solved_) {
    solved_ = false;
    try {
      if (!backtrack()) return Outcome::Failure;
    } catch (PrologThrow& t) {
      if (!handle_throw(t.ball)) return Outcome::Error;
    }
  }
  Outcome o = solve();
  solved_ = o == Outcome::Success;
  note_peak();
  return o;
}

void Machine::stop() {
  if (runs_.empty()) return;
  Run r = runs_.back();
  cut_to(r.barrier + 1);
  ChoicePoint barrier = cps_[r.barrier];
  restore(barrier);
  cps_.pop_back();
  args_stack_.resize(barrier.args_base);
  hb_ = cps_.empty() ? heap_base_ : cps_.back().h;
  runs_.pop_back();
  set_depth_cap();
  solved_ = false;
  if (runs_.empty()) {
    cap_end_ = heap_base_ + default_heap_cap;
    update_heap_end();
  }
}

Outcome Machine::run_nested(Cell goal, const Limits& limits) {
  uint32_t saved_cont = cont_;
  bool saved_solved = solved_;
  Cell saved_areg[8];
  std::memcpy(saved_areg, areg_, sizeof(saved_areg));
  Cell* saved_end = cap_end_;
  uint64_t saved_check = next_check_;
  start(goal, limits);
  cap_end_ = saved_end;  // a nested run keeps the outer cap
  update_heap_end();
  runs_.back().limits.heap_limit = cap_end_;
  Outcome o = solve();
  Run r = runs_.back();
  if (o == Outcome::Success) {
    // Keep the bindings: drop the run's choicepoints and its barrier without undoing.
    cut_to(r.barrier);
    frames_.resize(r.done_frame);
    runs_.pop_back();
    set_depth_cap();
  } else {
    stop();
    cap_end_ = saved_end;
    update_heap_end();
  }
  cont_ = saved_cont;
  solved_ = saved_solved;
  std::memcpy(areg_, saved_areg, sizeof(saved_areg));
  next_check_ = saved_check;
  return o;
}

Outcome Machine::solve() {
  for (;;) {
    try {
      for (;;) {
        if (has_pending_) {
          // The first goal of the clause just entered (resolve_clause): a safe point too.
          if (h_ >= gc_next_) maybe_collect();
          has_pending_ = false;
          const Frame& p = pending_;
          if (!call_goal(p.goal, p.env, p.clause, p.next, p.cut_b, p.depth, p.aux)) {
            if (!backtrack()) return Outcome::Failure;
          }
          continue;
        }
        const Frame& fr = frames_[cont_];
        switch (fr.kind) {
          case FrameKind::Done:
            return Outcome::Success;
          case FrameKind::Goal: {
            // A safe point: no C++ local holds a heap cell. (Collection updates the
            // frames in place; `fr` stays valid.)
            if (h_ >= gc_next_) maybe_collect();
            Cell goal = fr.goal;
            Cell* env = fr.env;
            const Clause* owner = fr.clause;
            uint32_t next = fr.next, cut_b = fr.cut_b, depth = fr.depth, gi = fr.aux;
            // Last-call: a frame on top that no choicepoint can come back to is dead now.
            if (cont_ + 1 == frames_.size() && cont_ >= cps_.back().frames_top) frames_.pop_back();
            if (!call_goal(goal, env, owner, next, cut_b, depth, gi)) {
              if (!backtrack()) return Outcome::Failure;
            }
            break;
          }
          case FrameKind::IteThen: {
            uint32_t next = fr.next;
            cut_to(fr.aux);
            cont_ = next;
            break;
          }
          case FrameKind::SoftThen: {
            uint32_t next = fr.next;
            if (fr.aux < cps_.size() && cps_[fr.aux].kind == CpKind::Alt)
              cps_[fr.aux].kind = CpKind::Disabled;
            cont_ = next;
            break;
          }
          case FrameKind::NotFail:
            cut_to(fr.aux);
            if (!backtrack()) return Outcome::Failure;
            break;
          case FrameKind::CatchExit: {
            uint32_t next = fr.next, aux = fr.aux;
            if (cps_.size() == aux + 1) {
              cut_to(aux);  // the catch goal left no choicepoints: the catch is over
            } else {
              Cell* flag = cps_[aux].flag;
              bind(flag, kTrue);
            }
            cont_ = next;
            break;
          }
          case FrameKind::FindallCollect: {
            uint32_t aux = fr.aux;
            Cell t = fr.goal;
            Collector& col = collectors_[aux];
            uint32_t nv = 0;
            bool shared = false;
            // The collected solutions count against the memory limit (their stacks'
            // capacity), and so does the room the result list will take on the heap while
            // they are still held: their cells and a list cell (3 cells) each.
            Cell root = store_append(t, col.cells, nv, &shared);
            if (!heap_room(col.cells.size() + 3 * (col.roots.size() / 2 + 1)))
              resource_error("memory");
            // Each solution numbers its variables from 0; remember where its cells start.
            col.roots.push_back(root);
            col.roots.push_back(nv | (shared ? Cell(1) << 32 : 0));
            if (!backtrack()) return Outcome::Failure;
            break;
          }
          case FrameKind::PopBarrier:
            cont_ = fr.next;
            break;
        }
      }
    } catch (PrologThrow& t) {
      if (!handle_throw(t.ball)) return Outcome::Error;
    }
  }
}

bool Machine::backtrack() {
  for (;;) {
    ChoicePoint& cp = cps_.back();
    switch (cp.kind) {
      case CpKind::Barrier:
        restore(cp);
        return false;
      case CpKind::Disabled:
      case CpKind::Catch:
        restore(cp);
        cut_to(static_cast<uint32_t>(cps_.size() - 1));
        continue;
      case CpKind::Alt: {
        restore(cp);
        ChoicePoint c = cp;
        cut_to(static_cast<uint32_t>(cps_.size() - 1));
        cont_ = push_frame(c.goal, c.env, c.clause, c.cont, c.cut_b, c.depth);
        return true;
      }
      case CpKind::Clauses: {
        restore(cp);
        if (try_clauses(&cp, cp.cur.pred, Functor{}, nullptr, cp.arity, cp.cont, cp.depth)) return true;
        continue;
      }
      case CpKind::Redo: {
        restore(cp);
        // A retried builtin is an inference: limits must stop `length(L, N), fail`.
        if (++inferences_ >= next_check_) check_limits();
        uint64_t state = cp.state;
        const BuiltinDef* b = cp.builtin;
        uint32_t cont = cp.cont;
        int r = b->nondet(*this, args_stack_.data() + cps_.back().args_base, state);
        if (r == kFail) {
          ChoicePoint& top = cps_.back();
          restore(top);
          cut_to(static_cast<uint32_t>(cps_.size() - 1));
          continue;
        }
        if (r == kLast) {
          cut_to(static_cast<uint32_t>(cps_.size() - 1));
        } else {
          cps_.back().state = state;
        }
        cont_ = cont;
        return true;
      }
      case CpKind::Findall: {
        restore(cp);
        ChoicePoint c = cp;
        Collector col = std::move(collectors_.back());
        cut_to(static_cast<uint32_t>(cps_.size() - 1));  // pops the collector too
        // The list cells first, then each solution's copy (the room was checked as they
        // were collected).
        size_t n = col.roots.size() / 2;
        Cell list = kNil;
        if (n) {
          Cell* lp = alloc(3 * n);
          list = make_str(lp);
          for (size_t i = 0; i < n; ++i) {
            Cell* c = lp + 3 * i;
            c[0] = kDotFun;
            c[1] = kNil;  // (a valid cell while the solution is loaded)
            c[2] = i + 1 < n ? make_str(c + 3) : kNil;
          }
          for (size_t i = 0; i < n; ++i) {
            Cell root = col.roots[2 * i], info = col.roots[2 * i + 1];
            uint32_t nv = static_cast<uint32_t>(info);
            Cell* env = nv ? alloc(nv) : nullptr;
            for (uint32_t k = 0; k < nv; ++k) env[k] = make_ref(env + k);
            lp[3 * i + 1] = info >> 32 ? load_shared(col.cells.data(), root, env)
                                       : load(col.cells.data(), root, env);
          }
        }
        if (unify(c.goal2, list)) {
          cont_ = c.cont;
          return true;
        }
        continue;
      }
    }
  }
}

bool Machine::handle_throw(Cell ball) {
  has_pending_ = false;
  StoredTerm saved;
  {
    // The ball is stored whatever the cap: storing it may not raise (its marks uncounted).
    untracked_store_ = true;
    struct Reset {
      bool& flag;
      ~Reset() { flag = false; }
    } reset{untracked_store_};
    store(ball, saved);
  }
  note_throw_site();
  for (;;) {
    ChoicePoint& cp = cps_.back();
    if (cp.kind == CpKind::Barrier) {
      restore(cp);
      error_where = throw_site_text();
      error_ball_ = std::move(saved);
      return false;
    }
    if (cp.kind == CpKind::Catch && *cp.flag == make_ref(cp.flag)) {
      restore(cp);
      ChoicePoint c = cp;
      cut_to(static_cast<uint32_t>(cps_.size() - 1));
      cap_end_ = runs_.back().limits.heap_limit;
      update_heap_end();
      trim_stacks(false);  // what the stacks grew to before the error is free again
      Cell b = load(saved);
      size_t tr = trail_.size();
      Cell* hmark = h_;
      if (unify(c.goal, b)) {
        cont_ = push_frame(c.goal2, nullptr, nullptr, c.cont,
                           static_cast<uint32_t>(cps_.size()), c.depth);
        return true;
      }
      undo_bindings_to(tr);
      h_ = hmark;
      continue;
    }
    restore(cp);
    cut_to(static_cast<uint32_t>(cps_.size() - 1));
  }
}

// ---------------------------------------------------------------------------------------
// calls

Cell Machine::load_arg(const Cell* base, Cell t, Cell* env) {
  switch (tag_of(t)) {
    case kVar: return env[payload(t)];
    case kAtm: case kInt: return t;
    default: return load(base, t, env);
  }
}

// The two head cases every head-unification path shares: a clause variable (its first
// occurrence takes the argument; the slot is newer than every choicepoint) and an atom or
// small integer. An unbound slot may already stand in a compound built for an earlier
// argument (`p([f(X)|X], X)`), so under the occurs check it is unified as a variable.
namespace {
[[gnu::always_inline]] inline bool head_var(Machine& m, Cell* slot, Cell a) {
  if (*slot == make_ref(slot)) {
    if (m.occurs_checking()) [[unlikely]]
      return m.head_bind_checked(slot, a);
    *slot = a;
    return true;
  }
  return m.unify_head_pair(*slot, a);
}
[[gnu::always_inline]] inline bool head_const(Machine& m, Cell t, Cell a) {
  Cell d = deref(a);
  if (d == t) return true;
  if (tag_of(d) != kRef) return false;
  m.bind(ptr_of(d), t);
  return true;
}
}  // namespace

bool Machine::unify_head(const Cell* base, Cell t, Cell a, Cell* env, int budget) {
  // Deeply nested non-last arguments: past `budget` levels, build the rest of the template
  // and unify it iteratively (no C++ recursion with the term's depth).
  if (budget <= 0) return unify_head_pair(load(base, t, env), a);
  for (;;) {
    switch (tag_of(t)) {
      case kVar: return head_var(*this, env + payload(t), a);
      case kAtm:
      case kInt: return head_const(*this, t, a);
      case kFlt:
      case kBig: {
        Cell d = deref(a);
        if (tag_of(d) == kRef) {
          bind(ptr_of(d), load(base, t, env));
          return true;
        }
        return tag_of(d) == tag_of(t) && *ptr_of(d) == base[payload(t)];
      }
      case kStr: {
        Cell d = deref(a);
        const Cell* tp = base + payload(t);
        if (tag_of(d) == kRef) {
          Cell built = load(base, t, env);
          if (occurs_checking()) return head_bind_checked(ptr_of(d), built);
          bind(ptr_of(d), built);
          return true;
        }
        if (tag_of(d) != kStr) return false;
        Cell* dp = ptr_of(d);
        if (dp[0] != tp[0]) return false;
        uint32_t n = arity_of(tp[0]);
        for (uint32_t i = 1; i < n; ++i)
          if (!unify_head(base, tp[i], dp[i], env, budget - 1)) return false;
        t = tp[n];
        a = dp[n];
        continue;
      }
      default:
        return false;
    }
  }
}

// A stored clause a scan of `key`'s call may try: the first-argument key first, so that a
// clause it rejects is not read further.
[[gnu::always_inline]] static inline bool scan_candidate(const Clause* k, Cell key, uint64_t gen) {
  return !(key && k->key0 && k->key0 != key) && k->visible(gen);
}

// The choicepoint of a scan whose next candidate is at `pos`: its cursor goes on over the
// store from there (next() returns that candidate).
[[gnu::always_inline]] inline void Machine::open_scan_choicepoint(Predicate* pred, uint64_t gen,
                                                                  Cell key, int64_t pos,
                                                                  int64_t end, Cell* args,
                                                                  uint32_t arity, uint32_t next,
                                                                  uint32_t depth, uint32_t cut_b) {
  push_cp(CpKind::Clauses, next);
  ChoicePoint& cp = cps_.back();
  cp.cur.open_store(pred, gen, key, pos, end);
  cp.arity = arity;
  cp.depth = depth;
  cp.cut_b = cut_b;
  args_stack_.append(args, arity);
}

// A call of a predicate with a few clauses and no local ones (scan_clauses: no index, or
// one whose candidates the first-argument key finds as well): the store is scanned here,
// and a cursor is only built when a second candidate needs a choicepoint. Inlined into
// call_goal, its hot caller: this saves a call level on most calls of a program.
[[gnu::always_inline]] inline bool Machine::call_few_clauses(Predicate* pred, Cell* args,
                                                             uint32_t arity, uint32_t next,
                                                             uint32_t depth) {
  uint32_t cut_b = static_cast<uint32_t>(cps_.size());
  const ClauseStore& st = pred->clauses;
  int64_t pos = std::max(st.begin(), st.skip), end = st.end();
  uint64_t gen = prog_->generation();
  Cell key = arity ? heap_index_key(args[0]) : 0;
  auto candidate = [gen, key](const Clause* k) { return scan_candidate(k, key, gen); };
  Clause* c = nullptr;
  while (pos < end) {
    Clause* k = st.at(pos++);
    if (candidate(k)) {
      c = k;
      break;
    }
  }
  if (!c) return false;
  for (; pos < end; ++pos) {
    if (!candidate(st.at(pos))) continue;
    // Out of line: the loop here stays as small as it was for calls without a neck cut.
    if (c->neck_cut) [[unlikely]]
      return call_neck_cut(c, pred, args, arity, next, depth, pos, key);
    open_scan_choicepoint(pred, gen, key, pos, end, args, arity, next, depth, cut_b);
    break;
  }
  return resolve_clause(c, args, arity, next, cut_b, depth);
}

// call_few_clauses' candidate `c` is `h :- !, ...` and `pos` holds another candidate. The
// cut removes c's alternatives as soon as its head has matched, so the head is tried first
// with every binding trailed (hb_ at the top), and a choicepoint is left only if it fails:
// then the scan goes on from `pos` as call_few_clauses' would (a later neck cut alike).
bool Machine::call_neck_cut(Clause* c, Predicate* pred, Cell* args, uint32_t arity, uint32_t next,
                            uint32_t depth, int64_t pos, Cell key) {
  uint32_t cut_b = static_cast<uint32_t>(cps_.size());
  const ClauseStore& st = pred->clauses;
  int64_t end = st.end();
  uint64_t gen = prog_->generation();
  auto candidate = [gen, key](const Clause* k) { return scan_candidate(k, key, gen); };
  for (;;) {
    if (pos == end) return resolve_clause(c, args, arity, next, cut_b, depth);
    if (!c->neck_cut) break;
    size_t mark = trail_.size();
    Cell* saved_h = h_;
    Cell* saved_hb = hb_;
    hb_ = h_;
    bool ok = resolve_clause(c, args, arity, next, cut_b, depth);
    hb_ = saved_hb;
    if (ok) return true;  // its cut finds nothing to cut
    undo_bindings_to(mark);
    h_ = saved_h;
    c = st.at(pos++);
    while (pos < end && !candidate(st.at(pos))) ++pos;
  }
  open_scan_choicepoint(pred, gen, key, pos, end, args, arity, next, depth, cut_b);
  return resolve_clause(c, args, arity, next, cut_b, depth);
}

bool Machine::try_clauses(ChoicePoint* retry, Predicate* pred, Functor f, Cell* args,
                          uint32_t arity, uint32_t next, uint32_t depth) {
  if (!retry) {
    // The general first call (call_few_clauses takes the common case): an index, local
    // clauses, or an undefined predicate's local ones.
    uint32_t cut_b = static_cast<uint32_t>(cps_.size());
    ClauseCursor cur;
    prog_->open_cursor(cur, pred, args, arity);
    if (!local_clauses.empty() && has_local(f)) {
      auto it = local_clauses.find(f.id);
      if (it != local_clauses.end()) cur.local = &it->second;
    }
    Clause* c = cur.next();
    if (!c) return false;
    if (cur.has_next()) {
      // Leave a choicepoint that resumes with the next candidate.
      push_cp(CpKind::Clauses, next);
      ChoicePoint& cp = cps_.back();
      cp.cur = cur;
      cp.arity = arity;
      cp.depth = depth;
      cp.cut_b = cut_b;
      args_stack_.append(args, arity);
    }
    return resolve_clause(c, args, arity, next, cut_b, depth);
  }
  // Retry from a choicepoint: the saved arguments are on the args stack.
  uint32_t cut_b = static_cast<uint32_t>(cps_.size() - 1);
  ChoicePoint& cp = *retry;
  Cell* saved = args_stack_.data() + cp.args_base;
  Clause* c = cp.cur.next();
  if (!c) {
    cut_to(cut_b);
    return false;
  }
  if (!cp.cur.has_next()) {
    // Last alternative: drop the choicepoint before resolving.
    std::copy(saved, saved + arity, areg_);
    cut_to(cut_b);
    return resolve_clause(c, areg_, arity, next, cut_b, depth);
  }
  return resolve_clause(c, saved, arity, next, cut_b, depth);
}

// A compound of a clause's cells (its FUN header at `tp`) built on the heap. Arguments that
// are variables or atomic are copied in place (the common flat case: [H|T], f(X, a));
// deeper ones go through load(), which loops on last arguments.
// Inlined into unify_head_arg, its one caller (a call per output compound cost more).
[[gnu::always_inline]] inline Cell Machine::build_stored(const Cell* base, const Cell* tp,
                                                         Cell* env) {
  uint32_t n = arity_of(tp[0]);
  Cell* p = alloc(n + 1);
  p[0] = tp[0];
  Cell* end = p + n + 1;
  const Cell* from = tp + 1;
  for (Cell* to = p + 1; to != end; ++to, ++from) {
    Cell s = *from;
    switch (tag_of(s)) {
      case kVar: *to = env[payload(s)]; break;
      case kFirst: *to = env[payload(s)] = make_ref(to); break;
      case kAtm: case kInt: *to = s; break;
      default: *to = load(base, s, env);
    }
  }
  return make_str(p);
}

// One head argument: the cases of a clause head that need no recursion are done here
// (variables, constants, compounds whose arguments are variables or constants); anything
// deeper goes to unify_head().
[[gnu::always_inline]] inline bool Machine::unify_head_arg(const Cell* base, Cell t, Cell a,
                                                           Cell* env) {
  switch (tag_of(t)) {
    case kFirst: env[payload(t)] = a; return true;
    case kVar: return head_var(*this, env + payload(t), a);
    case kAtm:
    case kInt: return head_const(*this, t, a);
    case kStr: {
      Cell d = deref(a);
      const Cell* tp = base + payload(t);
      if (tag_of(d) == kRef) {
        Cell built = build_stored(base, tp, env);
        if (occurs_checking()) [[unlikely]]
          return head_bind_checked(ptr_of(d), built);
        bind(ptr_of(d), built);
        return true;
      }
      if (tag_of(d) != kStr) return false;
      Cell* dp = ptr_of(d);
      if (dp[0] != tp[0]) return false;
      const Cell* end = tp + arity_of(tp[0]) + 1;
      for (const Cell* from = tp + 1; from != end; ++from) {
        Cell s = *from;
        Cell x = *++dp;
        Tag ts = tag_of(s);
        if (ts == kFirst) {
          env[payload(s)] = x;
          continue;
        }
        if (!(ts == kVar   ? head_var(*this, env + payload(s), x)
              : ts == kAtm || ts == kInt ? head_const(*this, s, x)
                                         : unify_head(base, s, x, env)))
          return false;
      }
      return true;
    }
    default:
      return unify_head(base, t, a, env);
  }
}

// A fused list instruction (HeadOp::ListFF ..): [X|Y] against `a`, X and Y variables each
// a first occurrence (F1, F2) or a later one, as Struct does with its two sub-instructions.
namespace {
template <bool F1, bool F2>
[[gnu::always_inline]] inline bool head_list(Machine& m, Cell ins, Cell a, Cell* env) {
  Cell* x = env + head_var1_of(ins);
  Cell* y = env + head_var2_of(ins);
  Cell d = deref(a);
  if (tag_of(d) == kRef) {
    Cell* p = m.alloc(3);
    p[0] = kDotFun;
    if constexpr (F1)
      p[1] = *x = make_ref(p + 1);
    else
      p[1] = *x;
    if constexpr (F2)
      p[2] = *y = make_ref(p + 2);
    else
      p[2] = *y;
    m.bind(ptr_of(d), make_str(p));
    return true;
  }
  if (tag_of(d) != kStr) return false;
  Cell* dp = ptr_of(d);
  if (dp[0] != kDotFun) return false;
  if constexpr (F1)
    *x = dp[1];
  else if (!head_var(m, x, dp[1]))
    return false;
  if constexpr (F2)
    *y = dp[2];
  else if (!head_var(m, y, dp[2]))
    return false;
  return true;
}
}  // namespace

// A compiled head (Clause::hcode) against the call's arguments: the same steps as
// unify_head_arg over each argument, dispatched on instructions instead of stored cells.
[[gnu::always_inline]] inline bool Machine::run_head_code(const Clause* c, const Cell* base,
                                                          const Cell* args, Cell* env) {
  const Cell* pc = c->hcode_ptr;
  const Cell* end = pc + c->hcode_len;
  while (pc != end) {
    // Each top-level instruction is one argument's, in order.
    Cell ins = *pc++;
    Cell a = *args++;
    switch (head_op(ins)) {
      case HeadOp::First:
        env[head_var_of(ins)] = a;
        break;
      case HeadOp::Var:
        if (!head_var(*this, env + head_var_of(ins), a)) return false;
        break;
      case HeadOp::Const:
        if (!head_const(*this, *pc++, a)) return false;
        break;
      case HeadOp::ListFF:
        if (!head_list<true, true>(*this, ins, a, env)) return false;
        break;
      case HeadOp::ListFV:
        if (!head_list<true, false>(*this, ins, a, env)) return false;
        break;
      case HeadOp::ListVF:
        if (!head_list<false, true>(*this, ins, a, env)) return false;
        break;
      case HeadOp::ListVV:
        if (!head_list<false, false>(*this, ins, a, env)) return false;
        break;
      case HeadOp::Struct: {
        Cell fun = *pc++;
        uint32_t n = arity_of(fun);
        Cell d = deref(a);
        if (tag_of(d) == kRef) {
          // Write mode: the compound is built as build_stored builds it, then bound.
          Cell* p = alloc(n + 1);
          p[0] = fun;
          for (uint32_t j = 1; j <= n; ++j) {
            Cell u = *pc++;
            switch (head_op(u)) {
              case HeadOp::UFirst:
                p[j] = env[head_var_of(u)] = make_ref(p + j);
                break;
              case HeadOp::UVar:
                p[j] = env[head_var_of(u)];
                break;
              case HeadOp::UConst:
                p[j] = *pc++;
                break;
              default:
                p[j] = load(base, *pc++, env);
            }
          }
          bind(ptr_of(d), make_str(p));
          break;
        }
        if (tag_of(d) != kStr) return false;
        Cell* dp = ptr_of(d);
        if (dp[0] != fun) return false;
        for (uint32_t j = 1; j <= n; ++j) {
          Cell u = *pc++;
          Cell x = dp[j];
          switch (head_op(u)) {
            case HeadOp::UFirst:
              env[head_var_of(u)] = x;
              break;
            case HeadOp::UVar:
              if (!head_var(*this, env + head_var_of(u), x)) return false;
              break;
            case HeadOp::UConst:
              if (!head_const(*this, *pc++, x)) return false;
              break;
            default:
              if (!unify_head(base, *pc++, x, env)) return false;
          }
        }
        break;
      }
      default:  // Term: a float or bignum (what unify_head_arg passes to unify_head)
        if (!unify_head(base, *pc++, a, env)) return false;
    }
  }
  return true;
}

// The head interpreted from its stored cells: clauses without head code, the occurs check,
// and the tests comparing the two. Out of line, so that resolve_clause stays small.
bool Machine::interpret_head(const Clause* c, const Cell* base, const Cell* args, uint32_t arity,
                             Cell* env) {
  const Cell* hp = base + payload(c->head) + 1;
  for (uint32_t i = 0; i < arity; ++i)
    if (!unify_head_arg(base, hp[i], args[i], env)) return false;
  return true;
}

bool Machine::resolve_clause(Clause* c, Cell* args, uint32_t arity, uint32_t next,
                             uint32_t cut_b, uint32_t depth) {
  // env must not be null even without variables: a null env marks a heap goal.
  uint32_t nv = c->nvars;
  Cell* env = nv ? alloc(nv) : h_;
  for (uint32_t v : c->init_vars) env[v] = make_ref(env + v);
  const Cell* base = c->hcells.empty() ? c->cells.data() : c->hcells.data();
  if (head_code_ok_ && c->hcode_len) {
    if (!run_head_code(c, base, args, env)) return false;
  } else if (arity) {
    if (!interpret_head(c, base, args, arity, env)) return false;
  }
  size_t n = c->goals.size();
  uint32_t nxt = next;
  // A body goal's frame carries 1 + its index (its BodyGoal record) in aux.
  for (size_t i = n; i > 1; --i)
    nxt = push_frame(c->goals[i - 1], env, c, nxt, cut_b, depth, FrameKind::Goal,
                     static_cast<uint32_t>(i));
  cont_ = nxt;
  // The first body goal is the next to run: the solver loop takes it from here, without
  // the round trip through a frame.
  if (n) {
    // Only the fields the pending goal uses (its kind is Goal for good; it is goal 0, whose
    // BodyGoal record its caller passes as 1).
    pending_.goal = c->goals[0];
    pending_.env = env;
    pending_.clause = c;
    pending_.next = nxt;
    pending_.cut_b = cut_b;
    pending_.depth = depth;
    pending_.aux = 1;  // its BodyGoal record: the clause's first
    has_pending_ = true;
  }
  return true;
}

void Machine::check_callable_body(Cell goal) {
  {
    // The common case: no control construct at the top (one goal), nothing to walk.
    Cell g = deref(goal);
    if (tag_of(g) == kRef || tag_of(g) == kAtm) return;
    if (tag_of(g) == kStr && !is_control_functor(*ptr_of(g))) return;
  }
  // The storage is kept from one call to the next (call/1 of a conjunction in a loop).
  ReusedStack<Cell> reused;
  std::vector<Cell>& stack = *reused;
  stack.push_back(goal);
  std::unordered_set<Cell*> seen;  // a cyclic control structure is checked once round
  size_t steps = 0;
  while (!stack.empty()) {
    Cell g = deref(stack.back());
    stack.pop_back();
    switch (tag_of(g)) {
      case kRef: case kAtm: break;
      case kStr: {
        Cell* p = ptr_of(g);
        if (++steps > 4096 && !seen.insert(p).second) break;
        if (is_control_functor(p[0])) {
          stack.push_back(p[1]);
          stack.push_back(p[2]);
        }
        break;
      }
      default:
        type_error("callable", goal);
    }
  }
}

bool Machine::call_goal(Cell goal, Cell* env, const Clause* owner, uint32_t next, uint32_t cut_b,
                        uint32_t depth, uint32_t gi) {
  // A clause entered here leaves its first body goal pending: that goal is called in the
  // next round of this loop rather than back in solve(), so a chain of calls (app/3
  // calling itself) stays in one C++ frame with its registers.
  for (;;) {
    if (++inferences_ >= next_check_) check_limits();
    // For error messages: where a raised error arose (the same owner as the last call, as in
    // a recursion, changes nothing).
    last_next_ = next;
    if (owner != last_owner_) {
      last_owner_ = owner;
      if (owner && !(owner->pred && owner->pred->system)) last_user_ = owner;
    }
    if (depth >= depth_cap_) resource_error("depth");

    const Cell* base = owner ? owner->cells.data() : nullptr;
    Functor f;
    uint32_t arity = 0;
    Predicate* pred;
    Cell* args = areg_;
    const BodyGoal* bg = gi ? &owner->bgoals[gi - 1] : nullptr;
    uint8_t shape = bg ? bg->shape : BodyGoal::kNone;
    if (shape != BodyGoal::kNone && shape != BodyGoal::kBuiltin) {
      // A compiled call of a user predicate: decoded when the clause was compiled.
      f = bg->f;
      arity = bg->arity;
      pred = bg->pred.load(std::memory_order_relaxed);
      if (!pred) [[unlikely]] {
        pred = prog_->lookup(f);  // defined after the clause was compiled (or still not)
        if (pred) bg->pred.store(pred, std::memory_order_relaxed);
      }
      const uint32_t* v = bg->var;
      switch (shape) {
        case 1:
          areg_[0] = env[v[0]];
          break;
        case 2:
          areg_[0] = env[v[0]];
          areg_[1] = env[v[1]];
          break;
        case 3:
          areg_[0] = env[v[0]];
          areg_[1] = env[v[1]];
          areg_[2] = env[v[2]];
          break;
        case 4:
          areg_[0] = env[v[0]];
          areg_[1] = env[v[1]];
          areg_[2] = env[v[2]];
          areg_[3] = env[v[3]];
          break;
        default: {
          // In argument order (a built argument's heap position is the interpreter's).
          const Cell* sub = bg->sub;
          for (uint32_t i = 0; i < arity; ++i) {
            Cell s = sub[i];
            areg_[i] = tag_of(s) == kVar ? env[payload(s)] : load_arg(base, s, env);
          }
        }
      }
    } else {
      Cell g = goal;
      const Cell* sub = nullptr;  // the goal's arguments, stored (env != nullptr) or on the heap
      if (shape == BodyGoal::kBuiltin) {
        // A compiled builtin goal: its predicate and arguments known, the rest as below.
        f = bg->f;
        arity = bg->arity;
        sub = bg->sub;
        pred = bg->pred.load(std::memory_order_relaxed);
      } else {
        if (env) {
          switch (tag_of(g)) {
            case kVar: {
              // A variable body goal X means call(X): opaque to cut.
              Cell h = deref(env[payload(g)]);
              if (tag_of(h) == kRef) instantiation_error();
              check_callable_body(h);
              cont_ =
                  push_frame(h, nullptr, nullptr, next, static_cast<uint32_t>(cps_.size()), depth);
              return true;
            }
            case kAtm:
              f = Functor{0};
              break;
            case kStr: {
              const Cell* sp = base + payload(g);
              f = functor_of(sp[0]);
              arity = arity_of(sp[0]);
              sub = sp + 1;
              break;
            }
            default:
              type_error("callable", load(base, g, env));
          }
        } else {
          g = deref(g);
          switch (tag_of(g)) {
            case kRef: instantiation_error();
            case kAtm: f = Functor{0}; break;
            case kStr: {
              Cell* p = ptr_of(g);
              f = functor_of(p[0]);
              arity = arity_of(p[0]);
              sub = p + 1;
              break;
            }
            default: type_error("callable", g);
          }
        }
        if (arity == 0) {
          Atom a = atom_of(g);
          pred = prog_->lookup_atom(a);
          if (!pred) f = intern_functor(a, 0);
          else f = pred->functor;
        } else {
          pred = prog_->lookup(f);
        }
      }

      if (pred && pred->builtin) {
        const BuiltinDef* b = pred->builtin;
        if (b->control != Control::None)
          return call_control(b->control, g, const_cast<Cell*>(sub), env, owner, next, cut_b,
                              depth);
        if (b->arith && env) {
          bool ok;
          if (quick_arith(b, base, sub, env, ok)) {
            if (!ok) return false;
            cont_ = next;
            return true;
          }
        }
      }

      // The goal's arguments as heap cells: stored goals are instantiated into the argument
      // registers (or, past 256 arguments, as a whole term on the heap).
      if (arity) {
        if (!env) {
          args = const_cast<Cell*>(sub);
        } else if (arity > 256) {
          args = ptr_of(load(base, g, env)) + 1;
        } else {
          // A variable first (most arguments of most goals), without load_arg's dispatch; in
          // argument order (a built argument's heap position is that of the loop's).
          auto ld = [&](uint32_t i) {
            Cell s = sub[i];
            areg_[i] = tag_of(s) == kVar ? env[payload(s)] : load_arg(base, s, env);
          };
          switch (arity) {
            case 1:
              ld(0);
              break;
            case 2:
              ld(0);
              ld(1);
              break;
            case 3:
              ld(0);
              ld(1);
              ld(2);
              break;
            case 4:
              ld(0);
              ld(1);
              ld(2);
              ld(3);
              break;
            default:
              for (uint32_t i = 0; i < arity; ++i) ld(i);
          }
        }
      } else {
        args = nullptr;
      }
      if (pred && pred->builtin) return call_builtin(pred->builtin, args, arity, next, depth);
    }
    if (!pred || (pred->live == 0 && !pred->defined)) {
      bool local = false;
      if (!local_clauses.empty() && has_local(f)) {
        auto it = local_clauses.find(f.id);
        local = it != local_clauses.end() && !it->second.empty();
      }
      if (!local) {
        if (pred && pred->defined) return false;
        if (!prog_->flags.unknown_error) return false;
        existence_error("procedure", indicator(f));
      }
    }
    if (pred && scan_clauses(pred, args, arity) && (local_clauses.empty() || !has_local(f))) {
      if (!call_few_clauses(pred, args, arity, next, depth + 1)) return false;
    } else if (!try_clauses(nullptr, pred, f, args, arity, next, depth + 1)) {
      return false;
    }
    if (!has_pending_) return true;
    // The safe point solve() would take before the pending goal (the goal is read back from
    // pending_, which the collector updates).
    if (h_ >= gc_next_) maybe_collect();
    has_pending_ = false;
    goal = pending_.goal;
    env = pending_.env;
    owner = pending_.clause;
    next = pending_.next;
    cut_b = pending_.cut_b;
    depth = pending_.depth;
    gi = pending_.aux;
  }
}

bool Machine::call_builtin(const BuiltinDef* b, Cell* args, uint32_t arity, uint32_t next,
                           uint32_t /*depth*/) {
  if (b->det) {
    try {
      if (!b->det(*this, args)) return false;
    } catch (PrologThrow& e) {
      fill_error_context(b, e.ball);
      throw;
    }
    cont_ = next;
    return true;
  }
  // Nondeterministic: the choicepoint goes first so that the builtin's bindings are undone
  // when it is retried.
  push_cp(CpKind::Redo, next);
  ChoicePoint& cp = cps_.back();
  cp.builtin = b;
  cp.arity = arity;
  args_stack_.append(args, arity);
  uint64_t state = 0;
  int r;
  try {
    r = b->nondet(*this, args_stack_.data() + cps_.back().args_base, state);
  } catch (PrologThrow& e) {
    fill_error_context(b, e.ball);
    throw;
  }
  if (r == kFail) {
    restore(cps_.back());
    cut_to(static_cast<uint32_t>(cps_.size() - 1));
    return false;
  }
  if (r == kLast) {
    cut_to(static_cast<uint32_t>(cps_.size() - 1));
  } else {
    cps_.back().state = state;
  }
  cont_ = next;
  return true;
}

bool Machine::call_control(Control c, Cell goal, Cell* sub, Cell* env, const Clause* owner,
                           uint32_t next, uint32_t cut_b, uint32_t depth) {
  const Cell* base = owner ? owner->cells.data() : nullptr;
  // The functor of a sub-goal, whether stored or on the heap.
  auto head_fun = [&](Cell t) -> Cell {
    if (env) {
      if (tag_of(t) == kStr) return base[payload(t)];
      if (tag_of(t) == kVar) {
        Cell d = deref(env[payload(t)]);
        return tag_of(d) == kStr ? *ptr_of(d) : 0;
      }
      return 0;
    }
    Cell d = deref(t);
    return tag_of(d) == kStr ? *ptr_of(d) : 0;
  };
  // The two arguments of a sub-goal known to be binary (stored or heap).
  auto sub_args = [&](Cell t, Cell& x, Cell& y, Cell*& e, const Clause*& o) {
    if (env && tag_of(t) == kStr) {
      const Cell* p = base + payload(t);
      x = p[1];
      y = p[2];
      e = env;
      o = owner;
      return;
    }
    Cell d = env ? deref(env[payload(t)]) : deref(t);
    Cell* p = ptr_of(d);
    x = p[1];
    y = p[2];
    e = nullptr;
    o = nullptr;
  };
  auto to_heap = [&](Cell t) -> Cell { return env ? load_arg(base, t, env) : t; };

  switch (c) {
    case Control::True:
      cont_ = next;
      return true;
    case Control::Fail:
      return false;
    case Control::Cut:
      cut_to(cut_b);
      cont_ = next;
      return true;
    case Control::Conj: {
      uint32_t fb = push_frame(sub[1], env, owner, next, cut_b, depth);
      cont_ = push_frame(sub[0], env, owner, fb, cut_b, depth);
      return true;
    }
    case Control::Disj: {
      Cell lf = head_fun(sub[0]);
      uint32_t h = static_cast<uint32_t>(cps_.size());
      push_cp(CpKind::Alt, next);
      ChoicePoint& cp = cps_.back();
      cp.goal = sub[1];
      cp.env = env;
      cp.clause = owner;
      cp.cut_b = cut_b;
      cp.depth = depth;
      if (lf == make_fun(functors::arrow2, 2) || lf == make_fun(functors::soft_arrow2, 2)) {
        Cell cond, then;
        Cell* e;
        const Clause* o;
        sub_args(sub[0], cond, then, e, o);
        uint32_t ft = push_frame(then, e, o, next, cut_b, depth);
        uint32_t fi = lf == make_fun(functors::arrow2, 2)
                          ? push_frame(0, nullptr, nullptr, ft, 0, depth, FrameKind::IteThen, h)
                          : push_frame(0, nullptr, nullptr, ft, 0, depth, FrameKind::SoftThen, h);
        cont_ = push_frame(cond, e, o, fi, h + 1, depth);
        return true;
      }
      cont_ = push_frame(sub[0], env, owner, next, cut_b, depth);
      return true;
    }
    case Control::IfThen: {
      uint32_t h = static_cast<uint32_t>(cps_.size());
      uint32_t ft = push_frame(sub[1], env, owner, next, cut_b, depth);
      uint32_t fi = push_frame(0, nullptr, nullptr, ft, 0, depth, FrameKind::IteThen, h);
      cont_ = push_frame(sub[0], env, owner, fi, h, depth);
      return true;
    }
    case Control::SoftIf: {
      uint32_t fb = push_frame(sub[1], env, owner, next, cut_b, depth);
      cont_ = push_frame(sub[0], env, owner, fb, static_cast<uint32_t>(cps_.size()), depth);
      return true;
    }
    case Control::Not: {
      uint32_t h = static_cast<uint32_t>(cps_.size());
      push_cp(CpKind::Alt, next);
      ChoicePoint& cp = cps_.back();
      cp.goal = kTrue;
      cp.cut_b = cut_b;
      cp.depth = depth;
      uint32_t fn = push_frame(0, nullptr, nullptr, 0, 0, depth, FrameKind::NotFail, h);
      cont_ = push_frame(sub[0], env, owner, fn, h + 1, depth);
      return true;
    }
    case Control::Call: {
      Cell g = deref(to_heap(sub[0]));
      uint32_t extra = 0;
      Cell gf = 0;
      if (tag_of(goal) == kStr || (env && tag_of(goal) == kStr)) {
        Cell hf = env ? base[payload(goal)] : *ptr_of(goal);
        extra = arity_of(hf) - 1;
        gf = hf;
      }
      (void)gf;
      if (extra > 0) {
        if (tag_of(g) == kRef) instantiation_error();
        Atom name;
        std::vector<Cell> args;
        if (tag_of(g) == kAtm) {
          name = atom_of(g);
        } else if (tag_of(g) == kStr) {
          Cell* p = ptr_of(g);
          name = functor_name(functor_of(p[0]));
          args.assign(p + 1, p + 1 + arity_of(p[0]));
        } else {
          type_error("callable", g);
        }
        for (uint32_t i = 1; i <= extra; ++i) args.push_back(to_heap(sub[i]));
        g = make_compound(intern_functor(name, static_cast<uint32_t>(args.size())), args.data());
      }
      if (tag_of(g) == kRef) instantiation_error();
      check_callable_body(g);
      cont_ = push_frame(g, nullptr, nullptr, next, static_cast<uint32_t>(cps_.size()), depth);
      return true;
    }
    case Control::Catch: {
      Cell g = to_heap(sub[0]);
      if (!is_unbound(deref(g))) check_callable_body(g);
      Cell catcher = to_heap(sub[1]);
      Cell recovery = to_heap(sub[2]);
      Cell* flag = alloc(1);
      *flag = make_ref(flag);
      uint32_t h = static_cast<uint32_t>(cps_.size());
      push_cp(CpKind::Catch, next);
      ChoicePoint& cp = cps_.back();
      cp.goal = catcher;
      cp.goal2 = recovery;
      cp.flag = flag;
      cp.depth = depth;
      uint32_t fe = push_frame(0, nullptr, nullptr, next, 0, depth, FrameKind::CatchExit, h);
      cont_ = push_frame(g, nullptr, nullptr, fe, h + 1, depth);
      return true;
    }
    case Control::Findall: {
      Cell tmpl = to_heap(sub[0]);
      Cell g = to_heap(sub[1]);
      Cell result = to_heap(sub[2]);
      if (is_unbound(deref(g))) instantiation_error();
      check_callable_body(g);
      // ISO: the result must be a partial list.
      Cell tail = for_each_list(result, [](Cell) {});
      if (tag_of(tail) != kRef && tail != kNil) type_error("list", result);
      uint32_t h = static_cast<uint32_t>(cps_.size());
      collectors_.emplace_back(&budget_);
      push_cp(CpKind::Findall, next);
      ChoicePoint& cp = cps_.back();
      cp.goal2 = result;
      cp.collector = static_cast<uint32_t>(collectors_.size() - 1);
      cp.depth = depth;
      uint32_t fc = push_frame(tmpl, nullptr, nullptr, 0, 0, depth, FrameKind::FindallCollect,
                               cp.collector);
      cont_ = push_frame(g, nullptr, nullptr, fc, h + 1, depth);
      return true;
    }
    case Control::Throw: {
      Cell b = deref(to_heap(sub[0]));
      if (tag_of(b) == kRef) instantiation_error();
      throw_term(b);
    }
    case Control::None:
      break;
  }
  return false;
}

}  // namespace onlooker::logic::engine
