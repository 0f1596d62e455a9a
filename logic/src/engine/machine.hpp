// The engine's internals: the clause database (ProgramImpl, Predicate, Clause) and the
// abstract machine (EngineImpl: heap, trail, continuation frames, choicepoints).
//
// Execution model. A goal list is a chain of immutable continuation frames; a frame holds
// a goal either as a heap term (env == nullptr) or as a stored clause-body goal plus the
// clause's variable frame on the heap (env), so body goals are only instantiated when they
// are called. Choicepoints save the heap top, trail top, frame top and the continuation;
// backtracking truncates all of them. Nothing in C++ recurses with the depth of the Prolog
// computation: the solver is one loop over frames.
#pragma once

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "engine/bounded_stack.hpp"
#include "engine/cell.hpp"
#include "onlooker/logic/ast.hpp"
#include "onlooker/logic/diagnostics.hpp"
#include "onlooker/logic/engine.hpp"
#include "onlooker/logic/operators.hpp"
#include "onlooker/logic/reader.hpp"
#include "onlooker/logic/writer.hpp"

namespace onlooker::logic {

namespace engine {
class Machine;
struct Predicate;
struct ClauseCursor;
}  // namespace engine

namespace engine {

// ---------------------------------------------------------------------------------------
// Stored terms

/// A term stored outside the heap: cells whose STR/FLT/BIG hold offsets into `cells` and
/// whose variables are VAR n (n < nvars). Clause templates, findall results and balls.
struct StoredTerm {
  std::vector<Cell> cells;
  Cell root = 0;
  uint32_t nvars = 0;
  bool shared = false;  // compounds shared or cyclic: load() keeps them so
};

// ---------------------------------------------------------------------------------------
// The database

/// A compiled body goal (body_code.cpp): a top-level goal of a clause body that is an atom
/// or a compound (a user predicate's call, a builtin's or a control construct's), decoded at
/// consult/assert time. call_goal takes its functor, arity, arguments and predicate from
/// here instead of decoding the stored goal and looking the predicate up. The predicate is
/// resolved when the clause is compiled if it exists then, else at its first call (it may
/// be defined later); predicates are never removed (abolish/1 and reconsulting wipe their
/// clauses, the Predicate stays), so a cached pointer never goes stale. Builtins all exist
/// from the program's start, so a goal whose functor has no builtin then never gets one.
struct BodyGoal {
  /// The kind and argument shape: for a user predicate, kLoad (some argument is not a
  /// variable: each is loaded by load_arg's rules from `sub`) or the arity (1..4) of a goal
  /// whose arguments are all variables, loaded from env by their numbers in `var`;
  /// kBuiltin for a builtin or control construct (predicate, functor, arity and `sub`
  /// known; the interpreter's builtin path from there); kNone: not compiled (a variable
  /// goal, more than 256 arguments, or compilation turned off).
  static constexpr uint8_t kNone = 0, kBuiltin = 0xfe, kLoad = 0xff;
  uint8_t shape = kNone;
  uint32_t arity = 0;
  Functor f{};
  uint32_t var[4] = {};
  const Cell* sub = nullptr;  // the stored arguments, in the clause's cells
  mutable std::atomic<Predicate*> pred{nullptr};
};

struct Clause {
  std::vector<Cell> cells;     // storage for head and body
  Cell head = 0;               // stored cell
  Cell body = 0;               // stored cell; `true` for facts
  std::vector<Cell> goals;     // the body's conjunction, flattened; empty for facts
  uint32_t nvars = 0;
  /// Head unification reads `cells` as `hcells` when that is not empty: a copy in which each
  /// variable whose first occurrence (in the order head unification meets it) is a head
  /// argument or an argument of a head argument is kFirst n instead of VAR n. Such a
  /// variable takes its value there with no test and needs no initialisation; `init_vars`
  /// lists the others, which resolve_clause initialises unbound.
  std::vector<Cell> hcells;
  std::vector<uint32_t> init_vars;
  Cell key0 = 0;               // first-argument index key (0: variable / no arguments)
  uint64_t born = 0;           // generation it became visible
  uint64_t died = UINT64_MAX;  // generation it was retracted
  uint64_t id = 0;
  int64_t pos = 0;             // position in its predicate's ClauseStore
  Predicate* pred = nullptr;
  bool local = false;          // engine-local (candidate) clause
  /// The body starts with a cut (`h :- !, ...`): once the head matches, the clause's
  /// alternatives are cut, so a call may try the head before it leaves a choicepoint.
  bool neck_cut = false;
  Atom file{};                 // source file and line when consulted (line 0: unknown)
  uint32_t line = 0;
  // --- compiled head (head_code.cpp): the head's unification as instructions (HeadOp),
  // run by Machine::run_head_code in place of unify_head_arg over `hcells`: hcode_len
  // words at hcode_ptr, which points into hcode_small when they fit (no allocation for
  // most asserted facts) or else into hcode_big. hcode_len is 0 when the head is not
  // compiled (no arguments, more than kHeadCodeMaxArity of them, or over
  // kHeadCodeMaxWords). hcode_ptr points into the clause itself: a Clause is never copied.
  const Cell* hcode_ptr = nullptr;
  uint32_t hcode_len = 0;
  static constexpr size_t kSmallCode = 4;
  Cell hcode_small[kSmallCode];
  std::vector<Cell> hcode_big;
  // --- compiled body goals (body_code.cpp): one record per entry of `goals` (null for
  // facts); bgoals[i].shape is BodyGoal::kNone where goal i is not compiled.
  std::unique_ptr<BodyGoal[]> bgoals;
  Clause() = default;
  Clause(const Clause&) = delete;
  Clause& operator=(const Clause&) = delete;
  bool erased() const { return died != UINT64_MAX; }
  bool visible(uint64_t gen) const { return born <= gen && gen < died; }
};

/// A sequence growing at both ends (asserta/assertz) and shrinking at the front, whose
/// positions stay valid meanwhile: position p is data_[p - base_], and positions increase
/// in sequence order. The storage moves (growing at the front, giving back a consumed
/// front) but positions never change.
template <typename T>
class TwoEnded {
 public:
  int64_t begin() const { return base_ + static_cast<int64_t>(head_); }
  int64_t end() const { return base_ + static_cast<int64_t>(data_.size()); }
  T at(int64_t p) const { return data_[static_cast<size_t>(p - base_)]; }
  int64_t push_back(T v) { data_.push_back(v); return end() - 1; }
  int64_t push_front(T v) {
    if (head_ == 0) grow_front();
    data_[--head_] = v;
    return begin();
  }
  void pop_front() {
    ++head_;
    if (head_ >= 64 && head_ * 2 >= data_.size()) {
      data_.erase(data_.begin(), data_.begin() + static_cast<std::ptrdiff_t>(head_));
      base_ += static_cast<int64_t>(head_);
      head_ = 0;
    }
  }
  size_t size() const { return data_.size() - head_; }
  bool empty() const { return size() == 0; }
  void clear() { data_ = {}; base_ = 0; head_ = 0; }  // and gives the memory back
  void reserve_back(size_t n) { data_.reserve(n); }
  /// Keeps, in order, the elements for which `keep(v)` is true (it may rewrite v); the
  /// sequence then starts at position 0. The storage is kept unless it is mostly empty.
  template <typename F>
  void retain(F&& keep) {
    size_t out = 0;
    for (size_t i = head_; i < data_.size(); ++i) {
      T v = data_[i];
      if (keep(v)) data_[out++] = v;
    }
    data_.resize(out);
    if (out * 4 < data_.capacity()) data_.shrink_to_fit();
    base_ = 0;
    head_ = 0;
  }

