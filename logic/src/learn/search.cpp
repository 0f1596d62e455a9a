// Best-first branch-and-bound over the subsets of a bottom clause's body.
#include "onlooker/logic/learn/search.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cmath>
#include <functional>
#include <map>
#include <ostream>
#include <queue>
#include <set>

namespace onlooker::logic::learn {

Clause candidate_clause(const BottomClause& bottom, std::span<const uint32_t> literals) {
  Clause c;
  c.head = bottom.head;
  c.body.reserve(literals.size());
  for (uint32_t k : literals) c.body.push_back(bottom.body[k].atom);
  return c;
}

std::string clause_text(const Clause& c, const TermBank& bank) {
  std::vector<uint32_t> order;
  pattern_vars(c.head, order);
  for (const Pat& b : c.body) pattern_vars(b, order);
  uint32_t top = 0;
  for (uint32_t v : order) top = std::max(top, v + 1);
  std::vector<std::string> names(top);
  for (size_t k = 0; k < order.size(); ++k) names[order[k]] = var_letter_name(static_cast<uint32_t>(k));
  std::string out = pattern_text(c.head, bank, names);
  if (!c.body.empty()) {
    out += " :- ";
    for (size_t k = 0; k < c.body.size(); ++k) {
      if (k) out += ", ";
      out += pattern_text(c.body[k], bank, names);
    }
  }
  return out + ".";
}

std::vector<uint32_t> literal_order(const BottomClause& bottom, std::vector<uint32_t> set) {
  std::sort(set.begin(), set.end());
  std::vector<uint32_t> out;
  std::vector<bool> bound(bottom.var_count(), false);
  for (uint32_t v : bottom.head_inputs) bound[v] = true;
  while (!set.empty()) {
    size_t pick = set.size();
    for (size_t k = 0; k < set.size() && pick == set.size(); ++k) {
      bool ok = true;
      for (uint32_t v : bottom.body[set[k]].inputs) ok = ok && bound[v];
      if (ok) pick = k;
    }
    if (pick == set.size()) pick = 0;  // not reached for a set of the lattice
    for (uint32_t v : bottom.body[set[pick]].outputs) bound[v] = true;
    out.push_back(set[pick]);
    set.erase(set.begin() + static_cast<long>(pick));
  }
  return out;
}

namespace {

constexpr double kEps = 1e-9;
constexpr uint32_t kNoLiteral = UINT32_MAX;

struct Node {
  std::vector<uint32_t> lits;
  TestResult res;
  double score = 0, bound = 0, priority = 0;
  uint64_t seq = 0;
  std::vector<bool> bound_vars;
  std::vector<uint32_t> key;  // the literals' ranks (see literal_rank_), sorted
  size_t h = 0;               // fewest further literals that bind the head's outputs
  size_t fresh = 0;           // the negatives the score counts (see Searcher::fresh)
  bool acceptable = false;
  uint32_t added = kNoLiteral;  // the literal this refinement added to its parent
  // While the node waits in the queue, res.neg as a bitset over the examples when that is
  // smaller (more than one example in 32 covered): see pack().
  std::vector<uint64_t> neg_bits;
  bool packed = false;
};

// True when a is a better clause than b: higher score, then fewer literals, then the
// smaller sorted list of literal ranks. Ranks order literals by their text, head variables
// named by their place in the head and the others by the seed term and type they stand
// for, so the choice among equally good clauses does not depend on the order of the mode
// declarations.
bool better(const Node& a, const Node& b) {
  if (a.score > b.score + kEps) return true;
  if (a.score < b.score - kEps) return false;
  if (a.lits.size() != b.lits.size()) return a.lits.size() < b.lits.size();
  return a.key < b.key;
}

class Searcher {
 public:
  Searcher(BottomClause& b, std::span<const TermId> pos, std::span<const TermId> neg,
           CoverageTester& tester, const TermBank& bank, const SearchOptions& o)
      : b_(b), pos_(pos), neg_(neg), tester_(tester), bank_(bank), o_(o) {
    // Head variables are named A, B, ... by their place in the head, body variables by the
    // seed term and type they stand for, after "_" (which sorts after the letters, so a
    // literal on head variables comes first).
    std::vector<std::string> names(b_.var_count());
    std::vector<uint32_t> head_order;
    pattern_vars(b_.head, head_order);
    for (uint32_t v = 0; v < b_.var_count(); ++v)
      names[v] = "_" + bank_.text(b_.var_term[v]) + "/" + std::string(atom_name(b_.var_type[v]));
    for (size_t k = 0; k < head_order.size(); ++k)
      names[head_order[k]] = var_letter_name(static_cast<uint32_t>(k));
    std::vector<std::pair<std::string, uint32_t>> texts;
    for (uint32_t j = 0; j < b_.body.size(); ++j)
      texts.push_back({pattern_text(b_.body[j].atom, bank_, names), j});
    std::sort(texts.begin(), texts.end());
    literal_rank_.assign(b_.body.size(), 0);
    // Even ranks for the bottom clause's literals, odd ones for lazy literals the search
    // appends (between the texts they sort between).
    for (uint32_t r = 0; r < texts.size(); ++r) {
      literal_rank_[texts[r].second] = 2 * r;
      sorted_texts_.push_back(texts[r].first);
    }
    rank_names_ = names;
    original_size_ = static_cast<uint32_t>(b_.body.size());
    if (o_.lazy_bank) hole_ = o_.lazy_bank->atom("#");
    std::vector<uint32_t> hv;
    pattern_vars(b_.head, hv);
    head_var_.assign(b_.var_count(), false);
    for (uint32_t v : hv) head_var_[v] = true;
    recursive_lit_.assign(b_.body.size(), false);
    for (uint32_t j = 0; j < b_.body.size(); ++j)
      for (const PredKey& t : o_.recursive)
        if (pred_of(b_.body[j].atom, bank_) == t) recursive_lit_[j] = true;
  }

