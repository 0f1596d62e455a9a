// Two-player search (negamax with alpha-beta), the exact solver, players and matches.
#include "onlooker/games/two_player.hpp"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "onlooker/games/play.hpp"

namespace onlooker::games {

TurnRules model_rules(const Game& g) {
  return {[&g](const State& s) { return g.legal_moves(s); },
          [&g](const State& s) { return g.outcome(s); }};
}

Heuristic line_heuristic(const Game& g, int k) {
  auto lines = std::make_shared<const std::vector<std::vector<int>>>(grid_lines(g.places(), k));
  return [&g, lines](const State& s) {
    int value = 0;
    for (const auto& line : *lines) {
      int n[2] = {0, 0};
      for (int c : line)
        if (!s.places[c].empty()) {
          const int o = g.pieces()[s.places[c].back()].owner;
          if (o == 0 || o == 1) ++n[o];
        }
      const int mine = n[s.turn], theirs = n[1 - s.turn];
      if (mine > 0 && theirs == 0) value += 1 << (2 * (mine - 1));
      if (theirs > 0 && mine == 0) value -= 1 << (2 * (theirs - 1));
    }
    return value;
  };
}

std::vector<Move> ordered_moves(const Game& g, std::vector<Move> moves) {
  double cx = 0, cy = 0;
  int n = 0;
  for (const Place& p : g.places())
    if (p.role == PlaceRole::Board) cx += p.gx, cy += p.gy, ++n;
  if (n) cx /= n, cy /= n;
  auto dist = [&](const Move& m) {
    const Place& p = g.places()[m.to];
    return (p.gx - cx) * (p.gx - cx) + (p.gy - cy) * (p.gy - cy);
  };
  std::sort(moves.begin(), moves.end());
  std::stable_sort(moves.begin(), moves.end(),
                   [&](const Move& a, const Move& b) { return dist(a) < dist(b); });
  return moves;
}

AlphaBeta::AlphaBeta(const Game& g, TurnRules rules, SearchOptions o)
    : game_(g), rules_(std::move(rules)), opts_(std::move(o)) {}

int AlphaBeta::search(const State& s, int ply, int alpha, int beta) {
  ++nodes_;
  const Outcome o = rules_.outcome(s);
  if (o.over) return o.winner < 0 ? 0 : (o.winner == s.turn ? kWin - ply : -(kWin - ply));
  if (opts_.depth > 0 && ply >= opts_.depth) return opts_.heuristic ? opts_.heuristic(s) : 0;
  const auto moves = ordered_moves(game_, rules_.moves(s));
  if (moves.empty()) return 0;  // no move, yet not over: as play_game, a draw
  int best = -2 * kWin;
  for (const Move& m : moves) {
    best = std::max(best, -search(game_.apply(s, m), ply + 1, -beta, -alpha));
    alpha = std::max(alpha, best);
    if (alpha >= beta) break;
  }
  return best;
}

int AlphaBeta::value(const State& s) {
  return search(s, 0, -2 * kWin, 2 * kWin);
}

Move AlphaBeta::choose(const State& s) {
  const auto moves = ordered_moves(game_, rules_.moves(s));
  if (moves.empty()) throw std::logic_error("AlphaBeta::choose: no move in this state");
  ++nodes_;
  Move chosen = moves.front();
  int alpha = -2 * kWin;
  for (const Move& m : moves) {
    // Only a strictly better value replaces the choice: the first best in move order.
    const int v = -search(game_.apply(s, m), 1, -2 * kWin, -alpha);
    if (v > alpha) alpha = v, chosen = m;
  }
  return chosen;
}

Solver::Solver(const Game& g, TurnRules rules) : game_(g), rules_(std::move(rules)) {}

int Solver::value(const State& s) {
  const State key = game_.canonical(s);
  if (const auto it = memo_.find(key); it != memo_.end()) return it->second;
  int v;
  const Outcome o = rules_.outcome(s);
  if (o.over) {
    v = o.winner < 0 ? 0 : (o.winner == s.turn ? 1 : -1);
  } else {
    v = -1;
    const auto moves = rules_.moves(s);
    if (moves.empty()) v = 0;
    for (const Move& m : moves) v = std::max(v, -value(game_.apply(s, m)));
  }
  memo_.emplace(key, v);
  return v;
}

std::vector<Move> Solver::best_moves(const State& s) {
  const int v = value(s);
  std::vector<Move> out;
  for (const Move& m : rules_.moves(s))
    if (-value(game_.apply(s, m)) == v) out.push_back(m);
  return out;
}

Player random_player(TurnRules rules, uint64_t seed) {
  auto rng = std::make_shared<SplitMix64>(seed);
  return [rules = std::move(rules), rng](const State& s) {
    const auto moves = rules.moves(s);
    if (moves.empty()) throw std::logic_error("random_player: no move in this state");
    return moves[rng->below(moves.size())];
  };
}

Player perfect_player(Solver& solver, uint64_t seed) {
  auto rng = std::make_shared<SplitMix64>(seed);
  return [&solver, rng](const State& s) {
    const auto moves = solver.best_moves(s);
    if (moves.empty()) throw std::logic_error("perfect_player: no move in this state");
    return moves[rng->below(moves.size())];
  };
}

Player search_player(AlphaBeta& search) {
  return [&search](const State& s) { return search.choose(s); };
}

namespace {

// One game; calls `at_turn(s)` before each move of the player `watch` (-1: none).
Outcome play_watched(const Game& g, const TurnRules& rules, const Player (&players)[2],
                     std::vector<Move>* moves, int watch,
                     const std::function<void(const State&)>& at_turn) {
  State s = g.start();
  for (;;) {
    const Outcome o = rules.outcome(s);
    if (o.over) return o;
    if (rules.moves(s).empty()) return Outcome::draw();
    if (s.turn == watch && at_turn) at_turn(s);
    const Move m = players[s.turn](s);
    if (moves) moves->push_back(m);
    s = g.apply(s, m);
  }
}

}  // namespace

Outcome play_game(const Game& g, const TurnRules& rules, const Player (&players)[2],
                  std::vector<Move>* moves) {
  return play_watched(g, rules, players, moves, -1, {});
}

MatchStats play_match(const Game& g, const TurnRules& rules, const Player& player, int side,
                      const std::function<Player(int)>& opponent, int n, Solver* solver) {
  MatchStats st;
  for (int i = 0; i < n; ++i) {
    const Player other = opponent(i);
    const Player players[2] = {side == 0 ? player : other, side == 0 ? other : player};
    bool had_win = false;
    const Outcome o = play_watched(g, rules, players, nullptr, side, [&](const State& s) {
      if (solver && solver->value(s) == 1) had_win = true;
    });
    ++st.games;
    const bool won = o.winner == side;
    if (!o.over || o.winner < 0)
      ++st.draws;
    else if (won)
      ++st.wins;
    else
      ++st.losses;
    if (had_win) {
      ++st.won_positions;
      if (!won) ++st.thrown_wins;
    }
  }
  return st;
}

SearchOptions strong_search(const Game& g) {
  int board = 0;
  for (const Place& p : g.places()) board += p.role == PlaceRole::Board;
  if (board <= 9) return {};
  return {4, line_heuristic(g, 4)};
}

std::string PlaySpec::text() const {
  const char* name[2] = {strong[0] ? "strong" : "random", strong[1] ? "strong" : "random"};
  return strong[0] == strong[1] ? name[0] : std::string(name[0]) + "," + name[1];
}

PlaySpec parse_play_spec(const std::string& text) {
  auto side = [&](const std::string& t) {
    if (t == "random") return false;
    if (t == "strong") return true;
    throw GameError("--play must be random, strong or FIRST,SECOND (each random or strong), not '" +
                    text + "'");
  };
  PlaySpec p;
  const size_t comma = text.find(',');
  if (comma == std::string::npos) {
    p.strong[0] = p.strong[1] = side(text);
  } else {
    p.strong[0] = side(text.substr(0, comma));
    p.strong[1] = side(text.substr(comma + 1));
  }
  return p;
}

std::vector<Move> play_moves(const Game& g, const PlaySpec& spec, uint64_t seed) {
  if (g.players() != 2)
    throw GameError(g.name() + " is a puzzle: --play is for two-player games (use --moves)");
  const TurnRules rules = model_rules(g);
  AlphaBeta search(g, rules, strong_search(g));
  const Player players[2] = {
      spec.strong[0] ? search_player(search) : random_player(rules, seed),
      spec.strong[1] ? search_player(search) : random_player(rules, seed + 1)};
  std::vector<Move> moves;
  play_game(g, rules, players, &moves);
  return moves;
}

}  // namespace onlooker::games