 private:
  void grow_front() {
    size_t extra = std::max<size_t>(4, data_.size());
    std::vector<T> d(extra + data_.size());
    std::copy(data_.begin(), data_.end(), d.begin() + static_cast<std::ptrdiff_t>(extra));
    data_.swap(d);
    head_ = extra;
    base_ -= static_cast<int64_t>(extra);
  }
  std::vector<T> data_;
  int64_t base_ = 0;
  size_t head_ = 0;
};

/// A predicate's clauses in order. Retracted clauses stay (invisible to calls of later
/// generations) until the predicate is compacted, which happens only while no call holds a
/// cursor into it; `skip` is a position before which every clause is retracted, where new
/// calls start.
struct ClauseStore : TwoEnded<Clause*> {
  int64_t skip = 0;
};

/// Positions of clauses (into the ClauseStore) in order, with the same `skip` rule.
struct PosList : TwoEnded<int64_t> {
  int64_t skip = 0;
};

/// Index keys (non-zero cells) to their position lists: open addressing with linear
/// probing in a power-of-two table at most half full, hashed by one multiplication (a call
/// looks a key up without a division or a chain walk). Each list is allocated on its own,
/// so a cursor's pointer to it stays valid while other keys are added or the table grows.
class KeyTable {
 public:
  KeyTable() = default;
  KeyTable(const KeyTable&) = delete;
  KeyTable& operator=(const KeyTable&) = delete;
  ~KeyTable() {
    for (Slot& s : slots_) delete s.list;
  }
  /// The list of `key`, or nullptr.
  PosList* find(Cell key) const {
    if (slots_.empty()) return nullptr;
    for (size_t i = home(key);; i = (i + 1) & mask_) {
      const Slot& s = slots_[i];
      if (s.key == key) return s.list;
      if (!s.key) return nullptr;
    }
  }
  /// The list of `key`, created empty when there is none.
  PosList& get(Cell key) {
    if (PosList* l = find(key)) return *l;
    if ((count_ + 1) * 2 > slots_.size()) grow();
    size_t i = home(key);
    while (slots_[i].key) i = (i + 1) & mask_;
    slots_[i] = Slot{key, new PosList()};
    ++count_;
    return *slots_[i].list;
  }
  /// Drops the list of `key` (no cursor may point to it).
  void erase(Cell key) {
    if (slots_.empty()) return;
    size_t i = home(key);
    while (slots_[i].key != key) {
      if (!slots_[i].key) return;
      i = (i + 1) & mask_;
    }
    delete slots_[i].list;
    --count_;
    // Backward-shift deletion: move up each later entry of the run whose home slot is
    // not cyclically within (i, j], so that every key stays reachable from its home.
    for (size_t j = (i + 1) & mask_; slots_[j].key; j = (j + 1) & mask_) {
      size_t k = home(slots_[j].key);
      bool stays = i <= j ? (i < k && k <= j) : (i < k || k <= j);
      if (stays) continue;
      slots_[i] = slots_[j];
      i = j;
    }
    slots_[i] = Slot{};
  }
  size_t size() const { return count_; }
  /// Keeps the lists for which `keep(list)` is true (it may rewrite the list) and drops the
  /// others; the table is rebuilt at the size the kept ones need. No cursor may point to a
  /// dropped list.
  template <typename F>
  void retain(F&& keep) {
    std::vector<Slot> old;
    old.swap(slots_);
    size_t kept = 0;
    for (Slot& s : old) {
      if (!s.key) continue;
      if (keep(*s.list)) {
        ++kept;
      } else {
        delete s.list;
        s = Slot{};
      }
    }
    count_ = 0;
    mask_ = 0;
    shift_ = 64;
    if (!kept) return;
    size_t n = 8;
    while (n < kept * 2) n *= 2;
    rehash(old, n);
    count_ = kept;
  }

 private:
  struct Slot {
    Cell key = 0;
    PosList* list = nullptr;
  };
  size_t home(Cell key) const {
    return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
  }
  void grow() {
    std::vector<Slot> old;
    old.swap(slots_);
    rehash(old, old.empty() ? 8 : old.size() * 2);
  }
  // The table at `n` slots (a power of two) holding `old`'s lists.
  void rehash(const std::vector<Slot>& old, size_t n) {
    slots_.assign(n, Slot{});
    mask_ = n - 1;
    shift_ = 64 - std::countr_zero(n);
    for (const Slot& s : old) {
      if (!s.key) continue;
      size_t i = home(s.key);
      while (slots_[i].key) i = (i + 1) & mask_;
      slots_[i] = s;
    }
  }
  std::vector<Slot> slots_;
  size_t mask_ = 0;
  int shift_ = 64;
  size_t count_ = 0;
};

/// Index of a predicate's clauses on one argument position, kept up to date by every
/// assert: for each key the positions of the clauses whose argument has that key, and the
/// positions of the clauses whose argument is a variable (they match every key). A call
/// merges the two lists by position, so clause order is kept.
struct ArgIndex {
  KeyTable by_key;
  PosList vars;
};

enum class Control : uint8_t {
  None, Conj, True, Cut, Disj, IfThen, SoftIf, Not, Call, Catch, Findall, Fail, Throw
};

using DetFn = bool (*)(Machine&, Cell* args);
/// Nondeterministic builtin: `state` is 0 on the first call; return kFail, kLast (succeeded,
/// no more solutions) or kMore (succeeded; call again on backtracking with the new state).
using NondetFn = int (*)(Machine&, Cell* args, uint64_t& state);
enum : int { kFail = 0, kLast = 1, kMore = 2 };

/// One entry of the builtin table: the table is the documentation (`ilp builtins`).
struct BuiltinDef {
  const char* name;
  uint32_t arity;
  DetFn det;
  NondetFn nondet;
  Control control;
  const char* mode;  // e.g. "+atom, -integer"
  const char* doc;
  /// is/2 (1) or an arithmetic comparison (=:= 2, =\= 3, < 4, > 5, =< 6, >= 7): a call
  /// from a clause body whose operands are small integers is evaluated from the clause's
  /// cells, without building the expression on the heap (Machine::quick_arith). From
  /// kQuickUnify on (builtins.hpp): a type test, =/2, ==/2, \==/2, arg/3 or functor/3 run
  /// from the clause's cells in their usual modes (Machine::quick_builtin).
  uint8_t arith = 0;
};

struct Predicate {
  Functor functor;
  ClauseStore clauses;
  size_t live = 0;              // clauses not erased
  size_t dead = 0;              // erased clauses still in `clauses`
  size_t compact_floor = 0;     // no compaction attempt before `dead` reaches this
  bool compact_pending = false; // a compaction was blocked by a cursor: retried when idle
  size_t trim_floor = 0;        // no attempt to drop the retracted front before this many
  bool dynamic = false;
  bool defined = false;         // declared or has had clauses: calling it never raises
  bool system = false;          // part of the system library: not listed, not redefinable
  bool discontiguous = false;
  const BuiltinDef* builtin = nullptr;
  static constexpr int kIndexedArgs = 4;
  std::mutex index_mutex;       // building an index (readers build them lazily)
  std::atomic<ArgIndex*> index[kIndexedArgs] = {};
  std::unique_ptr<ArgIndex> owned_index[kIndexedArgs];
};

/// The occurs_check flag: unifications of `=/2` and of clause heads fail (True) or raise
/// error(occurs_check(Var, Term), _) (Error) where a variable would be bound to a term that
/// contains it.
enum class OccursCheck : uint8_t { False = 0, True = 1, Error = 2 };

struct Flags {
  DoubleQuotes double_quotes = DoubleQuotes::Codes;
  bool unknown_error = true;   // unknown = error | fail | warning (warning: fail quietly)
  bool unknown_warning = false;
  OccursCheck occurs_check = OccursCheck::False;
};

class ProgramImpl {
 public:
  ProgramImpl();
  ~ProgramImpl();

