// Connect Four, table-top: the board (7 columns x 6 rows by default) lies flat, row 1 nearest
// the camera standing for the bottom of the upright rack. Players red and yellow take turns
// to place a piece from their supply on the lowest empty square of a column (where it would
// come to rest when dropped); four of a player's pieces in a row, column or diagonal win; a
// full board without a line is a draw.
#include <algorithm>

#include "registry.hpp"

namespace onlooker::games::detail {
namespace {

// Squares of 6 cm for discs 3.2 cm wide, as tic-tac-toe's (the supplies lie out at the same
// pitch): vision joins fragments of one colour closer than 1.5 neighbour tolerances
// (segment/stages.hpp), about 2.5 cm for a 320x240 camera at the far rows, 1.1 m away; the
// 2.8 cm between neighbouring discs keep them apart, where 4 cm squares left 8 mm.
constexpr double kSquare = 0.06;

class ConnectFour final : public Game {
 public:
  ConnectFour(int columns, int rows) : columns_(columns), rows_(rows) {
    for (int gy = 1; gy <= rows; ++gy)
      for (int gx = 1; gx <= columns; ++gx)
        places_.push_back({"x" + std::to_string(gx) + "y" + std::to_string(gy),
                           (gx - (columns + 1) / 2.0) * kSquare, (gy - (rows + 1) / 2.0) * kSquare,
                           gx, gy});
    const int cells = columns * rows;
    const Side sides[2] = {{"red", "disc", "red", Shape::Cylinder, (cells + 1) / 2},
                           {"yellow", "disc", "yellow", Shape::Cylinder, cells / 2}};
    add_sides(sides, true, false, columns * kSquare / 2, pieces_, places_);
    look_.square = kSquare;
    look_.grid_line = 0.004;
    lines_ = grid_lines(places_, 4);
    look_.size_x = columns * kSquare + 0.03;
    look_.size_y = rows * kSquare + 0.03;
  }
  std::string name() const override { return "connect-four"; }
  std::vector<Param> params() const override { return {{"columns", columns_}, {"rows", rows_}}; }
  State start() const override { return supplies_full(*this); }
  std::vector<Move> legal_moves(const State& s) const override {
    std::vector<Move> out;
    if (outcome(s).over) return out;
    const int from = place_of(PlaceRole::Supply, s.turn);
    if (s.places[from].empty()) return out;
    for (int gx = 1; gx <= columns_; ++gx)
      for (int gy = 1; gy <= rows_; ++gy) {
        const int c = (gy - 1) * columns_ + (gx - 1);
        if (!s.places[c].empty()) continue;
        out.push_back({s.places[from].back(), from, c});  // the lowest empty square
        break;
      }
    std::sort(out.begin(), out.end());
    return out;
  }
  bool has_goal() const override { return false; }
  bool is_goal(const State&) const override { return false; }
  int players() const override { return 2; }
  std::vector<std::string> player_names() const override { return {"red", "yellow"}; }
  Outcome outcome(const State& s) const override {
    return line_outcome(pieces_, s, lines_, columns_ * rows_);
  }

 private:
  int columns_, rows_;
  std::vector<std::vector<int>> lines_;
};

}  // namespace

std::unique_ptr<Game> make_connect_four(const GameOptions& o) {
  return std::make_unique<ConnectFour>(*o.columns, *o.rows);  // in the table's ranges
}

}  // namespace onlooker::games::detail
