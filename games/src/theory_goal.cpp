// A learned goal/1 or start/1 beside the model's goal test and start state: both asked in
// every state of a set (the reachable ones), and the disagreements kept for printing.
#include "onlooker/games/play.hpp"
#include "onlooker/games/theory.hpp"

namespace onlooker::games {

namespace {

constexpr size_t kShowDiffering = 3;

}  // namespace

std::vector<State> reachable_states(const Game& g, size_t cap, bool* all) {
  BreadthFirst bfs(g, g.start(), [&](const State& s) { return g.legal_moves(s); });
  bfs.run({}, cap);
  if (all) *all = !bfs.stopped();
  return bfs.states();
}

Agreement compare_with_model(const Game& g, LearnedRules& rules, const std::string& predicate,
                             const std::vector<State>& states, bool all_reachable) {
  Agreement a;
  a.predicate = predicate;
  const bool goal = predicate == "goal/1";
  a.learned = goal ? rules.defines_goal() : rules.defines_start();
  a.model = goal ? g.has_goal() : true;
  a.states = states.size();
  a.all_reachable = all_reachable;
  if (!a.learned) return a;
  const State start = g.start();
  for (const State& s : states) {
    const bool learned = goal ? rules.goal_holds(s) : rules.start_holds(s);
    const bool model = goal ? g.has_goal() && g.is_goal(s) : s == start;
    a.learned_holds += learned;
    a.model_holds += model;
    if (a.model && learned != model) {
      ++a.differ;
      if (a.differing.size() < kShowDiffering) a.differing.push_back({s, learned});
    }
  }
  return a;
}

std::string Agreement::text(const Game& g) const {
  const bool goal = predicate == "goal/1";
  const std::string models = goal ? "the model's goal" : "the model's start state";
  const std::string where =
      all_reachable ? " reachable states" : " states examined (not every reachable one)";
  if (!learned) {
    if (!model)
      return "the theory defines no " + predicate + " and " + g.name() + " has no goal (free play)";
    return "the theory defines no " + predicate + ": " + models + " is used";
  }
  const std::string holds = " (it holds in " + std::to_string(learned_holds) + ")";
  if (!model)
    return g.name() + " has no goal (free play): nothing to compare; the learned " + predicate +
           " holds in " + std::to_string(learned_holds) + " of " + std::to_string(states) + where;
  if (differ == 0)
    return "learned " + predicate + " agrees with " + models + " in all " + std::to_string(states) +
           where + holds;
  std::string out = "learned " + predicate + " differs from " + models + " in " +
                    std::to_string(differ) + " of " + std::to_string(states) + where + holds +
                    ", e.g.";
  for (size_t i = 0; i < differing.size(); ++i)
    out += std::string(i ? ";" : "") + " " + state_text(g, differing[i].first) +
           (differing[i].second ? " (learned: yes, model: no)" : " (learned: no, model: yes)");
  return out;
}

}  // namespace onlooker::games
