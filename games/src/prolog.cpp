// Prolog text for games (facts, state terms) matching kb/rules/<game>.pl.
#include "onlooker/games/prolog.hpp"

namespace onlooker::games {

std::string prolog_facts(const Game& g) {
  // Grouped by predicate, so no Prolog warns about discontiguous clauses.
  std::string out;
  for (const Piece& p : g.pieces()) out += "piece(" + p.label + ").\n";
  for (const Piece& p : g.pieces()) out += "size(" + p.label + "," + std::to_string(p.size) + ").\n";
  for (const Piece& p : g.pieces()) out += "colour(" + p.label + "," + p.colour + ").\n";
  for (const Piece& p : g.pieces()) out += "shape(" + p.label + "," + shape_name(p.shape) + ").\n";
  for (const Piece& p : g.pieces()) out += "kind(" + p.label + "," + p.kind + ").\n";
  for (const Place& pl : g.places()) {
    if (pl.gy)
      out += "square(" + pl.label + "," + std::to_string(pl.gy) + "," + std::to_string(pl.gx) + ").\n";
    else
      out += "project(" + pl.label + "," + std::to_string(pl.gx) + ").\n";
  }
  return out;
}

std::string prolog_state(const Game& g, const State& s) {
  std::string out = "[";
  for (size_t p = 0; p < s.places.size(); ++p) {
    if (p) out += ',';
    out += "place(" + g.places()[p].label + ",[";
    for (size_t k = 0; k < s.places[p].size(); ++k) {
      if (k) out += ',';
      out += g.pieces()[s.places[p][k]].label;
    }
    out += "])";
  }
  return out + "]";
}

std::string rules_file(const Game& g) {
  std::string name = g.name();
  for (char& c : name)
    if (c == '-') c = '_';
  return "kb/rules/" + name + ".pl";
}

}  // namespace onlooker::games