  Predicate* lookup(Functor f) const {
    return f.id < by_functor_.size() ? by_functor_[f.id] : nullptr;
  }
  Predicate* lookup_atom(Atom a) const {
    return a.id < by_atom_.size() ? by_atom_[a.id] : nullptr;
  }
  Predicate* get_or_create(Functor f);

  /// Adds a compiled clause; `front` = asserta.
  void add(std::unique_ptr<Clause> c, bool front);
  /// Marks a clause retracted at a new generation.
  void erase(Clause* c);
  /// Removes every clause of a predicate (abolish / reconsult).
  void wipe(Predicate* p);
  /// Before a user's clause or declaration for `p`: a library predicate ISO does not
  /// define yields (its library clauses are dropped and it becomes the user's, as SWI's
  /// library predicates do). False, nothing changed, for a builtin or an ISO predicate
  /// of the library (the caller raises permission_error).
  bool yield_to_user(Predicate* p);
  Clause* by_id(uint64_t id) const;
  static Functor functor_of_head(const Clause* c);

  /// The index of `p` on argument `arg`, built on first use.
  const ArgIndex* index_for(Predicate* p, int arg);
  /// Sets up `cur` for a call of `p` (may be nullptr) with heap arguments `args`: the
  /// current generation, the first argument's key, and the index list of the first bound
  /// argument among the first four when `p` has enough clauses.
  inline void open_cursor(ClauseCursor& cur, Predicate* p, const Cell* args, uint32_t arity);
  void open_indexed(ClauseCursor& cur, Predicate* p, const Cell* args, uint32_t arity);
  /// Compacts `p` (drops its retracted clauses, rebuilds its indexes) when enough of them
  /// have accumulated, or drops the retracted clauses at its front (a queue), when no call
  /// of any registered machine holds a cursor into it. Only called where no cursor of the
  /// caller is on the C++ stack.
  void maybe_compact(Predicate* p);
  /// Once no query is open: compacts the predicates whose compaction a cursor blocked,
  /// and frees retracted rules (frames may point into their bodies until then). The API
  /// reports queries opening and closing; the last one closing does this.
  void release_retired();
  void query_opened();
  void query_closed();
  void register_machine(Machine* m);
  void unregister_machine(Machine* m);
  struct Stats {
    size_t live = 0;     // clauses
    size_t stored = 0;   // store entries: live clauses and retracted ones not yet dropped
    size_t retired = 0;  // retracted rules dropped from their stores, awaiting release
    uint64_t compactions = 0;
  };
  Stats stats() const;

  uint64_t generation() const { return generation_.load(std::memory_order_acquire); }

  OperatorTable ops;
  Flags flags;
  /// Body goals of clauses compiled from now on get BodyGoal records (tests turn it off).
  bool compile_bodies = true;
  std::unordered_map<std::string, StoredTerm> user_flags;  // set_prolog_flag on unknown names
  std::atomic<uint64_t> next_clause_id{1};
  std::vector<Predicate*> predicates_in_order;  // creation order, for listing
  size_t user_clause_count = 0;
  bool loading_system = false;
  /// Source files consulted (as opened), for ensure_loaded/1.
  void note_loaded(const std::string& path) { loaded_files_.insert(canonical_path(path)); }
  bool was_loaded(const std::string& path) const {
    return loaded_files_.count(canonical_path(path)) != 0;
  }

 private:
  static std::string canonical_path(const std::string& path);
  std::unordered_set<std::string> loaded_files_;
  std::vector<Predicate*> by_functor_;
  std::vector<Predicate*> by_atom_;  // arity-0 predicates by atom id
  std::vector<std::unique_ptr<Predicate>> owned_preds_;
  std::unordered_map<uint64_t, Clause*> clause_by_id_;
  std::atomic<uint64_t> generation_{1};
  // Clauses are owned by their predicate's store; retracted rules move here at compaction.
  std::vector<Clause*> retired_;
  std::vector<Predicate*> pending_;  // compaction blocked by a cursor
  size_t open_queries_ = 0;          // API queries open, all engines (machines_mutex_)
  void idle_cleanup();               // with machines_mutex_ held
  uint64_t compactions_ = 0;
  mutable std::mutex machines_mutex_;
  std::vector<Machine*> machines_;
  void compact(Predicate* p);
  void trim_front(Predicate* p);
  void drop(Clause* c);
  void rebuild_index(Predicate* p, int arg);
};

/// The index key of a heap term (0 for an unbound variable).
inline Cell heap_index_key(Cell a) {
  a = deref(a);
  switch (tag_of(a)) {
    case kAtm: case kInt: return a;
    case kStr: return *ptr_of(a);
    case kFlt: case kBig: return (*ptr_of(a) & ~kTagMask) | tag_of(a);
    default: return 0;
  }
}

/// The index key of a clause's argument `arg` (0 when it is a variable).
Cell clause_arg_key(const Clause* c, int arg);

/// ',', ';', '->' or '*->': the control constructs whose arguments are goals in a body.
inline bool is_control_functor(Cell fun) {
  return fun == make_fun(functors::comma2, 2) || fun == make_fun(functors::semicolon2, 2) ||
         fun == make_fun(functors::arrow2, 2) || fun == make_fun(functors::soft_arrow2, 2);
}

/// The tag of a first occurrence in Clause::hcells (kFirst n: payload n). A FUN header
/// never stands in an argument position, so the tag is free there.
inline constexpr Tag kFirst = kFun;

/// Fills `c->hcells` and `c->init_vars` from its stored head and `heap_head`, the heap term
/// it was stored from (compile_clause does this).
void mark_first_occurrences(Machine& m, Cell heap_head, Clause* c);

/// Builds the stored form of a clause term (H :- B or H) from the heap; validates it and
/// raises ISO errors (instantiation_error, type_error(callable, ...)).
std::unique_ptr<Clause> compile_clause(Machine& m, Cell term, bool local);

// ---------------------------------------------------------------------------------------
// Compiled clause heads (head_code.cpp; run by Machine::run_head_code in solver.cpp)
//
// A head argument compiles to one instruction word (op | argument << 8 | variable << 16),
// a compound argument to Struct with its FUN header in the next word and one sub-
// instruction per argument of it; a constant's cell follows its instruction. Deeper
// subterms and floats/bignums keep their stored cells (in Clause::hcells or cells) and run
// the interpreter's unify_head / load on them. The code does exactly what unify_head_arg
// does over the same cells, in the same order; it is not used under the occurs check.
enum class HeadOp : uint8_t {
  First,   // first occurrence: env[v] = A[a]
  Var,     // later occurrence: unify env[v] with A[a]
  Const,   // atom or small integer (next word) against A[a]
  Struct,  // compound (header next word) against A[a], then arity sub-instructions
  Term,    // any other stored cell (next word) against A[a], by unify_head_arg
  // sub-instructions of Struct, one per argument of the compound
  UFirst,  // first occurrence
  UVar,    // later occurrence
  UConst,  // atom or small integer (next word)
  UTerm,   // a stored cell (next word): unify_head (read) or load (write)
  // a list cell [X|Y] whose X and Y are variables, each a first (F) or later (V)
  // occurrence: one word, op | argument << 8 | X's variable << 16 | Y's variable << 40
  ListFF,
  ListFV,
  ListVF,
  ListVV,
};
inline constexpr uint64_t kHeadListMaxVar = (uint64_t(1) << 24) - 1;
inline uint64_t head_var2_of(Cell ins) {
  return ins >> 40;
}
inline constexpr uint32_t kHeadCodeMaxArity = 255;
inline constexpr size_t kHeadCodeMaxWords = 1024;
inline constexpr Cell head_ins(HeadOp op, uint32_t arg, uint64_t var) {
  return Cell(op) | (Cell(arg) << 8) | (var << 16);
}
inline HeadOp head_op(Cell ins) {
  return static_cast<HeadOp>(ins & 0xff);
}
inline uint32_t head_arg(Cell ins) {
  return static_cast<uint32_t>((ins >> 8) & 0xff);
}
inline uint64_t head_var_of(Cell ins) {
  return ins >> 16;
}
inline uint64_t head_var1_of(Cell ins) {
  return (ins >> 16) & kHeadListMaxVar;
}
/// Fills `c->hcode` from its head cells (after mark_first_occurrences).
void compile_head_code(Clause* c);
/// Fills `c->bgoals` from its goals; `enabled` false leaves every goal uncompiled (tests
/// compare the two paths).
void compile_body_code(const ProgramImpl& prog, Clause* c, bool enabled);

// ---------------------------------------------------------------------------------------
// The machine

enum class FrameKind : uint8_t {
  Goal,            // call `goal`
  Done,            // a solution of the current run
  IteThen,         // condition succeeded: cut to aux, go on
  SoftThen,        // *-> condition succeeded: disable choicepoint aux
  NotFail,         // \+ goal succeeded: cut to aux and fail
  CatchExit,       // catch goal exited: deactivate catch choicepoint aux
  FindallCollect,  // findall goal succeeded: store the template (goal) and fail
  PopBarrier,      // call_cleanup-free barrier removal for nested runs
};

struct Frame {
  Cell goal = 0;
  Cell* env = nullptr;  // clause variable frame when `goal` is stored, else nullptr
  const Clause* clause = nullptr;  // owner of a stored goal (for its cells)
  uint32_t next = 0;
  uint32_t cut_b = 0;   // choicepoint height to cut back to
  uint32_t depth = 0;
  uint32_t aux = 0;
  FrameKind kind = FrameKind::Goal;
};

enum class CpKind : uint8_t { Barrier, Clauses, Alt, Redo, Catch, Findall, Disabled };

/// Where a call stands in its candidate clauses: the program's (the whole store, or an
/// index's key list merged by position with its variable list) and then the engine-local
/// ones. Positions stay valid while clauses are added; a predicate is compacted only while
/// no cursor into it exists.
struct ClauseCursor {
  Predicate* pred;
  const PosList* keyed;  // indexed: clauses with the call's key (may be nullptr)
  const PosList* vars;   // indexed: clauses with a variable there; nullptr: store
  int64_t pos, end;      // the store, or `keyed`
  int64_t vpos, vend;    // `vars`
  const std::vector<Clause*>* local;
  uint32_t local_pos;
  uint64_t gen;  // the call's generation (logical update view)
  Cell key;      // first-argument key of the call (0: unbound)

