// The Prolog engine's public API — the only part of the engine the learner, the vision
// front end and the games module use.
//
// A Program is a clause database with its operator table and flags. An Engine runs goals
// against one Program; it owns the heap, trail and stacks of a computation. Several
// engines (one per thread) may query one Program at the same time as long as no one
// modifies the Program meanwhile; each engine may also hold private "local" clauses that
// only it sees, which is how a learner tests candidate clauses on both cores at once.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "onlooker/logic/ast.hpp"
#include "onlooker/logic/diagnostics.hpp"
#include "onlooker/logic/operators.hpp"

namespace onlooker::logic {

/// Per-query limits. Exceeding one raises error(resource_error(R), _) with R one of
/// inferences, depth, memory, time — catchable by catch/3, otherwise the query's outcome.
struct Limits {
  uint64_t inferences = 0;   // calls made; 0 = unlimited
  uint32_t depth = 0;        // nesting of calls (recursion depth); 0 = unlimited
  /// Memory, in 8-byte cells: the heap in use plus the capacity the frames, choicepoints,
  /// trail, saved arguments and findall solutions being collected reserve (a stack is
  /// refused growth past it). 0 = the engine's default cap (1 GiB unless changed with
  /// Engine::set_default_heap_cap).
  uint64_t heap_cells = 0;
  double seconds = 0;        // wall time; 0 = unlimited
};

/// What the heap's garbage collector did during a query.
struct MemoryStats {
  uint64_t collections = 0;
  uint64_t reclaimed_cells = 0;
  /// Highest heap use seen, in cells (sampled at collections, limit checks — every few
  /// thousand inferences — and solutions).
  uint64_t peak_heap_cells = 0;
};

/// When the heap's garbage collector runs. It reclaims what finished deterministic work
/// left on the heap (backtracking already reclaims the rest), at the next call once the
/// heap has grown by min_growth_cells, or, if `proportional`, by as many cells as were
/// live after the previous collection when that is more.
struct GcSettings {
  bool enabled = true;
  uint64_t min_growth_cells = uint64_t(1) << 18;
  bool proportional = true;
};

enum class Outcome { Success, Failure, Error };

/// One entry of the engine's builtin table (control constructs included).
struct BuiltinInfo {
  std::string name;
  uint32_t arity = 0;
  std::string mode;
  std::string doc;
};
/// Every builtin predicate, in registration order: the table is the documentation.
std::vector<BuiltinInfo> builtin_predicates();

namespace engine {
class ProgramImpl;
}
class EngineImpl;

/// Stable handle to a clause added through the API, for removing it again.
struct ClauseId {
  uint64_t value = 0;
  explicit operator bool() const { return value != 0; }
};

class Program {
 public:
  Program();  // with the system library (lists, bagof/setof, ...) loaded
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  OperatorTable& ops();
  const OperatorTable& ops() const;
  /// Number of user clauses (all predicates).
  size_t clause_count() const;
  /// Clause storage, all predicates: `live` clauses; `stored` entries of the clause stores
  /// (live ones plus retracted ones not yet reclaimed); `retired` retracted rules taken out
  /// of their stores, freed once no engine runs a query; `compactions` so far.
  struct StoreStats {
    size_t live = 0, stored = 0, retired = 0;
    uint64_t compactions = 0;
  };
  StoreStats store_stats() const;

 private:
  friend class Engine;
  friend class EngineImpl;
  std::unique_ptr<engine::ProgramImpl> impl_;
};

class Engine;

/// An open query: call next() for each solution. Only one query per engine is open at a
/// time; opening another closes the previous one.
class Query {
 public:
  Query(Query&&) noexcept;
  Query& operator=(Query&&) noexcept;
  ~Query();

