// Seeded random two-player games as a learning problem (traces.hpp).
#include "onlooker/games/traces.hpp"

#include <map>
#include <set>

#include "onlooker/games/two_player.hpp"
#include "onlooker/logic/clause_set.hpp"

namespace onlooker::games {

namespace lg = onlooker::logic;

std::string theory_place_term(const Game& g, int place) {
  const Place& p = g.places().at(place);
  if (p.role != PlaceRole::Board) return p.label;
  const int gx = p.gx ? p.gx : place + 1;
  return p.gy ? "pos(" + std::to_string(p.gy) + "," + std::to_string(gx) + ")" : std::to_string(gx);
}

std::string home_row_facts(const Game& g) {
  if (g.players() != 2) return "";
  std::string out;
  const State s0 = g.start();
  for (int pl = 0; pl < 2; ++pl) {
    std::set<int> rows;
    for (size_t p = 0; p < s0.places.size(); ++p)
      if (g.places()[p].role == PlaceRole::Board)
        for (int piece : s0.places[p])
          if (g.pieces()[piece].owner == pl) rows.insert(g.places()[p].gy);
    if (rows.size() == 1 && *rows.begin() > 0)
      out += "home_row(" + g.player_names().at(pl) + "," + std::to_string(*rows.begin()) + ").\n";
  }
  return out;
}

Traces two_player_traces(const Game& g, const TraceOptions& o) {
  if (g.players() != 2) throw GameError(g.name() + " is not a two-player game");
  if (o.games < 1)
    throw GameError("--games must be at least 1 (got " + std::to_string(o.games) + ")");
  const auto names = g.player_names();
  const TurnRules rules = model_rules(g);
  Traces t;
  std::map<State, std::string> ids;  // a configuration seen again keeps its id
  std::string states_text, turns_text, at_text;
  std::set<std::string> legal, ends;
  std::string legal_text, ends_text;
  auto id_of = [&](const State& s) {
    auto [it, fresh] = ids.emplace(s, "s" + std::to_string(ids.size() + 1));
    if (fresh) {
      states_text += "state(" + it->second + ").\n";
      turns_text += "turn(" + it->second + "," + names.at(s.turn) + ").\n";
      for (size_t p = 0; p < s.places.size(); ++p)
        for (size_t k = 0; k < s.places[p].size(); ++k)
          at_text += "at(" + it->second + "," + g.pieces()[s.places[p][k]].label + "," +
                     theory_place_term(g, static_cast<int>(p)) + "," + std::to_string(k + 1) +
                     ").\n";
    }
    return it->second;
  };
  for (int i = 0; i < o.games; ++i) {
    const Player players[2] = {random_player(rules, o.seed + 2 * static_cast<uint64_t>(i)),
                               random_player(rules, o.seed + 2 * static_cast<uint64_t>(i) + 1)};
    std::vector<Move> moves;
    const Outcome out = play_game(g, rules, players, &moves);
    State s = g.start();
    for (const Move& m : moves) {
      const std::string e = "legal(" + id_of(s) + "," + g.pieces()[m.piece].label + "," +
                            theory_place_term(g, m.from) + "," + theory_place_term(g, m.to) + ")";
      if (legal.insert(e).second) legal_text += ":- example(pos, " + e + ").\n";
      s = g.apply(s, m);
    }
    const std::string e = out.winner >= 0 ? "wins(" + id_of(s) + "," + names.at(out.winner) + ")"
                                          : "draw(" + id_of(s) + ")";
    (out.winner >= 0 ? t.wins : t.draws)++;
    if (ends.insert(e).second) ends_text += ":- example(pos, " + e + ").\n";
  }
  std::string text = "% " + g.name() + ": " + std::to_string(o.games) +
                     " seeded random games (seed " + std::to_string(o.seed) +
                     "), written by games traces\n";
  text += ":- ensure_loaded(grid).\n:- ensure_loaded(bias/two_player).\n";
  for (const Piece& p : g.pieces()) text += "piece(" + p.label + ").\n";
  for (const Piece& p : g.pieces()) text += "colour(" + p.label + "," + p.colour + ").\n";
  for (const std::string& n : names) text += "player(" + n + ").\n";
  for (const Piece& p : g.pieces())
    if (p.owner >= 0) text += "owner(" + p.label + "," + names.at(p.owner) + ").\n";
  for (const Place& pl : g.places())
    if (pl.role == PlaceRole::Supply)
      text += "supply(" + pl.label + "," + names.at(pl.owner) + ").\n";
  for (const Place& pl : g.places())
    if (pl.role == PlaceRole::Aside)
      text += "aside(" + pl.label + "," + names.at(pl.owner) + ").\n";
  text += home_row_facts(g);
  std::set<int> xs, ys;
  for (const Place& pl : g.places())
    if (pl.role == PlaceRole::Board) {
      if (pl.gx) xs.insert(pl.gx);
      if (pl.gy) ys.insert(pl.gy);
    }
  for (int x : xs) text += "x(" + std::to_string(x) + ").\n";
  for (int y : ys) text += "y(" + std::to_string(y) + ").\n";
  text += states_text + turns_text + at_text + legal_text + ends_text;
  t.states = ids.size();
  t.moves = legal.size();
  lg::Diagnostics d;
  lg::OperatorTable ops;
  const lg::ClauseSet cs = lg::clause_set_from_prolog(text, "<traces of " + g.name() + ">", ops, d);
  if (d.has_errors()) throw std::logic_error("two_player_traces wrote text it cannot read");
  t.prolog = lg::clause_set_to_prolog(cs, ops);
  t.json = lg::clause_set_to_json(cs);
  return t;
}

}  // namespace onlooker::games
