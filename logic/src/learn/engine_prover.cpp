// Engine-backed background prover and coverage tester, one engine per worker of a pool.
#include "onlooker/logic/learn/engine_prover.hpp"

#include <unordered_map>

#include "onlooker/logic/learn/search.hpp"
#include "onlooker/logic/workers.hpp"

namespace onlooker::logic::learn {

ast::NodeId clause_to_ast(const Clause& clause, const TermBank& bank, ast::Arena& arena) {
  std::vector<int64_t> vars;
  ast::NodeId head = pattern_to_ast(clause.head, bank, arena, vars);
  if (clause.body.empty()) return head;
  std::vector<ast::NodeId> lits;
  for (const Pat& b : clause.body) lits.push_back(pattern_to_ast(b, bank, arena, vars));
  ast::NodeId body = lits.back();
  for (size_t k = lits.size() - 1; k-- > 0;) {
    ast::NodeId pair[2] = {lits[k], body};
    body = arena.compound(atoms::comma, pair);
  }
  ast::NodeId c[2] = {head, body};
  return arena.compound(atoms::neck, c);
}

struct EngineProver::Impl {
  std::shared_ptr<Program> program;
  Limits limits;
  std::vector<std::unique_ptr<Engine>> engines;
  // Examples converted to parse-time terms once; read by all workers during a test.
  ast::Arena example_arena;
  std::unordered_map<TermId, ast::NodeId> example_nodes;
  // Facts assumed for saturation: local clauses of engine 0.
  std::vector<ClauseId> assumed;
  // Clauses add_to_background added, by their text.
  std::vector<std::pair<std::string, ClauseId>> added;

