// The covering loop (Progol's): take the first positive not yet covered, saturate it,
// search, keep the best clause, drop the positives it covers, repeat — per target
// predicate, in modeh order. Under posonly (the default without negatives) the head modes'
// universe of type tuples (all of it when small, else a seeded sample; generality.hpp)
// stands in for the negatives (Muggleton 1996).
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

#include "onlooker/logic/diagnostics.hpp"
#include "onlooker/logic/learn/bottom.hpp"
#include "onlooker/logic/learn/modes.hpp"
#include "onlooker/logic/learn/prover.hpp"
#include "onlooker/logic/learn/search.hpp"
#include "onlooker/logic/learn/settings.hpp"

namespace onlooker::logic::learn {

/// One recording's own constants (its pieces and states, renamed TAG_NAME by read_inputs):
/// a tuple of a head universe takes them from one recording only (generality.hpp).
struct Recording {
  std::string tag;
  std::vector<Atom> constants;
};

/// A learning problem as data: bias, examples and settings; the background lives behind
/// the BackgroundProver.
struct Problem {
  TermBank bank;
  std::vector<Mode> modes;
  std::vector<Determination> determinations;
  std::vector<TermId> positives, negatives;  // ground atoms
  std::vector<Location> positive_locs, negative_locs;
  std::vector<PredKey> targets;              // restrict to these (Progol's generalise/1); empty = all modeh
  std::vector<PredKey> lgg_targets;          // learned by least general generalisation (`:- lgg(P/N).`, lgg.hpp)
  std::vector<Recording> recordings;         // two or more when several recordings were read
  Settings settings;
};

/// One clause of a learned theory with its statistics.
struct LearnedClause {
  Clause clause;
  std::string text;         // Prolog, variables A, B, ... in order of appearance
  PredKey target;
  size_t positives = 0;     // positives covered when it was found (not covered by earlier clauses)
  size_t negatives = 0;     // negatives covered (posonly: random examples)
  size_t length = 0;        // literals, head included
  double score = 0;
  std::string seed;         // the example whose bottom clause it came from
  uint64_t nodes = 0;       // clauses evaluated in its search
  size_t bottom_literals = 0;
  size_t lgg_positives = 0; // learned by lgg: the positives generalised (0: by search)
};

struct Theory {
  std::vector<LearnedClause> clauses;
  std::vector<TermId> uncovered;  // positives no clause covers
  EvalFn evalfn = EvalFn::PosOnly;
  size_t positives = 0, negatives = 0, random = 0;
  // posonly: targets whose generality was counted over their whole universe / sampled
  std::vector<PredKey> exact_targets, sampled_targets;
  uint64_t nodes = 0, limit_proofs = 0, background_calls = 0;
  // posonly: clauses the revision after covering tested (refinements, each clause's cover of
  // every positive, the re-covering searches' nodes); not in `nodes`, the covering searches'
  uint64_t revision_nodes = 0;
  double seconds = 0;
  std::vector<std::string> notes;  // limits hit, truncations: shown to the user
  // The run-wide limit that ended learning early ("timelimit" or "total_nodes"; "" when
  // learning finished): the clauses are those accepted before it, the rest uncovered.
  std::string stopped;
  std::vector<std::string> warnings;  // what the user should fix (lgg: a positive equal to a negative)
};

/// Checks the problem against the background (modes naming unknown predicates, missing
/// modeh, contradictory examples, ...). Errors make learning impossible; warnings do not.
bool check_problem(const Problem& problem, BackgroundProver& prover, Diagnostics& diags);

/// Closed-world negatives for `target`: every tuple of its universe (its head modes' type
/// domains, several recordings kept apart: generality.hpp) that is not a positive, up to
/// `cap`, in a fixed order.
std::vector<TermId> closed_world_negatives(Problem& problem, PredKey target, size_t cap,
                                           BackgroundProver& prover);

/// What learn_theory reports before each seed's search: the target, the positives of it
/// that no clause covers yet, and all its positives.
using LearnProgress = std::function<void(PredKey target, size_t open, size_t positives)>;

/// Learns a theory. `trace`, when set, receives bottom clauses and the search; `progress`,
/// when set, is told before each seed's search how far the covering loop is.
Theory learn_theory(Problem& problem, BackgroundProver& prover, CoverageTester& tester,
             std::ostream* trace = nullptr, const LearnProgress& progress = {});

/// The theory as Prolog text: a header comment, each clause after a statistics comment,
/// then the uncovered positives as comments.
std::string theory_to_prolog(const Theory& t, const Problem& problem);
/// The theory as JSON ({"format": "onlooker-theory", "version": 1, ...}).
std::string theory_to_json(const Theory& t, const Problem& problem);
/// One line for stderr: clauses, examples covered, nodes, time.
std::string theory_summary(const Theory& t);

}  // namespace onlooker::logic::learn
