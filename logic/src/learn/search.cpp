// Best-first branch-and-bound over the subsets of a bottom clause's body.
#include "onlooker/logic/learn/search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ostream>
#include <map>
#include <queue>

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

namespace {

constexpr double kEps = 1e-9;

struct Node {
  std::vector<uint32_t> lits;
  TestResult res;
  double score = 0, bound = 0, priority = 0;
  uint64_t seq = 0;
  std::vector<bool> bound_vars;
  bool acceptable = false;
};

// True when a is a better clause than b: higher score, then fewer literals, then the
// lexicographically smaller literal list (earlier bottom-clause literals).
bool better(const Node& a, const Node& b) {
  if (a.score > b.score + kEps) return true;
  if (a.score < b.score - kEps) return false;
  if (a.lits.size() != b.lits.size()) return a.lits.size() < b.lits.size();
  return a.lits < b.lits;
}

class Searcher {
 public:
  Searcher(const BottomClause& b, std::span<const TermId> pos, std::span<const TermId> neg,
           CoverageTester& tester, const TermBank& bank, const SearchOptions& o)
      : b_(b), pos_(pos), neg_(neg), tester_(tester), bank_(bank), o_(o) {}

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
      if (best_ && nodes_[ni].bound <= best_->score + kEps) continue;
      expand(ni, open);
    }
    SearchResult r;
    r.nodes = evaluated_;
    r.limit_proofs = limit_proofs_;
    r.node_limit = node_limit_;
    r.time_limit = time_limit_;
    r.table_nodes = table_nodes_;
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
  bool expandable(const Node& n) const {
    if (n.res.p() == 0) return false;
    if (n.lits.size() + 2 > o_.clauselength) return false;
    return !best_ || n.bound > best_->score + kEps;
  }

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
  struct Table {
    bool built = false, usable = false;
    std::vector<uint32_t> free_vars;                // the literal's variables not in the head
    std::vector<uint8_t> status;                    // per example: 0 fails, 1 one answer
    std::vector<std::vector<TermId>> values;        // values of free_vars, per example
  };

  TermId example_at(size_t e) const { return e < pos_.size() ? pos_[e] : neg_[e - pos_.size()]; }

  void build_head_values() {
    head_vals_.assign(pos_.size() + neg_.size(), {});
    head_match_.clear();
    for (size_t e = 0; e < head_vals_.size(); ++e) {
      head_vals_[e].assign(b_.var_count(), UINT32_MAX);
      head_match_.push_back(match(b_.head, example_at(e), bank_, head_vals_[e]));
    }
  }

  Table& table(uint32_t j) {
    Table& t = tables_[j];
    if (t.built) return t;
    t.built = true;
    const BottomLiteral& l = b_.body[j];
    if (l.depth != 1) return t;
    std::vector<uint32_t> vars;
    pattern_vars(l.atom, vars);
    for (uint32_t v : vars)
      if (!is_head_var_[v]) t.free_vars.push_back(v);
    size_t ne = pos_.size() + neg_.size();
    t.status.assign(ne, 0);
    t.values.assign(ne, {});
    // The call depends only on the literal's head variables: examples that agree on them
    // (many, when posonly counts a whole universe) share one call.
    std::vector<uint32_t> head_vars;
    for (uint32_t v : vars)
      if (is_head_var_[v]) head_vars.push_back(v);
    std::map<std::vector<TermId>, size_t> done;  // head values -> an example already called
    std::vector<uint32_t> num(b_.var_count(), UINT32_MAX);
    for (size_t k = 0; k < t.free_vars.size(); ++k) num[t.free_vars[k]] = static_cast<uint32_t>(k);
    std::vector<TermId> key(head_vars.size());
    for (size_t e = 0; e < ne; ++e) {
      if (!head_match_[e]) continue;  // the head does not match: never covered
      for (size_t k = 0; k < head_vars.size(); ++k) key[k] = head_vals_[e][head_vars[k]];
      if (auto d = done.find(key); d != done.end()) {
        t.status[e] = t.status[d->second];
        t.values[e] = t.values[d->second];
        continue;
      }
      done.emplace(key, e);
      Pat goal = substitute(l.atom, head_vals_[e], num);
      CallAnswers a = o_.table_prover->call(goal, static_cast<uint32_t>(t.free_vars.size()), 2,
                                            *o_.table_bank);
      if (a.limit_hit || !a.error.empty() || a.rows.size() > 1) return t;  // not usable
      if (a.rows.size() == 1) {
        t.status[e] = 1;
        t.values[e] = std::move(a.rows[0]);
      }
    }
    t.usable = true;
    return t;
  }

