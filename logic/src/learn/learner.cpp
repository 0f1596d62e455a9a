// Problem checks, example sampling, the covering loop and the theory's text form.
#include "onlooker/logic/learn/learner.hpp"

#include "onlooker/logic/learn/generality.hpp"
#include "onlooker/logic/learn/lgg.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <ostream>
#include <set>

namespace onlooker::logic::learn {

namespace {

// Body modes `target` may use: all of them, or those its determinations name.
std::vector<const Mode*> body_modes(const Problem& problem, PredKey target) {
  std::vector<const Mode*> body;
  bool restricted = std::any_of(problem.determinations.begin(), problem.determinations.end(),
                                [&](const Determination& d) { return d.target == target; });
  for (const Mode& m : problem.modes) {
    if (m.head) continue;
    if (restricted &&
        std::none_of(problem.determinations.begin(), problem.determinations.end(),
                     [&](const Determination& d) { return d.target == target && d.body == m.pred; }))
      continue;
    body.push_back(&m);
  }
  return body;
}

// The targets in modeh order, except that a target whose body modes name another target
// comes after it (what is learned for one target is background for the next); a cycle
// keeps modeh order.
std::vector<PredKey> target_preds(const Problem& p) {
  std::vector<PredKey> heads;
  for (const Mode& m : p.modes) {
    if (!m.head) continue;
    if (std::find(heads.begin(), heads.end(), m.pred) != heads.end()) continue;
    if (!p.targets.empty() && std::find(p.targets.begin(), p.targets.end(), m.pred) == p.targets.end())
      continue;
    heads.push_back(m.pred);
  }
  std::vector<std::vector<size_t>> uses(heads.size());
  for (size_t k = 0; k < heads.size(); ++k)
    for (const Mode* m : body_modes(p, heads[k]))
      for (size_t j = 0; j < heads.size(); ++j)
        if (j != k && m->pred == heads[j]) uses[k].push_back(j);
  std::vector<PredKey> out;
  std::vector<bool> done(heads.size(), false);
  while (out.size() < heads.size()) {
    size_t pick = heads.size();
    for (size_t k = 0; k < heads.size() && pick == heads.size(); ++k) {
      if (done[k]) continue;
      bool ready = std::all_of(uses[k].begin(), uses[k].end(), [&](size_t j) { return done[j]; });
      if (ready) pick = k;
    }
    if (pick == heads.size())  // a cycle: the first one left
      for (size_t k = 0; k < heads.size() && pick == heads.size(); ++k)
        if (!done[k]) pick = k;
    done[pick] = true;
    out.push_back(heads[pick]);
  }
  return out;
}

// Whether the background has clauses for `pred` (or cannot say).
bool has_clauses(BackgroundProver& prover, PredKey pred, TermBank& bank) {
  std::vector<Pat> args;
  for (uint32_t k = 0; k < pred.arity; ++k) args.push_back(Pat::var(k));
  Pat head = pred.arity ? Pat::structure(pred.name, std::move(args)) : Pat::constant(bank.atom(pred.name));
  Pat goal = Pat::structure(intern("clause"), {head, Pat::var(pred.arity)});
  CallAnswers a = prover.call(goal, pred.arity + 1, 1, bank);
  return !a.rows.empty() || a.nonground || a.limit_hit || !a.error.empty();
}

std::string fmt(double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// The bottom clause of `seed` under the first of `heads` it matches.
std::optional<BottomClause> saturate_seed(TermId seed, const std::vector<const Mode*>& heads,
                                          const std::vector<const Mode*>& body,
                                          BackgroundProver& prover, TermBank& bank,
                                          const SaturationOptions& so) {
  for (const Mode* h : heads)
    if (auto b = saturate(seed, *h, body, prover, bank, so)) return b;
  return std::nullopt;
}

LearnedClause learned_clause(const BottomClause& bottom, const Candidate& best, PredKey target,
                             uint64_t nodes, const TermBank& bank) {
  LearnedClause lc;
  lc.clause = candidate_clause(bottom, best.literals);
  lc.text = clause_text(lc.clause, bank);
  lc.target = target;
  lc.positives = best.result.p();
  lc.negatives = best.result.n();
  lc.length = best.literals.size() + 1;
  lc.score = best.score;
  lc.seed = bank.text(bottom.example);
  lc.nodes = nodes;
  lc.bottom_literals = bottom.body.size();
  return lc;
}

// The whole run's limits: timelimit (a deadline from the start of learning) and total_nodes
// (a budget of clauses evaluated, covering searches and revision alike). Once one is
// reached, `stopped` names it and nothing more is searched; everything before that point is
// what an unlimited run does, so a run that ends within its limits is unchanged by them.
struct RunLimit {
  std::optional<std::chrono::steady_clock::time_point> deadline;
  uint64_t budget = 0;  // 0: none
  std::string stopped;  // "", "timelimit" or "total_nodes"

  RunLimit(const Settings& s, std::chrono::steady_clock::time_point start) : budget(s.total_nodes) {
    if (s.timelimit > 0)
      deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(s.timelimit));
  }
  // Whether the run must stop, `used` clauses evaluated so far.
  bool reached(uint64_t used) {
    if (stopped.empty() && budget && used >= budget) stopped = "total_nodes";
    if (stopped.empty() && deadline && std::chrono::steady_clock::now() >= *deadline)
      stopped = "timelimit";
    return !stopped.empty();
  }
  // The next search's options: `nodes`, or what is left of the budget when that is less,
  // and the deadline.
  void limit(SearchOptions& o, uint64_t nodes, uint64_t used) const {
    o.nodes = budget ? std::min(nodes, budget - std::min(budget, used)) : nodes;
    o.deadline = deadline;
  }
  // After a search limited by limit(o, nodes, ...): whether the run's limits stopped it.
  void after(const SearchResult& r, const SearchOptions& o, uint64_t nodes) {
    if (stopped.empty() && r.deadline) stopped = "timelimit";
    if (stopped.empty() && r.node_limit && o.nodes < nodes) stopped = "total_nodes";
  }
};

// Posonly theory revision. One clause of a non-recursive target's theory: its bottom
// clause and literals, and which of the target's positives and generality examples it covers.
struct HeldClause {
  BottomClause bottom;
  std::vector<uint32_t> lits;
  std::vector<uint32_t> pos, neg;  // indices into the target's positives / generality examples
  LearnedClause lc;
};

// What the revision of one target works with.
struct Reviser {
  const std::vector<TermId>& pos;
  const std::vector<TermId>& neg;
  const std::vector<const Mode*>& heads;
  const std::vector<const Mode*>& body;
  BackgroundProver& prover;
  CoverageTester& tester;
  TermBank& bank;
  const SaturationOptions& so;
  SearchOptions opt;  // the covering loop's, theory context and trace reset per search
  PredKey target;
  std::ostream* trace;
  RunLimit& run;
  uint64_t nodes = 0;  // clauses tested: one test each, and the re-covering searches' nodes
  uint64_t others = 0;  // the run's clauses evaluated outside the revision (the covering's)

