// Clause scores (Aleph's evalfn) and the optimistic bounds branch-and-bound prunes with.
#pragma once

#include <cstddef>

#include "onlooker/logic/learn/settings.hpp"

namespace onlooker::logic::learn {

/// What a score needs besides a clause's own counts.
struct ScoreContext {
  EvalFn fn = EvalFn::Compression;
  double random_total = 0;  // posonly: size of the random sample R
  double prior = 0.5;       // m-estimate: P / (P + N) of the examples
  double m = 2.0;           // m-estimate's m
};

/// Score of a clause with `body` body literals covering p positives and n negatives (or, for
/// posonly, n random examples). Higher is better.
///   coverage p - n; compression p - n - body (Progol's f = p - (n + c));
///   posonly ln p + ln(R + 2) - ln(n + 1) - (body + 1) / p (Muggleton 1996, as in Aleph);
///   laplace (p + 1) / (p + n + 2); mestimate (p + m prior) / (p + n + m).
double clause_score(const ScoreContext& ctx, size_t p, size_t n, size_t body);

/// The best score any refinement with at least `extra` (>= 1) more body literals could
/// reach: p' <= p, n' >= 0 — the bound every branch is pruned against.
double refinement_bound(const ScoreContext& ctx, size_t p, size_t body, size_t extra);

/// Progol's A* value f = p - (n + c + h) used to order nodes by compression-like scores;
/// for other functions the node's refinement bound.
double node_priority(const ScoreContext& ctx, size_t p, size_t n, size_t body, size_t h);

}  // namespace onlooker::logic::learn