  static Pat substitute(const Pat& p, const std::vector<TermId>& head, const std::vector<uint32_t>& num) {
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

  bool table_covers(const std::vector<uint32_t>& lits, size_t e) {
    if (!head_match_[e]) return false;
    bound_.clear();
    for (uint32_t j : lits) {
      Table& t = tables_[j];
      if (t.status[e] == 0) return false;
      for (size_t k = 0; k < t.free_vars.size(); ++k) {
        uint32_t v = t.free_vars[k];
        TermId x = t.values[e][k];
        auto it = std::find_if(bound_.begin(), bound_.end(), [v](auto& pr) { return pr.first == v; });
        if (it == bound_.end()) bound_.push_back({v, x});
        else if (it->second != x) return false;
      }
    }
    return true;
  }

  // True when the node was tested from the tables.
  bool evaluate_by_tables(Node& n, const std::vector<uint32_t>& pos_idx,
                          const std::vector<uint32_t>& neg_idx) {
    if (!o_.table_prover || !o_.table_bank) return false;
    if (head_vals_.empty()) {
      build_head_values();
      tables_.assign(b_.body.size(), Table{});
      is_head_var_.assign(b_.var_count(), false);
      std::vector<uint32_t> hv;
      pattern_vars(b_.head, hv);
      for (uint32_t v : hv) is_head_var_[v] = true;
    }
    for (uint32_t j : n.lits)
      if (!table(j).usable) return false;
    n.res = TestResult{};
    for (uint32_t k : pos_idx)
      if (table_covers(n.lits, k)) n.res.pos.push_back(k);
    for (uint32_t k : neg_idx)
      if (table_covers(n.lits, pos_.size() + k)) n.res.neg.push_back(k);
    ++table_nodes_;
    return true;
  }

  void evaluate(Node& n, const std::vector<uint32_t>& pos_idx, const std::vector<uint32_t>& neg_idx) {
    if (evaluate_by_tables(n, pos_idx, neg_idx)) {  // the empty body too: the head alone decides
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

  void finish(Node& n) {
    ++evaluated_;
    n.seq = evaluated_;
    size_t h = needed(n);
    n.acceptable = h == 0;
    size_t body = n.lits.size();
    n.score = clause_score(o_.score, n.res.p(), n.res.n(), body);
    n.bound = refinement_bound(o_.score, n.res.p(), body, std::max<size_t>(1, h));
    n.priority = node_priority(o_.score, n.res.p(), n.res.n(), body, h);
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
      if (o_.score.fn == EvalFn::Coverage && n.res.p() <= n.res.n()) return;
      double acc = static_cast<double>(n.res.p()) / static_cast<double>(n.res.p() + n.res.n());
      if (acc + kEps < o_.minacc) return;
    }
    if (!std::isfinite(n.score)) return;
    if (!empty_body_acceptable(o_.score, n.res.p(), n.res.n(), n.lits.size())) return;
    if (!best_ || better(n, *best_)) {
      best_ = n;
      if (o_.trace) *o_.trace << "%   best so far: [" << n.seq << "] score=" << n.score << "\n";
    }
  }

  bool out_of_time() {
    if (o_.searchtime <= 0) return false;
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    return s > o_.searchtime;
  }

  template <typename Q>
  void expand(uint32_t ni, Q& open) {
    uint32_t first = nodes_[ni].lits.empty() ? 0 : nodes_[ni].lits.back() + 1;
    for (uint32_t j = first; j < b_.body.size(); ++j) {
      const Node& parent = nodes_[ni];
      const BottomLiteral& l = b_.body[j];
      bool ok = true;
      for (uint32_t v : l.inputs) ok = ok && parent.bound_vars[v];
      if (!ok) continue;
      if (evaluated_ >= o_.nodes) { node_limit_ = stop_ = true; return; }
      if (out_of_time()) { time_limit_ = stop_ = true; return; }
      Node child;
      child.lits = parent.lits;
      child.lits.push_back(j);
      child.bound_vars = parent.bound_vars;
      for (uint32_t v : l.outputs) child.bound_vars[v] = true;
      // A refinement covers a subset of what its parent covers: test only those.
      std::vector<uint32_t> pos_idx = parent.res.pos, neg_idx = parent.res.neg;
      evaluate(child, pos_idx, neg_idx);
      consider(child);
      // A test literal (no new variables) that rejects nothing adds length and nothing else:
      // its refinements are the parent's, longer. Do not expand it.
      bool new_vars = false;
      for (uint32_t v : l.outputs) new_vars = new_vars || !nodes_[ni].bound_vars[v];
      bool same = child.res.pos.size() == nodes_[ni].res.pos.size() &&
                  child.res.neg.size() == nodes_[ni].res.neg.size();
      if (!new_vars && same) continue;
      if (expandable(child)) {
        nodes_.push_back(std::move(child));
        open.push(static_cast<uint32_t>(nodes_.size() - 1));
      }
    }
  }

  const BottomClause& b_;
  std::span<const TermId> pos_, neg_;
  CoverageTester& tester_;
  const TermBank& bank_;
  const SearchOptions& o_;
  std::vector<Node> nodes_;
  std::optional<Node> best_;
  std::vector<Proof> proofs_;
  std::vector<std::vector<TermId>> head_vals_;
  std::vector<Table> tables_;
  std::vector<bool> is_head_var_;
  std::vector<bool> head_match_;
  std::vector<std::pair<uint32_t, TermId>> bound_;
  uint64_t table_nodes_ = 0;
  uint64_t evaluated_ = 0, limit_proofs_ = 0;
  bool stop_ = false, node_limit_ = false, time_limit_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

SearchResult search_clause(const BottomClause& bottom, std::span<const TermId> pos,
                           std::span<const TermId> neg, CoverageTester& tester,
                           const TermBank& bank, const SearchOptions& options) {
  Searcher s(bottom, pos, neg, tester, bank, options);
  return s.run();
}

}  // namespace onlooker::logic::learn