  ClauseCursor()
      : pred(nullptr), keyed(nullptr), vars(nullptr), pos(0), end(0), vpos(0), vend(0),
        local(nullptr), local_pos(0), gen(0), key(0), ahead(nullptr), primed(false) {}
  /// A cursor into nothing whose positions are left unset: every choicepoint has one,
  /// and only a clause choicepoint (open_store, or a whole cursor assigned) or a builtin
  /// that opens it (redo_cursor) reads more than `pred` and the look-ahead.
  struct Unset {};
  explicit ClauseCursor(Unset) : pred(nullptr), ahead(nullptr), primed(false) {}
  /// Iterates positions [from, to) of `p`'s store (no index, no local clauses) from the
  /// start.
  void open_store(Predicate* p, uint64_t generation, Cell first_key, int64_t from, int64_t to) {
    pred = p;
    keyed = nullptr;
    vars = nullptr;
    pos = from;
    end = to;
    local = nullptr;
    gen = generation;
    key = first_key;
    primed = false;
  }

  /// The next clause that may match, or nullptr. The cursor looks one candidate ahead, so
  /// after next() `has_next()` says whether another one follows (a call that has no other
  /// candidate leaves no choicepoint) without scanning twice.
  Clause* next() {
    Clause* c = primed ? ahead : scan();
    ahead = c ? scan() : nullptr;
    primed = true;
    return c;
  }
  /// After next(): is there another candidate?
  bool has_next() const { return ahead != nullptr; }

 private:
  Clause* ahead;
  bool primed;
  Clause* scan() {
    if (pred) {
      if (!vars) {
        while (pos < end) {
          Clause* c = pred->clauses.at(pos++);
          if (!c->visible(gen)) continue;
          if (key && c->key0 && c->key0 != key) continue;
          return c;
        }
      } else {
        for (;;) {
          int64_t p;
          if (pos < end) {
            p = keyed->at(pos);
            if (vpos < vend) {
              int64_t q = vars->at(vpos);
              if (q < p) { p = q; ++vpos; } else { ++pos; }
            } else {
              ++pos;
            }
          } else if (vpos < vend) {
            p = vars->at(vpos++);
          } else {
            break;
          }
          Clause* c = pred->clauses.at(p);
          if (!c->visible(gen)) continue;
          if (key && c->key0 && c->key0 != key) continue;
          return c;
        }
      }
    }
    if (local) {
      while (local_pos < local->size()) {
        Clause* c = (*local)[local_pos++];
        if (c->erased()) continue;
        if (key && c->key0 && c->key0 != key) continue;
        return c;
      }
    }
    return nullptr;
  }
};

/// Does a call scan the predicate's store (call_few_clauses) rather than open an index? A
/// store of under kIndexFrom live clauses is never indexed (open_cursor). A call with a
/// bound first argument scans a store of up to kScanFrom clauses too: the scan filters by
/// the same first-argument key the index would use first, so it finds the same candidates,
/// and by callgrind a clause passed over costs about 10 instructions against about 300 for
/// opening the index and its cursor (deriv's d/3, 10 clauses). Those clauses are counted
/// with the retracted ones the scan would pass (a compaction put off by an open call may
/// leave many). Without a first-argument key the index may use a later argument, which the
/// scan cannot.
inline constexpr uint32_t kIndexFrom = 8, kScanFrom = 32;
inline bool scan_clauses(const Predicate* pred, const Cell* args, uint32_t arity) {
  if (pred->live < kIndexFrom) return true;
  const ClauseStore& st = pred->clauses;
  return st.end() - std::max(st.begin(), st.skip) < kScanFrom && arity &&
         heap_index_key(args[0]) != 0;
}

inline void ProgramImpl::open_cursor(ClauseCursor& cur, Predicate* pred, const Cell* args,
                                     uint32_t arity) {
  cur = ClauseCursor{};
  cur.pred = pred;
  cur.gen = generation();
  cur.key = arity ? heap_index_key(args[0]) : 0;
  if (!pred) return;
  const ClauseStore& st = pred->clauses;
  cur.pos = std::max(st.begin(), st.skip);
  cur.end = st.end();
  if (pred->live >= kIndexFrom && arity) open_indexed(cur, pred, args, arity);
}

struct ChoicePoint {
  ChoicePoint() = default;
  /// As push_cp makes them: the clause cursor unset (ClauseCursor::Unset), which saves
  /// zeroing its 96 bytes on every choicepoint.
  struct Bare {};
  explicit ChoicePoint(Bare) : cur(ClauseCursor::Unset{}) {}
  CpKind kind = CpKind::Barrier;
  Cell* h = nullptr;
  uint32_t trail_top = 0;
  uint32_t frames_top = 0;
  uint32_t args_base = 0;  // saved goal arguments live in args_stack_[args_base ..]
  uint32_t arity = 0;
  uint32_t cont = 0;       // continuation frame
  uint32_t cut_b = 0;
  uint32_t depth = 0;
  // Clauses: iteration state
  ClauseCursor cur;
  // Alt: the alternative frame's goal; Catch: catcher + recovery; Findall: template
  Cell goal = 0;
  Cell* env = nullptr;
  const Clause* clause = nullptr;
  Cell goal2 = 0;
  Cell* flag = nullptr;    // Catch: bound when the catch goal has exited
  // Redo
  const BuiltinDef* builtin = nullptr;
  uint64_t state = 0;
  uint32_t collector = 0;  // Findall
};

/// A Prolog exception in flight inside C++ code: the ball is a heap term.
struct PrologThrow {
  Cell ball;
};

/// halt/0,1: unwinds everything; the API reports the exit code.
struct HaltRequest {
  int code = 0;
};

/// One open stream.
struct Stream {
  std::string alias;
  std::string path;
  bool input = false;
  bool is_std = false;       // user_input / user_output / user_error
  std::ostream* out = nullptr;
  std::unique_ptr<std::ostream> owned_out;
  std::string text;          // input: whole content read so far
  size_t offset = 0;         // input: read position
  bool eof_seen = false;
  bool past_eof = false;
  bool reposition = false;
  bool eof_action_error = false;  // eof_action(error)
  uint32_t line = 1;
  uint32_t col = 0;
  bool open = true;
  bool binary = false;
  std::string mode;          // read, write or append ("" for the standard streams)
  uint64_t chars_out = 0;    // output: characters and bytes written (stream positions)
  uint64_t bytes_out = 0;
};

struct Limits2 {
  uint64_t max_inferences = 0;
  uint32_t max_depth = 0;
  Cell* heap_limit = nullptr;
  std::chrono::steady_clock::time_point deadline{};
  bool has_deadline = false;
};

class Machine {
 public:
  explicit Machine(ProgramImpl* prog);
  ~Machine();
  Machine(const Machine&) = delete;
  Machine& operator=(const Machine&) = delete;

