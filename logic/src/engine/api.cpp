// The public engine API (engine.hpp) over the machine.
#include <iostream>

#include "engine/builtins.hpp"

namespace onlooker::logic {

using namespace engine;

std::vector<BuiltinInfo> builtin_predicates() {
  std::vector<BuiltinInfo> out;
  for (const BuiltinDef& b : builtin_table()) out.push_back({b.name, b.arity, b.mode, b.doc});
  return out;
}

// ---------------------------------------------------------------------------------------
// Program

Program::Program() : impl_(std::make_unique<ProgramImpl>()) {
  // Load the system library with a throw-away machine.
  Machine m(impl_.get());
  Diagnostics diags;
  impl_->register_machine(&m);
  impl_->loading_system = true;
  m.consult_text(system_library_text(), "<system>", diags);
  m.consult_text(compat_library_text(), "<system>", diags);
  impl_->loading_system = false;
  impl_->unregister_machine(&m);
  if (diags.has_errors()) {
    diags.print(std::cerr);
    throw std::logic_error("system library does not load");
  }
}

Program::~Program() = default;
OperatorTable& Program::ops() { return impl_->ops; }
const OperatorTable& Program::ops() const { return impl_->ops; }
size_t Program::clause_count() const { return impl_->user_clause_count; }
Program::StoreStats Program::store_stats() const {
  ProgramImpl::Stats s = impl_->stats();
  return StoreStats{s.live, s.stored, s.retired, s.compactions};
}

// ---------------------------------------------------------------------------------------
// EngineImpl

EngineImpl::EngineImpl(std::shared_ptr<Program> p) : program(std::move(p)) {
  m = std::make_unique<Machine>(program->impl_.get());
  program->impl_->register_machine(m.get());
}

void EngineImpl::close_query() {
  if (!open) return;
  while (m->running()) m->stop();
  m->h_ = query_heap_mark;  // the goal itself was built below the query's barrier
  m->gc_root_cells = nullptr;
  m->gc_heap_mark = nullptr;
  open = false;
  query_vars.clear();
  query_var_names.clear();
  program->impl_->query_closed();
}

void EngineImpl::open_query(const ast::Arena& arena, ast::NodeId goal, const Limits& limits) {
  close_query();
  ++serial;
  std::vector<Cell> vars;
  query_heap_mark = m->top();
  Cell g = m->from_ast(arena, goal, vars);
  query_vars.clear();
  query_var_names.clear();
  for (uint32_t i = 0; i < vars.size(); ++i) {
    query_vars.push_back(vars[i] ? ptr_of(vars[i]) : nullptr);
    query_var_names.push_back(i < arena.var_count() ? arena.var_name(i) : std::string());
  }
  program->impl_->query_opened();
  // The collector may run during this query: it keeps the variables alive and moves them.
  m->gc_root_cells = &query_vars;
  m->gc_heap_mark = &query_heap_mark;
  m->gc_stats = {};
  m->note_peak();
  m->start(g, limits);
  query_start_inferences = m->inferences();
  open = true;
  outcome = Outcome::Failure;
  last_error_text.clear();
  last_resource.clear();
}

std::string EngineImpl::error_text() const {
  if (m->error_ball().cells.empty()) return {};
  Cell* mark = m->top();
  Cell b = m->load(m->error_ball());
  std::string s = describe_error(*m, b);
  if (!m->error_where.empty()) s += ", called from " + m->error_where;
  m->h_ = mark;
  return s;
}

std::string EngineImpl::resource() const {
  if (m->error_ball().cells.empty()) return {};
  Cell* mark = m->top();
  Cell b = deref(m->load(m->error_ball()));
  std::string r;
  if (is_functor(b, functors::error2)) {
    Cell f = deref(arg_of(b, 1));
    if (is_compound(f) && compound_arity(f) == 1 &&
        atom_name(functor_name(compound_functor(f))) == "resource_error") {
      Cell what = deref(arg_of(f, 1));
      if (is_atom(what)) r = std::string(atom_name(atom_of(what)));
    }
  }
  m->h_ = mark;
  return r;
}

// ---------------------------------------------------------------------------------------
// Query

Query::Query(EngineImpl* engine, uint64_t serial) : engine_(engine), serial_(serial) {}
Query::Query(Query&& o) noexcept : engine_(o.engine_), serial_(o.serial_) { o.engine_ = nullptr; }
Query& Query::operator=(Query&& o) noexcept {
  if (this != &o) {
    close();
    engine_ = o.engine_;
    serial_ = o.serial_;
    o.engine_ = nullptr;
  }
  return *this;
}
Query::~Query() { close(); }

namespace {
bool live(EngineImpl* e, uint64_t serial) { return e && e->open && e->serial == serial; }
}  // namespace

bool Query::next() {
  if (!live(engine_, serial_)) return false;
  EngineImpl& e = *engine_;
  try {
    e.outcome = e.m->resume();
  } catch (HaltRequest& h) {
    e.halted = h.code;
    e.outcome = Outcome::Failure;
    e.close_query();
    return false;
  } catch (std::bad_alloc&) {
    e.outcome = Outcome::Error;
    e.last_error_text = "resource limit exceeded: memory";
    e.last_resource = "memory";
    e.close_query();
    return false;
  }
  if (e.outcome == Outcome::Error) {
    e.last_error_text = e.error_text();
    e.last_resource = e.resource();
  }
  return e.outcome == Outcome::Success;
}

Outcome Query::outcome() const { return engine_ ? engine_->outcome : Outcome::Failure; }

ast::OwnedTerm Query::value(uint32_t var_index) const {
  ast::OwnedTerm out;
  if (!live(engine_, serial_) || var_index >= engine_->query_vars.size() ||
      !engine_->query_vars[var_index]) {
    out.root = out.arena.new_var("_");
    return out;
  }
  std::unordered_map<Cell*, uint32_t> names;
  out.root = engine_->m->to_ast(make_ref(engine_->query_vars[var_index]), out.arena, names);
  return out;
}

ast::OwnedTerm Query::value(std::string_view name) const {
  if (engine_)
    for (uint32_t i = 0; i < engine_->query_var_names.size(); ++i)
      if (engine_->query_var_names[i] == name) return value(i);
  ast::OwnedTerm out;
  out.root = out.arena.new_var("_");
  return out;
}

std::vector<std::pair<std::string, std::string>> Query::bindings() const {
  std::vector<std::pair<std::string, std::string>> out;
  if (!live(engine_, serial_)) return out;
  EngineImpl& e = *engine_;
  for (uint32_t i = 0; i < e.query_vars.size(); ++i) {
    const std::string& n = e.query_var_names[i];
    if (n.empty() || n[0] == '_' || !e.query_vars[i]) continue;
    Cell v = deref(make_ref(e.query_vars[i]));
    if (is_var(v) && ptr_of(v) == e.query_vars[i]) continue;  // still unbound: nothing to show
    out.emplace_back(n, e.m->format_q(v));
  }
  return out;
}

ast::OwnedTerm Query::error() const {
  ast::OwnedTerm out;
  if (!engine_ || engine_->m->error_ball().cells.empty()) {
    out.root = out.arena.atom("none");
    return out;
  }
  Machine& m = *engine_->m;
  Cell* mark = m.top();
  Cell b = m.load(m.error_ball());
  std::unordered_map<Cell*, uint32_t> names;
  out.root = m.to_ast(b, out.arena, names);
  m.h_ = mark;
  return out;
}

std::string Query::error_text() const { return engine_ ? engine_->last_error_text : std::string(); }
std::string Query::resource_exceeded() const { return engine_ ? engine_->last_resource : std::string(); }
MemoryStats Query::memory_stats() const {
  MemoryStats s;
  if (!engine_) return s;
  const auto& g = engine_->m->gc_stats;
  s.collections = g.collections;
  s.reclaimed_cells = g.reclaimed_cells;
  s.peak_heap_cells = g.peak_heap_cells;
  return s;
}

uint64_t Query::inferences() const {
  return engine_ ? engine_->m->inferences() - engine_->query_start_inferences : 0;
}

void Query::close() {
  if (live(engine_, serial_)) engine_->close_query();
  engine_ = nullptr;
}

// ---------------------------------------------------------------------------------------
// Engine

Engine::Engine() : Engine(std::make_shared<Program>()) {}
Engine::Engine(std::shared_ptr<Program> program)
    : impl_(std::make_unique<EngineImpl>(std::move(program))) {}
Engine::~Engine() {
  impl_->close_query();
  impl_->program->impl_->unregister_machine(impl_->m.get());
}

Program& Engine::program() { return *impl_->program; }
std::shared_ptr<Program> Engine::shared_program() { return impl_->program; }

bool Engine::consult_file(const std::string& path, Diagnostics& diags) {
  impl_->close_query();
  try {
    return impl_->m->consult_path(path, diags);
  } catch (HaltRequest& h) {
    impl_->halted = h.code;
    while (impl_->m->running()) impl_->m->stop();
    return !diags.has_errors();
  }
}

bool Engine::consult_string(std::string_view text, const std::string& name, Diagnostics& diags) {
  impl_->close_query();
  try {
    return impl_->m->consult_text(text, name, diags);
  } catch (HaltRequest& h) {
    impl_->halted = h.code;
    while (impl_->m->running()) impl_->m->stop();
    return !diags.has_errors();
  }
}

namespace {
std::unique_ptr<Clause> compile_from_ast(Machine& m, const ast::Arena& arena, ast::NodeId clause,
                                         bool local, std::string& error) {
  Cell* mark = m.top();
  std::unique_ptr<Clause> c;
  try {
    std::vector<Cell> vars;
    Cell t = m.from_ast(arena, clause, vars);
    c = compile_clause(m, t, local);
  } catch (PrologThrow& e) {
    error = describe_error(m, e.ball);
  }
  m.h_ = mark;
  return c;
}
}  // namespace

ClauseId Engine::add_clause(const ast::Arena& arena, ast::NodeId clause, bool at_end) {
  impl_->close_query();
  std::string err;
  auto c = compile_from_ast(*impl_->m, arena, clause, false, err);
  if (!c) {
    impl_->last_error_text = err;
    return ClauseId{};
  }
  Clause* raw = c.get();
  Functor f = ProgramImpl::functor_of_head(raw);
  ProgramImpl& p = *impl_->program->impl_;
  Predicate* pred = p.lookup(f);
  if (pred && !p.yield_to_user(pred)) {
    impl_->last_error_text = "no permission to modify static procedure " +
                             std::string(atom_name(functor_name(f))) + "/" +
                             std::to_string(functor_arity(f));
    return ClauseId{};
  }
  p.add(std::move(c), !at_end);
  return ClauseId{raw->id};
}

bool Engine::remove_clause(ClauseId id) {
  impl_->close_query();
  ProgramImpl& p = *impl_->program->impl_;
  Clause* c = p.by_id(id.value);
  if (!c) return false;
  p.erase(c);
  p.maybe_compact(c->pred);
  p.release_retired();
  return true;
}

ClauseId Engine::add_local_clause(const ast::Arena& arena, ast::NodeId clause) {
  impl_->close_query();
  std::string err;
  auto c = compile_from_ast(*impl_->m, arena, clause, true, err);
  if (!c) {
    impl_->last_error_text = err;
    return ClauseId{};
  }
  c->id = impl_->program->impl_->next_clause_id.fetch_add(1);
  Functor f = ProgramImpl::functor_of_head(c.get());
  impl_->m->local_clauses[f.id].push_back(c.get());
  impl_->m->set_has_local(f, true);
  ClauseId id{c->id};
  impl_->m->owned_local.push_back(std::move(c));
  return id;
}

bool Engine::remove_local_clause(ClauseId id) {
  impl_->close_query();
  auto& owned = impl_->m->owned_local;
  for (size_t i = 0; i < owned.size(); ++i) {
    if (owned[i]->id != id.value) continue;
    Clause* c = owned[i].get();
    Functor f = ProgramImpl::functor_of_head(c);
    auto& list = impl_->m->local_clauses[f.id];
    list.erase(std::remove(list.begin(), list.end(), c), list.end());
    if (list.empty()) {
      impl_->m->local_clauses.erase(f.id);
      impl_->m->set_has_local(f, false);
    }
    owned.erase(owned.begin() + static_cast<std::ptrdiff_t>(i));
    return true;
  }
  return false;
}

Query Engine::query(std::string_view goal_text, const Limits& limits) {
  ast::Arena arena;
  Diagnostics diags;
  auto rt = read_one(goal_text, arena, impl_->program->ops(), diags);
  if (!rt || diags.has_errors()) {
    impl_->close_query();
    impl_->outcome = Outcome::Error;
    impl_->last_error_text =
        diags.all().empty() ? "syntax error in goal" : "syntax error: " + diags.all()[0].message;
    impl_->m->error_ball_.cells.clear();
    return Query(impl_.get(), 0);
  }
  impl_->open_query(arena, rt->term, limits);
  return Query(impl_.get(), impl_->serial);
}

Query Engine::query(const ast::Arena& arena, ast::NodeId goal, const Limits& limits) {
  impl_->open_query(arena, goal, limits);
  return Query(impl_.get(), impl_->serial);
}

Outcome Engine::prove(const ast::Arena& arena, ast::NodeId goal, const Limits& limits) {
  Query q = query(arena, goal, limits);
  q.next();
  Outcome o = q.outcome();
  return o;
}

uint64_t Engine::count_solutions(const ast::Arena& arena, ast::NodeId goal, const Limits& limits,
                                 uint64_t max) {
  Query q = query(arena, goal, limits);
  uint64_t n = 0;
  while ((max == 0 || n < max) && q.next()) ++n;
  return n;
}

std::string Engine::last_error_text() const { return impl_->last_error_text; }
std::string Engine::last_resource_exceeded() const { return impl_->last_resource; }
void Engine::set_output(std::ostream* out) { impl_->m->user_out = out; }
void Engine::set_error_output(std::ostream* err) { impl_->m->user_err = err; }
void Engine::set_default_heap_cap(uint64_t cells) { impl_->m->default_heap_cap = cells; }
uint64_t Engine::default_heap_cap() const { return impl_->m->default_heap_cap; }
void Engine::set_gc(const GcSettings& settings) {
  impl_->close_query();
  auto& c = impl_->m->gc_config;
  c.enabled = settings.enabled;
  c.min_growth = settings.min_growth_cells ? settings.min_growth_cells : 1;
  c.proportional = settings.proportional;
}
void Engine::set_compiled_heads(bool on) {
  impl_->close_query();
  impl_->m->set_head_code(on);
}
void Engine::set_compiled_bodies(bool on) { impl_->program->impl_->compile_bodies = on; }
uint64_t Engine::total_inferences() const { return impl_->m->inferences(); }
std::optional<int> Engine::halt_requested() const {
  if (impl_->halted < 0) return std::nullopt;
  return impl_->halted;
}

}  // namespace onlooker::logic
