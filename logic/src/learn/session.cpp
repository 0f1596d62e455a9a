// A learning session over the engine.
#include "onlooker/logic/learn/session.hpp"

#include "onlooker/logic/engine.hpp"
#include "onlooker/logic/learn/engine_prover.hpp"
#include "onlooker/logic/learn/inputs.hpp"

namespace onlooker::logic::learn {

OperatorTable learner_operators() {
  OperatorTable ops;
  if (!ops.prefix(intern("#"))) ops.add(intern("#"), 500, OpType::fy);
  // CProgol's table has `not` as a prefix operator: `modeb(1, not has_milk(+animal))`.
  if (!ops.prefix(intern("not"))) ops.add(intern("not"), 900, OpType::fy);
  return ops;
}

std::unique_ptr<LearnSession> learn_from_files(const LearnRequest& request, std::ostream* trace) {
  auto s = std::make_unique<LearnSession>();
  if (request.inputs.empty()) {
    s->diags.error({}, "no input files (give .pl, .json, or an Aleph stem)");
    return s;
  }
  OperatorTable ops = learner_operators();
  InputSet in;
  bool ok = read_inputs(request.inputs, ops, in, s->diags);
  classify_examples(in);
  ok = build_problem(in, request.overrides, s->problem, s->diags) && ok;
  if (!ok) return s;
  const Settings& st = s->problem.settings;
  ProofLimits limits;
  limits.inferences = st.resolutions;
  limits.depth = st.depth;
  auto program = std::make_shared<Program>();
  EngineProver prover(program, limits, st.threads);
  if (!load_background(in, prover.engine(), s->diags)) return s;
  if (!check_problem(s->problem, prover, s->diags)) return s;
  s->theory = learn_theory(s->problem, prover, prover, trace, request.progress);
  for (const std::string& w : s->theory.warnings) s->diags.warning({}, w);
  s->ok = true;
  return s;
}

}  // namespace onlooker::logic::learn