  ProgramImpl& prog() { return *prog_; }

  // --- heap
  Cell* heap_base() const { return heap_base_; }
  Cell* top() const { return h_; }
  /// Allocates n cells; raises resource_error(memory) past the limit.
  Cell* alloc(size_t n) {
    if (static_cast<size_t>(heap_end_ - h_) < n) heap_overflow(n);
    Cell* p = h_;
    h_ += n;
    return p;
  }
  Cell new_var() {
    Cell* p = alloc(1);
    *p = make_ref(p);
    return *p;
  }
  Cell make_integer(int64_t v);
  Cell make_float(double v);
  Cell make_compound(Functor f, const Cell* args);
  Cell make_compound(const char* name, std::initializer_list<Cell> args);
  Cell make_list(const std::vector<Cell>& items, Cell tail);
  /// A list of n elements built in place on the heap (no vector of items beside it):
  /// item(i, slot) gives the i-th element, `slot` being its cell (an unbound variable is
  /// make_ref(slot)); item may not allocate.
  template <typename F>
  Cell build_list(size_t n, Cell tail, F&& item) {
    if (!n) return tail;
    if (n > static_cast<size_t>(heap_reserve_end_ - heap_base_) / 3) heap_overflow(SIZE_MAX);
    Cell* p = alloc(3 * n);
    for (size_t i = 0; i < n; ++i) {
      Cell* c = p + 3 * i;
      c[0] = kDotFun;
      c[1] = item(i, c + 1);
      c[2] = i + 1 < n ? make_str(c + 3) : tail;
    }
    return make_str(p);
  }
  bool get_integer(Cell c, int64_t& out) const;  // c dereferenced; false if not an integer
  double float_value(Cell c) const { return raw_to_double(*ptr_of(c)); }

  // --- binding
  void bind(Cell* var, Cell value) {
    *var = value;
    if (var < hb_) {
      if (trail_.full()) [[unlikely]]
        grow_trail(var);
      trail_.push_unchecked(var);
    }
  }
  bool unify(Cell a, Cell b);
  bool unify_occurs_check(Cell a, Cell b);
  /// Unification as `=/2` does it: with the occurs check when the occurs_check flag asks.
  bool unify_flagged(Cell a, Cell b) {
    if (occurs_mode_ != OccursCheck::False) [[unlikely]]
      return unify_checked(a, b, occurs_mode_);
    return unify(a, b);
  }
  /// Reads the occurs_check flag again (a top-level run's start and set_prolog_flag/2 do).
  void refresh_occurs_mode() {
    occurs_mode_ = prog_->flags.occurs_check;
    update_head_code();
  }
  bool occurs_checking() const { return occurs_mode_ != OccursCheck::False; }
  /// Head unification under the occurs_check flag: binds the unbound `var` to `t` unless t
  /// contains var (then false, or the error, per the flag). Out of line: the flag is rarely on.
  [[gnu::noinline, gnu::cold]] bool head_bind_checked(Cell* var, Cell t);
  /// unify() for head unification: with the occurs check when the flag asks for it.
  bool unify_head_pair(Cell a, Cell b);
  /// False if the term is a rational tree (has a cycle). Linear in its distinct compounds.
  bool is_acyclic(Cell t);
  /// The term's variables in depth-first order (only the first with stop_at_first); safe on
  /// cyclic and shared terms.
  void term_vars(Cell t, std::vector<Cell>& out, bool stop_at_first = false);
  /// Would a and b unify? Leaves no bindings.
  bool unify_probe(Cell a, Cell b);
  /// Unifies a[i] with b[i] for i < n as `=/2` does (under the occurs_check flag; under
  /// `error` a refusal raises), all or nothing: when one fails, or when not `keep`, no
  /// binding is left.
  bool unify_pairs_flagged(const Cell* a, const Cell* b, size_t n, bool keep);
  bool occurs_in(Cell* var, Cell term);
  /// Standard order: <0, 0, >0.
  int compare(Cell a, Cell b);
  bool variant(Cell a, Cell b);

  // --- stored terms
  /// Copies a heap term out; its unbound variables become VAR 0..n-1 (order of first
  /// occurrence). `vars`, if given, receives the heap variables in that order.
  void store(Cell term, StoredTerm& out, std::vector<Cell*>* vars = nullptr);
  /// Appends a heap term to `out` (same numbering rules, numbering continuing from
  /// out.nvars) and returns its stored root cell.
  /// With `shared`, sharing and cycles are kept (*shared set when the stored cells refer
  /// back; load such cells with load_shared); without, a cyclic term raises
  /// representation_error(cyclic_term).
  Cell store_append(Cell term, std::vector<Cell>& cells, uint32_t& nvars, bool* shared = nullptr);
  Cell store_append(Cell term, BoundedStack<Cell>& cells, uint32_t& nvars, bool* shared = nullptr);
  /// Instantiates a stored cell on the heap; VAR n maps to env[n] (fresh cells supplied by
  /// the caller, initialised unbound).
  Cell load(const Cell* base, Cell stored, Cell* env);
  Cell load(const StoredTerm& t);
  Cell load_shallow(const Cell* base, Cell stored, Cell* env, int budget);
  Cell load_deep(const Cell* base, Cell stored, Cell* env);
  /// Instantiates stored cells that may share compounds or contain cycles.
  Cell load_shared(const Cell* base, Cell stored, Cell* env);
  Cell copy_term(Cell t);

