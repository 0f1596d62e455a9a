// The examples a posonly score measures a clause's generality on (Muggleton 1996): the
// whole universe of a target's head tuples when it is finite and small enough, so the
// generality is counted exactly and the theory does not depend on a seed; otherwise a
// seeded random sample (Progol's size, or one that follows from Hoeffding's bound).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "onlooker/logic/learn/learner.hpp"

namespace onlooker::logic::learn {

struct GeneralitySample {
  std::vector<TermId> examples;  // every tuple (exact) or the random sample, no duplicates when exact
  bool exact = false;            // examples are the whole universe
  double universe = 0;           // number of tuples of the universe; 0 when a domain is not finite
  double space = 0;              // number of tuples the examples are drawn from (= universe when
                                 // finite; else the product of the enumerated domains)
  std::string why_sampled;       // when not exact: the reason, for the theory's header
};

/// Smallest sample size n with 2 exp(-2 n eps^2) <= delta: with probability at least
/// 1 - delta the sampled fraction of the universe a clause covers is within eps of the true
/// fraction (Hoeffding), for any one clause.
uint64_t hoeffding_sample_size(double eps, double delta);

/// The universe of `target`: for each of its head modes the product of its places' domains
/// (the type predicate's answers, when it has finitely many, plus the terms the positives
/// hold there). With several recordings (problem.recordings) it is the union of the
/// recordings' universes: a tuple takes the values that hold a recording's own constants
/// (its states, its pieces, stacks of them) from one recording, the shared ones (places,
/// colours, numbers) from anywhere — so n recordings give about n times one recording's
/// tuples, not n^2, and no tuple pairs a state of one game with a piece of another.
/// Exact when every domain is finite and the universe has at most `exact_generality`
/// tuples; else `gsamplesize` random tuples (or, with gsample_epsilon > 0,
/// hoeffding_sample_size(gsample_epsilon, gsample_delta)), from splitmix64 seeded by `seed`.
GeneralitySample generality_sample(Problem& problem, PredKey target, BackgroundProver& prover);

/// The tuples of `target`'s universe (as generality_sample defines it, each recording's own
/// values kept apart) that `keep` accepts, without repeats, head mode by head mode in the
/// domains' order, up to `cap` of them.
std::vector<TermId> universe_tuples(Problem& problem, PredKey target, BackgroundProver& prover,
                                    size_t cap, const std::function<bool(TermId)>& keep);

}  // namespace onlooker::logic::learn