  SearchResult run() {
    start_ = std::chrono::steady_clock::now();
    if (o_.trace) *o_.trace << "% search: " << pos_.size() << " positives, " << neg_.size()
                            << (o_.score.fn == EvalFn::PosOnly ? " random" : " negative")
                            << " examples\n";
    Node root;
    root.bound_vars.assign(b_.var_count(), false);
    for (uint32_t v : b_.head_inputs) root.bound_vars[v] = true;
    std::vector<uint32_t> all_pos(pos_.size()), all_neg(neg_.size());
    for (uint32_t k = 0; k < all_pos.size(); ++k) all_pos[k] = k;
    for (uint32_t k = 0; k < all_neg.size(); ++k) all_neg[k] = k;
    evaluate(root, all_pos, all_neg);
    consider(root);
    auto cmp = [this](uint32_t x, uint32_t y) {  // priority_queue: true = x after y
      const Node& a = nodes_[x];
      const Node& c = nodes_[y];
      if (a.priority != c.priority) return a.priority < c.priority;
      if (a.score != c.score) return a.score < c.score;
      if (a.lits.size() != c.lits.size()) return a.lits.size() > c.lits.size();
      return a.seq > c.seq;
    };
    std::priority_queue<uint32_t, std::vector<uint32_t>, decltype(cmp)> open(cmp);
    nodes_.push_back(std::move(root));
    if (expandable(nodes_[0])) open.push(0);
    while (!open.empty() && !stop_) {
      uint32_t ni = open.top();
      open.pop();
      unpack(nodes_[ni]);
      if (promising(nodes_[ni])) expand(ni, open);
      // A node is popped once: its refinements are made, or none can beat the best, so the
      // examples it covers are not needed again (best_ holds its own copy). A universe of
      // 10^6 tuples is up to 4 MB a node.
      release(nodes_[ni].res);
    }
    if (o_.trace)
      *o_.trace << "% search: " << evaluated_ << " nodes, " << table_nodes_ << " from tables, "
                << memo_nodes_ << " over memoised answers, " << memo_open_
                << " examples the memo left to the engine\n";
    SearchResult r;
    r.nodes = evaluated_;
    r.limit_proofs = limit_proofs_;
    r.node_limit = node_limit_;
    r.time_limit = time_limit_ && !deadline_;
    r.deadline = deadline_;
    r.table_nodes = table_nodes_;
    r.memo_nodes = memo_nodes_;
    r.lazy_notes = lazy_notes_;
    if (best_) {
      Candidate c;
      c.literals = best_->lits;
      c.result = best_->res;
      c.score = best_->score;
      r.best = std::move(c);
    }
    return r;
  }

 private:
  static void release(TestResult& r) {
    std::vector<uint32_t>().swap(r.pos);
    std::vector<uint32_t>().swap(r.neg);
  }

  // The negatives (under posonly: the generality examples) a queued node covers, held in
  // the smaller of two forms until the node is expanded: the sorted indices (4 bytes each)
  // or one bit per example. Every open node holds a list, and near the root most cover a
  // large part of a universe of up to 10^6 tuples (Connect Four from three recordings:
  // 1,300 open nodes, 2.7 GB as lists).
  void pack(Node& n) const {
    const size_t words = (neg_.size() + 63) / 64;
    if (n.res.neg.size() * sizeof(uint32_t) <= words * sizeof(uint64_t)) return;
    if (!std::is_sorted(n.res.neg.begin(), n.res.neg.end())) return;
    n.neg_bits.assign(words, 0);
    for (uint32_t k : n.res.neg) n.neg_bits[k / 64] |= uint64_t{1} << (k % 64);
    std::vector<uint32_t>().swap(n.res.neg);
    n.packed = true;
  }

  void unpack(Node& n) const {
    if (!n.packed) return;
    for (size_t w = 0; w < n.neg_bits.size(); ++w)
      for (uint64_t b = n.neg_bits[w]; b; b &= b - 1)
        n.res.neg.push_back(static_cast<uint32_t>(w * 64 + std::countr_zero(b)));
    std::vector<uint64_t>().swap(n.neg_bits);
    n.packed = false;
  }

  bool expandable(const Node& n) const {
    if (n.res.p() == 0) return false;
    if (n.lits.size() + 2 > o_.clauselength) return false;
    return promising(n);
  }

  // Whether some refinement of `n` could be better than the best clause so far: every
  // refinement has at least max(1, h) more literals and scores at most n.bound.
  bool promising(const Node& n) const {
    if (!best_) return true;
    if (n.bound > best_->score + kEps) return true;
    if (n.bound < best_->score - kEps) return false;
    return n.lits.size() + std::max<size_t>(1, n.h) <= best_->lits.size();  // a tie, shorter or as long
  }

  // Whether `lits` plus `extra`, minus `skip` (UINT32_MAX: none), is a clause of the lattice:
  // some order of its literals has each literal's inputs bound by the head or earlier ones.
  bool valid_set(const std::vector<uint32_t>& lits, uint32_t extra, uint32_t skip) {
    scratch_bound_.assign(b_.var_count(), false);
    for (uint32_t v : b_.head_inputs) scratch_bound_[v] = true;
    scratch_todo_.clear();
    for (uint32_t j : lits)
      if (j != skip) scratch_todo_.push_back(j);
    if (extra != skip) scratch_todo_.push_back(extra);
    bool grew = true;
    while (!scratch_todo_.empty() && grew) {
      grew = false;
      for (size_t k = 0; k < scratch_todo_.size();) {
        const BottomLiteral& l = b_.body[scratch_todo_[k]];
        bool ok = true;
        for (uint32_t v : l.inputs) ok = ok && scratch_bound_[v];
        if (!ok) { ++k; continue; }
        for (uint32_t v : l.outputs) scratch_bound_[v] = true;
        scratch_todo_[k] = scratch_todo_.back();
        scratch_todo_.pop_back();
        grew = true;
      }
    }
    return scratch_todo_.empty();
  }

  std::vector<uint32_t> clause_order(std::vector<uint32_t> set) const { return literal_order(b_, std::move(set)); }

  // Progol's h: the fewest further literals needed to bind every head output.
  size_t needed(const Node& n) const {
    std::vector<bool> have = n.bound_vars;
    size_t layers = 0;
    while (true) {
      bool all = true;
      for (uint32_t v : b_.head_outputs) all = all && have[v];
      if (all) return layers;
      std::vector<bool> next = have;
      bool grew = false;
      for (const BottomLiteral& l : b_.body) {
        bool ok = true;
        for (uint32_t v : l.inputs) ok = ok && have[v];
        if (!ok) continue;
        for (uint32_t v : l.outputs)
          if (!next[v]) { next[v] = true; grew = true; }
      }
      if (!grew) return 1000;  // cannot be completed
      have = std::move(next);
      ++layers;
    }
  }

