// theory_equal: the end-to-end suite's assertion that a learned theory is a given one.
// Usage: theory_equal LEARNED.pl EXPECTED.pl — exit 0 when, for every predicate EXPECTED
// defines, both hold the same clauses, up to the naming of variables, the order of body
// literals and the order of clauses; otherwise prints the clauses each has that the other
// lacks and exits 1 (2 on unreadable input). Learned predicates EXPECTED does not define
// (e.g. fromto/5 where the thesis learned only move/3) are listed, not compared: the suite
// checks them through `games check`.
// The comparison is syntactic, and strict on purpose: a clause with one literal more or less
// than the expected one differs even where it generates the same moves in every state of the
// game (coloured Hanoi's legal/4 with a literal that holds in every reachable state). That
// semantic measure is `games check` (precision and recall over every reachable state);
// bench_pipeline --matrix reports both.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "onlooker/logic/reader.hpp"
#include "onlooker/logic/writer.hpp"

namespace lg = onlooker::logic;
using lg::ast::Arena;
using lg::ast::Kind;
using lg::ast::NodeId;

namespace {

// A term's text with every variable written as `V` (for ordering literals independently of
// variable names) or by its rank of first appearance (for the final comparison).
void text(const Arena& a, NodeId t, std::map<uint32_t, int>* ranks, std::string& out) {
  const auto& n = a.node(t);
  switch (n.kind) {
    case Kind::Var:
      if (!ranks) {
        out += "V";
      } else {
        auto it = ranks->emplace(n.var, static_cast<int>(ranks->size())).first;
        out += "V" + std::to_string(it->second);
      }
      return;
    case Kind::Int: out += std::to_string(n.integer); return;
    case Kind::Float: out += lg::format_float(n.real); return;
    case Kind::Atom: out += lg::quote_atom_if_needed(lg::atom_name(n.atom)); return;
    case Kind::Compound: break;
  }
  out += lg::quote_atom_if_needed(lg::atom_name(n.atom)) + "(";
  for (uint32_t i = 0; i < n.arity; ++i) {
    if (i) out += ",";
    text(a, a.arg(t, i), ranks, out);
  }
  out += ")";
}

void conjuncts(const Arena& a, NodeId t, std::vector<NodeId>& out) {
  if (a.is_compound(t, ",", 2)) {
    conjuncts(a, a.arg(t, 0), out);
    conjuncts(a, a.arg(t, 1), out);
  } else {
    out.push_back(t);
  }
}

// Canonical text: head, then body literals sorted by their variable-blind text, variables
// renamed by first appearance in that order.
std::string canonical(const Arena& a, NodeId c) {
  NodeId head = c;
  std::vector<NodeId> body;
  if (a.is_compound(c, ":-", 2)) {
    head = a.arg(c, 0);
    conjuncts(a, a.arg(c, 1), body);
  }
  std::stable_sort(body.begin(), body.end(), [&](NodeId x, NodeId y) {
    std::string sx, sy;
    text(a, x, nullptr, sx);
    text(a, y, nullptr, sy);
    return sx < sy;
  });
  std::map<uint32_t, int> ranks;
  std::string out;
  text(a, head, &ranks, out);
  for (size_t i = 0; i < body.size(); ++i) {
    out += i ? ", " : " :- ";
    text(a, body[i], &ranks, out);
  }
  return out + ".";
}

using Clauses = std::map<std::string, std::multiset<std::string>>;  // per name/arity

bool load(const std::string& path, Clauses& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << "theory_equal: cannot read " << path << "\n";
    return false;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  Arena a;
  lg::OperatorTable ops;
  lg::Diagnostics d;
  const auto terms = lg::read_all(ss.str(), path, a, ops, d);
  if (d.has_errors()) {
    d.sort();
    d.print(std::cerr);
    return false;
  }
  for (const auto& t : terms) {
    if (a.is_compound(t.term, ":-", 1)) continue;
    const NodeId h = a.is_compound(t.term, ":-", 2) ? a.arg(t.term, 0) : t.term;
    const std::string key = std::string(lg::atom_name(a.name(h))) + "/" + std::to_string(a.node(h).arity);
    out[key].insert(canonical(a, t.term));
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: theory_equal LEARNED.pl EXPECTED.pl\n";
    return 2;
  }
  Clauses learned, expected;
  if (!load(argv[1], learned) || !load(argv[2], expected)) return 2;
  if (expected.empty()) {
    std::cerr << "theory_equal: " << argv[2] << " defines no predicate\n";
    return 2;
  }
  bool same = true;
  size_t n = 0;
  for (const auto& [pred, want] : expected) {
    const auto& got = learned[pred];
    n += want.size();
    if (got == want) continue;
    same = false;
    for (const auto& c : got)
      if (!want.count(c)) std::cout << "  learned, not expected: " << c << "\n";
    for (const auto& c : want)
      if (!got.count(c)) std::cout << "  expected, not learned: " << c << "\n";
  }
  for (const auto& [pred, got] : learned)
    if (!expected.count(pred) && !got.empty())
      std::cout << "  not compared (no expected rule): " << pred << ", " << got.size() << " clause(s)\n";
  if (same) std::cout << "theory_equal: " << n << " expected clauses, all learned\n";
  else
    std::cout << "theory_equal: not the expected clauses (compared up to variable names and the "
                 "order of literals and clauses; a literal more or less is a difference even "
                 "where games check finds the same moves in every state)\n";
  return same ? 0 : 1;
}
