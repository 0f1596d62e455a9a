// The learner's windows onto the Prolog engine: background calls for saturation and
// coverage tests, the latter spread over several threads, each with its own Engine over the
// one shared Program and the candidate clause added as that engine's local clause.
#pragma once

#include <memory>
#include <vector>

#include "onlooker/logic/engine.hpp"
#include "onlooker/logic/learn/prover.hpp"

namespace onlooker::logic::learn {

class EngineProver final : public BackgroundProver, public CoverageTester {
 public:
  /// `threads` engines over `program` (at least one); every proof runs under `limits`.
  EngineProver(std::shared_ptr<Program> program, const ProofLimits& limits, unsigned threads);
  ~EngineProver() override;
  EngineProver(const EngineProver&) = delete;
  EngineProver& operator=(const EngineProver&) = delete;

  CallAnswers call(const Pat& goal, uint32_t nvars, uint64_t max, TermBank& bank) override;
  CallAnswers call_limited(const Pat& goal, uint32_t nvars, uint64_t max, TermBank& bank,
                           const ProofLimits& limits) override;
  bool defined(PredKey pred) override;
  void add_to_background(const Clause& clause, const TermBank& bank) override;
  bool remove_from_background(const Clause& clause, const TermBank& bank) override;
  std::string claim_target(PredKey pred) override;
  void assume_facts(std::span<const TermId> facts, const TermBank& bank) override;
  void withdraw_facts() override;
  void test(const Clause& clause, std::span<const TermId> examples, const TermBank& bank,
            std::vector<Proof>& out) override;

  /// The first engine (the one background calls use).
  Engine& engine();
  /// Total inferences over all engines.
  uint64_t inferences() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Builds (H :- B1, ..., Bn) — or H for an empty body — in `arena`.
ast::NodeId clause_to_ast(const Clause& clause, const TermBank& bank, ast::Arena& arena);

}  // namespace onlooker::logic::learn
