// vision_truth_check TRUTH.json STATES.json: compares what `vision extract` found
// (states.json) with what `games render` recorded (truth.json) — the pieces, the places,
// every game state and every move, and each piece's colour and its size and height order
// among the pieces — and exits 0 only when they are equal.
//
// vision_truth_check --visibility TRUTH.json prints the pixels of the least visible piece (pixels
// the sensor returns a depth for, after its dropouts: the points a reader of the frames gets)
// (per piece the median over the frames of game states, then the least of those): the test
// of a configuration vision refused as too small to see.
//
// The two sides name things differently: the recorder labels places l1.. or x1y1.. and
// numbers them along its own axes; vision numbers its places along the axes it discovered,
// which may point the other way (or be swapped on a square board). The checker tries each
// symmetry of the place grid, maps vision's pieces to the recorder's through the first
// state (same place, same height in the stack), and then requires every later state and
// move to agree under that one mapping: an identity switch shows up as a mismatch.
//
// Two-player recordings: the recorder's supply and put-aside places and vision's off-board
// places are one cell each, keyed by role and side (left or right of the board as the camera
// sees it; their pieces side by side, compared as sets). Pieces waiting in a supply are
// mapped through the first move that takes each; the players by the side they sit on. Then
// every piece's owner, every state's turn and every move's player must agree too.
// A puzzle's extraction must not see two players.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "onlooker/obs/states.hpp"
#include "onlooker/obs/truth.hpp"

