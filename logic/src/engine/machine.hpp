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

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <ostream>
#include <string>
#include <unordered_map>
#include <vector>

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
};

// ---------------------------------------------------------------------------------------
// The database

struct Clause {
  std::vector<Cell> cells;     // storage for head and body
  Cell head = 0;               // stored cell
  Cell body = 0;               // stored cell; `true` for facts
  std::vector<Cell> goals;     // the body's conjunction, flattened; empty for facts
  uint32_t nvars = 0;
  Cell key0 = 0;               // first-argument index key (0: variable / no arguments)
  uint64_t born = 0;           // generation it became visible
  uint64_t died = UINT64_MAX;  // generation it was retracted
  uint64_t id = 0;
  Predicate* pred = nullptr;
  bool local = false;          // engine-local (candidate) clause
  bool erased() const { return died != UINT64_MAX; }
  bool visible(uint64_t gen) const { return born <= gen && gen < died; }
};

/// Clauses in order, growing at both ends (asserta/assertz) so that positions stay valid
/// while calls iterate: position p < 0 is front_[-p-1], p >= 0 is back_[p].
class ClauseStore {
 public:
  int64_t begin() const { return -static_cast<int64_t>(front_.size()); }
  int64_t end() const { return static_cast<int64_t>(back_.size()); }
  Clause* at(int64_t p) const { return p < 0 ? front_[-p - 1] : back_[p]; }
  int64_t push_back(Clause* c) { back_.push_back(c); return end() - 1; }
  int64_t push_front(Clause* c) { front_.push_back(c); return begin(); }
  size_t size() const { return front_.size() + back_.size(); }
  void clear() { front_.clear(); back_.clear(); }

 private:
  std::vector<Clause*> front_, back_;
};

/// Index of a predicate's clauses on one argument position: for each key the positions
/// of the clauses whose argument has that key or is a variable, in order.
struct ArgIndex {
  uint64_t built_at = 0;  // Predicate::mod_count when built
  std::unordered_map<Cell, std::vector<int64_t>> by_key;
  std::vector<int64_t> var_only;  // for keys no clause names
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
};

struct Predicate {
  Functor functor;
  ClauseStore clauses;
  size_t live = 0;              // clauses not erased
  bool dynamic = false;
  bool defined = false;         // declared or has had clauses: calling it never raises
  bool system = false;          // part of the system library: not listed, not redefinable
  bool discontiguous = false;
  const BuiltinDef* builtin = nullptr;
  uint64_t mod_count = 0;       // bumped by every change of `clauses`
  std::atomic<uint32_t> calls_since_mod{0};
  static constexpr int kIndexedArgs = 4;
  std::mutex index_mutex;
  std::atomic<ArgIndex*> index[kIndexedArgs] = {};
  std::vector<std::unique_ptr<ArgIndex>> indexes;  // owned: current and retired ones
};

struct Flags {
  DoubleQuotes double_quotes = DoubleQuotes::Codes;
  bool unknown_error = true;   // unknown = error | fail | warning (warning: fail quietly)
  bool unknown_warning = false;
  bool occurs_check = false;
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
  Clause* by_id(uint64_t id) const;
  static Functor functor_of_head(const Clause* c);

  /// The index of `p` on argument `arg`, built if worth it; nullptr when not.
  const ArgIndex* index_for(Predicate* p, int arg);

  uint64_t generation() const { return generation_.load(std::memory_order_acquire); }

  OperatorTable ops;
  Flags flags;
  std::unordered_map<std::string, StoredTerm> user_flags;  // set_prolog_flag on unknown names
  std::atomic<uint64_t> next_clause_id{1};
  std::vector<Predicate*> predicates_in_order;  // creation order, for listing
  size_t user_clause_count = 0;
  bool loading_system = false;

 private:
  std::vector<Predicate*> by_functor_;
  std::vector<Predicate*> by_atom_;  // arity-0 predicates by atom id
  std::vector<std::unique_ptr<Predicate>> owned_preds_;
  std::vector<std::unique_ptr<Clause>> owned_clauses_;
  std::unordered_map<uint64_t, Clause*> clause_by_id_;
  std::atomic<uint64_t> generation_{1};
};

/// The index key of a clause's argument `arg` (0 when it is a variable).
Cell clause_arg_key(const Clause* c, int arg);

/// Builds the stored form of a clause term (H :- B or H) from the heap; validates it and
/// raises ISO errors (instantiation_error, type_error(callable, ...)).
std::unique_ptr<Clause> compile_clause(Machine& m, Cell term, bool local);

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

/// Where a call stands in its candidate clauses: the program's (an index list or the whole
/// store) and then the engine-local ones.
struct ClauseCursor {
  Predicate* pred = nullptr;
  const std::vector<int64_t>* list = nullptr;  // index list, or nullptr for the whole store
  int64_t pos = 0;
  int64_t end = 0;
  const std::vector<Clause*>* local = nullptr;
  uint32_t local_pos = 0;
  uint64_t gen = 0;  // the call's generation (logical update view)
  Cell key = 0;      // first-argument key of the call (0: unbound)

