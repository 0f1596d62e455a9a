// The search for the best clause: the lattice of subsets of a bottom clause's body that
// have an order binding each literal's + inputs by the head or an earlier literal, walked
// as a tree (each clause once, every clause reachable), best-first with branch-and-bound on
// the refinement bound of score.hpp, under the nodes, clauselength and searchtime limits.
// Without those limits the clause found has the best score of the whole lattice; ties are
// broken by length, then by the literals' texts over head places and seed terms (not by
// the order of the modes).
#pragma once

#include <chrono>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "onlooker/logic/learn/bottom.hpp"
#include "onlooker/logic/learn/memo.hpp"
#include "onlooker/logic/learn/prover.hpp"
#include "onlooker/logic/learn/score.hpp"

namespace onlooker::logic::learn {

struct SearchOptions {
  ScoreContext score;
  uint32_t clauselength = 4;   // head included
  uint64_t nodes = 5000;
  uint64_t noise = 0;          // not applied to posonly's random examples
  double minacc = 0;           // not applied to posonly
  uint64_t minpos = 1;
  double searchtime = 0;       // seconds; 0 = none
  /// The whole run's end (the timelimit setting): the search stops there as at searchtime.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  std::ostream* trace = nullptr;
  /// When set, clauses made only of depth-1 literals that are determinate on every example
  /// (at most one answer, no limit hit) are tested from a table of each literal's answer
  /// per example (one background call per literal and example) instead of one proof per
  /// clause and example. Sound for pure background predicates; others fall back to `tester`.
  BackgroundProver* table_prover = nullptr;
  TermBank* table_bank = nullptr;  // the bank table_prover interns answers into
  /// When set, other clauses (without a recursive literal) are tested by walking their
  /// literals over the memoised answers of each call (memo.hpp); examples it cannot decide
  /// go to `tester`. The target must have no clauses besides the candidate.
  LiteralMemo* memo = nullptr;
  /// Predicates whose literals call the clause being searched for (the target, when its
  /// body modes name it): never tested from tables, never pruned as redundant tests.
  std::vector<PredKey> recursive;
  /// Posonly: which of `neg` (the generality examples) the target's clauses so far cover;
  /// the score's n counts the covered examples outside it. Null: none covered yet.
  const std::vector<bool>* theory_cover = nullptr;
  /// Lazy literals (BottomLiteral::lazy): when the search adds one to a clause, the inputs'
  /// values over the examples the clause covers are found with `lazy_prover` (answers
  /// interned in `lazy_bank`, the bank of the search) and the # constants computed from
  /// them; the literal with those constants is appended to the bottom clause. Without a
  /// prover lazy literals are never added.
  BackgroundProver* lazy_prover = nullptr;
  TermBank* lazy_bank = nullptr;
  uint64_t recall_star = 1000;  // constants a lazy literal of recall * takes at most
};

/// A clause of the lattice: chosen bottom-clause body literals, in the order they are
/// tested and printed (each literal's inputs bound by the head or an earlier literal).
struct Candidate {
  std::vector<uint32_t> literals;
  TestResult result;
  double score = 0;
};

struct SearchResult {
  std::optional<Candidate> best;
  uint64_t nodes = 0;           // clauses evaluated (each tested once)
  uint64_t limit_proofs = 0;    // proofs a limit stopped, over all nodes
  bool node_limit = false;      // stopped by `nodes`
  bool time_limit = false;      // stopped by `searchtime`
  bool deadline = false;        // stopped by SearchOptions::deadline (the run's timelimit)
  uint64_t table_nodes = 0;     // nodes tested from the literal tables
  uint64_t memo_nodes = 0;      // nodes tested over memoised literal answers
  std::vector<std::string> lazy_notes;  // lazy calls that raised an error or hit a limit
};

/// The clause made of the bottom clause's head and the chosen body literals.
Clause candidate_clause(const BottomClause& bottom, std::span<const uint32_t> literals);

/// The order a clause's literals (bottom-clause indices) are tested and printed in:
/// repeatedly the earliest literal whose inputs the head or earlier literals bind (for a
/// bottom clause built layer by layer, increasing literal order).
std::vector<uint32_t> literal_order(const BottomClause& bottom, std::vector<uint32_t> set);

/// Searches for the best acceptable clause over positives `pos` and negatives `neg` (the
/// generality examples under posonly). Acceptable: head outputs bound, p >= minpos, and
/// under posonly a positive gain (beats_bare_positives), otherwise n <= noise,
/// p/(p+n) >= minacc, and for compression p - n - c >= 0 (for coverage p > n).
/// Lazy literals the search computes are appended to `bottom` (Candidate::literals may
/// name them); the bottom clause is otherwise unchanged.
SearchResult search_clause(BottomClause& bottom, std::span<const TermId> pos,
                           std::span<const TermId> neg, CoverageTester& tester,
                           const TermBank& bank, const SearchOptions& options);

/// Text of a clause with variables renamed A, B, C... in order of appearance.
std::string clause_text(const Clause& c, const TermBank& bank);

}  // namespace onlooker::logic::learn
