// Shared game machinery: move application, the registry of games, text forms.
#include "onlooker/games/game.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

#include "registry.hpp"

namespace onlooker::games {

const char* shape_name(Shape s) {
  switch (s) {
    case Shape::Cylinder: return "cylinder";
    case Shape::Box: return "box";
    case Shape::Sphere: return "sphere";
  }
  return "?";
}

bool Game::is_legal(const State& s, const Move& m) const {
  const auto moves = legal_moves(s);
  return std::binary_search(moves.begin(), moves.end(), m);
}

State Game::apply(const State& s, const Move& m) const {
  if (m.from < 0 || m.to < 0 || m.from >= static_cast<int>(s.places.size()) ||
      m.to >= static_cast<int>(s.places.size()) || s.places[m.from].empty() ||
      s.places[m.from].back() != m.piece)
    throw std::logic_error("Game::apply: move of a piece that is not on top of its place");
  State t = s;
  t.places[m.from].pop_back();
  auto& target = t.places[m.to];
  const int mover = pieces_[m.piece].owner;
  if (places_[m.to].role == PlaceRole::Board && !target.empty() && mover >= 0) {
    const int taken = target.back();
    if (pieces_[taken].owner >= 0 && pieces_[taken].owner != mover) {
      const int aside = place_of(PlaceRole::Aside, mover);
      if (aside < 0)
        throw std::logic_error("Game::apply: a capture in a game without a put-aside place");
      target.pop_back();
      t.places[aside].push_back(taken);
    }
  }
  target.push_back(m.piece);
  t.turn = (s.turn + 1) % players();
  return t;
}

State Game::canonical(const State& s) const {
  State t = s;
  // Per (owner, kind): the class's piece indices in increasing order, handed out in the
  // order the class's pieces stand.
  std::map<std::pair<int, std::string>, std::vector<int>> ids;
  for (size_t i = 0; i < pieces_.size(); ++i)
    if (pieces_[i].owner >= 0)
      ids[{pieces_[i].owner, pieces_[i].kind}].push_back(static_cast<int>(i));
  if (ids.empty()) return t;
  std::map<std::pair<int, std::string>, size_t> next;
  for (auto& stack : t.places)
    for (int& p : stack)
      if (pieces_[p].owner >= 0) {
        const std::pair<int, std::string> c{pieces_[p].owner, pieces_[p].kind};
        p = ids[c][next[c]++];
      }
  return t;
}

int Game::place_of(PlaceRole role, int player) const {
  for (size_t i = 0; i < places_.size(); ++i)
    if (places_[i].role == role && places_[i].owner == player) return static_cast<int>(i);
  return -1;
}

int Game::piece_index(const std::string& label) const {
  for (size_t i = 0; i < pieces_.size(); ++i)
    if (pieces_[i].label == label) return static_cast<int>(i);
  return -1;
}

const std::vector<GameSpec>& game_table() {
  using O = GameOptions;
  static const std::vector<GameSpec> table = {
      {"hanoi", {}, "Towers of Hanoi: 3 poles; never a larger disk on a smaller one",
       {{"disks", 3, 8, 4, "disks", &O::disks}}, detail::make_hanoi, {"kb/rules/hanoi.pl"}},
      {"peg", {"peg-solitaire"},
       "1D peg solitaire (frogs and toads): blue steps/jumps right, red left, into the hole",
       {{"pegs", 2, 4, 2, "pegs per colour (2 = the thesis' 2+2)", &O::pegs}}, detail::make_peg,
       {"kb/rules/peg.pl"}},
      {"coloured-hanoi", {"colored-hanoi"},
       "Hanoi variant: only a red disk may go on a larger green one; shift all to the right",
       {{"disks", 3, 7, 5, "disks", &O::disks},
        {"distractors", 0, 4, 2, "fixed pieces of other colours and shapes", &O::distractors}},
       detail::make_coloured_hanoi, {"kb/rules/coloured_hanoi.pl"}},
      {"chess", {}, "knights and bishops on an NxN board, no captures; free play (no goal)",
       {{"board", 3, 8, 5, "board side N (NxN)", &O::board},
        {"knights", 0, 4, 2, "knights (at most the board side)", &O::knights},
        {"bishops", 0, 4, 2, "bishops (at most the board side)", &O::bishops}},
       detail::make_chess, {"kb/rules/chess.pl"}},
      {"tic-tac-toe", {"tictactoe"},
       "two players (x, o) place pieces from their supplies on a 3x3 board; three in a row wins",
       {}, detail::make_tic_tac_toe, {"kb/rules/lines.pl", "kb/rules/tic_tac_toe.pl"}, 2, true},
      {"hexapawn", {},
       "two players, three pawns each on 3x3: step forward, capture diagonally; the far row or "
       "leaving the opponent no move wins",
       {}, detail::make_hexapawn, {"kb/rules/hexapawn.pl"}, 2, true},
      {"connect-four", {"connect4"},
       "two players drop pieces into the lowest empty cell of a column; four in a row wins",
       {{"columns", 4, 9, 7, "board columns", &O::columns},
        {"rows", 4, 8, 6, "board rows (a piece goes to the lowest empty row)", &O::rows}},
       detail::make_connect_four, {"kb/rules/lines.pl", "kb/rules/connect_four.pl"}, 2, true},
  };
  return table;
}

std::string GameSpec::parameters_text() const {
  std::string out;
  for (const auto& p : params)
    out += (out.empty() ? "--" : " --") + p.name + " N (" + std::to_string(p.lo) + ".." +
           std::to_string(p.hi) + ", default " + std::to_string(p.def) + ")";
  return out;
}

const GameParamSpec* GameSpec::param(const std::string& n) const {
  for (const auto& p : params)
    if (p.name == n) return &p;
  return nullptr;
}

const GameSpec* find_game(const std::string& name) {
  for (const auto& g : game_table()) {
    if (g.name == name) return &g;
    for (const auto& a : g.aliases)
      if (a == name) return &g;
  }
  return nullptr;
}

std::vector<std::string> game_param_names() {
  std::vector<std::string> out;
  for (const auto& g : game_table())
    for (const auto& p : g.params)
      if (std::find(out.begin(), out.end(), p.name) == out.end()) out.push_back(p.name);
  return out;
}

std::unique_ptr<Game> make_game(const std::string& name, const GameOptions& opts) {
  const GameSpec* spec = find_game(name);
  if (!spec) {
    std::string known;
    for (const auto& g : game_table()) known += (known.empty() ? "" : ", ") + g.name;
    throw GameError("unknown game '" + name + "' (known: " + known + ")");
  }
  // Every field of GameOptions belongs to some game's table entry; one this game does not
  // list must stay empty.
  for (const auto& g : game_table())
    for (const auto& p : g.params)
      if ((opts.*p.field).has_value() && !spec->param(p.name))
        throw GameError(spec->name + " does not take --" + p.name);
  GameOptions resolved = opts;
  for (const auto& p : spec->params) {
    auto& v = resolved.*p.field;
    if (!v) v = p.def;
    detail::check_range(spec->name, "--" + p.name, *v, p.lo, p.hi);
  }
  return spec->make(resolved);
}

std::string state_text(const Game& g, const State& s) {
  std::string out = "{";
  for (size_t p = 0; p < s.places.size(); ++p) {
    out += p ? ",{" : "{";
    for (size_t i = 0; i < s.places[p].size(); ++i) {
      if (i) out += ',';
      out += g.pieces()[s.places[p][i]].label;
    }
    out += '}';
  }
  return out + "}";
}

std::string move_text(const Game& g, const Move& m) {
  return g.pieces()[m.piece].label + ": " + g.places()[m.from].label + " -> " +
         g.places()[m.to].label;
}

std::string outcome_text(const Game& g, const Outcome& o) {
  if (!o.over) return "not over";
  if (o.winner < 0) return "draw";
  const auto names = g.player_names();
  const bool named = o.winner < static_cast<int>(names.size());
  return (named ? names[o.winner] : "player " + std::to_string(o.winner)) + " wins";
}

std::vector<std::vector<int>> grid_lines(const std::vector<Place>& places, int k) {
  std::map<std::pair<int, int>, int> at;  // (gx, gy) -> place index
  for (size_t i = 0; i < places.size(); ++i)
    if (places[i].role == PlaceRole::Board && places[i].gx >= 1 && places[i].gy >= 1)
      at[{places[i].gx, places[i].gy}] = static_cast<int>(i);
  static const int dirs[4][2] = {{1, 0}, {0, 1}, {1, 1}, {1, -1}};
  std::vector<std::vector<int>> out;
  for (const auto& [xy, first] : at)
    for (const auto& d : dirs) {
      std::vector<int> line{first};
      for (int i = 1; i < k; ++i) {
        const auto it = at.find({xy.first + i * d[0], xy.second + i * d[1]});
        if (it == at.end()) break;
        line.push_back(it->second);
      }
      if (static_cast<int>(line.size()) == k) out.push_back(std::move(line));
    }
  return out;
}

namespace detail {

NamedColour palette(const std::string& name) {
  static const NamedColour colours[] = {
      {"red", {215, 30, 35}},     {"green", {30, 165, 60}},   {"blue", {35, 70, 215}},
      {"yellow", {235, 205, 30}}, {"orange", {240, 125, 20}}, {"violet", {135, 55, 195}},
      {"cyan", {30, 195, 205}},   {"magenta", {215, 40, 165}}, {"white", {235, 235, 235}},
  };
  for (const auto& c : colours)
    if (name == c.name) return c;
  throw std::logic_error("palette: no colour " + name);
}

std::string piece_label(int i) {
  std::string s(1, static_cast<char>('a' + i % 26));
  if (i >= 26) s += std::to_string(i / 26);
  return s;
}

void add_sides(const Side (&sides)[2], bool supply, bool aside, double half_width,
               std::vector<Piece>& pieces, std::vector<Place>& places) {
  for (int player = 0; player < 2; ++player) {
    const Side& side = sides[player];
    const auto c = palette(side.colour);
    for (int i = 0; i < side.count; ++i) {
      Piece p;
      p.label = piece_label(static_cast<int>(pieces.size()));
      p.kind = side.kind;
      p.colour = c.name;
      p.rgb = c.rgb;
      p.shape = side.shape;
      p.radius = 0.016;
      p.half_x = p.half_y = 0.015;
      p.height = 0.012;
      p.size = 32;
      p.owner = player;
      pieces.push_back(p);
    }
    // Player 0's side of the table is the left one, as the camera sees it.
    const double x = (player == 0 ? -1 : 1) * (half_width + 0.06);
    const std::string initial(1, side.name[0]);
    if (supply) {
      Place s{"s" + initial, x, 0.05, 0, 0, PlaceRole::Supply, player};
      places.push_back(s);
    }
    if (aside) places.push_back({"a" + initial, x, -0.05, 0, 0, PlaceRole::Aside, player});
  }
}

State supplies_full(const Game& g) {
  State s;
  s.places.assign(g.places().size(), {});
  for (int i = 0; i < static_cast<int>(g.pieces().size()); ++i)
    s.places[g.place_of(PlaceRole::Supply, g.pieces()[i].owner)].push_back(i);
  return s;
}

Outcome line_outcome(const std::vector<Piece>& pieces, const State& s,
                     const std::vector<std::vector<int>>& lines, int board_places) {
  for (const auto& line : lines) {
    int owner = -2;  // -2: no piece seen yet
    for (int c : line) {
      const int o = s.places[c].empty() ? -1 : pieces[s.places[c].back()].owner;
      owner = (owner == -2 || owner == o) ? o : -1;
      if (owner == -1) break;
    }
    if (owner >= 0) return Outcome::win(owner);
  }
  for (int c = 0; c < board_places; ++c)
    if (s.places[c].empty()) return Outcome::ongoing();
  return Outcome::draw();
}

void check_range(const std::string& game, const std::string& option, int v, int lo, int hi) {
  if (v < lo || v > hi)
    throw GameError(game + ": " + option + " must be between " + std::to_string(lo) + " and " +
                    std::to_string(hi) + " (got " + std::to_string(v) + ")");
}

}  // namespace detail
}  // namespace onlooker::games
