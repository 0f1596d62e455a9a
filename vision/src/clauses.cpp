// Clause generation (thesis §3.3) into a logic::ClauseSet: background facts piece/1, x/1
// (y/1), colour/2, size/2, height/2 and their comparators greatersize/2, greaterheight/2;
// positive examples on/2, move/3 and fromto/5 (thesis order, as kb/ uses); modes that fit
// them, with kb/'s types (piece, loc; row, col on 2-D boards; stack, colour). Also its Prolog text.
#include <set>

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
  NodeId var_again(NodeId v) { return A.var(A.node(v).var); }
  NodeId conj(const std::vector<NodeId>& goals) {
    NodeId body = goals.back();
    for (size_t i = goals.size() - 1; i-- > 0;) body = f(",", {goals[i], body});
    return body;
  }
  // greater<feature>(A,B) :- piece(A), piece(B), feature(A,NA), feature(B,NB), NA > NB.
  NodeId comparator(const std::string& feature) {
    const NodeId a = A.new_var("A"), b = A.new_var("B"), na = A.new_var("NA"), nb = A.new_var("NB");
    const NodeId head = f("greater" + feature, {a, b});
    const NodeId body = conj({f("piece", {var_again(a)}), f("piece", {var_again(b)}),
                              f(feature, {var_again(a), na}), f(feature, {var_again(b), nb}),
                              f(">", {var_again(na), var_again(nb)})});
    return f(":-", {head, body});
  }
  NodeId mode_arg(const char* sign, const std::string& type) { return f(sign, {atom(type)}); }
};

}  // namespace

logic::ClauseSet make_clauses(const Extraction& x) {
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
  if (!x.pieces.empty()) {
    cs.background.push_back(B.comparator("size"));
    cs.background.push_back(B.comparator("height"));
  }

  // Positive examples, each once, in order of first observation.
  // 2-D squares are pos(Row, Col) as in kb/games.pl: row = y place, column = x place.
  auto place = [&](int px, int py) { return two_d ? B.f("pos", {B.num(py), B.num(px)}) : B.num(px); };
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

  // Modes: heads for the examples present, bodies for the background and kb/games.pl.
  auto mode = [&](bool head, int64_t recall, NodeId t) { cs.modes.push_back({head, recall, t, {}}); };
  auto plus = [&](const std::string& t) { return B.mode_arg("+", t); };
  auto place_mode = [&] { return two_d ? B.f("pos", {plus("row"), plus("col")}) : plus("loc"); };
  if (!on_seen.empty()) mode(true, -1, B.f("on", {plus("piece"), plus("piece")}));
  if (!x.moves.empty()) {
    mode(true, -1, B.f("move", {plus("piece"), place_mode(), place_mode()}));
    mode(true, -1, B.f("fromto", {place_mode(), plus("stack"), plus("piece"), place_mode(), plus("stack")}));
  }
  if (!x.pieces.empty()) {
    mode(false, 1, B.f("colour", {plus("piece"), B.mode_arg("#", "colour")}));
    mode(false, -1, B.f("greatersize", {plus("piece"), plus("piece")}));
    mode(false, -1, B.f("greaterheight", {plus("piece"), plus("piece")}));
  }
  if (!x.moves.empty()) {
    if (two_d) {
      mode(false, 1, B.f("xdiff", {plus("col"), plus("col"), B.mode_arg("-", "delta")}));
      mode(false, 1, B.f("ydiff", {plus("row"), plus("row"), B.mode_arg("-", "delta")}));
      mode(false, 1, B.f("xdiff", {plus("col"), plus("col"), B.mode_arg("#", "delta")}));
      mode(false, 1, B.f("ydiff", {plus("row"), plus("row"), B.mode_arg("#", "delta")}));
    } else {
      mode(false, 1, B.f("diff", {plus("loc"), plus("loc"), B.mode_arg("#", "int")}));
    }
    mode(false, 1, B.f("top", {plus("piece"), plus("stack")}));
    mode(false, 1, B.f("bottom", {plus("piece"), plus("stack")}));
  }
  return cs;
}

std::string clauses_prolog_text(const logic::ClauseSet& cs) {
  logic::OperatorTable ops;
  logic::WriteOptions q;
  q.quoted = true;
  std::string out = "% Observations written by `vision extract` (Progol conventions).\n";
  for (const auto& m : cs.modes) {
    out += m.head ? ":- modeh(" : ":- modeb(";
    out += m.recall < 0 ? std::string("*") : std::to_string(m.recall);
    out += ", " + logic::term_to_string(cs.arena, m.atom, ops, q) + ").\n";
  }
  out += "\n";
  for (NodeId c : cs.background) out += logic::term_to_string(cs.arena, c, ops, q) + ".\n";
  out += "\n";
  for (NodeId c : cs.positives) out += logic::term_to_string(cs.arena, c, ops, q) + ".\n";
  return out;
}

}  // namespace onlooker::vision