  // --- literal tables ---------------------------------------------------------------------
  // The examples grouped by their values of the head variables `vars` (sorted): of[e] is
  // the group of example e (groups numbered by first appearance), count the number of groups.
  struct Classes {
    std::vector<uint32_t> of;
    uint32_t count = 0;
  };
  const Classes& classes(std::vector<uint32_t> vars) {
    std::sort(vars.begin(), vars.end());
    auto [it, added] = classes_.try_emplace(vars);
    Classes& c = it->second;
    if (!added) return c;
    // One variable at a time: a group is a group of the variables before and a value,
    // numbered through an open-addressing map of those pairs (at most half full).
    const size_t ne = head_match_.size();
    c.of.assign(ne, 0);
    c.count = ne ? 1 : 0;
    int bits = 1;
    while ((size_t{1} << bits) < 2 * ne) ++bits;
    const size_t mask = (size_t{1} << bits) - 1;
    std::vector<uint64_t>& keys = group_keys_;
    std::vector<uint32_t>& ids = group_ids_;  // UINT32_MAX: a free slot
    if (ids.size() < mask + 1) {
      keys.resize(mask + 1);
      ids.assign(mask + 1, UINT32_MAX);
    }
    std::vector<size_t>& used = group_slots_;
    for (uint32_t v : vars) {
      used.clear();
      for (size_t e = 0; e < ne; ++e) {
        const uint64_t key = (static_cast<uint64_t>(c.of[e]) << 32) | head_val(e, v);
        size_t slot = ((key * 0x9e3779b97f4a7c15ULL) >> (64 - bits)) & mask;
        while (ids[slot] != UINT32_MAX && keys[slot] != key) slot = (slot + 1) & mask;
        if (ids[slot] == UINT32_MAX) {
          keys[slot] = key;
          ids[slot] = static_cast<uint32_t>(used.size());
          used.push_back(slot);
        }
        c.of[e] = ids[slot];
      }
      c.count = static_cast<uint32_t>(used.size());
      for (size_t slot : used) ids[slot] = UINT32_MAX;
    }
    return c;
  }

  // A literal's answers, one call per group of examples that agree on the literal's head
  // variables (many agree when posonly counts a whole universe).
  struct Table {
    bool built = false, usable = false;
    std::vector<uint32_t> free_vars;  // the literal's variables not in the head
    const Classes* groups = nullptr;  // the examples grouped by the literal's head variables
    std::vector<uint8_t> status;      // per group: 0 fails, 1 one answer
    std::vector<TermId> values;       // per group: the values of free_vars
  };

  TermId example_at(size_t e) const { return e < pos_.size() ? pos_[e] : neg_[e - pos_.size()]; }

  // Example e's values of the bottom clause's variables (unset = UINT32_MAX).
  std::span<const TermId> head_row(size_t e) const {
    return {head_vals_.data() + e * b_.var_count(), b_.var_count()};
  }
  TermId head_val(size_t e, uint32_t v) const { return head_vals_[e * b_.var_count() + v]; }

  void build_head_values() {
    const size_t ne = pos_.size() + neg_.size(), nv = b_.var_count();
    head_vals_.assign(ne * nv, UINT32_MAX);
    head_match_.assign(ne, false);
    std::vector<TermId> vals(nv);
    for (size_t e = 0; e < ne; ++e) {
      std::fill(vals.begin(), vals.end(), UINT32_MAX);
      head_match_[e] = match(b_.head, example_at(e), bank_, vals);
      std::copy(vals.begin(), vals.end(), head_vals_.begin() + static_cast<long>(e * nv));
    }
  }

  Table& table(uint32_t j) {
    Table& t = tables_[j];
    if (t.built) return t;
    t.built = true;
    const BottomLiteral& l = b_.body[j];
    if (l.depth != 1 || recursive_lit_[j]) return t;
    std::vector<uint32_t> vars;
    pattern_vars(l.atom, vars);
    std::vector<uint32_t> head_vars;
    for (uint32_t v : vars) (is_head_var_[v] ? head_vars : t.free_vars).push_back(v);
    // The call depends only on the literal's head variables: one call per group.
    t.groups = &classes(head_vars);
    const size_t nf = t.free_vars.size();
    t.status.assign(t.groups->count, 0);
    t.values.assign(t.groups->count * nf, UINT32_MAX);
    std::vector<bool> called(t.groups->count, false);
    std::vector<uint32_t> num(b_.var_count(), UINT32_MAX);
    for (size_t k = 0; k < nf; ++k) num[t.free_vars[k]] = static_cast<uint32_t>(k);
    for (size_t e = 0; e < head_match_.size(); ++e) {
      if (!head_match_[e]) continue;  // the head does not match: never covered
      const uint32_t g = t.groups->of[e];
      if (called[g]) continue;
      called[g] = true;
      Pat goal = substitute(l.atom, head_row(e), num);
      CallAnswers a = o_.table_prover->call(goal, static_cast<uint32_t>(nf), 2, *o_.table_bank);
      if (a.limit_hit || !a.error.empty() || a.rows.size() > 1) return t;  // not usable
      if (a.rows.size() == 1) {
        t.status[g] = 1;
        std::copy(a.rows[0].begin(), a.rows[0].end(), t.values.begin() + static_cast<long>(g * nf));
      }
    }
    t.usable = true;
    return t;
  }

  static Pat substitute(const Pat& p, std::span<const TermId> head,
                        const std::vector<uint32_t>& num) {
    switch (p.kind) {
      case Pat::Kind::Var:
        return num[p.id] != UINT32_MAX ? Pat::var(num[p.id]) : Pat::constant(head[p.id]);
      case Pat::Kind::Const: return p;
      case Pat::Kind::Struct: {
        std::vector<Pat> args;
        for (const Pat& a : p.args) args.push_back(substitute(a, head, num));
        return Pat::structure(p.name, std::move(args));
      }
    }
    return p;
  }

  // How a node's literals are tested from their tables on an example: the answers of the
  // literals in `check` must exist, and each free variable's value is bound (`bind`) or
  // compared with the value bound before.
  struct CoverPlan {
    std::vector<const Table*> lits;
    std::vector<uint32_t> check;  // indices into lits
    struct Step {
      uint32_t lit, k, slot;
      bool bind;
    };
    std::vector<Step> steps;
    uint32_t slots = 0;
    bool head = true;  // whether the head's match is checked too
  };

