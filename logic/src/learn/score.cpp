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
    {
      double n_r = ctx.tested > 0 ? N * ctx.random_total / ctx.tested : N;
      return std::log(P) + std::log(ctx.random_total + 2.0) - std::log(n_r + 1.0) - (L + 1.0) / P;
    }
    case EvalFn::Laplace: return (P + 1.0) / (P + N + 2.0);
    case EvalFn::MEstimate: return (P + ctx.m * ctx.prior) / (P + N + ctx.m);
  }
  return 0;
}

double refinement_bound(const ScoreContext& ctx, size_t p, size_t body, size_t extra) {
  if (extra < 1) extra = 1;
  return clause_score(ctx, p, 0, body + extra);
}

bool empty_body_acceptable(const ScoreContext& ctx, size_t p, size_t n, size_t body) {
  if (ctx.fn != EvalFn::PosOnly || p == 0) return true;
  // A body that rejects no generality example is no more specific than the empty body.
  double tested = ctx.tested > 0 ? ctx.tested : ctx.random_total;
  if (body > 0 && static_cast<double>(n) < tested) return true;
  const double P = static_cast<double>(p);
  // The p facts as a theory: size p literals (c + 1 = p, so the size term is -1), and the
  // random examples among them: p R / |U| when the universe is known, else none.
  double facts_random = ctx.universe > 0 ? P * ctx.random_total / ctx.universe : 0.0;
  double facts = std::log(P) + std::log(ctx.random_total + 2.0) - std::log(facts_random + 1.0) - 1.0;
  return clause_score(ctx, p, n, body) > facts + 1e-9;
}

double node_priority(const ScoreContext& ctx, size_t p, size_t n, size_t body, size_t h) {
  if (ctx.fn == EvalFn::Compression)
    return static_cast<double>(p) - static_cast<double>(n + body + h);
  return refinement_bound(ctx, p, body, h);
}

}  // namespace onlooker::logic::learn
