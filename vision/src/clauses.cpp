// Clause generation (thesis §3.3) into a logic::ClauseSet: background facts piece/1, x/1
// (y/1), colour/2, size/2, height/2, stack/1, and the states (state/1, at/4); positive
// examples on/2, move/3 and fromto/5 (thesis order, as kb/ uses) and legal/4 (each move in
// the state it was made in); and the directives that name the learning bias in kb/bias/
// for what was discovered (obs::bias_files). Vision writes facts and examples only: the
// modes, the type predicates over x/1 and y/1, and the comparators (kb/games.pl) are kb/'s.
// Also its Prolog text.
#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <tuple>

#include "onlooker/obs/bias.hpp"

#include "onlooker/logic/writer.hpp"
#include "onlooker/vision/clauses_text.hpp"
#include "onlooker/vision/extract.hpp"

namespace onlooker::vision {

namespace {

using logic::ast::Arena;
using logic::ast::NodeId;

struct Builder {
  Arena& A;
  NodeId atom(const std::string& s) { return A.atom(s); }
  NodeId num(int64_t v) { return A.integer(v); }
  NodeId f(const std::string& name, std::initializer_list<NodeId> args) { return A.compound(name, args); }
  NodeId list(const std::vector<std::string>& items) {
    std::vector<NodeId> ids;
    for (const auto& s : items) ids.push_back(atom(s));
    return A.list(ids);
  }
};

}  // namespace

std::vector<std::string> state_ids(const Extraction& x) {
  using Config = std::vector<std::pair<std::pair<int, int>, std::vector<std::string>>>;
  std::map<Config, std::string> ids;
  std::vector<std::string> out;
  for (const GameState& st : x.states) {
    Config c = st.stacks;
    std::sort(c.begin(), c.end());
    out.push_back(ids.emplace(c, "s" + std::to_string(ids.size() + 1)).first->second);
  }
  return out;
}

namespace {

// The x.states index that introduced each state id.
std::vector<size_t> first_of_ids(const std::vector<std::string>& id_of_state) {
  std::vector<size_t> first;
  for (size_t i = 0; i < id_of_state.size(); ++i)
    if (id_of_state[i] == "s" + std::to_string(first.size() + 1)) first.push_back(i);
  return first;
}

// legal(State, Piece, From, To): each move in the state before it, once.
template <class PlaceTerm>
void add_legal_examples(logic::ClauseSet& cs, Builder& B, const Extraction& x,
                        const std::vector<std::string>& id_of_state, PlaceTerm place) {
  std::set<std::tuple<std::string, std::string, int, int, int, int>> legal_seen;
  for (const auto& m : x.moves) {
    if (m.state < 1 || static_cast<size_t>(m.state) > id_of_state.size()) continue;
    const std::string& sid = id_of_state[m.state - 1];
    if (legal_seen.insert({sid, m.piece, m.from_x, m.from_y, m.to_x, m.to_y}).second)
      cs.positives.push_back(B.f("legal", {B.atom(sid), B.atom(m.piece), place(m.from_x, m.from_y),
                                           place(m.to_x, m.to_y)}));
  }
}

// The clause set of a two-player recording, in `games traces`' vocabulary (docs/two-player.md):
// piece/1, colour/2, player/1 (turn order), owner/2, supply/2, aside/2, home_row/2, x/1, y/1,
// state/1, turn/2, at/4 (off-board places by name, their pieces side by side: level 1) and
// positive examples legal/4, under the directives that load kb/grid.pl and its bias.
logic::ClauseSet two_player_clauses(const Extraction& x) {
  logic::ClauseSet cs;
  Builder B{cs.arena};
  const bool two_d = x.board.dimensions == 2;
  cs.directives.push_back(B.f("ensure_loaded", {B.atom(obs::kGridBackground)}));
  cs.directives.push_back(
      B.f("ensure_loaded", {B.f("/", {B.atom(obs::kBiasFolder), B.atom(obs::kTwoPlayerBias)})}));
  auto player = [&](int side) { return B.atom(kSideNames[side]); };
  auto place = [&](int px, int py) {
    if (px < 0) return B.atom(kOffBoardNames[-px - 1]);
    return two_d ? B.f("pos", {B.num(py), B.num(px)}) : B.num(px);
  };
  for (const auto& p : x.pieces) cs.background.push_back(B.f("piece", {B.atom(p.name)}));
  for (const auto& p : x.pieces) cs.background.push_back(B.f("colour", {B.atom(p.name), B.atom(p.colour)}));
  for (int side : x.players) cs.background.push_back(B.f("player", {player(side)}));
  for (const auto& p : x.pieces)
    if (p.owner >= 0) cs.background.push_back(B.f("owner", {B.atom(p.name), player(p.owner)}));
  // The off-board places seen holding a piece, supplies first.
  std::set<int> off;
  for (const GameState& st : x.states)
    for (int px : st.px)
      if (px < 0) off.insert(-px - 1);
  for (int k : off)
    cs.background.push_back(B.f(off_board_supply(k) ? "supply" : "aside",
                                {B.atom(kOffBoardNames[k]), player(off_board_side(k))}));
  // home_row(P, R): the one board row all of P's pieces on the board start on.
  if (two_d && !x.states.empty())
    for (int side : x.players) {
      std::set<int> rows;
      for (size_t i = 0; i < x.pieces.size(); ++i)
        if (x.pieces[i].owner == side && x.states.front().px[i] > 0) rows.insert(x.states.front().py[i]);
      if (rows.size() == 1) cs.background.push_back(B.f("home_row", {player(side), B.num(*rows.begin())}));
    }
  int max_x = 0, max_y = 0;
  for (int v : x.board.x_numbers) max_x = std::max(max_x, v);
  for (int v : x.board.y_numbers) max_y = std::max(max_y, v);
  for (int i = 1; i <= max_x; ++i) cs.background.push_back(B.f("x", {B.num(i)}));
  if (two_d)
    for (int i = 1; i <= max_y; ++i) cs.background.push_back(B.f("y", {B.num(i)}));
  const std::vector<std::string> id_of_state = state_ids(x);
  const std::vector<size_t> first_of_id = first_of_ids(id_of_state);
  for (size_t i : first_of_id) cs.background.push_back(B.f("state", {B.atom(id_of_state[i])}));
  for (size_t i : first_of_id)
    if (x.states[i].turn >= 0)
      cs.background.push_back(B.f("turn", {B.atom(id_of_state[i]), player(x.states[i].turn)}));
  for (size_t i : first_of_id)
    for (const auto& [xy, names] : x.states[i].stacks)
      for (size_t level = 0; level < names.size(); ++level)
        cs.background.push_back(B.f("at", {B.atom(id_of_state[i]), B.atom(names[level]), place(xy.first, xy.second),
                                           B.num(xy.first < 0 ? 1 : static_cast<int64_t>(level) + 1)}));
  add_legal_examples(cs, B, x, id_of_state, place);
  return cs;
}

}  // namespace

logic::ClauseSet make_clauses(const Extraction& x) {
  if (x.board.sides.two_player) return two_player_clauses(x);
  logic::ClauseSet cs;
  Builder B{cs.arena};
  const bool two_d = x.board.dimensions == 2;
  for (const auto& p : x.pieces) cs.background.push_back(B.f("piece", {B.atom(p.name)}));
  auto numbers = [](const std::vector<int>& used) {
    int hi = 0;
    for (int v : used) hi = std::max(hi, v);
    return hi;
  };
  if (!x.pieces.empty()) {
    for (int i = 1; i <= numbers(x.board.x_numbers); ++i) cs.background.push_back(B.f("x", {B.num(i)}));
    if (two_d)
      for (int i = 1; i <= numbers(x.board.y_numbers); ++i) cs.background.push_back(B.f("y", {B.num(i)}));
  }
  for (const auto& p : x.pieces) cs.background.push_back(B.f("colour", {B.atom(p.name), B.atom(p.colour)}));
  for (const auto& p : x.pieces) cs.background.push_back(B.f("size", {B.atom(p.name), B.num(p.size_mm)}));
  for (const auto& p : x.pieces) cs.background.push_back(B.f("height", {B.atom(p.name), B.num(p.height_mm)}));
  // stack/1, the type of fromto/5's stack places: each stack a move started from or made,
  // bottom to top, once, in order of first observation.
  std::set<std::vector<std::string>> stacks_seen;
  for (const auto& m : x.moves)
    for (const auto* st : {&m.from_before, &m.to_after})
      if (stacks_seen.insert(*st).second) cs.background.push_back(B.f("stack", {B.list(*st)}));

  // 2-D squares are pos(Row, Col) as in kb/games.pl: row = y place, column = x place.
  auto place = [&](int px, int py) { return two_d ? B.f("pos", {B.num(py), B.num(px)}) : B.num(px); };

  // The states: one id per distinct configuration (s1, s2, ... in order of first
  // observation; a configuration seen again keeps its id), state/1 and, per piece,
  // at(State, Piece, Place, Level) with level 1 at the bottom of its stack.
  const std::vector<std::string> id_of_state = state_ids(x);
  const std::vector<size_t> first_of_id = first_of_ids(id_of_state);
  for (size_t i : first_of_id) cs.background.push_back(B.f("state", {B.atom(id_of_state[i])}));
  for (size_t i : first_of_id)
    for (const auto& [xy, names] : x.states[i].stacks)
      for (size_t level = 0; level < names.size(); ++level)
        cs.background.push_back(B.f("at", {B.atom(id_of_state[i]), B.atom(names[level]),
                                           place(xy.first, xy.second), B.num(static_cast<int64_t>(level) + 1)}));

  // Positive examples, each once, in order of first observation.
  std::set<std::pair<std::string, std::string>> on_seen;
  for (const auto& st : x.states)
    for (const auto& e : st.graph.edges)
      if (e.on && e.b != "board" && on_seen.insert({e.a, e.b}).second)
        cs.positives.push_back(B.f("on", {B.atom(e.a), B.atom(e.b)}));
  std::set<std::tuple<std::string, int, int, int, int>> move_seen;
  for (const auto& m : x.moves)
    if (move_seen.insert({m.piece, m.from_x, m.from_y, m.to_x, m.to_y}).second)
      cs.positives.push_back(B.f("move", {B.atom(m.piece), place(m.from_x, m.from_y), place(m.to_x, m.to_y)}));
  std::set<std::string> fromto_seen;
  for (const auto& m : x.moves) {
    std::string key = m.piece + "|" + std::to_string(m.from_x) + "," + std::to_string(m.from_y) + "|" +
                      std::to_string(m.to_x) + "," + std::to_string(m.to_y) + "|";
    for (const auto& s : m.from_before) key += s + ",";
    key += "|";
    for (const auto& s : m.to_after) key += s + ",";
    if (!fromto_seen.insert(key).second) continue;
    // fromto(From, StackBefore, Piece, To, StackAfter), the order of thesis §3.3.2 and kb/.
    cs.positives.push_back(B.f("fromto", {place(m.from_x, m.from_y), B.list(m.from_before), B.atom(m.piece),
                                          place(m.to_x, m.to_y), B.list(m.to_after)}));
  }

  // legal(State, Piece, From, To): the move in the state before it.
  add_legal_examples(cs, B, x, id_of_state, place);

  // The bias: `:- ensure_loaded(bias/NAME).` for each file of kb/bias/ that applies.
  obs::Discovery found;
  found.board_dimensions = two_d ? 2 : 1;
  found.stacks = !on_seen.empty();
  for (const std::string& name : obs::bias_files(found))
    cs.directives.push_back(B.f("ensure_loaded", {B.f("/", {B.atom(obs::kBiasFolder), B.atom(name)})}));
  return cs;
}

std::optional<Warning> add_goal_examples(Extraction& x, bool goal, bool drawn) {
  const std::vector<std::string> ids = state_ids(x);
  if (ids.empty()) return std::nullopt;
  logic::ClauseSet& cs = x.clauses;
  Builder B{cs.arena};
  if (x.board.sides.two_player) {
    // The recording ends where the game ended: won by the last mover, or drawn.
    if (goal && !x.moves.empty() && x.moves.back().player >= 0)
      cs.positives.push_back(drawn ? B.f("draw", {B.atom(ids.back())})
                                   : B.f("wins", {B.atom(ids.back()), B.atom(kSideNames[x.moves.back().player])}));
    return std::nullopt;
  }
  // The distinct ids in order of first observation (s1, s2, ...).
  std::vector<std::string> distinct;
  for (const std::string& id : ids)
    if (std::find(distinct.begin(), distinct.end(), id) == distinct.end()) distinct.push_back(id);
  auto examples = [&](const char* pred, const std::string& positive) {
    cs.positives.push_back(B.f(pred, {B.atom(positive)}));
    for (const std::string& id : distinct)
      if (id != positive) cs.negatives.push_back(B.f(pred, {B.atom(id)}));
  };
  examples("start", ids.front());
  std::optional<Warning> w;
  // The final state is the goal only when play ended somewhere new: a final configuration
  // seen before (the game went back, or nothing moved) says nothing about where play ends.
  const std::string& last = ids.back();
  // One state only: no move was seen (extract() warns one_state), nothing ends anywhere.
  const bool one_state = ids.size() == 1;
  const bool seen_before = std::find(ids.begin(), ids.end() - 1, last) != ids.end() - 1;
  if (goal && !one_state && !seen_before) {
    examples("goal", last);
  } else if (goal && !one_state) {
    w = Warning{};
    w->kind = "final_state_seen_before";
    w->frame = x.states.back().frame;
    w->file = x.states.back().frame_name;
    w->message = x.states.back().frame_name + ": the final state (" + last +
                 ") was seen before: no goal/1 examples written (the recording does not end where a game was "
                 "won; --no-goal says so for free play)";
    x.warnings.push_back(*w);
  }
  cs.directives.push_back(B.f("ensure_loaded", {B.f("/", {B.atom(obs::kBiasFolder), B.atom(obs::kGoalBias)})}));
  return w;
}

std::string clauses_prolog_text(const logic::ClauseSet& cs) {
  logic::OperatorTable ops;
  logic::WriteOptions q;
  q.quoted = true;
  std::string out = "% Observations written by `vision extract` (Progol conventions).\n";
  for (NodeId d : cs.directives) out += ":- " + logic::term_to_string(cs.arena, d, ops, q) + ".\n";
  for (const auto& m : cs.modes) {
    out += m.head ? ":- modeh(" : ":- modeb(";
    out += m.recall < 0 ? std::string("*") : std::to_string(m.recall);
    out += ", " + logic::term_to_string(cs.arena, m.atom, ops, q) + ").\n";
  }
  out += "\n";
  for (NodeId c : cs.background) out += logic::term_to_string(cs.arena, c, ops, q) + ".\n";
  out += "\n";
  for (NodeId c : cs.positives) out += logic::term_to_string(cs.arena, c, ops, q) + ".\n";
  // Negatives as Progol writes them: `:- Atom.` for an atom of a modeh predicate.
  if (!cs.negatives.empty()) out += "\n";
  for (NodeId c : cs.negatives) out += ":- " + logic::term_to_string(cs.arena, c, ops, q) + ".\n";
  return out;
}

}  // namespace onlooker::vision