namespace {

using Cell = std::pair<int, int>;                        // grid (x, y); y = 0 in 1-D
                                                         // off-board: (off_cell(...), -1)
// The cell of an off-board place: supply or aside, on the left (0) or right (1) side.
int off_cell(bool supply, int side) { return -1 - (supply ? 0 : 2) - side; }
bool off_board(const Cell& c) { return c.first < 0; }
using Layout = std::map<Cell, std::vector<std::string>>;  // place -> stack bottom to top

struct Side {
  int dims = 1;
  std::vector<int> xs, ys;             // the place numbers along each axis, sorted
  std::vector<std::string> pieces;
  struct Attributes {
    std::string colour, shape;         // shape: truth only (vision does not name shapes)
    double size_mm = 0, height_mm = 0;
  };
  std::map<std::string, Attributes> attributes;
  std::vector<Layout> states;
  struct Move { std::string piece; Cell from, to; std::string player; };
  std::vector<Move> moves;
  bool two_player = false;
  std::map<std::string, std::string> owner;  // piece -> player (sides: "left", "right")
  std::vector<std::string> turns;            // per state
};

Side read_truth(const onlooker::obs::Truth& t) {
  Side s;
  std::map<std::string, Cell> cell_of;
  std::set<int> xs, ys;
  // Two players: each player's side, from where their supply or put-aside place lies.
  std::map<std::string, std::string> side_of;
  for (const auto& p : t.places)
    if (p.role && *p.role != "board" && p.owner) side_of[*p.owner] = p.x < 0 ? "left" : "right";
  auto side = [&](const std::optional<std::string>& player) {
    return player && side_of.count(*player) ? side_of.at(*player) : std::string("?");
  };
  for (const auto& p : t.places) {
    if (p.role && *p.role != "board") {
      s.two_player = true;
      cell_of[p.label] = {off_cell(*p.role == "supply", p.x < 0 ? 0 : 1), -1};
      continue;
    }
    const Cell c{static_cast<int>(p.grid.at(0)), p.grid.size() > 1 ? static_cast<int>(p.grid[1]) : 0};
    if (p.grid.size() > 1) s.dims = 2;
    cell_of[p.label] = c;
    xs.insert(c.first);
    ys.insert(c.second);
  }
  if (s.two_player) {
    for (const auto& p : t.pieces)
      if (p.owner) s.owner[p.label] = side(p.owner);
    for (const auto& st : t.states) s.turns.push_back(side(st.turn));
  }
  s.xs.assign(xs.begin(), xs.end());
  if (s.dims == 2) s.ys.assign(ys.begin(), ys.end());
  for (const auto& p : t.pieces)
    if (p.movable) {
      s.pieces.push_back(p.label);
      s.attributes[p.label] = {p.colour, p.shape, static_cast<double>(p.size), 1000 * p.height};
    }
  for (const auto& st : t.states) {
    Layout l;
    for (size_t i = 0; i < st.places.size(); ++i) {
      const Cell c = cell_of.at(t.places.at(i).label);
      for (const auto& nm : st.places[i]) l[c].push_back(nm);
    }
    s.states.push_back(l);
  }
  for (const auto& m : t.moves) s.moves.push_back({m.piece, cell_of.at(m.from), cell_of.at(m.to), side(m.player)});
  return s;
}

Side read_vision(const onlooker::obs::States& j) {
  Side s;
  s.dims = static_cast<int>(j.board.dimensions);
  for (const auto& p : j.board.x_places) s.xs.push_back(static_cast<int>(p.number));
  if (s.dims == 2)
    for (const auto& p : j.board.y_places) s.ys.push_back(static_cast<int>(p.number));
  std::sort(s.xs.begin(), s.xs.end());
  std::sort(s.ys.begin(), s.ys.end());
  // Vision's off-board places by name: role and side.
  std::map<std::string, Cell> off;
  for (const auto& o : j.board.off_board) off[o.name] = {off_cell(o.role == "supply", o.player == "left" ? 0 : 1), -1};
  auto cell = [&](const std::string& place, int64_t x, int64_t y) {
    return place.empty() ? Cell{static_cast<int>(x), static_cast<int>(y)} : off.at(place);
  };
  s.two_player = !j.players.empty();
  for (const auto& p : j.pieces) {
    if (!p.owner.empty()) s.owner[p.name] = p.owner;
    s.pieces.push_back(p.name);
    s.attributes[p.name] = {p.colour, "", static_cast<double>(p.size_mm), static_cast<double>(p.height_mm)};
  }
  for (const auto& st : j.states) {
    Layout l;
    for (const auto& c : st.representation)
      for (const auto& nm : c.stack) l[cell(c.place, c.x, c.y)].push_back(nm);
    s.states.push_back(l);
    if (s.two_player) s.turns.push_back(st.turn);
  }
  for (const auto& m : j.moves)
    s.moves.push_back({m.piece, cell(m.from_place, m.from_x, m.from_y), cell(m.to_place, m.to_x, m.to_y), m.player});
  return s;
}

std::string cell_text(const Cell& c, int dims) {
  return dims == 2 ? "(" + std::to_string(c.first) + "," + std::to_string(c.second) + ")"
                   : std::to_string(c.first);
}

std::string layout_text(const Layout& l, int dims) {
  std::string out;
  for (const auto& [c, stack] : l) {
    if (stack.empty()) continue;
    if (!out.empty()) out += " ";
    out += cell_text(c, dims) + ":";
    for (const auto& p : stack) out += p;
  }
  return out.empty() ? "(empty)" : out;
}

// One way to read vision's grid in the recorder's numbers.
struct Symmetry {
  bool flip_x = false, flip_y = false, transpose = false;
  std::string text() const {
    std::string t = transpose ? "transposed" : "";
    if (flip_x) t += std::string(t.empty() ? "" : ", ") + "x reversed";
    if (flip_y) t += std::string(t.empty() ? "" : ", ") + "y reversed";
    return t.empty() ? "as found" : t;
  }
};

// Maps a vision cell to a truth cell by rank along each axis (place numbers may skip).
bool map_cell(const Cell& v, const Side& vis, const Side& tru, const Symmetry& sym, Cell& out) {
  auto rank = [](const std::vector<int>& axis, int value) -> int {
    const auto it = std::find(axis.begin(), axis.end(), value);
    return it == axis.end() ? -1 : static_cast<int>(it - axis.begin());
  };
  if (off_board(v)) {
    out = v;
    return true;
  }
  int rx = rank(vis.xs, v.first), ry = vis.dims == 2 ? rank(vis.ys, v.second) : 0;
  if (rx < 0 || ry < 0) return false;
  if (sym.flip_x) rx = static_cast<int>(vis.xs.size()) - 1 - rx;
  if (sym.flip_y && vis.dims == 2) ry = static_cast<int>(vis.ys.size()) - 1 - ry;
  if (sym.transpose) std::swap(rx, ry);
  if (rx >= static_cast<int>(tru.xs.size())) return false;
  if (tru.dims == 2 && ry >= static_cast<int>(tru.ys.size())) return false;
  out = {tru.xs[rx], tru.dims == 2 ? tru.ys[ry] : 0};
  return true;
}

struct Result {
  Symmetry sym;
  std::map<std::string, std::string> piece_map;  // vision name -> truth label
  int states_equal = 0, moves_equal = 0;
  std::vector<std::string> problems;
};

Result compare(const Side& vis, const Side& tru, const Symmetry& sym) {
  Result r;
  r.sym = sym;
  auto translate = [&](const Layout& l, Layout& out) {
    out.clear();
    for (const auto& [c, stack] : l) {
      Cell t;
      if (!map_cell(c, vis, tru, sym, t)) return false;
      for (const auto& p : stack) {
        const auto it = r.piece_map.find(p);
        out[t].push_back(it == r.piece_map.end() ? "?" + p : it->second);
      }
      if (off_board(t)) std::sort(out[t].begin(), out[t].end());  // side by side: a set
    }
    return true;
  };
  // Pieces from the first state: same place, same height.
  if (vis.states.empty() || tru.states.empty()) {
    r.problems.push_back("no states to compare");
    return r;
  }
  for (const auto& [c, stack] : vis.states[0]) {
    Cell t;
    if (!map_cell(c, vis, tru, sym, t)) {
      r.problems.push_back("place " + cell_text(c, vis.dims) + " has no counterpart");
      return r;
    }
    const auto it = tru.states[0].find(t);
    if (off_board(c)) continue;  // side by side: no order to map them by
    for (size_t k = 0; k < stack.size(); ++k)
      if (it != tru.states[0].end() && k < it->second.size()) r.piece_map[stack[k]] = it->second[k];
  }
  // Pieces waiting off the board: through the first move that takes each, then (never
  // taken) in name order within their place.
  std::set<std::string> taken;
  for (const auto& [v, t] : r.piece_map) taken.insert(t);
  for (size_t i = 0; i < std::min(vis.moves.size(), tru.moves.size()); ++i)
    if (off_board(vis.moves[i].from) && !r.piece_map.count(vis.moves[i].piece) && !taken.count(tru.moves[i].piece)) {
      r.piece_map[vis.moves[i].piece] = tru.moves[i].piece;
      taken.insert(tru.moves[i].piece);
    }
  for (const auto& [c, stack] : vis.states[0]) {
    const auto it = tru.states[0].find(c);
    if (!off_board(c) || it == tru.states[0].end()) continue;
    std::vector<std::string> left;
    for (const auto& t : it->second)
      if (!taken.count(t)) left.push_back(t);
    std::sort(left.begin(), left.end());
    size_t k = 0;
    for (const auto& v : stack)
      if (!r.piece_map.count(v) && k < left.size()) r.piece_map[v] = left[k++], taken.insert(left[k - 1]);
  }
  std::set<std::string> images;
  for (const auto& [v, t] : r.piece_map) images.insert(t);
  if (images.size() != r.piece_map.size()) r.problems.push_back("two pieces map to one");
  const size_t n = std::min(vis.states.size(), tru.states.size());
  for (size_t i = 0; i < n; ++i) {
    Layout mapped;
    Layout truth = tru.states[i];
    for (auto it = truth.begin(); it != truth.end();) it = it->second.empty() ? truth.erase(it) : std::next(it);
    if (translate(vis.states[i], mapped)) {
      for (auto it = mapped.begin(); it != mapped.end();) it = it->second.empty() ? mapped.erase(it) : std::next(it);
      for (auto& [c, stack] : truth)
        if (off_board(c)) std::sort(stack.begin(), stack.end());
      if (mapped == truth) {
        ++r.states_equal;
        continue;
      }
    }
    if (r.problems.size() < 8)
      r.problems.push_back("state " + std::to_string(i) + ": found " + layout_text(mapped, tru.dims) +
                           ", truth " + layout_text(truth, tru.dims));
  }
  const size_t m = std::min(vis.moves.size(), tru.moves.size());
  for (size_t i = 0; i < m; ++i) {
    const auto& a = vis.moves[i];
    const auto& b = tru.moves[i];
    Cell f, t;
    const auto it = r.piece_map.find(a.piece);
    if (it != r.piece_map.end() && it->second == b.piece && map_cell(a.from, vis, tru, sym, f) &&
        map_cell(a.to, vis, tru, sym, t) && f == b.from && t == b.to)
      ++r.moves_equal;
    else if (r.problems.size() < 12)
      r.problems.push_back("move " + std::to_string(i) + ": found " + a.piece + " " +
                           cell_text(a.from, vis.dims) + "->" + cell_text(a.to, vis.dims) + ", truth " + b.piece +
                           " " + cell_text(b.from, tru.dims) + "->" + cell_text(b.to, tru.dims));
  }
  return r;
}

// Vision's colour names are the recorder's palette names but for violet (a purple hue).
std::string colour_name(const std::string& truth_colour) {
  return truth_colour == "violet" ? "purple" : truth_colour;
}

// Colours, and the size and height order, of the pieces under the piece mapping. The
// learner sees sizes and heights only through greatersize/2 and greaterheight/2, so what
// must agree is their order: for every two pieces, truth larger means vision larger and
// truth equal means vision equal (vision merges values within its attribute resolution).
// Sizes are compared between pieces of one shape only: vision's size (the mean of the
// footprint's sides and the height) and the recorder's (the largest horizontal extent)
// order a sphere and a box differently. Heights are compared between every two pieces.
// Each of the three is its own check, so that a configuration's report names which failed.
struct AttributeProblems {
  std::vector<std::string> colour, size, height;
};

AttributeProblems compare_attributes(const Side& vis, const Side& tru,
                                     const std::map<std::string, std::string>& piece_map) {
  AttributeProblems problems;
  std::vector<std::pair<const Side::Attributes*, const Side::Attributes*>> pairs;  // (vision, truth)
  std::vector<std::string> names;
  for (const auto& [v, t] : piece_map) {
    const auto iv = vis.attributes.find(v);
    const auto it = tru.attributes.find(t);
    if (iv == vis.attributes.end() || it == tru.attributes.end()) continue;
    pairs.push_back({&iv->second, &it->second});
    names.push_back(v + "=" + t);
    if (iv->second.colour != colour_name(it->second.colour))
      problems.colour.push_back("colour of " + v + "=" + t + ": found " + iv->second.colour + ", truth " +
                                it->second.colour);
  }
  auto sign = [](double d) { return d > 0 ? 1 : (d < 0 ? -1 : 0); };
  auto order_text = [](int s) { return s > 0 ? ">" : (s < 0 ? "<" : "="); };
  // Records a disagreement of one order between pieces i and j (found values in mm).
  auto order = [&](std::vector<std::string>& out, const char* what, size_t i, size_t j, double vi, double vj,
                   double ti, double tj) {
    const int t = sign(ti - tj), v = sign(vi - vj);
    if (t == v) return;
    out.push_back(std::string(what) + " " + names[i] + " " + order_text(v) + " " + names[j] + " (found " +
                  std::to_string(static_cast<int>(vi)) + " and " + std::to_string(static_cast<int>(vj)) +
                  " mm), truth " + order_text(t));
  };
  for (size_t i = 0; i < pairs.size(); ++i)
    for (size_t j = i + 1; j < pairs.size(); ++j) {
      const auto &a = pairs[i], &b = pairs[j];
      order(problems.height, "height", i, j, a.first->height_mm, b.first->height_mm, a.second->height_mm,
            b.second->height_mm);
      if (a.second->shape == b.second->shape)
        order(problems.size, "size", i, j, a.first->size_mm, b.first->size_mm, a.second->size_mm,
              b.second->size_mm);
    }
  return problems;
}

// The least visible piece's pixels: per piece the median over the frames of game states.
int least_visible_pixels(const onlooker::obs::Truth& t) {
  std::map<std::string, std::vector<uint64_t>> seen;
  for (const auto& f : t.frames)
    if (f.state && f.visible_pixels)
      for (const auto& [label, pixels] : *f.visible_pixels) seen[label].push_back(pixels);
  int least = -1;
  for (const auto& p : t.pieces) {
    auto& v = seen[p.label];
    if (!p.movable || v.empty()) continue;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    const int median = static_cast<int>(v[v.size() / 2]);
    least = least < 0 ? median : std::min(least, median);
  }
  return least;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--visibility") {
    try {
      std::cout << least_visible_pixels(onlooker::obs::read_truth(argv[2])) << "\n";
      return 0;
    } catch (const std::exception& e) {
      std::cerr << "vision_truth_check: error: " << e.what() << "\n";
      return 2;
    }
  }
  if (argc != 3) {
    std::cerr << "usage: vision_truth_check TRUTH.json STATES.json\n"
                 "       vision_truth_check --visibility TRUTH.json\n";
    return 2;
  }
  try {
    const Side tru = read_truth(onlooker::obs::read_truth(argv[1]));
    const Side vis = read_vision(onlooker::obs::read_states(argv[2]));
    std::ostringstream report;
    bool ok = true;
    auto need = [&](bool cond, const std::string& what) {
      if (!cond) ok = false;
      report << (cond ? "  ok    " : "  FAIL  ") << what << "\n";
    };
    auto places_text = [](const Side& s) {
      return std::to_string(s.xs.size()) + (s.dims == 2 ? " x " + std::to_string(s.ys.size()) : "");
    };
    need(vis.pieces.size() == tru.pieces.size(), "pieces: found " + std::to_string(vis.pieces.size()) +
                                                     ", truth " + std::to_string(tru.pieces.size()));
    const bool places_ok = vis.dims == tru.dims &&
                           ((vis.xs.size() == tru.xs.size() && vis.ys.size() == tru.ys.size()) ||
                            (vis.dims == 2 && vis.xs.size() == tru.ys.size() && vis.ys.size() == tru.xs.size()));
    need(places_ok, "places: found " + std::to_string(vis.dims) + "-D " + places_text(vis) + ", truth " +
                        std::to_string(tru.dims) + "-D " + places_text(tru));
    need(vis.states.size() == tru.states.size(), "states: found " + std::to_string(vis.states.size()) +
                                                     ", truth " + std::to_string(tru.states.size()));
    need(vis.moves.size() == tru.moves.size(), "moves: found " + std::to_string(vis.moves.size()) +
                                                   ", truth " + std::to_string(tru.moves.size()));
    Result best;
    best.states_equal = -1;
    if (places_ok) {
      for (int t = 0; t < (vis.dims == 2 ? 2 : 1); ++t)
        for (int fy = 0; fy < (vis.dims == 2 ? 2 : 1); ++fy)
          for (int fx = 0; fx < 2; ++fx) {
            Symmetry sym{fx == 1, fy == 1, t == 1};
            if (sym.transpose && vis.xs.size() != tru.ys.size()) continue;
            if (!sym.transpose && vis.xs.size() != tru.xs.size()) continue;
            Result r = compare(vis, tru, sym);
            if (r.states_equal + r.moves_equal > best.states_equal + best.moves_equal) best = r;
          }
      need(best.states_equal == static_cast<int>(tru.states.size()),
           "states equal to the truth's (pieces mapped through the first state, grid " + best.sym.text() +
               "): " + std::to_string(std::max(0, best.states_equal)) + " of " + std::to_string(tru.states.size()));
      need(best.moves_equal == static_cast<int>(tru.moves.size()),
           "moves equal to the truth's: " + std::to_string(best.moves_equal) + " of " +
               std::to_string(tru.moves.size()));
      for (const auto& p : best.problems) report << "        " << p << "\n";
      const auto attributes = compare_attributes(vis, tru, best.piece_map);
      auto attribute = [&](const std::vector<std::string>& problems, const std::string& what) {
        need(problems.empty(), what + " equal to the truth's" +
                                   (problems.empty() ? "" : ": " + std::to_string(problems.size()) + " differences"));
        constexpr size_t kShown = 6;  // differences listed per check
        for (size_t i = 0; i < problems.size() && i < kShown; ++i) report << "        " << problems[i] << "\n";
        if (problems.size() > kShown) report << "        ... and " << problems.size() - kShown << " more\n";
      };
      if (tru.two_player) {
        // Whose pieces, whose turn, who moved (players by side).
        std::vector<std::string> owners, turns, players;
        for (const auto& [v, t] : best.piece_map) {
          const auto iv = vis.owner.find(v);
          const std::string found = iv == vis.owner.end() ? "none" : iv->second;
          if (found != tru.owner.at(t)) owners.push_back(v + "=" + t + ": found " + found + ", truth " + tru.owner.at(t));
        }
        for (size_t i = 0; i < std::min(vis.turns.size(), tru.turns.size()); ++i)
          if (vis.turns[i] != tru.turns[i])
            turns.push_back("state " + std::to_string(i) + ": found " + vis.turns[i] + ", truth " + tru.turns[i]);
        for (size_t i = 0; i < std::min(vis.moves.size(), tru.moves.size()); ++i)
          if (vis.moves[i].player != tru.moves[i].player)
            players.push_back("move " + std::to_string(i) + ": found " + vis.moves[i].player + ", truth " +
                              tru.moves[i].player);
        need(vis.two_player, "two players seen (arms from both sides of the table)");
        attribute(owners, "owners");
        attribute(turns, "turns");
        attribute(players, "movers");
      } else {
        need(!vis.two_player, "one player seen (a puzzle: the arm from one side of the table)");
      }
      attribute(attributes.colour, "colours");
      attribute(attributes.size, "size order (within a shape)");
      attribute(attributes.height, "height order");
    }
    std::cout << (ok ? "TRUTH OK" : "TRUTH MISMATCH") << "\n" << report.str();
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "vision_truth_check: error: " << e.what() << "\n";
    return 2;
  }
}
