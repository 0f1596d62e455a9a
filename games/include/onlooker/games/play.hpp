// Producing play: the optimal solver (breadth-first search over states) and seeded random
// legal play, and the parser for the CLI's --moves spec.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "onlooker/games/game.hpp"

namespace onlooker::games {

/// How to choose the moves: a shortest solution, or N seeded random legal moves.
struct MovesSpec {
  bool optimal = true;
  int count = 0;  // random moves when !optimal
};

/// Parses "optimal" or "random:N" (1 <= N <= 10000); throws GameError otherwise.
MovesSpec parse_moves_spec(const std::string& text);

/// A shortest move sequence from the start state to a goal state, or nullopt when the
/// game has no goal or the goal is unreachable. Deterministic: ties are broken by the
/// sorted order of legal_moves().
std::optional<std::vector<Move>> solve_optimal(const Game& g);

/// `n` legal moves from the start, each drawn uniformly by a SplitMix64 stream seeded with
/// `seed`, avoiding the immediate undo of the previous move when another move exists.
/// Stops early only if a state has no legal move at all.
std::vector<Move> random_play(const Game& g, int n, uint64_t seed);

/// The moves `spec` asks for; throws GameError (e.g. "chess has no goal").
std::vector<Move> choose_moves(const Game& g, const MovesSpec& spec, uint64_t seed);

/// Number of states reachable from the start (for tests and `games list`).
size_t reachable_state_count(const Game& g, size_t cap = 1000000);

/// A small deterministic random generator (SplitMix64), identical on every platform.
class SplitMix64 {
 public:
  explicit SplitMix64(uint64_t seed) : state_(seed) {}
  /// The next 64 random bits.
  uint64_t next() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// Uniform integer in [0, n) (n > 0), by rejection so it is unbiased.
  uint64_t below(uint64_t n) {
    const uint64_t limit = ~0ull - (~0ull % n);
    uint64_t x;
    do x = next(); while (x >= limit);
    return x % n;
  }
  /// Uniform double in [0, 1).
  double uniform() { return (next() >> 11) * 0x1.0p-53; }

 private:
  uint64_t state_;
};

}  // namespace onlooker::games
