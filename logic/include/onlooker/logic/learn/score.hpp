// Clause scores (Aleph's evalfn) and the optimistic bounds branch-and-bound prunes with.
#pragma once

#include <cstddef>

#include "onlooker/logic/learn/settings.hpp"

namespace onlooker::logic::learn {

/// What a score needs besides a clause's own counts.
struct ScoreContext {
  EvalFn fn = EvalFn::Compression;
  double random_total = 0;  // posonly: R, the sample size the score assumes (gsamplesize)
  double tested = 0;        // posonly: generality examples a clause is tested on (0 = R)
  double universe = 0;      // posonly: tuples in the head universe (0 = not finite / unknown)
  double prior = 0.5;       // m-estimate: P / (P + N) of the examples
  double m = 2.0;           // m-estimate's m
};

/// Score of a clause with `body` body literals covering p positives and n negatives (or, for
/// posonly, n of the `tested` generality examples, which stands for n R / tested of a
/// sample of R: the generality is measured exactly or on a large sample, and the score is
/// the one R random examples would give in expectation, so it does not depend on a seed).
/// Higher is better.
///   coverage p - n; compression p - n - body (Progol's f = p - (n + c));
///   posonly ln p + ln(R + 2) - ln(n + 1) - (body + 1) / p (Muggleton 1996, as in Aleph);
///   laplace (p + 1) / (p + n + 2); mestimate (p + m prior) / (p + n + m).
double clause_score(const ScoreContext& ctx, size_t p, size_t n, size_t body);

/// The best score any refinement with at least `extra` (>= 1) more body literals could
/// reach: p' <= p, n' >= 0 — the bound every branch is pruned against.
double refinement_bound(const ScoreContext& ctx, size_t p, size_t body, size_t extra);

/// Posonly: whether a clause with an empty body covering p positives and n random examples
/// beats the bare positives — the p facts themselves, each one literal, covering (in
/// expectation) p R / universe of the R random examples — by the same score. Progol's
/// compression asks the same of every clause (p - n - c >= 0). A clause with a body that
/// covers every generality example is judged like the empty body; other clauses, and
/// other scores, are always acceptable here.
bool empty_body_acceptable(const ScoreContext& ctx, size_t p, size_t n, size_t body = 0);

/// Progol's A* value f = p - (n + c + h) used to order nodes by compression-like scores;
/// for other functions the node's refinement bound.
double node_priority(const ScoreContext& ctx, size_t p, size_t n, size_t body, size_t h);

}  // namespace onlooker::logic::learn