  // --- conversions
  Cell from_ast(const ast::Arena& arena, ast::NodeId id, std::vector<Cell>& var_cells);
  ast::NodeId to_ast(Cell t, ast::Arena& arena, std::unordered_map<Cell*, uint32_t>& names);
  std::string format(Cell t, const WriteOptions& opts);
  std::string format_q(Cell t) {
    WriteOptions o;
    o.quoted = true;
    o.numbervars = true;
    return format(t, o);
  }

  // --- errors: each builds error(Formal, Context) and throws PrologThrow
  [[noreturn]] void throw_term(Cell ball);
  [[noreturn]] void instantiation_error();
  [[noreturn]] void type_error(const char* type, Cell culprit);
  [[noreturn]] void domain_error(const char* domain, Cell culprit);
  [[noreturn]] void existence_error(const char* kind, Cell culprit);
  [[noreturn]] void permission_error(const char* action, const char* type, Cell culprit);
  [[noreturn]] void representation_error(const char* what);
  [[noreturn]] void evaluation_error(const char* what);
  [[noreturn]] void resource_error(const char* what);
  [[noreturn]] void syntax_error(const std::string& what);
  /// error(occurs_check(Var, Term), _), as SWI-Prolog raises it under occurs_check=error.
  [[noreturn]] void occurs_check_error(Cell var, Cell term);
  Cell indicator(Functor f);  // Name/Arity

  // --- running
  /// Runs `goal` (a heap term) from a fresh barrier: used for top-level queries.
  void start(Cell goal, const Limits& limits);
  /// Finds the next solution of the started query.
  Outcome resume();
  /// Drops the started query's choicepoints and bindings (back to before start()).
  void stop();
  /// Runs a goal to its first solution inside the current state (directives during
  /// consult): a nested run with its own barrier; bindings are kept on success.
  Outcome run_nested(Cell goal, const Limits& limits);
  bool running() const { return !runs_.empty(); }
  /// The cursor of the newest choicepoint: a nondeterministic builtin iterating clauses
  /// (retract/1, clause/2) keeps its position there, where compaction can see it.
  ClauseCursor& redo_cursor();
  /// Does a choicepoint hold a cursor into `p`? `cps` receives the number scanned.
  bool holds_cursor(const Predicate* p, size_t& cps) const;
  Cell* h_ = nullptr;  // heap top (public to the API layer for scratch marks)
  StoredTerm error_ball_;

  const StoredTerm& error_ball() const { return error_ball_; }
  uint64_t inferences() const { return inferences_; }
  /// Counts work a builtin does in proportion to its input as inferences, so that the
  /// inference limit bounds it (length/2 enumerating ever longer lists).
  void charge(uint64_t n) { inferences_ += n; }
  /// charge(), and inside a run the limits are checked when due (raises resource_error):
  /// for builtins whose work can outgrow the term sizes (a shared expression evaluated).
  void charge_checked(uint64_t n) {
    inferences_ += n;
    if (inferences_ >= next_check_ && !runs_.empty()) check_limits();
  }

  // --- loading
  bool consult_text(std::string_view text, const std::string& name, Diagnostics& diags);
  bool consult_path(const std::string& path, Diagnostics& diags);
  /// Handles one read clause: directive or clause to add.
  void load_clause(Cell term, const std::string& file, SourcePos pos, Diagnostics& diags,
                   std::vector<StoredTerm>& initialization);
  void add_clause_term(Cell term, bool front, const std::string* file = nullptr,
                       uint32_t line = 0);
  /// use_module/ensure_loaded of a library, module/2, table/1, initialization/2.
  bool compat_directive(Cell goal, const Location& loc, Diagnostics& diags,
                        std::vector<StoredTerm>& initialization);

  // --- local clauses
  std::unordered_map<uint32_t, std::vector<Clause*>> local_clauses;
  /// Does `local_clauses` hold clauses for `f`? A flag per functor id, so that a call of
  /// any other predicate (the background, while a learner tests a local candidate clause)
  /// takes the path for predicates without local clauses and never searches the map.
  bool has_local(Functor f) const { return f.id < local_flags_.size() && local_flags_[f.id]; }
  void set_has_local(Functor f, bool has) {
    if (local_flags_.size() <= f.id) local_flags_.resize(f.id + 1 + f.id / 2, 0);
    local_flags_[f.id] = has;
  }
  std::vector<std::unique_ptr<Clause>> owned_local;

  // --- streams
  std::vector<std::unique_ptr<Stream>> streams;
  int cur_in = 0, cur_out = 1;
  std::ostream* user_out = nullptr;
  std::ostream* user_err = nullptr;
  int stream_of(Cell s, bool output);  // resolves alias or '$stream'(N); raises
  Cell stream_term(int index);
  Stream& out_stream(Cell s) { return *streams[stream_of(s, true)]; }
  void write_out(int stream, std::string_view text);

  // --- misc state used by builtins
  std::vector<StoredTerm> global_vars_store;
  std::unordered_map<uint32_t, StoredTerm> global_vars;  // nb_setval copies by atom id
  /// b_setval/2: one slot per key (its address never changes) holding a heap term, or 0
  /// when the key's value is its nb_setval copy. Assignments are undone on backtracking.
  std::unordered_map<uint32_t, std::unique_ptr<Cell>> b_slots;
  /// *slot = value, restored to its old value when execution backtracks past this point:
  /// the trail gets an entry (an odd number: the index into value_trail_ * 2 + 1).
  void assign_trailed(Cell* slot, Cell value) {
    trail_.push_back(reinterpret_cast<Cell*>((value_trail_.size() << 1) | 1));
    value_trail_.emplace_back(slot, *slot);
    *slot = value;
  }
  /// Truncates the trail to `mark` without undoing its bindings (the heap above them is
  /// being discarded), restoring the trailed assignments among the dropped entries.
  void drop_trail(size_t mark);
  uint64_t random_state = 0x9E3779B97F4A7C15ull;
  std::string consult_dir;  // directory of the file being consulted
  std::vector<Cell> scratch;  // reusable by builtins (not across calls that can re-enter)
  uint64_t default_heap_cap = 0;
  std::unordered_map<uint32_t, uint32_t> char_conversions;  // char_conversion/2 table

  // --- where an uncaught error arose (for messages naming the user predicate)
  /// "p/1 (file.pl:3)" for the user clause running when the last uncaught error was
  /// raised, or "" when it arose outside any user clause.
  std::string error_where;
  /// Binds an unbound Context of error(Formal, Context) to context(Name/Arity, _) for the
  /// builtin that raised it.
  void fill_error_context(const BuiltinDef* b, Cell ball);
  /// Remembers the user clause in which a ball is being thrown (cheap; see error_where).
  void note_throw_site();
  std::string throw_site_text() const;
  const Clause* last_owner_ = nullptr;  // owner and continuation of the last call
  uint32_t last_next_ = 0;
  const Clause* last_user_ = nullptr;   // user clause of the last goal called from one
  const Clause* throw_clause_ = nullptr;