  bool stop() { return run.reached(others + nodes); }

  // Which of the positives `pi` and generality examples `ni` (indices) `c` covers: one test.
  void test_on(const Clause& c, const std::vector<uint32_t>& pi, const std::vector<uint32_t>& ni,
               std::vector<uint32_t>& pos_out, std::vector<uint32_t>& neg_out) {
    std::vector<TermId> sub;
    for (uint32_t k : pi) sub.push_back(pos[k]);
    for (uint32_t k : ni) sub.push_back(neg[k]);
    std::vector<Proof> proofs;
    if (!sub.empty()) tester.test(c, sub, bank, proofs);
    pos_out.clear();
    neg_out.clear();
    for (size_t k = 0; k < sub.size(); ++k) {
      if (proofs[k] != Proof::Proved) continue;
      if (k < pi.size()) pos_out.push_back(pi[k]);
      else neg_out.push_back(ni[k - pi.size()]);
    }
  }

  HeldClause hold(BottomClause bottom, const Candidate& best, uint64_t search_nodes) {
    HeldClause h;
    h.lc = learned_clause(bottom, best, target, search_nodes, bank);
    std::vector<uint32_t> all(pos.size()), none;
    for (uint32_t k = 0; k < all.size(); ++k) all[k] = k;
    ++nodes;  // its cover of every positive (the search tested it on the open ones)
    test_on(h.lc.clause, all, none, h.pos, h.neg);
    h.neg = best.result.neg;
    h.lits = best.literals;
    h.bottom = std::move(bottom);
    return h;
  }

  // The score context of a theory: its cover of the examples and positives, and its literals.
  ScoreContext context(const std::vector<const HeldClause*>& th, std::vector<bool>& tuples,
                       std::vector<bool>& covered, double& literals) const {
    tuples.assign(neg.size(), false);
    covered.assign(pos.size(), false);
    literals = 0;
    for (const HeldClause* c : th) {
      for (uint32_t k : c->neg) tuples[k] = true;
      for (uint32_t k : c->pos) covered[k] = true;
      literals += static_cast<double>(c->lits.size() + 1);
    }
    ScoreContext ctx = opt.score;
    ctx.theory_tuples = static_cast<double>(std::count(tuples.begin(), tuples.end(), true));
    ctx.theory_positives = static_cast<double>(std::count(covered.begin(), covered.end(), true));
    ctx.open_positives = static_cast<double>(pos.size()) - ctx.theory_positives;
    return ctx;
  }

  double length(const std::vector<const HeldClause*>& th) const {
    std::vector<bool> tuples, covered;
    double literals;
    ScoreContext ctx = context(th, tuples, covered, literals);
    return posonly_code_length(ctx, literals);
  }

  // The covering loop over the open positives `seeds` (in order) with `th` as the theory
  // so far: the clauses it adds.
  std::vector<HeldClause> cover(const std::vector<const HeldClause*>& th, std::vector<uint32_t> seeds) {
    std::vector<bool> tuples, covered;
    double literals;
    ScoreContext ctx = context(th, tuples, covered, literals);
    std::vector<HeldClause> added;
    std::vector<uint32_t> given_up;
    while (!seeds.empty() && !stop()) {
      const uint32_t seed = seeds.front();
      std::optional<BottomClause> bottom = saturate_seed(pos[seed], heads, body, prover, bank, so);
      // Every open positive counts: the seeds left first (the seed at 0), then the others.
      std::vector<uint32_t> open = seeds;
      for (uint32_t k = 0; k < pos.size(); ++k)
        if (!covered[k] && std::find(seeds.begin(), seeds.end(), k) == seeds.end()) open.push_back(k);
      std::optional<SearchResult> r;
      if (bottom) {
        std::vector<TermId> search_pos;
        for (uint32_t k : open) search_pos.push_back(pos[k]);
        SearchOptions o = opt;
        o.trace = nullptr;
        o.score = ctx;
        o.score.open_positives = static_cast<double>(open.size());
        o.score.theory_positives = static_cast<double>(pos.size() - open.size());
        o.theory_cover = &tuples;
        run.limit(o, opt.nodes, others + nodes);
        r = search_clause(*bottom, search_pos, neg, tester, bank, o);
        run.after(*r, o, opt.nodes);
        nodes += r->nodes;
      }
      bool seed_covered = false;
      if (r && r->best)
        for (uint32_t k : r->best->result.pos) seed_covered = seed_covered || k == 0;
      if (!seed_covered) {
        seeds.erase(seeds.begin());
        continue;
      }
      HeldClause h = hold(std::move(*bottom), *r->best, r->nodes);
      for (uint32_t k : h.neg)
        if (!tuples[k]) {
          tuples[k] = true;
          ctx.theory_tuples += 1;
        }
      for (uint32_t k : h.pos) covered[k] = true;
      std::erase_if(seeds, [&](uint32_t k) { return covered[k]; });
      added.push_back(std::move(h));
    }
    return added;
  }

