// Playing with a learned theory: breadth-first search from the start state over the moves
// the theory allows (the goal test is the theory's goal/1 when it has one, else the game's),
// then a check of the solution against the true rules, and a verdict saying plainly when the
// theory is not enough to play.
#include <chrono>
#include <optional>
#include <utility>

#include "onlooker/games/play.hpp"
#include "onlooker/games/theory.hpp"

namespace onlooker::games {

PlayReport play_with_theory(const Game& g, LearnedRules& rules, size_t max_states) {
  const auto t0 = std::chrono::steady_clock::now();
  PlayReport r;
  std::optional<std::pair<State, Move>> first_impossible;
  auto done = [&](std::string verdict) {
    if (r.impossible)
      verdict += "; the theory also allows " + std::to_string(r.impossible) + " move" +
                 (r.impossible == 1 ? "" : "s") + " no hand can make, e.g. " +
                 rules.move_text(first_impossible->second) + " in " + state_text(g, first_impossible->first);
    r.verdict = std::move(verdict);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
  };
  // The learned goal and start beside the model's, over every reachable state (or the first
  // max_states found).
  bool all = true;
  const std::vector<State> reachable = reachable_states(g, max_states, &all);
  r.goal = compare_with_model(g, rules, "goal/1", reachable, all);
  r.start = compare_with_model(g, rules, "start/1", reachable, all);
  r.learned_goal = rules.defines_goal();
  if (!g.has_goal() && !r.learned_goal)
    return done(g.name() + " has no goal (free play) and the theory defines no goal/1: there is no puzzle "
                           "to solve; `games check` measures the theory's moves instead");
  if (g.has_goal())
    if (const auto best = solve_optimal(g)) r.optimal = best->size();
  // The goal test: the learned goal/1 when the theory has one, else the model's.
  auto is_goal = [&](const State& s) { return r.learned_goal ? rules.goal_holds(s) : g.is_goal(s); };
  const std::string goal_name = r.learned_goal ? "the learned goal" : "a goal";

  // BFS over the theory's moves to is_goal. A state-reading theory is asked
  // about every (piece, from, to): a move no hand can make (a piece that is not on top of
  // `from`, or from == to) is left out and counted.
  BreadthFirst bfs(g, g.start(), [&](const State& s) {
    std::vector<Move> out;
    for (const Move& m : rules.moves(s)) {
      if (m.from != m.to && !s.places[m.from].empty() && s.places[m.from].back() == m.piece) {
        out.push_back(m);
        continue;
      }
      ++r.impossible;
      if (!first_impossible) first_impossible = {s, m};
    }
    return out;
  });
  const auto goal = bfs.run(is_goal, max_states);
  r.expanded = bfs.expanded();
  if (!goal && bfs.stopped())
    return done("not solved: the theory's moves reach more than " + std::to_string(max_states) +
                " states without " + goal_name + " (search stopped)");
  if (!goal)
    return done("the learned theory is not enough to play: its moves reach " +
                std::to_string(bfs.states().size()) + " states from the start, none of them " + goal_name);
  r.moves = bfs.path_to(*goal);
  r.solved = true;

  // Verify with the true rules.
  State s = g.start();
  for (size_t i = 0; i < r.moves.size(); ++i) {
    if (!g.is_legal(s, r.moves[i]))
      return done("the learned theory is not enough to play: its solution's move " + std::to_string(i + 1) +
                  " (" + games::move_text(g, r.moves[i]) + ") is illegal by the true rules");
    s = g.apply(s, r.moves[i]);
  }
  if (g.has_goal() && !g.is_goal(s))
    return done("the solution ends in " + goal_name + ", which is not a goal by the true rules");
  r.verified = true;
  std::string v = "solved in " + std::to_string(r.moves.size()) + " moves, every move legal by the true rules";
  if (r.learned_goal) v += g.has_goal() ? ", ending in the learned goal, a goal of the model's too"
                                        : ", ending in the learned goal (the model has none)";
  if (r.optimal) v += r.moves.size() == r.optimal ? " (optimal)" : " (a shortest solution has " + std::to_string(r.optimal) + ")";
  return done(v);
}

}  // namespace onlooker::games