  // The plan of the whole clause `lits`.
  void plan_cover(const std::vector<uint32_t>& lits, CoverPlan& plan) {
    plan = CoverPlan{};
    std::vector<std::pair<uint32_t, uint32_t>> slot_of;  // variable -> slot
    for (uint32_t i = 0; i < lits.size(); ++i) {
      const Table& t = tables_[lits[i]];
      plan.lits.push_back(&t);
      plan.check.push_back(i);
      for (uint32_t k = 0; k < t.free_vars.size(); ++k) {
        const uint32_t v = t.free_vars[k];
        auto it = std::find_if(slot_of.begin(), slot_of.end(),
                               [v](auto& pr) { return pr.first == v; });
        if (it == slot_of.end()) {
          slot_of.push_back({v, static_cast<uint32_t>(slot_of.size())});
          plan.steps.push_back({i, k, slot_of.back().second, true});
        } else {
          plan.steps.push_back({i, k, it->second, false});
        }
      }
    }
    plan.slots = static_cast<uint32_t>(slot_of.size());
  }

  // The plan of `lits` on examples its parent (lits without `added`) covers, the parent
  // tested from the tables: on those the parent's literals hold with one value for each of
  // their variables, so only `added` is tested, its free variables against the values the
  // parent's literals give them.
  void plan_refinement(const std::vector<uint32_t>& lits, uint32_t added, CoverPlan& plan) {
    plan = CoverPlan{};
    plan.head = false;
    const Table& t = tables_[added];
    plan.lits.push_back(&t);
    plan.check.push_back(0);
    for (uint32_t k = 0; k < t.free_vars.size(); ++k) {
      const uint32_t v = t.free_vars[k];
      for (uint32_t j : lits) {
        if (j == added) continue;
        const Table& u = tables_[j];
        auto at = std::find(u.free_vars.begin(), u.free_vars.end(), v);
        if (at == u.free_vars.end()) continue;
        const uint32_t slot = plan.slots++;
        plan.lits.push_back(&u);
        plan.steps.push_back({static_cast<uint32_t>(plan.lits.size() - 1),
                              static_cast<uint32_t>(at - u.free_vars.begin()), slot, true});
        plan.steps.push_back({0, k, slot, false});
        break;
      }
    }
  }

  bool table_covers(const CoverPlan& plan, size_t e) {
    if (plan.head && !head_match_[e]) return false;
    group_.resize(plan.lits.size());
    for (size_t i = 0; i < plan.lits.size(); ++i) group_[i] = plan.lits[i]->groups->of[e];
    for (uint32_t i : plan.check)
      if (plan.lits[i]->status[group_[i]] == 0) return false;
    slot_vals_.resize(plan.slots);
    for (const CoverPlan::Step& st : plan.steps) {
      const Table& t = *plan.lits[st.lit];
      const TermId x = t.values[group_[st.lit] * t.free_vars.size() + st.k];
      if (st.bind) slot_vals_[st.slot] = x;
      else if (slot_vals_[st.slot] != x) return false;
    }
    return true;
  }

  void ensure_head_values() {
    if (head_built_) return;
    head_built_ = true;
    is_head_var_.assign(b_.var_count(), false);
    std::vector<uint32_t> hv;
    pattern_vars(b_.head, hv);
    for (uint32_t v : hv) is_head_var_[v] = true;
    build_head_values();
    tables_.assign(b_.body.size(), Table{});
  }

  // True when the node was tested from the tables.
  bool evaluate_by_tables(Node& n, const std::vector<uint32_t>& pos_idx,
                          const std::vector<uint32_t>& neg_idx) {
    if (!o_.table_prover || !o_.table_bank) return false;
    ensure_head_values();
    for (uint32_t j : n.lits)
      if (!table(j).usable) return false;
    // A refinement is given the examples its parent covers (expand), the parent tested
    // from the tables too (its literals are the child's but one).
    if (n.added != kNoLiteral) plan_refinement(n.lits, n.added, plan_);
    else plan_cover(n.lits, plan_);
    n.res = TestResult{};
    auto select = [&](const std::vector<uint32_t>& idx, size_t offset, std::vector<uint32_t>& out) {
      hits_.resize(idx.size());
      size_t m = 0;
      if (!plan_.head) {  // a refinement's plan: steps are (bind, compare) pairs
        const Table& t = *plan_.lits[0];
        const uint32_t* of = t.groups->of.data();
        const uint8_t* status = t.status.data();
        const size_t nf = t.free_vars.size();
        for (uint32_t k : idx) {
          const size_t e = offset + k;
          const uint32_t g = of[e];
          if (!status[g]) continue;
          bool ok = true;
          for (size_t q = 0; q < plan_.steps.size() && ok; q += 2) {
            const CoverPlan::Step& b = plan_.steps[q];
            const Table& u = *plan_.lits[b.lit];
            ok = u.values[u.groups->of[e] * u.free_vars.size() + b.k] ==
                 t.values[g * nf + plan_.steps[q + 1].k];
          }
          if (ok) hits_[m++] = k;
        }
      } else {
        for (uint32_t k : idx)
          if (table_covers(plan_, offset + k)) hits_[m++] = k;
      }
      out.assign(hits_.begin(), hits_.begin() + static_cast<long>(m));
    };
    select(pos_idx, 0, n.res.pos);
    select(neg_idx, pos_.size(), n.res.neg);
    ++table_nodes_;
    return true;
  }