  // --- garbage collection (gc.cpp)
  struct GcConfig {
    bool enabled = true;
    uint64_t min_growth = uint64_t(1) << 18;  // cells allocated between collections, at least
    bool proportional = true;  // also wait for as many cells as were live after the last one
  };
  struct GcStats {
    uint64_t collections = 0;
    uint64_t reclaimed_cells = 0;
    uint64_t peak_heap_cells = 0;  // sampled at collections, limit checks and solutions
  };
  GcConfig gc_config;
  GcStats gc_stats;
  /// Heap cells the API layer holds (the query's variables): kept alive and forwarded.
  /// Collection only happens while this is set (a top-level query is running).
  std::vector<Cell*>* gc_root_cells = nullptr;
  /// A heap address the API layer holds (where the query's goal starts): forwarded.
  Cell** gc_heap_mark = nullptr;
  void note_peak();
  /// Memory in use, in cells: the heap up to its top, and the capacity reserved by the
  /// frames, choicepoints, trail, saved arguments and findall collectors — what the memory
  /// limit bounds.
  size_t memory_used() const;
  /// The bytes the stacks may still add under the cap (BoundedStack's growth rule).
  size_t stack_room() const;
  /// Gives back what every stack holds beyond its size (`all`), or what a stack holds beyond
  /// twice its size when that is more than half of it (not `all`: no churn near a size).
  void trim_stacks(bool all);
  /// A stack may not grow: resource_error(memory).
  [[noreturn]] void stack_refused();
  /// The stacks' reservation changed.
  void stacks_changed() { update_heap_end(); }

 private:
  friend class onlooker::logic::EngineImpl;
  friend class onlooker::logic::Query;
  friend class onlooker::logic::Engine;
  /// alloc(n) found no room: returns when trimming the stacks made room, else raises.
  [[noreturn]] void heap_overflow(size_t n);
  /// The trail is full: grows it, or unbinds `var` (bound, not yet trailed) and raises.
  [[gnu::noinline, gnu::cold]] void grow_trail(Cell* var);
  /// Are there n cells of room on the heap (after trimming the stacks if needed)?
  bool heap_room(size_t n);
  bool unify_work(Cell a, Cell b, bool occurs_check);
  // --- unification, comparison and binding fast paths (terms.cpp, builtins_arith.cpp)
  /// The argument pairs of two compounds (px, py: their headers): variables and constants
  /// settled in one loop, a pair of compounds through unify_work.
  bool unify_args(Cell* px, Cell* py, bool occurs_check);
  /// compare() of two dereferenced terms that are not both compounds.
  int compare_simple(Cell x, Cell y) const;
  /// The trail was full when `var` was bound: grows it (grow_trail) and trails var; true.
  [[gnu::noinline, gnu::cold]] bool trail_grown(Cell* var);
  /// bind() with the full trail's growth out of line (trail_grown): no registers to save for it.
  void bind_quick(Cell* var, Cell value) {
    *var = value;
    if (var < hb_) {
      if (trail_.full()) [[unlikely]] {
        trail_grown(var);
        return;
      }
      trail_.push_unchecked(var);
    }
  }
  // ---
  // unify_work per the flag's value: under Error, a refusal by the occurs check raises.
  bool unify_checked(Cell a, Cell b, OccursCheck oc);
  template <typename Cells>
  Cell store_impl(Cell term, Cells& cells, uint32_t& nvars, bool* shared, std::vector<Cell*>* vars);
  ast::NodeId to_ast_cut(Cell t, ast::Arena& arena, std::unordered_map<Cell*, uint32_t>& names,
                         const std::unordered_map<Cell*, ast::NodeId>* cut, size_t& budget);
  Outcome solve();
  bool backtrack();   // false when the current run's barrier was reached
  void cut_to(uint32_t height);
  bool handle_throw(Cell ball);  // true: caught, execution continues
  void push_cp(CpKind kind, uint32_t cont);
  uint32_t push_frame(Cell goal, Cell* env, const Clause* clause, uint32_t next, uint32_t cut_b,
                      uint32_t depth, FrameKind kind = FrameKind::Goal, uint32_t aux = 0);
  void check_limits();
  // gi: 1 + the goal's index in owner->goals when it is a clause's top-level body goal
  // (its BodyGoal record), else 0.
  bool call_goal(Cell goal, Cell* env, const Clause* owner, uint32_t next, uint32_t cut_b,
                 uint32_t depth, uint32_t gi);
  bool try_clauses(ChoicePoint* retry, Predicate* pred, Functor f, Cell* args, uint32_t arity,
                   uint32_t next, uint32_t depth);
  [[gnu::noinline]] bool call_neck_cut(Clause* c, Predicate* pred, Cell* args, uint32_t arity,
                                       uint32_t next, uint32_t depth, int64_t pos, Cell key);
  void open_scan_choicepoint(Predicate* pred, uint64_t gen, Cell key, int64_t pos, int64_t end,
                             Cell* args, uint32_t arity, uint32_t next, uint32_t depth,
                             uint32_t cut_b);
  bool call_few_clauses(Predicate* pred, Cell* args, uint32_t arity, uint32_t next, uint32_t depth);
  // --- compiled heads (see HeadOp): on unless a test turns them off
 public:
  void set_head_code(bool on) {
    head_code_on_ = on;
    update_head_code();
  }

 private:
  bool head_code_on_ = true;
  bool head_code_ok_ = true;  // head_code_on_ and no occurs check: compiled heads run
  void update_head_code() { head_code_ok_ = head_code_on_ && occurs_mode_ == OccursCheck::False; }
  bool run_head_code(const Clause* c, const Cell* base, const Cell* args, Cell* env);
  [[gnu::noinline]] bool interpret_head(const Clause* c, const Cell* base, const Cell* args,
                                        uint32_t arity, Cell* env);
  // --- end compiled heads
  bool unify_head(const Cell* base, Cell tmpl, Cell arg, Cell* env, int budget = 256);
  bool unify_head_arg(const Cell* base, Cell tmpl, Cell arg, Cell* env);
  /// A body goal of an arithmetic builtin (BuiltinDef::arith) on small integers, evaluated
  /// from its stored arguments: false when the operands are anything else (the general
  /// builtin then runs); otherwise `result` is whether the goal succeeded.
  bool quick_arith(const BuiltinDef* b, const Cell* base, const Cell* sub, Cell* env,
                   bool& result);
  // --- quick builtins (builtins_core.cpp)
  /// A body goal of a builtin with a quick kind (BuiltinDef::arith >= kQuickUnify) run from
  /// its stored arguments, without loading the argument registers or the builtin call: false
  /// when its arguments are not in the mode handled (the general builtin then runs, and
  /// raises what it raises); otherwise `result` is whether the goal succeeded.
  bool quick_builtin(const BuiltinDef* b, const Cell* base, const Cell* sub, Cell* env,
                     bool& result);
  /// quick_arith's dispatch of the kinds from kQuickUnify on (and the type tests).
  bool quick_other(const BuiltinDef* b, const Cell* base, const Cell* sub, Cell* env, bool& result);
  /// =/2 as quick_builtin runs it (its own function: the most frequent of them).
  bool quick_unify(const Cell* base, const Cell* sub, Cell* env, bool& result);
  // --- end quick builtins
  Cell build_stored(const Cell* base, const Cell* fun, Cell* env);
  Cell load_arg(const Cell* base, Cell tmpl, Cell* env);
  void check_callable_body(Cell goal);
  bool call_builtin(const BuiltinDef* b, Cell* args, uint32_t arity, uint32_t next,
                    uint32_t depth);
  bool call_control(Control c, Cell goal, Cell* sub, Cell* env, const Clause* owner,
                    uint32_t next, uint32_t cut_b, uint32_t depth);
  bool resolve_clause(Clause* c, Cell* args, uint32_t arity, uint32_t next, uint32_t cut_b,
                      uint32_t depth);
  void restore(const ChoicePoint& cp);
  void maybe_collect();
  void collect();
  void schedule_gc(size_t live, size_t scanned);

