// The learner's two narrow windows onto a Prolog engine (STYLE.md §6): a BackgroundProver
// that answers calls while the bottom clause is built, and a CoverageTester that says which
// examples background + candidate clause prove. Engine-backed implementations are in
// engine_prover.hpp; tests use small fakes.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "onlooker/logic/learn/terms.hpp"

namespace onlooker::logic::learn {

/// Proof limits applied to every call and every coverage proof.
struct ProofLimits {
  uint64_t inferences = 400;  // Progol's r
  uint32_t depth = 30;        // Progol's h
  double seconds = 0;         // 0 = none
};

/// Answers of one call made while saturating.
struct CallAnswers {
  std::vector<std::vector<TermId>> rows;  // values of the goal's variables 0..n-1, ground rows only
  bool limit_hit = false;                 // a proof limit stopped the call
  std::string error;                      // an uncaught error other than a limit, as text
  bool nonground = false;                 // some answer was not ground (and is not in rows)
  uint64_t inferences = 0;                // inferences the call took (0 when not counted)
};

/// A clause as the learner holds it: head and body literal patterns over numbered variables.
struct Clause {
  Pat head;
  std::vector<Pat> body;
};

/// Result of proving one example.
enum class Proof : uint8_t { Proved, Failed, Limit };

class BackgroundProver {
 public:
  virtual ~BackgroundProver() = default;
  /// Up to `max` answers (0 = all) of `goal`, whose variables are numbered 0..nvars-1;
  /// answer terms are interned in `bank`.
  virtual CallAnswers call(const Pat& goal, uint32_t nvars, uint64_t max, TermBank& bank) = 0;
  /// As call(), under `limits` instead of the prover's own.
  virtual CallAnswers call_limited(const Pat& goal, uint32_t nvars, uint64_t max, TermBank& bank,
                                   const ProofLimits& limits) {
    (void)limits;
    return call(goal, nvars, max, bank);
  }
  /// Whether `name/arity` has clauses in the background or is a builtin.
  virtual bool defined(PredKey pred) = 0;
  /// Adds a learned clause to the background, so later clauses may use it.
  virtual void add_to_background(const Clause& clause, const TermBank& bank) = 0;
  /// Removes a clause add_to_background added (the same clause); false if there is none.
  virtual bool remove_from_background(const Clause& clause, const TermBank& bank) {
    (void)clause;
    (void)bank;
    return false;
  }
  /// Makes `pred`, a target, the user's predicate: declared dynamic (so calling it before
  /// it has clauses fails), a library definition of the same name dropped. Returns "" or
  /// why it cannot be learned (a builtin).
  virtual std::string claim_target(PredKey pred) { (void)pred; return ""; }
  /// Ground facts call() sees until withdraw_facts(): a recursive target's other positives
  /// while its seed is saturated, so recursive calls enter the bottom clause (as in Aleph).
  /// Coverage tests never see them.
  virtual void assume_facts(std::span<const TermId> facts, const TermBank& bank) {
    (void)facts;
    (void)bank;
  }
  virtual void withdraw_facts() {}
};

class CoverageTester {
 public:
  virtual ~CoverageTester() = default;
  /// For each example (a ground atom of `bank`), whether background + `clause` proves it.
  /// `out` is resized to examples.size().
  virtual void test(const Clause& clause, std::span<const TermId> examples,
                    const TermBank& bank, std::vector<Proof>& out) = 0;
};

/// Popper-style confusion counts of one candidate clause over the examples it was tested on.
struct TestResult {
  std::vector<uint32_t> pos;  // indices (into the caller's positive list) proved
  std::vector<uint32_t> neg;  // indices of negatives (or random examples) proved
  uint32_t limits = 0;        // proofs stopped by a limit (counted as not proved)
  size_t p() const { return pos.size(); }
  size_t n() const { return neg.size(); }
};

}  // namespace onlooker::logic::learn