  // True when the node was tested over the memo (the examples it left open by the tester).
  bool evaluate_by_memo(Node& n, const std::vector<uint32_t>& pos_idx,
                        const std::vector<uint32_t>& neg_idx) {
    if (!o_.memo || !o_.memo->usable()) return false;
    for (uint32_t j : n.lits)
      if (recursive_lit_[j]) return false;
    ensure_head_values();
    body_.clear();
    for (uint32_t j : n.lits) body_.push_back(&b_.body[j].atom);
    const LiteralMemo::Body body = o_.memo->prepare(body_, is_head_var_);
    const size_t np = pos_idx.size();
    verdict_.assign(np + neg_idx.size(), Proof::Failed);
    open_.clear();
    open_at_.clear();
    // The walk reads only the head variables in body.given: examples that agree on them
    // share one walk.
    const Classes& cl = classes(body.given);
    ++stamp_;
    if (seen_.size() < cl.count) {
      seen_.resize(cl.count, 0);
      seen_verdict_.resize(cl.count);
    }
    for (size_t k = 0; k < verdict_.size(); ++k) {
      size_t e = k < np ? pos_idx[k] : pos_.size() + neg_idx[k - np];
      if (!head_match_[e]) continue;  // the candidate is the target's only clause
      const uint32_t c = cl.of[e];
      if (seen_[c] != stamp_) {
        seen_[c] = stamp_;
        seen_verdict_[c] = o_.memo->covers(body, head_row(e));
      }
      const std::optional<Proof> v = seen_verdict_[c];
      if (v) {
        verdict_[k] = *v;
        continue;
      }
      open_.push_back(example_at(e));
      open_at_.push_back(k);
    }
    memo_open_ += open_.size();
    if (!open_.empty()) {
      proofs_.clear();
      tester_.test(candidate_clause(b_, n.lits), open_, bank_, proofs_);
      for (size_t k = 0; k < open_.size(); ++k) verdict_[open_at_[k]] = proofs_[k];
    }
    n.res = TestResult{};
    for (size_t k = 0; k < verdict_.size(); ++k) {
      if (verdict_[k] == Proof::Limit) ++n.res.limits;
      if (verdict_[k] != Proof::Proved) continue;
      if (k < np) n.res.pos.push_back(pos_idx[k]);
      else n.res.neg.push_back(neg_idx[k - np]);
    }
    limit_proofs_ += n.res.limits;
    ++memo_nodes_;
    return true;
  }

  void evaluate(Node& n, const std::vector<uint32_t>& pos_idx, const std::vector<uint32_t>& neg_idx) {
    // The tables first: they test the empty body too, where the head alone decides.
    if (evaluate_by_tables(n, pos_idx, neg_idx) || evaluate_by_memo(n, pos_idx, neg_idx)) {
      finish(n);
      return;
    }
    Clause c = candidate_clause(b_, n.lits);
    std::vector<TermId> ex;
    ex.reserve(pos_idx.size() + neg_idx.size());
    for (uint32_t k : pos_idx) ex.push_back(pos_[k]);
    for (uint32_t k : neg_idx) ex.push_back(neg_[k]);
    proofs_.clear();
    if (!ex.empty()) tester_.test(c, ex, bank_, proofs_);
    n.res = TestResult{};
    for (size_t k = 0; k < ex.size(); ++k) {
      if (proofs_[k] == Proof::Limit) ++n.res.limits;
      if (proofs_[k] != Proof::Proved) continue;
      if (k < pos_idx.size()) n.res.pos.push_back(pos_idx[k]);
      else n.res.neg.push_back(neg_idx[k - pos_idx.size()]);
    }
    limit_proofs_ += n.res.limits;
    finish(n);
  }

  // The negatives the score counts: under posonly those the theory so far does not cover.
  size_t fresh(const TestResult& r) const {
    if (o_.score.fn != EvalFn::PosOnly || !o_.theory_cover) return r.n();
    const std::vector<bool>& cov = *o_.theory_cover;
    return static_cast<size_t>(std::count_if(r.neg.begin(), r.neg.end(),
                                             [&](uint32_t k) { return k >= cov.size() || !cov[k]; }));
  }

  void finish(Node& n) {
    ++evaluated_;
    n.seq = evaluated_;
    size_t h = needed(n);
    n.h = h;
    n.acceptable = h == 0;
    size_t body = n.lits.size();
    n.fresh = fresh(n.res);
    n.score = clause_score(o_.score, n.res.p(), n.fresh, body);
    n.bound = refinement_bound(o_.score, n.res.p(), n.fresh, body, std::max<size_t>(1, h));
    n.priority = node_priority(o_.score, n.res.p(), n.fresh, body, h);
    if (o_.trace) {
      Clause c = candidate_clause(b_, n.lits);
      *o_.trace << "%   [" << evaluated_ << "] " << clause_text(c, bank_) << "  p=" << n.res.p()
                << " n=" << n.res.n();
      if (n.res.limits) *o_.trace << " limits=" << n.res.limits;
      *o_.trace << " score=" << n.score << (n.acceptable ? "" : " (incomplete)") << "\n";
    }
  }

  void consider(const Node& n) {
    if (!n.acceptable || n.res.p() < o_.minpos || n.res.p() == 0) return;
    if (o_.score.fn != EvalFn::PosOnly) {
      if (n.res.n() > o_.noise) return;
      // As in Progol, a clause must compress (p - n - c >= 0) to be worth more than facts.
      if (o_.score.fn == EvalFn::Compression && n.score < -kEps) return;
      // As in Aleph, whose search starts from the seed kept as a ground fact (p = 1, n = 0):
      // a clause must score more than that seed, p - n > 1.
      if (o_.score.fn == EvalFn::Coverage && n.res.p() <= n.res.n() + 1) return;
      double acc = static_cast<double>(n.res.p()) / static_cast<double>(n.res.p() + n.res.n());
      if (acc + kEps < o_.minacc) return;
    }
    if (!std::isfinite(n.score)) return;
    if (!beats_bare_positives(o_.score, n.res.p(), n.fresh, n.lits.size())) return;
    if (!best_ || better(n, *best_)) {
      best_ = n;
      if (o_.trace) *o_.trace << "%   best so far: [" << n.seq << "] score=" << n.score << "\n";
    }
  }

  bool out_of_time() {
    if (o_.searchtime <= 0 && !o_.deadline) return false;
    const auto now = std::chrono::steady_clock::now();
    if (o_.deadline && now >= *o_.deadline) return deadline_ = true;
    return o_.searchtime > 0 && std::chrono::duration<double>(now - start_).count() > o_.searchtime;
  }

