// 7b. Whose turn (two-player recordings): the owner of each piece, the players in turn order,
// the player of each move and the player to move in each state.
#include <algorithm>
#include <map>

#include "pipeline/sequence.hpp"

namespace onlooker::vision::pipeline {

void assign_turns(Extraction& x, const Sequence& seq, int first_frame) {
  if (!x.board.sides.two_player || x.states.empty()) return;
  const size_t n = x.pieces.size();
  // The sequence's index of a recording frame (the first used frame at or after it).
  auto seq_index = [&](int frame) {
    const auto it = std::lower_bound(seq.used.begin(), seq.used.end(), static_cast<size_t>(frame - first_frame));
    return static_cast<int>(it - seq.used.begin());
  };
  // The side the hand came from in each move (between its two states).
  std::vector<int> hand(x.moves.size(), -1);
  for (size_t m = 0; m < x.moves.size(); ++m) {
    const GameState &p = x.states[x.moves[m].state - 1], &q = x.states[x.moves[m].state];
    hand[m] = hand_side(seq, seq_index(p.last_frame), seq_index(q.first_frame), x.board.sides);
  }
  // Owners: the side of the supply a piece waits in at the first state; else the side of the
  // hand that first moves it; else that of the pieces of its colour, when they agree.
  const GameState& start = x.states.front();
  for (size_t i = 0; i < n; ++i)
    if (start.px[i] < 0 && off_board_supply(-start.px[i] - 1)) x.pieces[i].owner = off_board_side(-start.px[i] - 1);
  for (size_t m = 0; m < x.moves.size(); ++m)
    for (auto& p : x.pieces)
      if (p.name == x.moves[m].piece && p.owner < 0) p.owner = hand[m];
  std::map<std::string, int> colour_owner;  // -2: the colour's pieces disagree
  for (const auto& p : x.pieces)
    if (p.owner >= 0) {
      auto [it, fresh] = colour_owner.emplace(p.colour, p.owner);
      if (!fresh && it->second != p.owner) it->second = -2;
    }
  for (auto& p : x.pieces)
    if (p.owner < 0)
      if (const auto it = colour_owner.find(p.colour); it != colour_owner.end() && it->second >= 0)
        p.owner = it->second;
  // Each move's player: the owner of the piece moved (else the hand's side).
  for (size_t m = 0; m < x.moves.size(); ++m) {
    int owner = -1;
    for (const auto& p : x.pieces)
      if (p.name == x.moves[m].piece) owner = p.owner;
    x.moves[m].player = owner >= 0 ? owner : hand[m];
  }
  // The players in turn order: the first mover's side first.
  const int first = !x.moves.empty() && x.moves.front().player >= 0 ? x.moves.front().player : 0;
  x.players = {first, 1 - first};
  // The player to move in a state: the one who moved from it; in the final state (or one no
  // single move left), the other player than the one who moved into it.
  for (size_t s = 0; s < x.states.size(); ++s) {
    int turn = -1;
    for (const Move& m : x.moves)
      if (static_cast<size_t>(m.state) == s + 1 && m.player >= 0) turn = m.player;
    if (turn < 0)
      for (const Move& m : x.moves)
        if (static_cast<size_t>(m.state) == s && m.player >= 0) turn = 1 - m.player;
    if (turn < 0) turn = s == 0 ? first : 1 - x.states[s - 1].turn;
    x.states[s].turn = turn;
  }
}

}  // namespace onlooker::vision::pipeline
