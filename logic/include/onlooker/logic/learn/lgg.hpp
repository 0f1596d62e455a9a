// Learning a target by relative least general generalisation (Plotkin 1971, as Golem does,
// Muggleton & Feng 1990) over the bottom clauses of bottom.hpp: for targets with one
// positive per observed game (its final or first state), which Progol's p-n-c search
// cannot generalise from. Marked in the input by `:- lgg(Name/Arity).`
#pragma once

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "onlooker/logic/learn/bottom.hpp"
#include "onlooker/logic/learn/learner.hpp"
#include "onlooker/logic/learn/prover.hpp"
#include "onlooker/logic/learn/terms.hpp"

namespace onlooker::logic::learn {

/// Bounds of the generalisation; all counts, so results never depend on the machine.
struct LggOptions {
  uint32_t i = 2;               // variable depth: literals more layers from the head are dropped
  size_t max_literals = 10000;  // most literal pairs an lgg keeps before reduction
  uint64_t max_match_steps = 200000;  // per redundancy test; beyond it the literal is kept
};

/// The lgg of two clauses of one target, each a BottomClause (a bottom clause or an earlier
/// lgg) over the body modes `body` (BottomLiteral::mode indexes it): heads and same-mode
/// body literals anti-unified with one table from pairs of differing terms (and the type
/// of their place) to variables, then cut to the literals whose inputs the head binds
/// within `i` layers. Nullopt when the heads do not generalise (different head modes).
/// `truncated` is set when max_literals stopped the pairing.
std::optional<BottomClause> lgg_clause(const BottomClause& a, const BottomClause& b,
                                       std::span<const Mode* const> body, const TermBank& bank,
                                       const LggOptions& options, bool* truncated = nullptr);

/// Drops the body literals whose clause, without them, is still equivalent (the clause
/// θ-subsumes itself minus the literal, the head kept fixed) and keeps every remaining
/// literal's inputs bound. Returns how many literals were dropped; `capped` is set when a
/// test gave up at max_match_steps (that literal was kept).
size_t reduce_clause(BottomClause& c, const TermBank& bank, const LggOptions& options,
                     bool* capped = nullptr, uint64_t total_steps = UINT64_MAX);

/// The body literals in canonical order: sorted by their text (variables refined by where
/// they occur), then each taken as soon as its inputs are bound. Independent of the order
/// of the modes and of the examples the clause was built from, up to symmetric ties.
std::vector<uint32_t> canonical_order(const BottomClause& c, const TermBank& bank);

/// What learning one target by lgg gives.
struct LggTargetResult {
  std::vector<LearnedClause> clauses;
  std::vector<TermId> kept_as_facts;  // positives whose own bottom clause covers a negative
  std::vector<std::string> notes;     // limits hit
  std::vector<std::string> warnings;  // positives kept as facts, and why
  uint64_t tests = 0;                 // coverage tests of candidate clauses
  uint64_t background_calls = 0;      // calls made building bottom clauses
};

/// Learns `target` by lgg: positives in the order of their text; the first's reduced bottom
/// clause starts a clause; each further positive is generalised into it when the reduced
/// lgg covers none of `neg`, otherwise left for a later clause (one clause per group of
/// positives whose lgg stays consistent). A positive whose own clause covers a negative is
/// kept as a fact, with a note. `heads`/`body` are the target's modes.
LggTargetResult learn_by_lgg(PredKey target, std::vector<TermId> pos, std::span<const TermId> neg,
                             std::span<const Mode* const> heads, std::span<const Mode* const> body,
                             BackgroundProver& prover, CoverageTester& tester, TermBank& bank,
                             const SaturationOptions& so, std::ostream* trace);

}  // namespace onlooker::logic::learn
