// The learned theory as JSON: statistics per clause plus the clauses themselves as an
// onlooker clause set (structured terms, readable by `ilp` like any other clause set).
#include <nlohmann/json.hpp>

#include "onlooker/logic/clause_set.hpp"
#include "onlooker/logic/learn/engine_prover.hpp"
#include "onlooker/logic/learn/learner.hpp"

namespace onlooker::logic::learn {

std::string theory_to_json(const Theory& t, const Problem& problem) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["format"] = "onlooker-theory";
  j["version"] = 1;
  j["evalfn"] = std::string(evalfn_name(t.evalfn));
  ClauseSet cs;
  ordered_json clauses = ordered_json::array();
  for (const LearnedClause& c : t.clauses) {
    cs.background.push_back(clause_to_ast(c.clause, problem.bank, cs.arena));
    ordered_json e;
    e["clause"] = c.text;
    e["target"] = pred_text(c.target);
    e["positives"] = c.positives;
    e[t.evalfn == EvalFn::PosOnly && !c.lgg_positives ? "random" : "negatives"] = c.negatives;
    e["length"] = c.length;
    e["score"] = c.score;
    e["nodes"] = c.nodes;
    e["seed"] = c.seed;
    e["bottom_literals"] = c.bottom_literals;
    if (c.lgg_positives) e["lgg_positives"] = c.lgg_positives;
    clauses.push_back(std::move(e));
  }
  j["clauses"] = std::move(clauses);
  j["theory"] = ordered_json::parse(clause_set_to_json(cs));
  ordered_json unc = ordered_json::array();
  for (TermId e : t.uncovered) unc.push_back(problem.bank.text(e));
  j["uncovered"] = std::move(unc);
  ordered_json s;
  s["positives"] = t.positives;
  s["covered"] = t.positives - std::min(t.positives, t.uncovered.size());
  s["negatives"] = t.negatives;
  s["random"] = t.random;
  if (t.evalfn == EvalFn::PosOnly)
    s["generality"] = t.sampled_targets.empty() ? "exact" : t.exact_targets.empty() ? "sample" : "mixed";
  s["seed"] = problem.settings.seed;
  s["nodes"] = t.nodes;
  s["limit_proofs"] = t.limit_proofs;
  s["background_calls"] = t.background_calls;
  s["seconds"] = t.seconds;
  if (!t.stopped.empty()) s["stopped"] = t.stopped;  // a run-wide limit ended learning early
  j["summary"] = std::move(s);
  j["notes"] = t.notes;
  if (!t.warnings.empty()) j["warnings"] = t.warnings;
  return j.dump(2) + "\n";
}

}  // namespace onlooker::logic::learn
