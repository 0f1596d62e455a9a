// Optimal solving by breadth-first search and seeded random legal play.
#include "onlooker/games/play.hpp"

#include <deque>
#include <map>

namespace onlooker::games {

MovesSpec parse_moves_spec(const std::string& text) {
  if (text == "optimal") return {true, 0};
  const std::string prefix = "random:";
  if (text.rfind(prefix, 0) == 0) {
    const std::string n = text.substr(prefix.size());
    bool digits = !n.empty() && n.size() <= 6;
    for (char c : n) digits = digits && c >= '0' && c <= '9';
    if (digits) {
      const int count = std::stoi(n);
      if (count >= 1 && count <= 10000) return {false, count};
    }
  }
  throw GameError("--moves must be 'optimal' or 'random:N' with 1 <= N <= 10000 (got '" + text +
                  "')");
}

std::optional<std::vector<Move>> solve_optimal(const Game& g) {
  if (!g.has_goal()) return std::nullopt;
  const State start = g.start();
  std::map<State, std::pair<State, Move>> parent;  // state -> (previous state, move)
  std::deque<State> queue{start};
  parent.emplace(start, std::make_pair(start, Move{}));
  while (!queue.empty()) {
    State s = std::move(queue.front());
    queue.pop_front();
    if (g.is_goal(s)) {
      std::vector<Move> path;
      while (!(s == start)) {
        const auto& [prev, m] = parent.at(s);
        path.push_back(m);
        s = prev;
      }
      return std::vector<Move>(path.rbegin(), path.rend());
    }
    for (const Move& m : g.legal_moves(s)) {
      State t = g.apply(s, m);
      if (parent.count(t)) continue;
      parent.emplace(t, std::make_pair(s, m));
      queue.push_back(std::move(t));
    }
  }
  return std::nullopt;
}

std::vector<Move> random_play(const Game& g, int n, uint64_t seed) {
  SplitMix64 rng(seed ^ 0x6A09E667F3BCC908ull);
  std::vector<Move> out;
  State s = g.start();
  Move last{};
  for (int i = 0; i < n; ++i) {
    std::vector<Move> moves = g.legal_moves(s);
    if (moves.empty()) break;
    if (moves.size() > 1 && last.piece >= 0) {  // do not just undo the previous move
      std::vector<Move> kept;
      for (const Move& m : moves)
        if (!(m.piece == last.piece && m.from == last.to && m.to == last.from)) kept.push_back(m);
      if (!kept.empty()) moves.swap(kept);
    }
    const Move m = moves[rng.below(moves.size())];
    out.push_back(m);
    s = g.apply(s, m);
    last = m;
  }
  return out;
}

std::vector<Move> choose_moves(const Game& g, const MovesSpec& spec, uint64_t seed) {
  if (!spec.optimal) return random_play(g, spec.count, seed);
  if (!g.has_goal())
    throw GameError(g.name() + " has no goal, so there is no optimal play; use --moves random:N");
  auto solution = solve_optimal(g);
  if (!solution) throw GameError(g.name() + ": the goal cannot be reached from the start");
  return *solution;
}

size_t reachable_state_count(const Game& g, size_t cap) {
  std::map<State, bool> seen;
  std::deque<State> queue{g.start()};
  seen.emplace(g.start(), true);
  while (!queue.empty() && seen.size() < cap) {
    const State s = std::move(queue.front());
    queue.pop_front();
    for (const Move& m : g.legal_moves(s)) {
      State t = g.apply(s, m);
      if (seen.emplace(t, true).second) queue.push_back(std::move(t));
    }
  }
  return seen.size();
}

}  // namespace onlooker::games