  // Revision: each clause in turn (the clauses a revision adds after the others) is
  // replaced by each of its one-literal refinements within clauselength, the positives it
  // then drops are covered again by the covering loop, and the best such theory is kept if
  // it is shorter than the theory (the same code length the score's gains are differences
  // of). A refinement is only re-covered when the shortest theory it could lead to — its
  // dropped positives covered by one head-only clause adding no tuple beyond them, the
  // bound of score.hpp — beats the current theory and the best revision found so far;
  // refinements are tried by that bound (then bottom-clause order), and of those covering
  // the same examples only the first. A revised clause is revised again before the next one.
  void revise(std::vector<HeldClause>& th) {
    std::vector<const HeldClause*> view;
    auto all = [&] {
      view.clear();
      for (const HeldClause& c : th) view.push_back(&c);
      return view;
    };
    double current = length(all());
    // A run-wide limit ends the revision before the next refinement is tested or applied:
    // `th` is then the theory after the revisions made so far.
    for (size_t i = 0; i < th.size() && !stop();) {
      struct Option {
        double bound;
        uint32_t literal;
        HeldClause clause;
        std::vector<uint32_t> dropped;
      };
      std::vector<Option> options;
      const HeldClause& c = th[i];
      std::vector<bool> bound_vars(c.bottom.var_count(), false);
      for (uint32_t v : c.bottom.head_inputs) bound_vars[v] = true;
      for (uint32_t j : c.lits)
        for (uint32_t v : c.bottom.body[j].outputs) bound_vars[v] = true;
      for (uint32_t j = 0; j < c.bottom.body.size() && c.lits.size() + 2 <= opt.clauselength; ++j) {
        if (std::find(c.lits.begin(), c.lits.end(), j) != c.lits.end()) continue;
        const BottomLiteral& l = c.bottom.body[j];
        if (l.lazy != Lazy::No) continue;  // a placeholder: its constants are the search's
        if (stop()) return;
        if (!std::all_of(l.inputs.begin(), l.inputs.end(), [&](uint32_t v) { return bound_vars[v]; }))
          continue;
        Option o{0, j, HeldClause{}, {}};
        std::vector<uint32_t> set = c.lits;
        set.push_back(j);
        o.clause.lits = literal_order(c.bottom, set);
        o.clause.lc = c.lc;
        o.clause.lc.clause = candidate_clause(c.bottom, o.clause.lits);
        ++nodes;
        test_on(o.clause.lc.clause, c.pos, c.neg, o.clause.pos, o.clause.neg);
        std::vector<const HeldClause*> rest;
        for (size_t m = 0; m < th.size(); ++m)
          if (m != i) rest.push_back(&th[m]);
        rest.push_back(&o.clause);
        std::vector<bool> tuples, covered;
        double literals;
        ScoreContext ctx = context(rest, tuples, covered, literals);
        for (uint32_t k : c.pos)
          if (!covered[k]) o.dropped.push_back(k);
        o.bound = posonly_code_length(ctx, literals);
        if (!o.dropped.empty()) {
          const size_t free_tuples = static_cast<size_t>(neg.size() - ctx.theory_tuples);
          // refinement_bound's clause has at least two literals; a head-only one has one.
          o.bound -= std::max(0.0, refinement_bound(ctx, o.dropped.size(), free_tuples, 0, 1) + 1.0);
        }
        // A refinement covering what an earlier one covers leads to the same theories.
        bool same = std::any_of(options.begin(), options.end(), [&](const Option& e) {
          return e.clause.pos == o.clause.pos && e.clause.neg == o.clause.neg;
        });
        if (!same && o.bound < current - 1e-9) options.push_back(std::move(o));
      }
      std::stable_sort(options.begin(), options.end(),
                       [](const Option& a, const Option& b) { return a.bound < b.bound; });
      double best = current;
      std::optional<size_t> pick;
      std::vector<HeldClause> pick_added;
      for (size_t k = 0; k < options.size() && options[k].bound < best - 1e-9; ++k) {
        std::vector<const HeldClause*> rest;
        for (size_t m = 0; m < th.size(); ++m)
          if (m != i) rest.push_back(&th[m]);
        rest.push_back(&options[k].clause);
        std::vector<HeldClause> added = cover(rest, options[k].dropped);
        if (!run.stopped.empty()) return;  // a cover cut short: not a revision
        for (const HeldClause& a : added) rest.push_back(&a);
        double len = length(rest);
        if (len < best - 1e-9) {
          best = len;
          pick = k;
          pick_added = std::move(added);
        }
      }
      if (!pick) {
        ++i;
        continue;
      }
      HeldClause revised = std::move(options[*pick].clause);
      revised.lc.text = clause_text(revised.lc.clause, bank);
      revised.lc.length = revised.lits.size() + 1;
      revised.lc.negatives = revised.neg.size();
      revised.bottom = th[i].bottom;
      revised.lc.bottom_literals = revised.bottom.body.size();
      if (trace) {
        *trace << "% revision: " << th[i].lc.text << " becomes " << revised.lc.text;
        for (const HeldClause& a : pick_added) *trace << " + " << a.lc.text;
        *trace << " (" << current << " -> " << best << " nats)\n";
      }
      th[i] = std::move(revised);
      for (HeldClause& a : pick_added) th.push_back(std::move(a));
      current = best;
      // Once revised, each clause's score is the theory's code length without it minus with it.
      for (size_t m = 0; m < th.size(); ++m) {
        std::vector<const HeldClause*> without;
        for (size_t q = 0; q < th.size(); ++q)
          if (q != m) without.push_back(&th[q]);
        th[m].lc.score = length(without) - current;
      }
    }
  }
};

// Theory reduction: a clause whose positives the target's other clauses also cover is
// dropped (covering can find a special case first and the general rule later). Each kept
// clause's `positives` becomes its coverage over all of the target's positives.
void reduce_theory(Theory& th, size_t first, const std::vector<TermId>& pos, CoverageTester& tester,
                   const TermBank& bank, std::ostream* trace) {
  size_t n = th.clauses.size() - first;
  if (n == 0) return;
  std::vector<std::vector<bool>> cov(n, std::vector<bool>(pos.size(), false));
  std::vector<Proof> proofs;
  for (size_t k = 0; k < n; ++k) {
    tester.test(th.clauses[first + k].clause, pos, bank, proofs);
    for (size_t j = 0; j < pos.size(); ++j) cov[k][j] = proofs[j] == Proof::Proved;
  }
  std::vector<bool> kept(n, true);
  for (size_t k = 0; k < n && n > 1; ++k) {
    bool redundant = true;
    for (size_t j = 0; j < pos.size() && redundant; ++j) {
      if (!cov[k][j]) continue;
      bool other = false;
      for (size_t m = 0; m < n && !other; ++m) other = m != k && kept[m] && cov[m][j];
      redundant = other;
    }
    if (redundant) {
      kept[k] = false;
      if (trace) *trace << "% reduction: dropped " << th.clauses[first + k].text
                        << " (the other clauses cover its positives)\n";
    }
  }
  std::vector<LearnedClause> out(th.clauses.begin(), th.clauses.begin() + static_cast<long>(first));
  for (size_t k = 0; k < n; ++k) {
    if (!kept[k]) continue;
    LearnedClause c = std::move(th.clauses[first + k]);
    c.positives = static_cast<size_t>(std::count(cov[k].begin(), cov[k].end(), true));
    out.push_back(std::move(c));
  }
  th.clauses = std::move(out);
}

// Theory reduction for a recursive target, whose clauses are in the background and call
// each other: a clause is dropped when the others (in their order) still prove every
// positive the whole theory proves.
void reduce_recursive_theory(Theory& th, size_t first, const std::vector<TermId>& pos,
                             BackgroundProver& prover, CoverageTester& tester,
                             const TermBank& bank, std::ostream* trace) {
  size_t n = th.clauses.size() - first;
  if (n < 2) return;
  Clause none;  // a hypothesis that proves nothing: the background alone is tested
  none.head = th.clauses[first].clause.head;
  none.body.push_back(Pat::structure(intern("fail"), {}));
  std::vector<Proof> proofs;
  tester.test(none, pos, bank, proofs);
  std::vector<TermId> covered;
  for (size_t j = 0; j < pos.size(); ++j)
    if (proofs[j] == Proof::Proved) covered.push_back(pos[j]);
  for (size_t k = 0; k < n; ++k) prover.remove_from_background(th.clauses[first + k].clause, bank);
  std::vector<bool> kept(n, true);
  for (size_t k = 0; k < n; ++k) {
    for (size_t m = 0; m < n; ++m)
      if (m != k && kept[m]) prover.add_to_background(th.clauses[first + m].clause, bank);
    tester.test(none, covered, bank, proofs);
    bool still = std::all_of(proofs.begin(), proofs.end(), [](Proof p) { return p == Proof::Proved; });
    for (size_t m = 0; m < n; ++m)
      if (m != k && kept[m]) prover.remove_from_background(th.clauses[first + m].clause, bank);
    if (still) {
      kept[k] = false;
      if (trace) *trace << "% reduction: dropped " << th.clauses[first + k].text
                        << " (the other clauses prove its positives)\n";
    }
  }
  std::vector<LearnedClause> out(th.clauses.begin(), th.clauses.begin() + static_cast<long>(first));
  for (size_t k = 0; k < n; ++k) {
    if (!kept[k]) continue;
    prover.add_to_background(th.clauses[first + k].clause, bank);
    out.push_back(std::move(th.clauses[first + k]));
  }
  th.clauses = std::move(out);
}

// A target marked `:- lgg(P/N).`: its negatives are the given ones (and closed-world ones
// when asked), never posonly's random examples, which are not known to be false.
void learn_target_by_lgg(Problem& problem, PredKey target, const std::vector<TermId>& pos,
                         const std::vector<const Mode*>& heads,
                         const std::vector<const Mode*>& body,
                         BackgroundProver& prover, CoverageTester& tester,
                         const SaturationOptions& so, Theory& th, std::ostream* trace) {
  std::vector<TermId> neg;
  std::set<TermId> nseen;
  for (TermId e : problem.negatives)
    if (pred_of_term(e, problem.bank) == target && nseen.insert(e).second) neg.push_back(e);
  if (problem.settings.closed_world)
    for (TermId e : closed_world_negatives(problem, target, problem.settings.max_negatives, prover))
      if (nseen.insert(e).second) neg.push_back(e);
  th.negatives += neg.size();
  if (trace)
    *trace << "% target " << pred_text(target) << ": " << pos.size() << " positives, "
           << neg.size() << " negative examples, learned by lgg\n";
  LggTargetResult r =
      learn_by_lgg(target, pos, neg, heads, body, prover, tester, problem.bank, so, trace);
  const size_t first_clause = th.clauses.size();
  for (LearnedClause& c : r.clauses) th.clauses.push_back(std::move(c));
  reduce_theory(th, first_clause, pos, tester, problem.bank, trace);
  for (TermId e : r.kept_as_facts) th.uncovered.push_back(e);
  for (std::string& n : r.notes) th.notes.push_back(std::move(n));
  for (std::string& w : r.warnings) th.warnings.push_back(std::move(w));
  th.nodes += r.tests;
  th.background_calls += r.background_calls;
  for (size_t k = first_clause; k < th.clauses.size(); ++k)
    prover.add_to_background(th.clauses[k].clause, problem.bank);
}

}  // namespace

bool check_problem(const Problem& problem, BackgroundProver& prover, Diagnostics& diags) {
  size_t errors_before = diags.error_count();
  bool any_head = false;
  std::set<uint32_t> warned_types;
  std::vector<PredKey> heads;
  for (const Mode& m : problem.modes)
    if (m.head && std::find(heads.begin(), heads.end(), m.pred) == heads.end()) heads.push_back(m.pred);
  // Targets are the user's predicates: a library predicate of the same name yields (the
  // examples, not the library, say what the target is); a builtin cannot be learned.
  for (PredKey t : heads) {
    std::string why = prover.claim_target(t);
    if (!why.empty())
      diags.error({}, "cannot learn " + pred_text(t) + ", a builtin predicate: " + why);
  }
  auto is_head = [&](PredKey k) { return std::find(heads.begin(), heads.end(), k) != heads.end(); };
  for (const Mode& m : problem.modes) {
    any_head = any_head || m.head;
    // A body mode may name a target (recursion, or a target learned earlier).
    if (!m.head && !is_head(m.pred) && !prover.defined(m.pred))
      diags.error(m.loc, "mode " + m.text + " names " + pred_text(m.pred) +
                             ", which the background knowledge does not define");
    if (!m.head) continue;
    for (const Place& pl : m.places) {
      if (warned_types.count(pl.type.id) || prover.defined({pl.type, 1})) continue;
      warned_types.insert(pl.type.id);
      diags.warning(m.loc, "type '" + std::string(atom_name(pl.type)) + "' of " + m.text +
                               " has no type predicate " + atom_text(atom_name(pl.type)) +
                               "/1; its domain is the terms the examples hold there");
    }
  }
  for (PredKey t : problem.lgg_targets)
    if (!is_head(t))
      diags.warning({}, "lgg(" + pred_text(t) + ") names no target: " + pred_text(t) +
                            " has no modeh declaration; ignored");
  if (!any_head) diags.error({}, "no modeh declaration: nothing to learn (add :- modeh(Recall, Template).)");
  for (const Determination& d : problem.determinations)
    if (!prover.defined(d.body) &&
        std::none_of(problem.modes.begin(), problem.modes.end(),
                     [&](const Mode& m) { return m.head && m.pred == d.body; }))
      diags.warning(d.loc, "determination names " + pred_text(d.body) +
                               ", which the background knowledge does not define; it adds nothing");
  std::set<TermId> pos(problem.positives.begin(), problem.positives.end());
  for (size_t k = 0; k < problem.negatives.size(); ++k)
    if (pos.count(problem.negatives[k]))
      diags.error(k < problem.negative_locs.size() ? problem.negative_locs[k] : Location{},
                  "contradictory examples: " + problem.bank.text(problem.negatives[k]) +
                      " is both a positive and a negative example");
  for (PredKey t : target_preds(problem)) {
    bool has = std::any_of(problem.positives.begin(), problem.positives.end(),
                           [&](TermId e) { return pred_of_term(e, problem.bank) == t; });
    if (!has) diags.warning({}, "no positive examples of " + pred_text(t) + "; nothing to learn for it");
  }
  if (problem.positives.empty()) diags.error({}, "no positive examples: facts of the modeh predicates are the positives");
  for (size_t k = 0; k < problem.positives.size(); ++k) {
    TermId e = problem.positives[k];
    bool matched = false;
    for (const Mode& m : problem.modes) {
      if (!m.head) continue;
      std::vector<TermId> vals(m.places.size(), UINT32_MAX);
      matched = matched || match(m.templ, e, problem.bank, vals);
    }
    if (!matched)
      diags.warning(k < problem.positive_locs.size() ? problem.positive_locs[k] : Location{},
                    "positive example " + problem.bank.text(e) + " matches no modeh template");
  }
  return diags.error_count() == errors_before;
}

std::vector<TermId> closed_world_negatives(Problem& problem, PredKey target, size_t cap,
                                           BackgroundProver& prover) {
  std::set<TermId> pos(problem.positives.begin(), problem.positives.end());
  return universe_tuples(problem, target, prover, cap, [&](TermId e) { return !pos.count(e); });
}

Theory learn_theory(Problem& problem, BackgroundProver& prover, CoverageTester& tester,
             std::ostream* trace, const LearnProgress& progress) {
  auto t0 = std::chrono::steady_clock::now();
  const Settings& s = problem.settings;
  Theory th;
  RunLimit run(s, t0);
  size_t unsearched = 0;  // positives of targets a run-wide limit left alone
  // The negatives of lgg targets (lgg.hpp: every state but the final one) say nothing of
  // the other targets: they do not switch the default away from posonly.
  auto is_lgg = [&](TermId e) {
    PredKey k = pred_of_term(e, problem.bank);
    const auto& l = problem.lgg_targets;
    return std::find(l.begin(), l.end(), k) != l.end();
  };
  bool have_negatives = !std::all_of(problem.negatives.begin(), problem.negatives.end(), is_lgg) ||
                        s.closed_world;
  th.evalfn = s.evalfn ? *s.evalfn : (have_negatives ? EvalFn::Compression : EvalFn::PosOnly);

  SaturationOptions so;
  so.i = s.i;
  so.recall_star = s.recall_star;

  for (PredKey target : target_preds(problem)) {
    std::vector<TermId> pos;
    std::set<TermId> seen;
    for (TermId e : problem.positives)
      if (pred_of_term(e, problem.bank) == target && seen.insert(e).second) pos.push_back(e);
    if (pos.empty()) continue;
    th.positives += pos.size();
    if (run.reached(th.nodes + th.revision_nodes)) {
      th.uncovered.insert(th.uncovered.end(), pos.begin(), pos.end());
      unsearched += pos.size();
      continue;
    }
    std::vector<const Mode*> heads, body = body_modes(problem, target);
    for (const Mode& m : problem.modes)
      if (m.head && m.pred == target) heads.push_back(&m);

    if (std::find(problem.lgg_targets.begin(), problem.lgg_targets.end(), target) !=
        problem.lgg_targets.end()) {
      learn_target_by_lgg(problem, target, pos, heads, body, prover, tester, so, th, trace);
      continue;
    }

    std::vector<TermId> neg;
    double universe = 0;
    if (th.evalfn == EvalFn::PosOnly) {
      GeneralitySample g = generality_sample(problem, target, prover);
      neg = std::move(g.examples);
      universe = g.space;
      th.random += neg.size();
      if (g.exact) th.exact_targets.push_back(target);
      else th.sampled_targets.push_back(target);
    } else {
      std::set<TermId> nseen;
      for (TermId e : problem.negatives)
        if (pred_of_term(e, problem.bank) == target && nseen.insert(e).second) neg.push_back(e);
      if (s.closed_world)
        for (TermId e : closed_world_negatives(problem, target, s.max_negatives, prover))
          if (nseen.insert(e).second) neg.push_back(e);
      th.negatives += neg.size();
    }

    bool recursive = std::any_of(body.begin(), body.end(), [&](const Mode* m) { return m->pred == target; });

    SearchOptions opt;
    opt.score.fn = th.evalfn;
    // Posonly: the generality examples the target's clauses cover so far (see score.hpp).
    std::vector<bool> theory_cover;
    if (th.evalfn == EvalFn::PosOnly) {
      opt.score.tested = static_cast<double>(neg.size());
      opt.score.universe = universe;
      theory_cover.assign(neg.size(), false);
      opt.theory_cover = &theory_cover;
    }
    double total = static_cast<double>(pos.size() + neg.size());
    opt.score.prior = total > 0 ? static_cast<double>(pos.size()) / total : 0.5;
    opt.score.m = s.mestimate_m;
    opt.clauselength = s.clauselength;
    opt.nodes = s.nodes;
    opt.noise = s.noise;
    opt.minacc = s.minacc;
    opt.minpos = s.minpos;
    opt.searchtime = s.searchtime;
    opt.trace = trace;
    if (s.table_coverage) {
      opt.table_prover = &prover;
      opt.table_bank = &problem.bank;
    }
    if (recursive) opt.recursive.push_back(target);
    opt.lazy_prover = &prover;
    opt.lazy_bank = &problem.bank;
    opt.recall_star = s.recall_star;
    // Clauses of a non-recursive target are tested over memoised literal answers when the
    // candidate is the target's only clause (the background defines none of it) and the
    // background does not change during its searches.
    std::optional<LiteralMemo> memo;
    if (s.table_coverage && !recursive && !has_clauses(prover, target, problem.bank)) {
      ProofLimits limits;
      limits.inferences = s.resolutions;
      limits.depth = s.depth;
      memo.emplace(prover, problem.bank, limits);
      opt.memo = &*memo;
    }

    if (trace)
      *trace << "% target " << pred_text(target) << ": " << pos.size() << " positives, "
             << neg.size() << (th.evalfn == EvalFn::PosOnly ? " random" : " negative")
             << " examples, evalfn " << evalfn_name(th.evalfn) << "\n";

    std::vector<TermId> remaining = pos;
    const size_t first_clause = th.clauses.size();
    // Posonly, non-recursive: the clauses as the revision holds them (see Reviser::revise).
    const bool revising = th.evalfn == EvalFn::PosOnly && !recursive;
    Reviser reviser{pos, neg, heads, body, prover, tester, problem.bank, so, opt, target, trace,
                    run};
    reviser.nodes = th.revision_nodes;
    std::vector<HeldClause> held;
    std::vector<TermId> given_up;  // seeds no clause covered (yet)
    while (true) {  // passes over the seeds (one unless the target is recursive)
      const size_t clauses_before_pass = th.clauses.size();
      while (!remaining.empty() && !run.reached(th.nodes + reviser.nodes)) {
        TermId seed = remaining.front();
        if (progress) progress(target, remaining.size() + given_up.size(), pos.size());
        // A recursive call in the bottom clause is answered by the other positives (never by
        // the seed itself, which would make the clause a tautology) and the clauses learned
        // so far; coverage is then tested against the background and the hypothesis only.
        if (recursive) {
          std::vector<TermId> others;
          for (TermId e : pos)
            if (e != seed) others.push_back(e);
          prover.assume_facts(others, problem.bank);
        }
        std::optional<BottomClause> bottom = saturate_seed(seed, heads, body, prover, problem.bank, so);
        if (recursive) prover.withdraw_facts();
        if (!bottom) {
          given_up.push_back(seed);
          remaining.erase(remaining.begin());
          continue;
        }
        th.background_calls += bottom->calls;
        if (bottom->truncated)
          th.notes.push_back("bottom clause of " + problem.bank.text(seed) +
                             " truncated at " + std::to_string(bottom->body.size()) + " literals");
        if (bottom->limit_hits)
          th.notes.push_back(std::to_string(bottom->limit_hits) + " background calls for " +
                             problem.bank.text(seed) + " stopped at a proof limit");
        for (const auto& e : bottom->errors)
          th.notes.push_back("a background call for " + problem.bank.text(seed) + " raised " + e);
        if (trace)
          *trace << "% seed " << problem.bank.text(seed) << ", bottom clause ("
                 << bottom->body.size() << " literals, " << bottom->calls << " calls):\n% "
                 << [&] {
                      std::string t = bottom_text(*bottom, problem.bank), o;
                      for (char c : t) { o += c; if (c == '\n') o += "% "; }
                      return o;
                    }()
                 << "\n";
        // Posonly scores a clause by every open positive it covers: the seeds given up so
        // far are tested too (after the remaining ones, so the seed stays first).
        std::vector<TermId> search_pos = remaining;
        if (th.evalfn == EvalFn::PosOnly) {
          search_pos.insert(search_pos.end(), given_up.begin(), given_up.end());
          opt.score.open_positives = static_cast<double>(search_pos.size());
          opt.score.theory_positives = static_cast<double>(pos.size() - search_pos.size());
        }
        run.limit(opt, s.nodes, th.nodes + reviser.nodes);
        SearchResult r = search_clause(*bottom, search_pos, neg, tester, problem.bank, opt);
        run.after(r, opt, s.nodes);
        th.nodes += r.nodes;
        th.limit_proofs += r.limit_proofs;
        for (const std::string& n : r.lazy_notes)
          if (std::find(th.notes.begin(), th.notes.end(), n) == th.notes.end())
            th.notes.push_back(n);
        if (r.node_limit && opt.nodes == s.nodes)
          th.notes.push_back("search from " + problem.bank.text(seed) + " stopped at nodes=" +
                             std::to_string(s.nodes));
        if (r.time_limit)
          th.notes.push_back("search from " + problem.bank.text(seed) + " stopped at searchtime");
        bool seed_covered = false;
        if (r.best)
          for (uint32_t k : r.best->result.pos) seed_covered = seed_covered || k == 0;
        if (!r.best || !seed_covered) {
          given_up.push_back(seed);
          remaining.erase(remaining.begin());
          continue;
        }
        LearnedClause lc = learned_clause(*bottom, *r.best, target, r.nodes, problem.bank);
        if (revising) held.push_back(reviser.hold(std::move(*bottom), *r.best, r.nodes));
        if (trace) *trace << "% accepted: " << lc.text << "\n";
        std::vector<bool> drop(search_pos.size(), false);
        for (uint32_t k : r.best->result.pos) drop[k] = true;
        std::vector<TermId> next, still_given_up;
        for (size_t k = 0; k < search_pos.size(); ++k) {
          if (drop[k]) continue;
          if (k < remaining.size()) next.push_back(search_pos[k]);
          else still_given_up.push_back(search_pos[k]);
        }
        remaining = std::move(next);
        if (th.evalfn == EvalFn::PosOnly) given_up = std::move(still_given_up);
        if (recursive) prover.add_to_background(lc.clause, problem.bank);
        if (opt.theory_cover)
          for (uint32_t k : r.best->result.neg)
            if (!theory_cover[k]) {
              theory_cover[k] = true;
              opt.score.theory_tuples += 1;
            }
        th.clauses.push_back(std::move(lc));
      }
      if (!run.stopped.empty()) {  // the seeds not searched stay open
        given_up.insert(given_up.end(), remaining.begin(), remaining.end());
        remaining.clear();
        break;
      }
      // A recursive clause found later can cover a seed given up earlier (its base case was
      // missing then): while a pass adds clauses, retry the seeds the theory still misses.
      if (!recursive || given_up.empty() || th.clauses.size() == clauses_before_pass) break;
      std::vector<Proof> proofs;
      tester.test(th.clauses.back().clause, given_up, problem.bank, proofs);
      for (size_t k = 0; k < given_up.size(); ++k)
        if (proofs[k] != Proof::Proved) remaining.push_back(given_up[k]);
      given_up.clear();
      if (remaining.empty()) break;
    }
    opt.nodes = s.nodes;
    if (revising && !held.empty() && run.stopped.empty()) {
      reviser.opt = opt;
      reviser.opt.theory_cover = nullptr;
      reviser.others = th.nodes;
      reviser.revise(held);
      th.clauses.resize(first_clause);
      std::vector<bool> covered(pos.size(), false);
      for (HeldClause& h : held) {
        for (uint32_t k : h.pos) covered[k] = true;
        th.clauses.push_back(std::move(h.lc));
      }
      // The seeds given up that stay open, then those the revision left open.
      std::vector<TermId> open;
      for (TermId e : given_up)
        if (!covered[static_cast<size_t>(std::find(pos.begin(), pos.end(), e) - pos.begin())]) open.push_back(e);
      for (size_t k = 0; k < pos.size(); ++k)
        if (!covered[k] && std::find(given_up.begin(), given_up.end(), pos[k]) == given_up.end())
          open.push_back(pos[k]);
      given_up = std::move(open);
    }
    th.revision_nodes = reviser.nodes;  // with the covering's tests of accepted clauses
    if (!recursive) reduce_theory(th, first_clause, pos, tester, problem.bank, trace);
    else reduce_recursive_theory(th, first_clause, pos, prover, tester, problem.bank, trace);
    // A seed given up early (its own clauses scored too little) may be covered by a clause
    // found from a later seed, which was scored on the open positives only: the theory
    // covers it, so it is not reported as uncovered.
    if (!revising && !given_up.empty() && th.clauses.size() > first_clause) {
      std::vector<bool> hit(given_up.size(), false);
      std::vector<Proof> proofs;
      for (size_t c = first_clause; c < th.clauses.size(); ++c) {
        tester.test(th.clauses[c].clause, given_up, problem.bank, proofs);
        for (size_t k = 0; k < given_up.size(); ++k) hit[k] = hit[k] || proofs[k] == Proof::Proved;
      }
      for (size_t k = 0; k < given_up.size(); ++k)
        if (!hit[k]) th.uncovered.push_back(given_up[k]);
    } else {
      for (TermId e : given_up) th.uncovered.push_back(e);
    }
    // What is learned for one target is background for the next.
    if (!recursive)
      for (size_t k = first_clause; k < th.clauses.size(); ++k)
        prover.add_to_background(th.clauses[k].clause, problem.bank);
  }
  th.stopped = run.stopped;
  if (!th.stopped.empty()) {
    const std::string limit = th.stopped == "timelimit"
                                  ? "timelimit=" + fmt(s.timelimit) + " s"
                                  : "total_nodes=" + std::to_string(s.total_nodes);
    th.notes.push_back(
        "learning stopped at " + limit + ": the clauses accepted until then" +
        (unsearched ? ", " + std::to_string(unsearched) + " positives of targets not searched"
                    : std::string()));
  }
  th.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return th;
}

std::string theory_to_prolog(const Theory& t, const Problem& problem) {
  std::string out = "% learned by ilp learn: evalfn " + std::string(evalfn_name(t.evalfn));
  const bool none_searched = t.sampled_targets.empty() && t.exact_targets.empty();
  if (t.evalfn == EvalFn::PosOnly && none_searched && !t.stopped.empty() && !t.negatives)
    out += ", stopped before any target was searched";
  else if (t.evalfn == EvalFn::PosOnly && none_searched)
    out += ", " + std::to_string(t.negatives) + " negative examples of lgg targets";
  else if (t.evalfn == EvalFn::PosOnly && t.sampled_targets.empty())
    out += ", generality counted exactly over all " + std::to_string(t.random) + " head tuples";
  else if (t.evalfn == EvalFn::PosOnly)
    out += ", " + std::to_string(t.random) + " random examples (seed " +
           std::to_string(problem.settings.seed) + ")" +
           (t.exact_targets.empty() ? "" : " and exact universes");
  else
    out += ", " + std::to_string(t.negatives) + " negative examples";
  size_t covered = t.positives - std::min(t.positives, t.uncovered.size());
  out += "; " + std::to_string(covered) + " of " + std::to_string(t.positives) +
         " positives covered\n";
  for (const LearnedClause& c : t.clauses) {
    out += "% pos " + std::to_string(c.positives) + ", " +
           (t.evalfn != EvalFn::PosOnly || c.lgg_positives ? "neg "
            : std::find(t.exact_targets.begin(), t.exact_targets.end(), c.target) != t.exact_targets.end()
                ? "tuples "
                : "random ") +
           std::to_string(c.negatives) +
           ", length " + std::to_string(c.length) + ", score " + fmt(c.score) + ", nodes " +
           std::to_string(c.nodes) + ", seed " + c.seed +
           (c.lgg_positives ? ", lgg of " + std::to_string(c.lgg_positives) + " positive" +
                                  (c.lgg_positives == 1 ? "" : "s")
                            : std::string()) +
           "\n";
    out += c.text + "\n";
  }
  if (!t.uncovered.empty()) {
    out += "% uncovered positives (" + std::to_string(t.uncovered.size()) + "):\n";
    for (TermId e : t.uncovered) out += "%   " + problem.bank.text(e) + ".\n";
  }
  for (const std::string& w : t.warnings) out += "% warning: " + w + "\n";
  for (const std::string& n : t.notes) out += "% note: " + n + "\n";
  return out;
}

std::string theory_summary(const Theory& t) {
  size_t covered = t.positives - std::min(t.positives, t.uncovered.size());
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "ilp learn: %zu clause%s, %zu/%zu positives covered, %llu nodes, %s, %.3f s",
                t.clauses.size(), t.clauses.size() == 1 ? "" : "s", covered, t.positives,
                static_cast<unsigned long long>(t.nodes), std::string(evalfn_name(t.evalfn)).c_str(),
                t.seconds);
  return t.stopped.empty() ? std::string(buf) : std::string(buf) + ", stopped at " + t.stopped;
}

}  // namespace onlooker::logic::learn