  // Coverage tests run on every engine at once, engine w on worker w.
  std::unique_ptr<WorkerPool> pool;
};

EngineProver::EngineProver(std::shared_ptr<Program> program, const ProofLimits& limits,
                           unsigned threads)
    : impl_(std::make_unique<Impl>()) {
  impl_->program = std::move(program);
  impl_->limits.inferences = limits.inferences;
  impl_->limits.depth = limits.depth;
  impl_->limits.seconds = limits.seconds;
  if (threads < 1) threads = 1;
  for (unsigned k = 0; k < threads; ++k)
    impl_->engines.push_back(std::make_unique<Engine>(impl_->program));
  impl_->pool = std::make_unique<WorkerPool>(threads);
}

EngineProver::~EngineProver() = default;

Engine& EngineProver::engine() { return *impl_->engines[0]; }

uint64_t EngineProver::inferences() const {
  uint64_t n = 0;
  for (const auto& e : impl_->engines) n += e->total_inferences();
  return n;
}

CallAnswers EngineProver::call(const Pat& goal, uint32_t nvars, uint64_t max, TermBank& bank) {
  ProofLimits l;
  l.inferences = impl_->limits.inferences;
  l.depth = impl_->limits.depth;
  l.seconds = impl_->limits.seconds;
  return call_limited(goal, nvars, max, bank, l);
}

CallAnswers EngineProver::call_limited(const Pat& goal, uint32_t nvars, uint64_t max,
                                       TermBank& bank, const ProofLimits& limits) {
  CallAnswers out;
  ast::Arena arena;
  std::vector<int64_t> vars(nvars, -1);
  ast::NodeId g = pattern_to_ast(goal, bank, arena, vars);
  Limits lim = impl_->limits;
  lim.inferences = limits.inferences;
  lim.depth = limits.depth;
  lim.seconds = limits.seconds;
  const uint64_t before = engine().total_inferences();
  Query q = engine().query(arena, g, lim);
  while ((max == 0 || out.rows.size() < max) && q.next()) {
    std::vector<TermId> row(nvars);
    bool ground = true;
    for (uint32_t v = 0; v < nvars && ground; ++v) {
      if (vars[v] < 0) { ground = false; break; }
      ast::OwnedTerm t = q.value(static_cast<uint32_t>(vars[v]));
      auto id = bank.from_ast(t.arena, t.root);
      if (!id) ground = false;
      else row[v] = *id;
    }
    if (ground) out.rows.push_back(std::move(row));
    else out.nonground = true;
  }
  if (q.outcome() == Outcome::Error) {
    if (!q.resource_exceeded().empty()) out.limit_hit = true;
    else out.error = q.error_text();
  }
  q.close();
  out.inferences = engine().total_inferences() - before;
  return out;
}

bool EngineProver::defined(PredKey pred) {
  // current_predicate(N/A) ; functor(H, N, A), predicate_property(H, built_in)
  ast::Arena a;
  ast::NodeId name = a.atom(pred.name);
  ast::NodeId arity = a.integer(pred.arity);
  ast::NodeId pi[2] = {name, arity};
  ast::NodeId ind = a.compound(atoms::slash, pi);
  ast::NodeId cp = a.compound(intern("current_predicate"), std::span<const ast::NodeId>(&ind, 1));
  if (engine().prove(a, cp, impl_->limits) == Outcome::Success) return true;
  ast::NodeId h = a.new_var("H");
  ast::NodeId fargs[3] = {h, a.atom(pred.name), a.integer(pred.arity)};
  ast::NodeId f = a.compound(intern("functor"), fargs);
  ast::NodeId pargs[2] = {a.var(a.node(h).var), a.atom("built_in")};
  ast::NodeId pp = a.compound(intern("predicate_property"), pargs);
  ast::NodeId both[2] = {f, pp};
  ast::NodeId g = a.compound(atoms::comma, both);
  return engine().prove(a, g, impl_->limits) == Outcome::Success;
}

void EngineProver::add_to_background(const Clause& clause, const TermBank& bank) {
  ast::Arena a;
  ast::NodeId c = clause_to_ast(clause, bank, a);
  ClauseId id = engine().add_clause(a, c, true);
  if (id) impl_->added.push_back({clause_text(clause, bank), id});
}

bool EngineProver::remove_from_background(const Clause& clause, const TermBank& bank) {
  std::string text = clause_text(clause, bank);
  for (auto it = impl_->added.begin(); it != impl_->added.end(); ++it) {
    if (it->first != text) continue;
    bool ok = engine().remove_clause(it->second);
    impl_->added.erase(it);
    return ok;
  }
  return false;
}

std::string EngineProver::claim_target(PredKey pred) {
  // dynamic(Name/Arity): a library predicate of that name yields to the user's; a builtin
  // raises permission_error.
  ast::Arena a;
  ast::NodeId pi[2] = {a.atom(pred.name), a.integer(pred.arity)};
  ast::NodeId ind = a.compound(atoms::slash, pi);
  ast::NodeId g = a.compound(intern("dynamic"), std::span<const ast::NodeId>(&ind, 1));
  Outcome o = engine().prove(a, g, impl_->limits);
  if (o == Outcome::Success) return "";
  return o == Outcome::Error ? engine().last_error_text() : "dynamic/1 failed";
}

void EngineProver::assume_facts(std::span<const TermId> facts, const TermBank& bank) {
  for (TermId f : facts) {
    ast::Arena a;
    ast::NodeId n = bank.to_ast(a, f);
    ClauseId id = engine().add_local_clause(a, n);
    if (id) impl_->assumed.push_back(id);
  }
}

void EngineProver::withdraw_facts() {
  for (ClauseId id : impl_->assumed) engine().remove_local_clause(id);
  impl_->assumed.clear();
}

void EngineProver::test(const Clause& clause, std::span<const TermId> examples,
                        const TermBank& bank, std::vector<Proof>& out) {
  out.assign(examples.size(), Proof::Failed);
  if (examples.empty()) return;
  ast::Arena carena;
  ast::NodeId cnode = clause_to_ast(clause, bank, carena);
  // Convert every example once (before the workers start, so they only read).
  std::vector<ast::NodeId> goals(examples.size());
  for (size_t k = 0; k < examples.size(); ++k) {
    auto [it, fresh] = impl_->example_nodes.try_emplace(examples[k], 0);
    if (fresh) it->second = bank.to_ast(impl_->example_arena, examples[k]);
    goals[k] = it->second;
  }
  // Small batches are not worth waking the other threads for.
  unsigned n = static_cast<unsigned>(impl_->engines.size());
  if (examples.size() < 16 * n) n = 1;
  const size_t chunk = (examples.size() + n - 1) / n;
  const ast::Arena& ex_arena = impl_->example_arena;
  impl_->pool->run(n, [&](unsigned w) {
    Engine& e = *impl_->engines[w];
    ClauseId id = e.add_local_clause(carena, cnode);
    size_t lo = w * chunk, hi = std::min(examples.size(), lo + chunk);
    for (size_t k = lo; k < hi; ++k) {
      Outcome o = e.prove(ex_arena, goals[k], impl_->limits);
      if (o == Outcome::Success) out[k] = Proof::Proved;
      else if (o == Outcome::Error && !e.last_resource_exceeded().empty()) out[k] = Proof::Limit;
    }
    e.remove_local_clause(id);
  });
}

}  // namespace onlooker::logic::learn