  // The lattice is searched as a tree: each clause (a set of bottom-clause literals that
  // has a valid order) has one parent, the clause without its highest-numbered literal
  // whose removal leaves a valid clause. So every clause within clauselength is reachable
  // and generated once, whatever order its literals' inputs force. A lazy literal is
  // computed for the clause it is added to and appended to the bottom clause (a higher
  // number than any other, and it binds nothing): only lazy literals follow it.
  template <typename Q>
  void expand(uint32_t ni, Q& open) {
    for (uint32_t j = 0; j < original_size_; ++j) {
      const Node& parent = nodes_[ni];
      if (std::find(parent.lits.begin(), parent.lits.end(), j) != parent.lits.end()) continue;
      const BottomLiteral& l = b_.body[j];
      bool ok = true;
      for (uint32_t v : l.inputs) ok = ok && parent.bound_vars[v];
      if (!ok) continue;
      if (l.lazy != Lazy::No) {
        for (uint32_t c : lazy_literals(ni, j)) {
          std::vector<uint32_t> set = nodes_[ni].lits;
          if (std::find(set.begin(), set.end(), c) != set.end()) continue;
          set.push_back(c);
          std::sort(set.begin(), set.end());
          if (!lazy_seen_.insert(std::move(set)).second) continue;  // reached another way
          if (!add_child(ni, c, open)) return;
        }
        continue;
      }
      // j must be the highest removable literal of parent + j.
      for (uint32_t m : parent.lits)
        if (m > j && valid_set(parent.lits, j, m)) { ok = false; break; }
      if (!ok) continue;
      if (!add_child(ni, j, open)) return;
    }
  }

  // Tests parent `ni` + literal `j`; false when a limit stops the search.
  template <typename Q>
  bool add_child(uint32_t ni, uint32_t j, Q& open) {
    if (evaluated_ >= o_.nodes) {
      node_limit_ = stop_ = true;
      return false;
    }
    if (out_of_time()) {
      time_limit_ = stop_ = true;
      return false;
    }
    const Node& parent = nodes_[ni];
    const BottomLiteral& l = b_.body[j];
    Node child;
    std::vector<uint32_t> set = parent.lits;
    set.push_back(j);
    child.lits = clause_order(set);
    child.key.reserve(set.size());
    for (uint32_t x : set) child.key.push_back(literal_rank_[x]);
    std::sort(child.key.begin(), child.key.end());
    child.added = j;
    child.bound_vars = parent.bound_vars;
    for (uint32_t v : l.outputs) child.bound_vars[v] = true;
    // A refinement covers a subset of what its parent covers: test only those (nodes_
    // does not grow during evaluate, so the parent's lists stay valid).
    evaluate(child, parent.res.pos, parent.res.neg);
    consider(child);
    // A literal over head variables only, binding nothing new, that rejects none of the
    // parent's examples holds on every example any refinement covers (its truth depends
    // on the example alone): each refinement of the child covers what the same
    // refinement without it covers, with one literal more. Those are in the tree, so the
    // child is not expanded. (A literal with a body variable is not such a test: in
    // has_car(A,B), short(B) the B of a later literal is restricted to short cars.)
    const Node& par = nodes_[ni];
    if (!recursive_lit_[j] && child.res.pos.size() == par.res.pos.size() &&
        child.res.neg.size() == par.res.neg.size()) {
      bool head_only = true, new_vars = false;
      std::vector<uint32_t> vars;
      pattern_vars(l.atom, vars);
      for (uint32_t v : vars) head_only = head_only && head_var_[v];
      for (uint32_t v : l.outputs) new_vars = new_vars || !par.bound_vars[v];
      if (head_only && !new_vars) return true;
    }
    if (expandable(child)) {
      pack(child);
      nodes_.push_back(std::move(child));
      open.push(static_cast<uint32_t>(nodes_.size() - 1));
    }
    return true;
  }

  // --- lazy literals ----------------------------------------------------------------------

  // The distinct tuples of values `inputs` take when the body `lits` is proved for example
  // `ex` (every answer of the body; inputs the head binds from the head alone).
  std::vector<std::vector<TermId>> input_tuples(const std::vector<uint32_t>& lits,
                                                const std::vector<uint32_t>& inputs, TermId ex) {
    std::vector<TermId> vals(b_.var_count(), UINT32_MAX);
    if (!match(b_.head, ex, bank_, vals)) return {};
    std::vector<std::vector<TermId>> out;
    if (std::all_of(inputs.begin(), inputs.end(),
                    [&](uint32_t v) { return vals[v] != UINT32_MAX; })) {
      std::vector<TermId> t;
      for (uint32_t v : inputs) t.push_back(vals[v]);
      out.push_back(std::move(t));
      return out;
    }
    std::vector<uint32_t> num(b_.var_count(), UINT32_MAX);
    uint32_t n = 0;
    std::optional<Pat> goal;
    for (auto it = lits.rbegin(); it != lits.rend(); ++it) {  // right-nested conjunction
      std::vector<uint32_t> vars;
      pattern_vars(b_.body[*it].atom, vars);
      for (uint32_t v : vars)
        if (vals[v] == UINT32_MAX && num[v] == UINT32_MAX) num[v] = n++;
    }
    for (auto it = lits.rbegin(); it != lits.rend(); ++it) {
      Pat g = substitute(b_.body[*it].atom, vals, num);
      goal = goal ? Pat::structure(intern(","), {std::move(g), std::move(*goal)}) : std::move(g);
    }
    CallAnswers a = o_.lazy_prover->call(*goal, n, o_.recall_star, *o_.lazy_bank);
    note_lazy_error(a, *goal);
    for (const auto& row : a.rows) {
      std::vector<TermId> t;
      for (uint32_t v : inputs) t.push_back(vals[v] != UINT32_MAX ? vals[v] : row[num[v]]);
      if (std::find(out.begin(), out.end(), t) == out.end()) out.push_back(std::move(t));
    }
    return out;
  }

