// The clause search against brute force. On hundreds of small seeded random learning
// problems (random background facts over a few predicates and two types, random examples,
// random modes, every evaluation function), the branch-and-bound search must find a
// clause with exactly the score of the best clause an exhaustive enumeration of every
// subset of the bottom clause finds (within clauselength, no node limit), with and without
// the literal tables; and the clause it picks must not depend on the order of the modes.
// Posonly's score is checked on every clause of the lattice against the theory's code
// length computed from the covered sets themselves.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "onlooker/logic/engine.hpp"
#include "onlooker/logic/learn/bottom.hpp"
#include "onlooker/logic/learn/engine_prover.hpp"
#include "onlooker/logic/learn/inputs.hpp"
#include "onlooker/logic/learn/learner.hpp"
#include "onlooker/logic/learn/search.hpp"
#include "onlooker/logic/learn/session.hpp"
#include "onlooker/logic/reader.hpp"

using namespace onlooker::logic;
using namespace onlooker::logic::learn;

namespace {

struct Rng {
  uint64_t s;
  uint64_t next() {
    uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  size_t below(size_t n) { return static_cast<size_t>(next() % n); }
  bool chance(unsigned percent) { return below(100) < percent; }
};

// One random problem as Prolog text plus its modes, examples and settings.
struct RandomProblem {
  std::string background;               // facts and type predicates
  std::vector<std::string> body_modes;  // modeb(...) templates
  std::string head_mode;
  std::vector<std::string> pos, neg;    // ground atoms
  EvalFn fn = EvalFn::Compression;
  uint32_t clauselength = 4;
  uint64_t noise = 0;
};

const char* const kTypes[2] = {"ta", "tb"};
const size_t kConsts[2] = {4, 3};

std::string constant(size_t type, size_t k) { return std::string(type ? "b" : "a") + std::to_string(k); }

RandomProblem make_problem(uint64_t seed) {
  Rng r{seed * 7919 + 13};
  RandomProblem p;
  std::ostringstream bg;
  for (size_t t = 0; t < 2; ++t)
    for (size_t k = 0; k < kConsts[t]; ++k) bg << kTypes[t] << "(" << constant(t, k) << ").\n";
  size_t npreds = 3 + r.below(3);
  for (size_t q = 0; q < npreds; ++q) {
    std::string name = "q" + std::to_string(q);
    size_t arity = r.chance(55) ? 1 : 2;
    std::vector<size_t> types(arity);
    for (auto& t : types) t = r.below(2);
    // Every tuple of the types, each a fact with some probability.
    std::vector<size_t> idx(arity, 0);
    unsigned density = 25 + static_cast<unsigned>(r.below(40));
    bool any = false;
    while (true) {
      if (r.chance(density)) {
        bg << name << "(";
        for (size_t a = 0; a < arity; ++a) bg << (a ? "," : "") << constant(types[a], idx[a]);
        bg << ").\n";
        any = true;
      }
      size_t a = arity;
      while (a > 0 && ++idx[a - 1] == kConsts[types[a - 1]]) idx[--a] = 0;
      if (a == 0) break;
    }
    if (!any) {
      bg << name << "(";
      for (size_t a = 0; a < arity; ++a) bg << (a ? "," : "") << constant(types[a], 0);
      bg << ").\n";
    }
    // One or two modes for it.
    size_t nmodes = 1 + r.below(2);
    for (size_t m = 0; m < nmodes; ++m) {
      std::string recall = r.chance(50) ? "*" : std::to_string(1 + r.below(2));
      std::string t = "modeb(" + recall + ", " + name + "(";
      for (size_t a = 0; a < arity; ++a) {
        size_t io = r.below(10);  // + 60%, - 30%, # 10%
        t += (a ? ", " : "");
        t += (io < 6 ? "+" : io < 9 ? "-" : "#");
        t += kTypes[types[a]];
      }
      p.body_modes.push_back(t + "))");
    }
  }
  p.background = bg.str();
  // Target: tgt(+ta) or tgt(+ta, +tb) or tgt(+ta, -tb).
  size_t shape = r.below(3);
  if (shape == 0) p.head_mode = "modeh(1, tgt(+ta))";
  else if (shape == 1) p.head_mode = "modeh(1, tgt(+ta, +tb))";
  else p.head_mode = "modeh(1, tgt(+ta, -tb))";
  std::vector<std::string> atoms;
  for (size_t x = 0; x < kConsts[0]; ++x) {
    if (shape == 0) atoms.push_back("tgt(" + constant(0, x) + ")");
    else
      for (size_t y = 0; y < kConsts[1]; ++y)
        atoms.push_back("tgt(" + constant(0, x) + "," + constant(1, y) + ")");
  }
  for (size_t k = atoms.size(); k > 1; --k) std::swap(atoms[k - 1], atoms[r.below(k)]);
  size_t npos = 2 + r.below(std::max<size_t>(1, atoms.size() / 2 - 1));
  for (size_t k = 0; k < atoms.size(); ++k) {
    if (k < npos) p.pos.push_back(atoms[k]);
    else if (r.chance(70)) p.neg.push_back(atoms[k]);
  }
  const EvalFn fns[] = {EvalFn::Compression, EvalFn::Coverage, EvalFn::PosOnly, EvalFn::Laplace,
                        EvalFn::MEstimate};
  p.fn = fns[seed % 5];
  p.clauselength = 3 + static_cast<uint32_t>(r.below(2));
  p.noise = r.below(2);
  return p;
}

TermId parse_ground(const std::string& text, TermBank& bank) {
  ast::Arena arena;
  Diagnostics d;
  OperatorTable ops;
  const std::string source = text + " .";  // the reader keeps a view of it
  Reader reader(source, "<test>", ops, ReaderFlags{});
  ReadTerm rt;
  REQUIRE(reader.next(arena, rt, d) == ReadStatus::Term);
  auto id = bank.from_ast(arena, rt.term);
  REQUIRE(id);
  return *id;
}

Mode parse_mode(const std::string& text, bool head, TermBank& bank) {
  ast::Arena arena;
  Diagnostics d;
  OperatorTable ops = learner_operators();
  const std::string source = text + " .";  // the reader keeps a view of it
  Reader reader(source, "<test>", ops, ReaderFlags{});
  ReadTerm rt;
  ReadStatus st = reader.next(arena, rt, d);
  std::ostringstream os;
  d.print(os);
  REQUIRE_MESSAGE(st == ReadStatus::Term, text << ": " << os.str());
  Mode m;
  m.head = head;
  ast::NodeId recall = arena.arg(rt.term, 0);
  m.recall = arena.kind(recall) == ast::Kind::Int ? static_cast<uint64_t>(arena.node(recall).integer) : 0;
  std::string why = parse_mode_template(arena, arena.arg(rt.term, 1), bank, m);
  REQUIRE_MESSAGE(why.empty(), why);
  m.text = text;
  return m;
}

// Every subset of the bottom clause's body with at most `max_body` literals that has an
// order binding each literal's inputs first (the lattice), scored as the search scores.
struct Exhaustive {
  bool found = false;
  double score = 0;
  size_t clauses = 0;
};

bool order_of(const BottomClause& b, const std::vector<uint32_t>& set, std::vector<uint32_t>& out) {
  std::vector<bool> bound(b.var_count(), false);
  for (uint32_t v : b.head_inputs) bound[v] = true;
  std::vector<uint32_t> left = set;
  out.clear();
  while (!left.empty()) {
    auto it = std::find_if(left.begin(), left.end(), [&](uint32_t j) {
      return std::all_of(b.body[j].inputs.begin(), b.body[j].inputs.end(),
                         [&](uint32_t v) { return bound[v]; });
    });
    if (it == left.end()) return false;
    for (uint32_t v : b.body[*it].outputs) bound[v] = true;
    out.push_back(*it);
    left.erase(it);
  }
  return true;
}

bool binds_outputs(const BottomClause& b, const std::vector<uint32_t>& set) {
  std::vector<bool> bound(b.var_count(), false);
  for (uint32_t v : b.head_inputs) bound[v] = true;
  for (uint32_t j : set)
    for (uint32_t v : b.body[j].outputs) bound[v] = true;
  return std::all_of(b.head_outputs.begin(), b.head_outputs.end(), [&](uint32_t v) { return bound[v]; });
}

double ln_choose(double n, double k) {
  return std::lgamma(n + 1) - std::lgamma(k + 1) - std::lgamma(n - k + 1);
}

// Posonly's gain from its definition (score.hpp), from the sets themselves: the theory's
// code length ln C(|T|, m_T) + ln C(|U| - |T|, m_F) + its literals before and after the
// clause, T the tuples its clauses cover. The generality examples hold the positives, and
// the theory so far covers `theory_cover` of them and 2 positives of its own (2 tuples of
// U outside the lists): |U| = generality examples + 2.
double posonly_reference(const SearchOptions& o, const std::vector<Proof>& proofs, size_t npos,
                         size_t body) {
  const std::vector<bool>& before = *o.theory_cover;
  double u = static_cast<double>(before.size()) + 2, t0 = 2, t1 = 2, m_t1 = 2;
  for (size_t k = 0; k < before.size(); ++k) {
    bool proved = proofs[npos + k] == Proof::Proved;
    t0 += before[k] ? 1 : 0;
    t1 += before[k] || proved ? 1 : 0;
  }
  for (size_t k = 0; k < npos; ++k) m_t1 += proofs[k] == Proof::Proved ? 1 : 0;
  const double m = 2 + static_cast<double>(npos);
  const double l0 = ln_choose(t0, 2) + ln_choose(u - t0, m - 2);
  const double l1 = ln_choose(t1, m_t1) + ln_choose(u - t1, m - m_t1) + static_cast<double>(body + 1);
  return l0 - l1;
}

Exhaustive exhaustive(const BottomClause& b, const std::vector<TermId>& pos,
                      const std::vector<TermId>& neg, CoverageTester& tester, const TermBank& bank,
                      const SearchOptions& o) {
  Exhaustive best;
  std::vector<TermId> all = pos;
  all.insert(all.end(), neg.begin(), neg.end());
  size_t max_body = o.clauselength - 1, nb = b.body.size();
  std::vector<uint32_t> set, order;
  std::vector<Proof> proofs;
  for (uint32_t mask = 0; mask < (1u << nb); ++mask) {
    set.clear();
    for (uint32_t j = 0; j < nb; ++j)
      if (mask & (1u << j)) set.push_back(j);
    if (set.size() > max_body || !order_of(b, set, order)) continue;
    ++best.clauses;
    Clause c = candidate_clause(b, order);
    tester.test(c, all, bank, proofs);
    size_t p = 0, n = 0;
    for (size_t k = 0; k < all.size(); ++k) {
      if (proofs[k] != Proof::Proved) continue;
      if (k < pos.size()) ++p;
      // Posonly counts the generality examples the theory so far does not cover.
      else if (!o.theory_cover || !(*o.theory_cover)[k - pos.size()]) ++n;
    }
    double s = clause_score(o.score, p, n, set.size());
    if (o.score.fn == EvalFn::PosOnly && p > 0) CHECK(s == doctest::Approx(posonly_reference(o, proofs, pos.size(), set.size())));
    bool ok = binds_outputs(b, set) && p >= o.minpos && p > 0 && std::isfinite(s);
    // Under posonly a clause must beat the bare positives.
    if (o.score.fn == EvalFn::PosOnly) ok = ok && beats_bare_positives(o.score, p, n, set.size());
    if (o.score.fn != EvalFn::PosOnly) {
      ok = ok && n <= o.noise;
      if (o.score.fn == EvalFn::Compression) ok = ok && s >= -1e-9;
      if (o.score.fn == EvalFn::Coverage) ok = ok && p > n + 1;
    }
    if (ok && (!best.found || s > best.score)) {
      best.found = true;
      best.score = s;
    }
  }
  return best;
}

// The chosen clause's literals with every variable named by the seed term and type it
// stands for, sorted: the same clause whatever the order of the modes.
std::vector<std::string> clause_signature(const BottomClause& b, const std::vector<uint32_t>& lits,
                                          const TermBank& bank) {
  std::vector<std::string> names(b.var_count());
  for (uint32_t v = 0; v < b.var_count(); ++v)
    names[v] = bank.text(b.var_term[v]) + ":" + std::string(atom_name(b.var_type[v]));
  std::vector<std::string> out;
  for (uint32_t j : lits) out.push_back(pattern_text(b.body[j].atom, bank, names));
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("search property: branch-and-bound finds the exhaustive optimum on random problems") {
  size_t run = 0, with_clause = 0, lattice_clauses = 0;
  uint64_t nodes_bb = 0;
  for (uint64_t seed = 0; seed < 600; ++seed) {
    RandomProblem rp = make_problem(seed);
    auto program = std::make_shared<Program>();
    ProofLimits limits;
    limits.inferences = 10000;
    EngineProver prover(program, limits, 1);
    Diagnostics d;
    REQUIRE(prover.engine().consult_string(rp.background, "<random>", d));
    TermBank bank;
    Mode head = parse_mode(rp.head_mode, true, bank);
    std::vector<Mode> modes;
    for (const auto& t : rp.body_modes) modes.push_back(parse_mode(t, false, bank));
    std::vector<TermId> pos, neg;
    for (const auto& e : rp.pos) pos.push_back(parse_ground(e, bank));
    for (const auto& e : rp.neg) neg.push_back(parse_ground(e, bank));
    SaturationOptions so;
    so.i = 2;
    so.recall_star = 100;

    SearchOptions o;
    o.score.fn = rp.fn;
    // Posonly: the generality examples are the negatives and the positives (a universe
    // holding the positives, as the learner's), a third of the negatives covered by a
    // theory learned before, which holds 2 positives of its own.
    std::vector<bool> cover;
    if (rp.fn == EvalFn::PosOnly) {
      cover.assign(neg.size(), false);
      for (size_t k = 0; k < neg.size(); k += 3) cover[k] = true;
      neg.insert(neg.end(), pos.begin(), pos.end());
      cover.resize(neg.size(), false);
      o.theory_cover = &cover;
      o.score.tested = o.score.universe = static_cast<double>(neg.size() + 2);
      o.score.theory_tuples = static_cast<double>(std::count(cover.begin(), cover.end(), true)) + 2;
      o.score.theory_positives = 2;
      o.score.open_positives = static_cast<double>(pos.size());
    }
    o.score.prior = static_cast<double>(pos.size()) / static_cast<double>(pos.size() + neg.size());
    o.clauselength = rp.clauselength;
    o.nodes = UINT64_MAX;
    o.noise = rp.noise;

    std::vector<const Mode*> body;
    for (const Mode& m : modes) body.push_back(&m);
    auto bottom = saturate(pos[0], head, body, prover, bank, so);
    REQUIRE(bottom);
    if (bottom->body.size() > 15) continue;  // keeps the brute force small
    ++run;
    INFO("seed " << seed << ", evalfn " << evalfn_name(rp.fn) << ", clauselength " << rp.clauselength
                 << "\n" << rp.background << rp.head_mode << "\n"
                 << [&] { std::string s; for (auto& m : rp.body_modes) s += m + "\n"; return s; }()
                 << bottom_text(*bottom, bank));

    Exhaustive ex = exhaustive(*bottom, pos, neg, prover, bank, o);
    lattice_clauses += ex.clauses;
    SearchResult plain = search_clause(*bottom, pos, neg, prover, bank, o);
    SearchOptions ot = o;
    ot.table_prover = &prover;
    ot.table_bank = &bank;
    SearchResult tabled = search_clause(*bottom, pos, neg, prover, bank, ot);
    nodes_bb += plain.nodes;
    CHECK_FALSE(plain.node_limit);
    REQUIRE(plain.best.has_value() == ex.found);
    REQUIRE(tabled.best.has_value() == ex.found);
    if (!ex.found) continue;
    ++with_clause;
    CHECK(plain.best->score == doctest::Approx(ex.score).epsilon(1e-12));
    CHECK(tabled.best->score == doctest::Approx(ex.score).epsilon(1e-12));
    CHECK(plain.best->literals == tabled.best->literals);
    CHECK(plain.nodes <= ex.clauses);  // each clause of the lattice evaluated at most once

    // The same problem with the body modes in reverse order: the same clause.
    std::vector<const Mode*> reversed(body.rbegin(), body.rend());
    auto bottom2 = saturate(pos[0], head, reversed, prover, bank, so);
    REQUIRE(bottom2);
    SearchResult again = search_clause(*bottom2, pos, neg, prover, bank, o);
    REQUIRE(again.best);
    CHECK(clause_signature(*bottom, plain.best->literals, bank) ==
          clause_signature(*bottom2, again.best->literals, bank));
  }
  // The problems are not trivial: most run, many learn a clause, the search prunes.
  CHECK(run >= 300);
  CHECK(with_clause >= 100);
  CHECK(nodes_bb < lattice_clauses);
  MESSAGE("problems " << run << ", with a clause " << with_clause << ", lattice clauses "
                      << lattice_clauses << ", nodes searched " << nodes_bb);
}