  ProgramImpl* prog_;
  // heap region (reserved once; never moves)
  Cell* heap_base_ = nullptr;
  Cell* heap_reserve_end_ = nullptr;
  Cell* heap_end_ = nullptr;        // current limit: the cap less what the stacks reserve
  Cell* cap_end_ = nullptr;         // the memory cap (heap and stacks together), as a heap address
  Cell* heap_dirty_end_ = nullptr;  // heap pages at or above this were never touched
  /// heap_end_ again after the cap or the stacks changed; the heap's pages the stacks now
  /// take are given back (past a slack), so resident memory stays within the cap.
  void update_heap_end();

  Cell* hb_ = nullptr;        // heap top of the newest choicepoint
  size_t reserved_cells_ = 0;

  // The stacks' capacity counts against the memory cap (bounded_stack.hpp).
  MemoryBudget budget_{this};
  bool untracked_store_ = false;  // handle_throw storing the ball: its marks are not counted
  BoundedStack<Cell*> trail_{&budget_};
  std::vector<std::pair<Cell*, Cell>> value_trail_;  // assign_trailed: slot, old value
  /// Unbinds what the trail recorded past `mark` (bindings only: unification's) and drops it.
  void undo_bindings_to(size_t mark) {
    for (size_t i = trail_.size(); i > mark; --i) *trail_[i - 1] = make_ref(trail_[i - 1]);
    trail_.resize(mark);
  }
  /// Undoes trail entry `e`: a binding (the cell becomes unbound again) or an assignment.
  void undo_entry(Cell* e) {
    auto bits = reinterpret_cast<uintptr_t>(e);
    if (bits & 1) {
      size_t i = bits >> 1;
      *value_trail_[i].first = value_trail_[i].second;
      value_trail_.resize(i);
    } else {
      *e = make_ref(e);
    }
  }
  std::vector<uint8_t> local_flags_;  // has_local(), by functor id
  BoundedStack<Frame> frames_{&budget_};
  BoundedStack<ChoicePoint> cps_{&budget_};
  BoundedStack<Cell> args_stack_{&budget_};
  /// A findall in progress: its solutions stored one after the other (`cells`), and for
  /// each its root cell and its variable count (| 1 << 32 when it shares subterms).
  struct Collector {
    explicit Collector(MemoryBudget* b) : cells(b), roots(b) {}
    BoundedStack<Cell> cells;
    BoundedStack<Cell> roots;
  };
  std::vector<Collector> collectors_;
  Cell areg_[256 + 8];         // the current goal's arguments
  // The goal to run before the frame at cont_ (resolve_clause's first body goal), when
  // has_pending_; its `next` is cont_.
  Frame pending_;
  bool has_pending_ = false;
  uint32_t cont_ = 0;
  bool solved_ = false;  // the current run stopped at a solution; resume() backtracks first

  struct Run {
    uint32_t barrier;      // index of the run's barrier choicepoint
    uint32_t done_frame;
    Limits2 limits;
    uint64_t start_inferences;
  };
  std::vector<Run> runs_;
  // The current run's depth limit (UINT32_MAX: none), kept beside runs_ so that a call
  // compares with one field.
  uint32_t depth_cap_ = UINT32_MAX;
  // The occurs_check flag as of the current run's start (or the last set_prolog_flag/2 of
  // this engine), read by head unification.
  OccursCheck occurs_mode_ = OccursCheck::False;
  // The variable and term unify_work's occurs check refused last (read by unify_checked).
  std::pair<Cell, Cell> occurs_refused_{};
  void set_depth_cap() {
    uint32_t d = runs_.empty() ? 0 : runs_.back().limits.max_depth;
    depth_cap_ = d ? d : UINT32_MAX;
  }
  uint64_t inferences_ = 0;
  uint64_t next_check_ = 0;
  std::vector<std::pair<Cell, Cell>> work_;       // unify / compare work stack
  std::vector<std::pair<Cell*, Cell>> load_work_;  // load work stack
  // garbage collection
  Cell* gc_next_ = nullptr;  // collect at the next safe point once h_ reaches this
  std::vector<uint64_t> gc_bits_, gc_raw_, gc_rank_, gc_frame_seen_;
  std::vector<Cell*> gc_stack_;
  std::vector<uint32_t> gc_trail_map_;
};

/// Is library(name) one whose predicates the engine provides (loading it is a no-op)?
bool provided_library(std::string_view name);
/// The warning for loading a library the engine does not provide; `what` names the
/// directive or goal ("directive use_module(library(clpfd))").
std::string unprovided_library_warning(std::string_view lib, std::string_view what);

/// A sentence describing an error term ("unknown procedure foo/1", ...).
std::string describe_error(Machine& m, Cell ball);

/// The builtin table (all modules), in registration order.
const std::vector<BuiltinDef>& builtin_table();
/// Per-file registration hooks, called once to build the table.
void register_control_builtins(std::vector<BuiltinDef>& t);
void register_term_builtins(std::vector<BuiltinDef>& t);
void register_arith_builtins(std::vector<BuiltinDef>& t);
void register_atom_builtins(std::vector<BuiltinDef>& t);
void register_db_builtins(std::vector<BuiltinDef>& t);
void register_io_builtins(std::vector<BuiltinDef>& t);
void register_stream_builtins(std::vector<BuiltinDef>& t);   // builtins_streams.cpp
void register_compat_builtins(std::vector<BuiltinDef>& t);   // builtins_compat.cpp
/// The system library written in Prolog (lists, bagof/setof, ...).
std::string_view system_library_text();
/// The compatibility library (SWI-style predicates: ordsets, pairs, writeln, ...).
std::string_view compat_library_text();

/// Iterates a proper or partial list: calls f(element) for each element; returns the tail.
/// A cyclic list ([a|L] with L the list itself) stops where a list cell comes back (Brent's
/// cycle finding): the returned "tail" is then a list cell, neither [] nor a variable, so
/// callers raise type_error(list, ...) as for any other non-list.
template <typename F>
Cell for_each_list(Cell list, F&& f) {
  Cell l = deref(list);
  Cell mark = l;
  uint64_t power = 1, lam = 0;
  while (tag_of(l) == kStr) {
    Cell* p = ptr_of(l);
    if (p[0] != kDotFun) break;
    f(deref(p[1]));
    l = deref(p[2]);
    if (l == mark) break;
    if (++lam == power) {
      mark = l;
      power <<= 1;
      lam = 0;
    }
  }
  return l;
}

}  // namespace engine

class EngineImpl {
 public:
  explicit EngineImpl(std::shared_ptr<Program> program);
  std::shared_ptr<Program> program;
  std::unique_ptr<engine::Machine> m;
  // query state
  uint64_t serial = 0;
  bool open = false;
  Outcome outcome = Outcome::Failure;
  std::vector<engine::Cell*> query_vars;   // goal variables by arena var index
  std::vector<std::string> query_var_names;
  std::string last_error_text, last_resource;
  int halted = -1;
  engine::Cell* query_heap_mark = nullptr;
  uint64_t query_start_inferences = 0;
  void open_query(const ast::Arena& arena, ast::NodeId goal, const Limits& limits);
  void close_query();
  std::string error_text() const;
  std::string resource() const;
};

}  // namespace onlooker::logic
