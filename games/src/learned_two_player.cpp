// Two-player games over a learned theory (learned_two_player.hpp).
#include "onlooker/games/learned_two_player.hpp"

#include <algorithm>
#include <chrono>
#include <regex>
#include <set>

#include "onlooker/games/play.hpp"

namespace onlooker::games {

LearnedTurns::LearnedTurns(const Game& g, LearnedRules& rules, MoveQuery query)
    : game_(g), rules_(rules), query_(query) {}

const LearnedTurns::Entry& LearnedTurns::entry(const State& s) {
  const State key = game_.canonical(s);
  if (auto it = cache_.find(key); it != cache_.end()) return it->second;
  Entry e;
  // The learned outcome as GDL's terminal and goal read it (the GDL export writes the same):
  // the first player in turn order for whom wins/2 holds has won, whatever draw/1 says;
  // else draw/1 is a draw. Both answers are kept, to report where the theory says both.
  const std::vector<int> winners = rules_.learned_winners(key);
  e.winners = winners.size();
  e.draw = rules_.draw_holds(key);
  if (!winners.empty())
    e.outcome = Outcome::win(winners.front());
  else if (e.draw)
    e.outcome = Outcome::draw();
  if (!e.outcome.over)
    for (const Move& m :
         query_ == MoveQuery::Open ? rules_.generated_moves(key) : rules_.moves(key)) {
      if (m.from == m.to || key.places[m.from].empty() || key.places[m.from].back() != m.piece) {
        ++impossible_;
        continue;
      }
      e.moves.emplace_back(m.from, m.to);
    }
  return cache_.emplace(key, std::move(e)).first->second;
}

std::vector<Move> LearnedTurns::moves(const State& s) {
  std::vector<Move> out;
  for (const auto& [from, to] : entry(s).moves) out.push_back({s.places[from].back(), from, to});
  std::sort(out.begin(), out.end());
  return out;
}

Outcome LearnedTurns::outcome(const State& s) {
  return entry(s).outcome;
}

LearnedTurns::Overlap LearnedTurns::overlap(const State& s) {
  const Entry& e = entry(s);
  return {e.winners > 0 && e.draw, e.winners > 1};
}

TurnRules LearnedTurns::rules() {
  return {[this](const State& s) { return moves(s); },
          [this](const State& s) { return outcome(s); }};
}

double TwoPlayerCheck::precision() const {
  return tp + fp ? double(tp) / double(tp + fp) : 1.0;
}
double TwoPlayerCheck::recall() const {
  return tp + fn ? double(tp) / double(tp + fn) : 1.0;
}
double TwoPlayerCheck::outcome_precision() const {
  return otp + ofp ? double(otp) / double(otp + ofp) : 1.0;
}
double TwoPlayerCheck::outcome_recall() const {
  return otp + ofn ? double(otp) / double(otp + ofn) : 1.0;
}

std::vector<State> two_player_states(const Game& g, const TwoPlayerCheckOptions& o, bool* sampled) {
  bool all = true;
  std::vector<State> states = reachable_states(g, o.max_states, &all);
  if (sampled) *sampled = !all;
  if (all) return states;
  // Too many: the distinct states of seeded random games, each played to its end.
  states.clear();
  std::set<State> seen;
  SplitMix64 rng(o.seed);
  for (size_t misses = 0; states.size() < o.sample && misses < 100 * o.sample;) {
    for (State s = g.start();;) {
      if (seen.insert(g.canonical(s)).second)
        states.push_back(s);
      else
        ++misses;
      if (states.size() >= o.sample) break;
      const auto legal = g.legal_moves(s);
      if (legal.empty()) break;
      s = g.apply(s, legal[rng.below(legal.size())]);
    }
  }
  return states;
}

TwoPlayerCheck check_two_player(const Game& g, LearnedRules& rules,
                                const TwoPlayerCheckOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  TwoPlayerCheck r;
  const std::vector<State> states = two_player_states(g, o, &r.sampled);
  LearnedTurns turns(g, rules, o.query);
  r.states = states.size();
  for (const State& s : states) {
    const auto truth = g.legal_moves(s);
    const auto said = turns.moves(s);
    std::vector<Move> both, extra, missed;
    std::set_intersection(said.begin(), said.end(), truth.begin(), truth.end(),
                          std::back_inserter(both));
    std::set_difference(said.begin(), said.end(), truth.begin(), truth.end(),
                        std::back_inserter(extra));
    std::set_difference(truth.begin(), truth.end(), said.begin(), said.end(),
                        std::back_inserter(missed));
    r.tp += both.size();
    r.fp += extra.size();
    r.fn += missed.size();
    for (const Move& m : extra)
      if (r.differences.size() < o.show)
        r.differences.push_back({s, "allows illegal " + move_text(g, m)});
    for (const Move& m : missed)
      if (r.differences.size() < o.show)
        r.differences.push_back({s, "misses legal " + move_text(g, m)});
    const LearnedTurns::Overlap ov = turns.overlap(s);
    r.win_and_draw += ov.win_and_draw;
    r.several_winners += ov.several_winners;
    const Outcome mo = g.outcome(s), lo = turns.outcome(s);
    if (mo.over) ++r.over;
    if (mo.over && lo == mo) ++r.otp;
    if (lo.over && !(lo == mo)) ++r.ofp;
    if (mo.over && !(lo == mo)) ++r.ofn;
    if (!(lo == mo) && r.differences.size() < o.show)
      r.differences.push_back(
          {s, "learned outcome " + outcome_text(g, lo) + ", the model's " + outcome_text(g, mo)});
  }
  r.impossible = turns.impossible();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

int learned_line_length(const LearnedRules& rules) {
  static const std::regex line(R"(in_line\([A-Z_][A-Za-z0-9_]*,[A-Z_][A-Za-z0-9_]*,([0-9]+)\))");
  int k = 0;
  for (const std::string& c : rules.clauses()) {
    if (c.rfind("wins(", 0) != 0) continue;
    std::string text;
    for (char ch : c)
      if (ch != ' ') text += ch;
    for (std::sregex_iterator it(text.begin(), text.end(), line), end; it != end; ++it)
      k = std::max(k, std::stoi((*it)[1]));
  }
  return k;
}

SearchOptions learned_search_options(const Game& g, const LearnedRules& rules, int depth) {
  SearchOptions o;
  o.depth = depth;
  if (depth > 0)
    if (const int k = learned_line_length(rules); k > 1) o.heuristic = line_heuristic(g, k);
  return o;
}

Player checked_player(const Game& g, Player p) {
  return [&g, p = std::move(p)](const State& s) {
    const Move m = p(s);
    if (!g.is_legal(s, m))
      throw GameError("the learned rules chose " + move_text(g, m) +
                      ", illegal by the true rules, in " + state_text(g, s));
    return m;
  };
}

}  // namespace onlooker::games
