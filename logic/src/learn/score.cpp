// Evaluation functions and their bounds.
#include "onlooker/logic/learn/score.hpp"

#include <cmath>
#include <limits>

namespace onlooker::logic::learn {

double clause_score(const ScoreContext& ctx, size_t p, size_t n, size_t body) {
  const double P = static_cast<double>(p), N = static_cast<double>(n);
  const double L = static_cast<double>(body);
  switch (ctx.fn) {
    case EvalFn::Coverage: return P - N;
    case EvalFn::Compression: return P - N - L;
    case EvalFn::PosOnly:
      if (p == 0) return -std::numeric_limits<double>::infinity();
      return std::log(P) + std::log(ctx.random_total + 2.0) - std::log(N + 1.0) - (L + 1.0) / P;
    case EvalFn::Laplace: return (P + 1.0) / (P + N + 2.0);
    case EvalFn::MEstimate: return (P + ctx.m * ctx.prior) / (P + N + ctx.m);
  }
  return 0;
}

double refinement_bound(const ScoreContext& ctx, size_t p, size_t body, size_t extra) {
  if (extra < 1) extra = 1;
  return clause_score(ctx, p, 0, body + extra);
}

double node_priority(const ScoreContext& ctx, size_t p, size_t n, size_t body, size_t h) {
  if (ctx.fn == EvalFn::Compression)
    return static_cast<double>(p) - static_cast<double>(n + body + h);
  return refinement_bound(ctx, p, body, h);
}

}  // namespace onlooker::logic::learn
