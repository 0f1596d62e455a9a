// Tic-tac-toe: players x and o take turns to place a piece from their supply (5 and 4
// pieces) on an empty square of a 3x3 board; three of a player's pieces in a row, column or
// diagonal win; a full board without a line is a draw.
#include <algorithm>

#include "registry.hpp"

namespace onlooker::games::detail {
namespace {

constexpr double kSquare = 0.06;

class TicTacToe final : public Game {
 public:
  TicTacToe() {
    for (int gy = 1; gy <= 3; ++gy)
      for (int gx = 1; gx <= 3; ++gx)
        places_.push_back({"x" + std::to_string(gx) + "y" + std::to_string(gy), (gx - 2) * kSquare,
                           (gy - 2) * kSquare, gx, gy});
    const Side sides[2] = {{"x", "cross", "red", Shape::Box, 5},
                           {"o", "nought", "blue", Shape::Cylinder, 4}};
    add_sides(sides, true, false, 1.5 * kSquare, pieces_, places_);
    look_.square = kSquare;
    look_.grid_line = 0.004;
    lines_ = grid_lines(places_, 3);
    look_.size_x = look_.size_y = 3 * kSquare + 0.03;
  }
  std::string name() const override { return "tic-tac-toe"; }
  std::vector<Param> params() const override { return {}; }
  State start() const override { return supplies_full(*this); }
  std::vector<Move> legal_moves(const State& s) const override {
    std::vector<Move> out;
    if (outcome(s).over) return out;
    const auto& supply = s.places[place_of(PlaceRole::Supply, s.turn)];
    if (supply.empty()) return out;
    for (int c = 0; c < 9; ++c)
      if (s.places[c].empty())
        out.push_back({supply.back(), place_of(PlaceRole::Supply, s.turn), c});
    std::sort(out.begin(), out.end());
    return out;
  }
  bool has_goal() const override { return false; }
  bool is_goal(const State&) const override { return false; }
  int players() const override { return 2; }
  std::vector<std::string> player_names() const override { return {"x", "o"}; }
  Outcome outcome(const State& s) const override { return line_outcome(pieces_, s, lines_, 9); }

 private:
  std::vector<std::vector<int>> lines_;
};

}  // namespace

std::unique_ptr<Game> make_tic_tac_toe(const GameOptions&) {
  return std::make_unique<TicTacToe>();
}

}  // namespace onlooker::games::detail