  /// Finds the next solution. False when there are no more, or on an uncaught error.
  bool next();
  Outcome outcome() const;
  /// The value of the goal's variable `var_index` (an index of the goal's arena) in the
  /// current solution; unbound variables come back as fresh variables named _G<n>.
  ast::OwnedTerm value(uint32_t var_index) const;
  /// The value of a named variable of a goal given as text.
  ast::OwnedTerm value(std::string_view var_name) const;
  /// "X = [a,b]" style bindings of the named variables (writeq form), for printing.
  std::vector<std::pair<std::string, std::string>> bindings() const;
  /// After Outcome::Error: the uncaught ball and its text.
  ast::OwnedTerm error() const;
  std::string error_text() const;
  /// After Outcome::Error: the R of resource_error(R) when a limit stopped the query, else "".
  std::string resource_exceeded() const;
  /// Inferences this query has used so far.
  uint64_t inferences() const;
  /// Garbage collections during this query, cells reclaimed, peak heap use.
  MemoryStats memory_stats() const;
  /// Closes the query, discarding its choicepoints and its bindings.
  void close();

 private:
  friend class Engine;
  Query(EngineImpl* engine, uint64_t serial);
  EngineImpl* engine_ = nullptr;
  uint64_t serial_ = 0;
};

class Engine {
 public:
  /// An engine with a Program of its own.
  Engine();
  /// An engine over a shared program.
  explicit Engine(std::shared_ptr<Program> program);
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  Program& program();
  std::shared_ptr<Program> shared_program();

  // --- loading: directives run in this engine; syntax errors, failed or raising
  //     directives become diagnostics; false if any error was reported.
  bool consult_file(const std::string& path, Diagnostics& diags);
  bool consult_string(std::string_view text, const std::string& name, Diagnostics& diags);
  /// Adds a clause (a fact, or (H :- B)) to the shared program; `at_end` = assertz.
  ClauseId add_clause(const ast::Arena& arena, ast::NodeId clause, bool at_end = true);
  bool remove_clause(ClauseId id);
  /// A clause only this engine sees, tried after the program's clauses of the same
  /// predicate. Cheap to add and remove; for candidate hypotheses.
  ClauseId add_local_clause(const ast::Arena& arena, ast::NodeId clause);
  bool remove_local_clause(ClauseId id);

  // --- running
  Query query(std::string_view goal_text, const Limits& limits = {});
  Query query(const ast::Arena& arena, ast::NodeId goal, const Limits& limits = {});
  /// First solution only: Success, Failure, or Error (see last_error()).
  Outcome prove(const ast::Arena& arena, ast::NodeId goal, const Limits& limits = {});
  /// Number of solutions, up to `max` (0 = all).
  uint64_t count_solutions(const ast::Arena& arena, ast::NodeId goal, const Limits& limits = {},
                           uint64_t max = 0);
  /// Text and resource name of the last uncaught error of prove()/count_solutions().
  std::string last_error_text() const;
  std::string last_resource_exceeded() const;

  /// Where user_output and user_error go (default std::cout / std::cerr).
  void set_output(std::ostream* out);
  void set_error_output(std::ostream* err);
  /// The cap on term storage, in cells, when a query sets no heap limit.
  void set_default_heap_cap(uint64_t cells);
  uint64_t default_heap_cap() const;
  /// Garbage collector settings for the following queries (tests force it to run often or
  /// turn it off).
  void set_gc(const GcSettings& settings);
  /// Clause heads run as compiled instructions (on by default) or by the interpreter of
  /// stored terms; both give the same answers (tests compare them).
  void set_compiled_heads(bool on);
  /// Body goals of the clauses consulted or asserted from now on are compiled (on by default)
  /// or decoded at each call; both give the same answers (tests compare them). It is a
  /// setting of the program, which engines may share.
  void set_compiled_bodies(bool on);
  /// Total inferences this engine has run.
  uint64_t total_inferences() const;
  /// Set once the program has called halt/0,1: the exit code it asked for.
  std::optional<int> halt_requested() const;

 private:
  friend class Query;
  std::unique_ptr<EngineImpl> impl_;
};

}  // namespace onlooker::logic