  // The lazy literal `j` with its constants computed for the clause of node `ni`: the
  // indices of the literals appended for it (or found appended before).
  std::vector<uint32_t> lazy_literals(uint32_t ni, uint32_t j) {
    std::vector<uint32_t> out;
    if (!o_.lazy_prover || !o_.lazy_bank) return out;
    const Node& par = nodes_[ni];
    for (uint32_t m : par.lits)
      if (recursive_lit_[m]) return out;  // the background cannot prove such a body
    const BottomLiteral proto = b_.body[j];
    const std::vector<uint32_t> lits = par.lits;
    std::vector<std::vector<std::vector<TermId>>> pv, nv;  // per example: its input tuples
    for (uint32_t k : par.res.pos) pv.push_back(input_tuples(lits, proto.inputs, pos_[k]));
    if (proto.lazy != Lazy::CallPositives)
      for (uint32_t k : par.res.neg) {
        // Posonly: the generality examples the theory so far covers do not count.
        if (o_.score.fn == EvalFn::PosOnly && o_.theory_cover && k < o_.theory_cover->size() &&
            (*o_.theory_cover)[k])
          continue;
        nv.push_back(input_tuples(lits, proto.inputs, neg_[k]));
      }
    std::vector<Pat> atoms = proto.lazy == Lazy::Threshold
                                 ? threshold_atoms(proto, pv, nv, lits.size() + 1)
                                 : called_atoms(proto, pv, nv);
    if (o_.trace) {
      std::vector<uint32_t> with = lits;
      with.push_back(j);
      *o_.trace << "%   lazy " << clause_text(candidate_clause(b_, with), bank_) << " ("
                << pv.size() << " positives, " << nv.size() << " negatives) gives";
      for (const Pat& a : atoms) {
        std::vector<TermId> found;
        hole_values(proto.atom, a, found);
        *o_.trace << " #=";
        for (size_t k = 0; k < found.size(); ++k)
          *o_.trace << (k ? "," : "") << bank_.text(found[k]);
      }
      if (atoms.empty()) *o_.trace << " nothing";
      *o_.trace << "\n";
    }
    for (Pat& a : atoms) {
      uint32_t c = concrete_literal(proto, std::move(a));
      if (std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
    }
    return out;
  }

  // Aleph's protocol: each input place gets [Ps, Ns], the values it takes in the distinct
  // input tuples of the positives and of the negatives (aligned: the k-th elements of
  // two inputs' lists come from one tuple), the # places are left unbound, and each
  // answer (up to the recall) gives their constants.
  std::vector<Pat> called_atoms(const BottomLiteral& proto,
                                const std::vector<std::vector<std::vector<TermId>>>& pv,
                                const std::vector<std::vector<std::vector<TermId>>>& nv) {
    auto distinct = [](const std::vector<std::vector<std::vector<TermId>>>& per) {
      std::vector<std::vector<TermId>> d;
      for (const auto& tuples : per)
        for (const auto& t : tuples)
          if (std::find(d.begin(), d.end(), t) == d.end()) d.push_back(t);
      return d;
    };
    const auto P = distinct(pv), N = distinct(nv);
    TermBank& bank = *o_.lazy_bank;
    std::vector<TermId> lists;  // per input place
    for (size_t q = 0; q < proto.inputs.size(); ++q) {
      std::vector<TermId> ps, ns;
      for (const auto& t : P) ps.push_back(t[q]);
      for (const auto& t : N) ns.push_back(t[q]);
      const TermId pair[2] = {bank.list(ps), bank.list(ns)};
      lists.push_back(bank.list(pair));
    }
    uint32_t holes = 0;
    std::function<Pat(const Pat&)> goal_of = [&](const Pat& p) -> Pat {
      switch (p.kind) {
        case Pat::Kind::Var: {
          size_t q =
              std::find(proto.inputs.begin(), proto.inputs.end(), p.id) - proto.inputs.begin();
          return Pat::constant(lists[q]);
        }
        case Pat::Kind::Const:
          return p.id == hole_ ? Pat::var(holes++) : p;
        case Pat::Kind::Struct: {
          std::vector<Pat> args;
          for (const Pat& a : p.args) args.push_back(goal_of(a));
          return Pat::structure(p.name, std::move(args));
        }
      }
      return p;
    };
    const Pat goal = goal_of(proto.atom);
    const uint64_t max = proto.recall == 0 ? o_.recall_star : proto.recall;
    CallAnswers a = o_.lazy_prover->call(goal, holes, max, bank);
    note_lazy_error(a, goal);
    std::vector<Pat> out;
    for (const auto& row : a.rows) {
      uint32_t h = 0;
      std::function<Pat(const Pat&)> fill = [&](const Pat& p) -> Pat {
        if (p.kind == Pat::Kind::Const && p.id == hole_) return Pat::constant(row[h++]);
        if (p.kind != Pat::Kind::Struct) return p;
        std::vector<Pat> args;
        for (const Pat& x : p.args) args.push_back(fill(x));
        return Pat::structure(p.name, std::move(args));
      };
      out.push_back(fill(proto.atom));
    }
    return out;
  }

  // A comparison `V >= C` or `V =< C` (either side written first): the bound C is one of
  // the values the positives give V (any other bound covers the same positives as the
  // nearest such value on its covering side, and no fewer negatives). An example is
  // covered when one of its values passes. Of those bounds, the ones the clause scores
  // best with (within `noise` first, then score, fewer negatives, more positives),
  // up to the mode's recall.
  std::vector<Pat> threshold_atoms(const BottomLiteral& proto,
                                   const std::vector<std::vector<std::vector<TermId>>>& pv,
                                   const std::vector<std::vector<std::vector<TermId>>>& nv,
                                   size_t body_len) {
    const bool var_first = proto.atom.args[0].kind == Pat::Kind::Var;
    const bool at_least = (atom_name(proto.atom.name) == ">=") == var_first;
    auto number = [&](TermId t, double& d) {
      if (bank_.kind(t) == ast::Kind::Int)
        d = static_cast<double>(bank_.int_value(t));
      else if (bank_.kind(t) == ast::Kind::Float)
        d = bank_.float_value(t);
      else
        return false;
      return std::isfinite(d);
    };
    // Per example its most permissive value: the largest for V >= C, the smallest for V =< C.
    auto extremes = [&](const std::vector<std::vector<std::vector<TermId>>>& per,
                        std::vector<std::pair<double, TermId>>& out) {
      for (const auto& tuples : per) {
        std::optional<std::pair<double, TermId>> e;
        for (const auto& t : tuples) {
          double d;
          if (!number(t[0], d)) continue;
          if (!e || (at_least ? d > e->first : d < e->first)) e = {d, t[0]};
        }
        if (e) out.push_back(*e);
      }
    };
    std::vector<std::pair<double, TermId>> pe, ne;
    extremes(pv, pe);
    extremes(nv, ne);
    std::vector<double> ps, ns;
    for (auto& x : pe) ps.push_back(x.first);
    for (auto& x : ne) ns.push_back(x.first);
    std::sort(ps.begin(), ps.end());
    std::sort(ns.begin(), ns.end());
    auto covered = [&](const std::vector<double>& v, double c) {
      return static_cast<size_t>(at_least ? v.end() - std::lower_bound(v.begin(), v.end(), c)
                                          : std::upper_bound(v.begin(), v.end(), c) - v.begin());
    };
    struct Bound {
      double value;
      TermId term;
      size_t p, n;
      double score;
      bool fits;
    };
    std::vector<Bound> bounds;
    std::sort(pe.begin(), pe.end(), [&](auto& a, auto& b) {
      return a.first != b.first ? a.first < b.first : bank_.compare(a.second, b.second) < 0;
    });
    for (size_t k = 0; k < pe.size(); ++k) {
      if (k && pe[k].first == pe[k - 1].first) continue;
      Bound b{pe[k].first, pe[k].second, covered(ps, pe[k].first), covered(ns, pe[k].first),
              0,           true};
      b.score = clause_score(o_.score, b.p, b.n, body_len);
      b.fits = o_.score.fn == EvalFn::PosOnly || b.n <= o_.noise;
      bounds.push_back(b);
    }
    std::stable_sort(bounds.begin(), bounds.end(), [](const Bound& a, const Bound& b) {
      if (a.fits != b.fits) return a.fits;
      if (std::abs(a.score - b.score) > kEps) return a.score > b.score;
      if (a.n != b.n) return a.n < b.n;
      return a.p > b.p;
    });
    const uint64_t max = proto.recall == 0 ? o_.recall_star : proto.recall;
    std::vector<Pat> out;
    for (size_t k = 0; k < bounds.size() && k < max; ++k) {
      Pat a = proto.atom;
      a.args[var_first ? 1 : 0] = Pat::constant(bounds[k].term);
      out.push_back(std::move(a));
    }
    return out;
  }

  // The constants `filled` has where placeholder `proto` has the atom `#`.
  void hole_values(const Pat& proto, const Pat& filled, std::vector<TermId>& out) const {
    if (proto.kind == Pat::Kind::Const && proto.id == hole_) out.push_back(filled.id);
    if (proto.kind != Pat::Kind::Struct) return;
    for (size_t k = 0; k < proto.args.size(); ++k) hole_values(proto.args[k], filled.args[k], out);
  }

  // A lazy call that raised an error or hit a proof limit gives no constants: the first
  // few distinct such outcomes are reported (SearchResult::lazy_notes).
  void note_lazy_error(const CallAnswers& a, const Pat& goal) {
    if (a.error.empty() && !a.limit_hit) return;
    std::vector<std::string> names;
    std::string text = pattern_text(goal, bank_, names);
    if (text.size() > 120) text = text.substr(0, 117) + "...";
    std::string note =
        "lazy call " + text + (a.limit_hit ? " stopped at a proof limit" : " raised " + a.error);
    if (lazy_notes_.size() < 3 &&
        std::find(lazy_notes_.begin(), lazy_notes_.end(), note) == lazy_notes_.end())
      lazy_notes_.push_back(std::move(note));
  }

  // The index of literal `atom` (a lazy literal with its constants), appended to the
  // bottom clause when it is not there yet.
  uint32_t concrete_literal(const BottomLiteral& proto, Pat atom) {
    const std::string key = pattern_text(atom, bank_, rank_names_);
    if (auto it = appended_.find(key); it != appended_.end()) return it->second;
    BottomLiteral c = proto;
    c.atom = std::move(atom);
    c.lazy = Lazy::No;
    const uint32_t idx = static_cast<uint32_t>(b_.body.size());
    b_.body.push_back(std::move(c));
    const size_t slot =
        std::lower_bound(sorted_texts_.begin(), sorted_texts_.end(), key) - sorted_texts_.begin();
    literal_rank_.push_back(static_cast<uint32_t>(2 * slot + 1));
    recursive_lit_.push_back(false);
    if (!tables_.empty()) tables_.emplace_back();
    appended_.emplace(key, idx);
    return idx;
  }

  BottomClause& b_;
  std::span<const TermId> pos_, neg_;
  CoverageTester& tester_;
  const TermBank& bank_;
  const SearchOptions& o_;
  std::vector<Node> nodes_;
  std::optional<Node> best_;
  std::vector<Proof> proofs_;
  std::vector<TermId> head_vals_;  // per example, its values of the bottom clause's variables
  bool head_built_ = false;
  std::vector<Table> tables_;
  CoverPlan plan_;
  std::vector<uint32_t> group_, hits_;
  std::vector<TermId> slot_vals_;
  std::vector<bool> is_head_var_;
  std::vector<bool> head_match_;
  std::vector<uint32_t> literal_rank_;
  std::vector<std::string> sorted_texts_, rank_names_;  // the bottom clause's literal texts
  uint32_t original_size_ = 0;                          // literals before any lazy one appended
  TermId hole_ = UINT32_MAX;                            // the atom `#` of lazy placeholders
  std::map<std::string, uint32_t> appended_;            // lazy literals appended, by text
  std::set<std::vector<uint32_t>> lazy_seen_;           // clauses with one, as sorted sets
  std::vector<std::string> lazy_notes_;
  std::vector<bool> head_var_, recursive_lit_;
  std::vector<bool> scratch_bound_;
  std::vector<uint32_t> scratch_todo_;
  uint64_t table_nodes_ = 0, memo_nodes_ = 0, memo_open_ = 0;
  std::vector<const Pat*> body_;
  std::vector<Proof> verdict_;
  std::map<std::vector<uint32_t>, Classes> classes_;
  std::vector<uint64_t> group_keys_;  // classes()' map, kept between calls
  std::vector<uint32_t> group_ids_;
  std::vector<size_t> group_slots_;
  std::vector<uint64_t> seen_;  // per group: the stamp_ of the node that walked it
  std::vector<std::optional<Proof>> seen_verdict_;
  uint64_t stamp_ = 0;
  std::vector<TermId> open_;
  std::vector<size_t> open_at_;
  uint64_t evaluated_ = 0, limit_proofs_ = 0;
  bool stop_ = false, node_limit_ = false, time_limit_ = false, deadline_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

SearchResult search_clause(BottomClause& bottom, std::span<const TermId> pos,
                           std::span<const TermId> neg, CoverageTester& tester,
                           const TermBank& bank, const SearchOptions& options) {
  Searcher s(bottom, pos, neg, tester, bank, options);
  return s.run();
}

}  // namespace onlooker::logic::learn