  /// The next clause that may match, or nullptr.
  Clause* next() {
    if (pred) {
      while (pos < end) {
        int64_t p = list ? (*list)[static_cast<size_t>(pos)] : pos;
        ++pos;
        Clause* c = pred->clauses.at(p);
        if (!c->visible(gen)) continue;
        if (key && c->key0 && c->key0 != key) continue;
        return c;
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

struct ChoicePoint {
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
    if (static_cast<size_t>(heap_end_ - h_) < n) heap_overflow();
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
  bool get_integer(Cell c, int64_t& out) const;  // c dereferenced; false if not an integer
  double float_value(Cell c) const { return raw_to_double(*ptr_of(c)); }

  // --- binding
  void bind(Cell* var, Cell value) {
    *var = value;
    if (var < hb_) trail_.push_back(var);
  }
  bool unify(Cell a, Cell b);
  bool unify_occurs_check(Cell a, Cell b);
  /// Would a and b unify? Leaves no bindings.
  bool unify_probe(Cell a, Cell b);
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
  Cell store_append(Cell term, std::vector<Cell>& cells, uint32_t& nvars);
  /// Instantiates a stored cell on the heap; VAR n maps to env[n] (fresh cells supplied by
  /// the caller, initialised unbound).
  Cell load(const Cell* base, Cell stored, Cell* env);
  Cell load(const StoredTerm& t);
  Cell load_shallow(const Cell* base, Cell stored, Cell* env, int budget);
  Cell load_deep(const Cell* base, Cell stored, Cell* env);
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
  Cell* h_ = nullptr;  // heap top (public to the API layer for scratch marks)
  StoredTerm error_ball_;

  const StoredTerm& error_ball() const { return error_ball_; }
  uint64_t inferences() const { return inferences_; }
  /// Counts work a builtin does in proportion to its input as inferences, so that the
  /// inference limit bounds it (length/2 enumerating ever longer lists).
  void charge(uint64_t n) { inferences_ += n; }

  // --- loading
  bool consult_text(std::string_view text, const std::string& name, Diagnostics& diags);
  bool consult_path(const std::string& path, Diagnostics& diags);
  /// Handles one read clause: directive or clause to add.
  void load_clause(Cell term, const std::string& file, SourcePos pos, Diagnostics& diags,
                   std::vector<StoredTerm>& initialization);
  void add_clause_term(Cell term, bool front);

  // --- local clauses
  std::unordered_map<uint32_t, std::vector<Clause*>> local_clauses;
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
  std::unordered_map<uint32_t, StoredTerm> global_vars;  // b_/nb_setval by atom id
  uint64_t random_state = 0x9E3779B97F4A7C15ull;
  std::string consult_dir;  // directory of the file being consulted
  std::vector<Cell> scratch;  // reusable by builtins (not across calls that can re-enter)
  uint64_t default_heap_cap = 0;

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
  /// Memory in use, in cells: heap, frames, choicepoints, trail, saved arguments and
  /// findall collectors — what the memory limit bounds.
  size_t memory_used() const;


 private:
  friend class onlooker::logic::EngineImpl;
  friend class onlooker::logic::Query;
  friend class onlooker::logic::Engine;
  [[noreturn]] void heap_overflow();
  Outcome solve();
  bool backtrack();   // false when the current run's barrier was reached
  void cut_to(uint32_t height);
  bool handle_throw(Cell ball);  // true: caught, execution continues
  void push_cp(CpKind kind, uint32_t cont);
  uint32_t push_frame(Cell goal, Cell* env, const Clause* clause, uint32_t next, uint32_t cut_b,
                      uint32_t depth, FrameKind kind = FrameKind::Goal, uint32_t aux = 0);
  void check_limits();
  bool call_goal(Cell goal, Cell* env, const Clause* owner, uint32_t next, uint32_t cut_b,
                 uint32_t depth);
  bool try_clauses(ChoicePoint* retry, Predicate* pred, Functor f, Cell* args, uint32_t arity,
                   uint32_t next, uint32_t depth);
  bool unify_head(const Cell* base, Cell tmpl, Cell arg, Cell* env);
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
  Cell* heap_end_ = nullptr;  // current limit
  Cell* hb_ = nullptr;        // heap top of the newest choicepoint
  size_t reserved_cells_ = 0;

  std::vector<Cell*> trail_;
  std::vector<Frame> frames_;
  std::vector<ChoicePoint> cps_;
  std::vector<Cell> args_stack_;
  std::vector<StoredTerm> collectors_;  // findall in progress; results appended
  std::vector<std::vector<Cell>> collector_roots_;
  Cell areg_[256 + 8];         // the current goal's arguments
  uint32_t cont_ = 0;
  bool solved_ = false;  // the current run stopped at a solution; resume() backtracks first

  struct Run {
    uint32_t barrier;      // index of the run's barrier choicepoint
    uint32_t done_frame;
    Limits2 limits;
    uint64_t start_inferences;
  };
  std::vector<Run> runs_;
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
/// The system library written in Prolog (lists, bagof/setof, ...).
std::string_view system_library_text();

/// Iterates a proper or partial list: calls f(element) for each element; returns the tail.
template <typename F>
Cell for_each_list(Cell list, F&& f) {
  Cell l = deref(list);
  while (tag_of(l) == kStr) {
    Cell* p = ptr_of(l);
    if (p[0] != kDotFun) break;
    f(deref(p[1]));
    l = deref(p[2]);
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
