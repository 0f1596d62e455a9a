// A learned theory as a move generator (LearnedRules) and its check against a game's true
// legal-move relation (check_theory). The mapping is documented in docs/e2e.md.
#include <algorithm>
#include <chrono>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "onlooker/games/play.hpp"
#include "onlooker/games/prolog.hpp"
#include "onlooker/games/theory.hpp"
#include "onlooker/games/traces.hpp"
#include "onlooker/logic/clause_set.hpp"
#include "onlooker/logic/engine.hpp"
#include "onlooker/logic/files.hpp"
#include "onlooker/logic/reader.hpp"
#include "onlooker/logic/writer.hpp"
#include "onlooker/obs/states.hpp"

namespace onlooker::games {

namespace lg = onlooker::logic;

namespace {

std::string read_text(const std::string& path, const char* what) {
  std::string text, why;
  if (!lg::read_whole_file(path, text, &why))
    throw GameError(std::string("cannot read ") + what + " " + path + " (" + why + ")");
  return text;
}

std::string diagnostics_text(lg::Diagnostics& d) {
  d.sort();
  std::string out;
  for (const auto& x : d.all())
    if (x.severity == lg::Severity::Error) out += lg::format_diagnostic(x);
  while (!out.empty() && out.back() == '\n') out.pop_back();
  return out;
}

// The head of a clause (H :- B) or fact H.
lg::ast::NodeId head_of(const lg::ast::Arena& a, lg::ast::NodeId c) {
  return a.is_compound(c, ":-", 2) ? a.arg(c, 0) : c;
}

std::string indicator(const lg::ast::Arena& a, lg::ast::NodeId t) {
  const auto& n = a.node(t);
  if (n.kind != lg::ast::Kind::Atom && n.kind != lg::ast::Kind::Compound) return "";
  return std::string(lg::atom_name(n.atom)) + "/" + std::to_string(n.arity);
}

std::string list_text(const std::vector<std::string>& xs) {
  std::string out = "[";
  for (size_t i = 0; i < xs.size(); ++i) out += (i ? "," : "") + xs[i];
  return out + "]";
}

}  // namespace

struct LearnedRules::Impl {
  const Game& g;
  lg::Engine engine;
  lg::Limits limits;
  std::vector<std::string> piece_names;  // per game piece
  std::vector<std::string> place_terms;  // per game place
  std::vector<std::string> clauses;
  std::vector<std::string> notes;
  bool has_on = false, has_fromto = false, has_move = false;
  bool has_legal = false;     // legal/4 reads the state: it alone generates the moves
  bool move_by_kind = false;  // move/3's first argument is the piece's kind (thesis chess)
  bool has_goal = false, has_start = false;  // goal/1, start/1: where play ends and begins
  bool has_wins = false, has_draw = false;   // wins/2, draw/1: how a two-player game ends
  std::optional<State> asserted;  // the state whose at/4 facts are in the engine now
  std::map<std::string, int> index_of_piece, index_of_place;  // generated_moves' answers

  explicit Impl(const Game& game) : g(game) {}

  void consult(const std::string& text, const std::string& name) {
    lg::Diagnostics d;
    if (!engine.consult_string(text, name, d)) throw GameError(diagnostics_text(d));
  }

  // Game places as the theory sees them: 1D the number along the board, 2D pos(Row, Col).
  void number_places() {
    for (size_t i = 0; i < g.places().size(); ++i)
      place_terms.push_back(theory_place_term(g, static_cast<int>(i)));
  }

  // The game's own facts, places as numbers (no project/2 or square/3 needed), and the
  // board's coordinates as vision writes them (x/1, and y/1 on a 2D board: kb/games.pl's
  // place/1 reads them).
  void game_facts() {
    for (const Piece& p : g.pieces()) piece_names.push_back(p.label);
    std::string facts;
    for (const std::string& line : split_lines(prolog_facts(g)))
      if (line.rfind("project(", 0) != 0 && line.rfind("square(", 0) != 0) facts += line + "\n";
    std::set<int> xs, ys;
    for (size_t i = 0; i < g.places().size(); ++i) {
      if (g.places()[i].role != PlaceRole::Board) continue;  // supplies, put-aside places
      xs.insert(g.places()[i].gx ? g.places()[i].gx : static_cast<int>(i) + 1);
      if (g.places()[i].gy) ys.insert(g.places()[i].gy);
    }
    for (int x : xs) facts += "x(" + std::to_string(x) + ").\n";
    for (int y : ys) facts += "y(" + std::to_string(y) + ").\n";
    facts += home_row_facts(g);
    consult(facts, "<facts of " + g.name() + ">");
    notes.push_back(g.players() == 2 ? "facts: the game model's (piece/1, colour/2, kind/2, player/1, "
                                       "owner/2, supply/2, aside/2, home_row/2, x/1, y/1) and kb/grid.pl"
                                     : "facts: the game model's (piece/1, size/2, colour/2, shape/2, kind/2)");
  }

  static std::vector<std::string> split_lines(const std::string& s) {
    std::vector<std::string> out;
    std::istringstream in(s);
    for (std::string l; std::getline(in, l);) out.push_back(l);
    return out;
  }

  // A recording's vocabulary: vision's background facts (clauses.json, examples left out)
  // and its piece names, matched to the game's pieces through the first observed state.
  void observed_facts(const std::string& dir) {
    const std::string cpath = dir + "/clauses.json";
    lg::Diagnostics d;
    lg::ClauseSet cs = lg::clause_set_from_json(read_text(cpath, "observations"), cpath, d);
    if (d.has_errors()) throw GameError(diagnostics_text(d));
    for (lg::ast::NodeId c : cs.background)
      if (!engine.add_clause(cs.arena, c))
        throw GameError(cpath + ": a background clause the engine rejects: " +
                        engine.last_error_text());
    const std::string spath = dir + "/states.json";
    obs::States observed;
    try {
      observed = obs::read_states(spath);
    } catch (const obs::ObsError& e) {
      throw GameError(e.what());
    }
    if (observed.states.empty())
      throw GameError(spath + ": no observed states, so the pieces cannot be matched to " +
                      g.name() + "'s");
    // Observed colour per name, to break ties between mirror-image matchings (peg).
    std::map<std::string, std::string> colour_of;
    for (const auto& p : observed.pieces) colour_of[p.name] = p.colour;
    std::map<std::pair<int, int>, std::vector<std::string>> seen;  // (x, y) -> stack
    int max_x = 0, max_y = 0;
    for (const auto& cell : observed.states[0].representation) {
      const int x = static_cast<int>(cell.x), y = static_cast<int>(cell.y);
      seen[{x, y}] = cell.stack;
      max_x = std::max(max_x, x);
      max_y = std::max(max_y, y);
    }
    // Try the four axis orientations; keep the one whose stacks have the game's heights and
    // whose colours agree most (vision numbers places from one side; the game from its left).
    const State s0 = g.start();
    int best = -1, best_score = -1;
    std::vector<std::string> best_names;
    for (int orient = 0; orient < 4; ++orient) {
      const bool flip_x = orient & 1, flip_y = orient & 2;
      if (flip_y && max_y == 0) continue;
      std::vector<std::string> names(g.pieces().size());
      bool fits = true;
      int score = 0;
      for (size_t i = 0; i < g.places().size() && fits; ++i) {
        const Place& p = g.places()[i];
        int x = p.gx ? p.gx : static_cast<int>(i) + 1, y = p.gy;
        if (flip_x) x = max_x + 1 - x;
        if (flip_y) y = max_y + 1 - y;
        auto it = seen.find({x, y});
        const std::vector<std::string> empty;
        const auto& obs = it == seen.end() ? empty : it->second;
        if (obs.size() != s0.places[i].size()) {
          fits = false;
          break;
        }
        for (size_t k = 0; k < obs.size(); ++k) {
          const int piece = s0.places[i][k];
          names[piece] = obs[k];
          if (colour_of.count(obs[k]) && colour_of[obs[k]] == g.pieces()[piece].colour) ++score;
        }
      }
      if (fits && score > best_score) {
        best = orient;
        best_score = score;
        best_names = names;
      }
    }
    if (best < 0)
      throw GameError(spath + ": the first observed state does not have the pieces of " + g.name() +
                      "'s start state on its places (a different game or game options?)");
    if (best & 1) notes.push_back("places: vision numbered x from the other side; mirrored");
    if (best & 2) notes.push_back("places: vision numbered y from the other side; mirrored");
    piece_names = best_names;
    for (size_t i = 0; i < piece_names.size(); ++i)
      if (piece_names[i].empty()) {
        // Not on a place at the start (a distractor): it never takes part in a move.
        piece_names[i] = "unseen_" + g.pieces()[i].label;
      }
    if (best & 1 || best & 2) {
      const int mx = max_x, my = max_y;
      for (size_t i = 0; i < g.places().size(); ++i) {
        const Place& p = g.places()[i];
        int x = p.gx ? p.gx : static_cast<int>(i) + 1, y = p.gy;
        if (best & 1) x = mx + 1 - x;
        if (best & 2) y = my + 1 - y;
        place_terms[i] = y ? "pos(" + std::to_string(y) + "," + std::to_string(x) + ")" : std::to_string(x);
      }
    }
    std::string map = "pieces: ";
    for (size_t i = 0; i < piece_names.size(); ++i)
      if (piece_names[i].rfind("unseen_", 0) != 0)
        map += g.pieces()[i].label + "=" + piece_names[i] + " ";
    notes.push_back(map + "(game=observed, matched on the first observed state)");
    notes.push_back("facts: the background vision wrote in " + cpath);
    // kind/2 is the game's knowledge of a piece (the thesis names chess moves by kind).
    std::string kinds;
    for (size_t i = 0; i < piece_names.size(); ++i)
      kinds += "kind(" + piece_names[i] + "," + g.pieces()[i].kind + ").\n";
    consult(":- dynamic kind/2.\n" + kinds, "<kinds of " + g.name() + ">");
  }

  void load_theory(const std::string& path, const std::vector<std::string>& use) {
    const std::string text = read_text(path, "theory");
    lg::Diagnostics d;
    lg::ast::Arena arena;
    lg::OperatorTable ops;
    auto terms = lg::read_all(text, path, arena, ops, d);
    if (d.has_errors()) throw GameError(diagnostics_text(d));
    std::set<std::string> kinds;
    for (const Piece& p : g.pieces()) kinds.insert(p.kind);
    lg::WriteOptions q;
    q.quoted = true;
    for (const auto& t : terms) {
      const lg::ast::NodeId h = head_of(arena, t.term);
      if (arena.is_compound(t.term, ":-", 1)) continue;  // directives are not rules
      const std::string ind = indicator(arena, h);
      if (ind == "on/2") has_on = true;
      if (ind == "fromto/5") has_fromto = true;
      if (ind == "legal/4") has_legal = true;
      if (ind == "goal/1") has_goal = true;
      if (ind == "start/1") has_start = true;
      if (ind == "wins/2") has_wins = true;
      if (ind == "draw/1") has_draw = true;
      if (ind == "move/3") {
        has_move = true;
        const auto a0 = arena.arg(h, 0);
        if (arena.kind(a0) == lg::ast::Kind::Atom && kinds.count(std::string(lg::atom_name(arena.name(a0)))))
          move_by_kind = true;
      }
      clauses.push_back(lg::term_to_string(arena, t.term, ops, q));
    }
    if (!has_on && !has_fromto && !has_move && !has_legal)
      throw GameError(path + ": the theory defines none of legal/4, on/2, fromto/5, move/3, so it says "
                             "nothing about moves");
    auto flag_of = [&](const std::string& p) -> bool& {
      return p == "legal/4" ? has_legal : p == "on/2" ? has_on : p == "fromto/5" ? has_fromto : has_move;
    };
    static const char* const kPredicates[] = {"legal/4", "on/2", "fromto/5", "move/3"};
    if (!use.empty()) {
      const std::set<std::string> want(use.begin(), use.end());
      for (const auto& u : want) {
        if (u != "legal/4" && u != "on/2" && u != "fromto/5" && u != "move/3")
          throw GameError("--use " + u + ": not a move predicate (legal/4, on/2, fromto/5, move/3)");
        if (!flag_of(u)) throw GameError("--use " + u + ": " + path + " defines no " + u);
      }
      if (want.count("legal/4") && want.size() > 1)
        throw GameError("--use legal/4 reads the state and generates the moves alone; it does not "
                        "combine with the state-free on/2, fromto/5, move/3");
      std::string ignored;
      for (const char* p : kPredicates) {
        bool& flag = flag_of(p);
        if (flag && !want.count(p) && !want.count("legal/4")) {  // legal/4 may call the others
          flag = false;
          ignored += std::string(ignored.empty() ? "" : ", ") + p;
        }
      }
      if (!ignored.empty()) notes.push_back("not used (--use): " + ignored);
    }
    if (has_legal) {
      // legal/4 alone generates the moves (it may call the other predicates itself).
      std::string ignored;
      for (const char* p : {"on/2", "fromto/5", "move/3"})
        if (flag_of(p)) ignored += std::string(ignored.empty() ? "" : ", ") + p;
      has_on = has_fromto = has_move = false;
      if (g.players() == 2)
        notes.push_back(
            "moves: legal/4 reads the state and turn/2; the engine generates them (piece, from "
            "and to open); none where the learned wins/2 or draw/1 holds");
      else
        notes.push_back(
            "moves: legal/4 reads the state; every (piece, from, to) is asked, no filter" +
            (ignored.empty() ? std::string() : " (" + ignored + " only where legal/4 calls them)"));
    } else {
      notes.push_back("moves: state-free rules; candidates are a top piece to another place (the "
                      "model's filter)");
    }
    lg::Diagnostics d2;
    if (!engine.consult_string(text, path, d2)) throw GameError(diagnostics_text(d2));
    if (move_by_kind) notes.push_back("move/3: first argument is the piece's kind (kind/2)");
    if (has_goal || has_start)
      notes.push_back(std::string("states: ") + (has_goal ? "goal/1" : "") + (has_goal && has_start ? " and " : "") +
                      (has_start ? "start/1" : "") + " asked over the state's at/4 facts");
  }

  // Whether pred(State) holds in `s` (goal/1, start/1), asked like legal/4.
  bool holds(const char* pred, const State& s) {
    assert_state(s);
    const std::string goal = std::string(pred) + "(game_state)";
    lg::Query q = engine.query(goal, limits);
    const bool yes = q.next();
    if (q.outcome() == lg::Outcome::Error)
      throw GameError("the theory raised an error on " + goal + ": " + q.error_text());
    return yes;
  }

  std::string stack_text(const std::vector<int>& st, int extra = -1) const {
    std::vector<std::string> names;
    for (int p : st) names.push_back(piece_names[p]);
    if (extra >= 0) names.push_back(piece_names[extra]);
    return list_text(names);
  }

  // The state as at/4 facts of the state `game_state` (kb/games.pl's vocabulary).
  void assert_state(const State& s) {
    if (asserted && *asserted == s) return;
    std::string goal = "retractall(at(game_state,_,_,_))";
    if (g.players() == 2)
      goal += ", retractall(turn(game_state,_)), assertz(turn(game_state," +
              g.player_names().at(s.turn) + "))";
    for (size_t i = 0; i < s.places.size(); ++i)
      for (size_t k = 0; k < s.places[i].size(); ++k)
        goal += ", assertz(at(game_state," + piece_names[s.places[i][k]] + "," + place_terms[i] + "," +
                std::to_string(k + 1) + "))";
    lg::Query q = engine.query(goal, limits);
    if (!q.next())
      throw GameError("cannot put the state into the engine (" + goal + "): " +
                      (q.outcome() == lg::Outcome::Error ? q.error_text() : std::string("failed")));
    asserted = s;
  }

  std::string goal(const State& s, const Move& m) {
    const std::string P = piece_names[m.piece], F = place_terms[m.from], T = place_terms[m.to];
    if (has_legal) {
      assert_state(s);
      return "legal(game_state," + P + "," + F + "," + T + ")";
    }
    const auto& to_stack = s.places[m.to];
    std::vector<std::string> parts;
    if (!to_stack.empty()) {
      // Stacking needs on/2; with no on/2 rule nothing was ever seen on a piece.
      if (!has_on) return "";
      parts.push_back("on(" + P + "," + piece_names[to_stack.back()] + ")");
    }
    if (has_fromto)
      parts.push_back("fromto(" + F + "," + stack_text(s.places[m.from]) + "," + P + "," + T + "," +
                      stack_text(to_stack, m.piece) + ")");
    if (has_move) {
      if (move_by_kind)
        parts.push_back("kind(" + P + ",K__), move(K__," + F + "," + T + ")");
      else
        parts.push_back("move(" + P + "," + F + "," + T + ")");
    }
    std::string out;
    for (const auto& p : parts) out += (out.empty() ? "" : ", ") + p;
    return out.empty() ? "true" : out;
  }
};

LearnedRules::LearnedRules(const Game& g, const TheorySources& src) : impl_(std::make_unique<Impl>(g)) {
  Impl& I = *impl_;
  I.limits.inferences = src.inference_limit;
  std::ostringstream sink;  // the theory's own output (print/1 in a directive) stays quiet
  I.engine.set_output(&sink);
  I.consult(read_text(src.kb_path, "background knowledge"), src.kb_path);
  if (g.players() == 2) {
    // Two-player games: kb/grid.pl beside the shared background (players, lines, directions).
    const std::string slash = src.kb_path.find('/') == std::string::npos
                                  ? std::string()
                                  : src.kb_path.substr(0, src.kb_path.rfind('/') + 1);
    const std::string grid = slash + "grid.pl";
    I.consult(read_text(grid, "background knowledge"), grid);
  }
  I.number_places();
  if (src.obs_dir.empty())
    I.game_facts();
  else
    I.observed_facts(src.obs_dir);
  I.load_theory(src.theory_path, src.use);
}

LearnedRules::~LearnedRules() = default;

std::vector<Move> LearnedRules::candidates(const State& s) const {
  std::vector<Move> out;
  if (impl_->has_legal) {
    // No filter: every piece, from every place, to every place.
    const int pieces = static_cast<int>(impl_->g.pieces().size());
    const int places = static_cast<int>(s.places.size());
    for (int p = 0; p < pieces; ++p)
      for (int f = 0; f < places; ++f)
        for (int t = 0; t < places; ++t) out.push_back({p, f, t});
    return out;
  }
  for (int f = 0; f < static_cast<int>(s.places.size()); ++f) {
    if (s.places[f].empty()) continue;
    const int p = s.places[f].back();
    if (!impl_->g.pieces()[p].movable) continue;
    for (int t = 0; t < static_cast<int>(s.places.size()); ++t)
      if (t != f) out.push_back({p, f, t});
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool LearnedRules::allows(const State& s, const Move& m) {
  const std::string goal = impl_->goal(s, m);
  if (goal.empty()) return false;
  lg::Query q = impl_->engine.query(goal, impl_->limits);
  const bool yes = q.next();
  if (q.outcome() == lg::Outcome::Error)
    throw GameError("the theory raised an error on " + goal + ": " + q.error_text());
  return yes;
}

std::vector<Move> LearnedRules::moves(const State& s) {
  std::vector<Move> out;
  for (const Move& m : candidates(s))
    if (allows(s, m)) out.push_back(m);
  return out;
}

const std::string& LearnedRules::piece_name(int i) const { return impl_->piece_names.at(i); }
const std::string& LearnedRules::place_term(int i) const { return impl_->place_terms.at(i); }
const std::vector<std::string>& LearnedRules::clauses() const { return impl_->clauses; }
const std::vector<std::string>& LearnedRules::notes() const { return impl_->notes; }

bool LearnedRules::reads_state() const { return impl_->has_legal; }
bool LearnedRules::defines_goal() const { return impl_->has_goal; }
bool LearnedRules::defines_start() const { return impl_->has_start; }
bool LearnedRules::defines_wins() const {
  return impl_->has_wins;
}
bool LearnedRules::defines_draw() const {
  return impl_->has_draw;
}

std::vector<int> LearnedRules::learned_winners(const State& s) {
  std::vector<int> out;
  if (!impl_->has_wins) return out;
  impl_->assert_state(s);
  const auto names = impl_->g.player_names();
  for (size_t p = 0; p < names.size(); ++p) {
    const std::string goal = "wins(game_state," + names[p] + ")";
    lg::Query q = impl_->engine.query(goal, impl_->limits);
    const bool yes = q.next();
    if (q.outcome() == lg::Outcome::Error)
      throw GameError("the theory raised an error on " + goal + ": " + q.error_text());
    if (yes) out.push_back(static_cast<int>(p));
  }
  return out;
}

bool LearnedRules::draw_holds(const State& s) {
  return impl_->has_draw && impl_->holds("draw", s);
}

std::vector<Move> LearnedRules::generated_moves(const State& s) {
  Impl& I = *impl_;
  if (!I.has_legal) return moves(s);
  I.assert_state(s);
  if (I.index_of_piece.empty()) {
    for (size_t i = 0; i < I.piece_names.size(); ++i)
      I.index_of_piece[I.piece_names[i]] = static_cast<int>(i);
    for (size_t i = 0; i < I.place_terms.size(); ++i)
      I.index_of_place[I.place_terms[i]] = static_cast<int>(i);
  }
  lg::Query q = I.engine.query("legal(game_state,P__,F__,T__)", I.limits);
  lg::OperatorTable ops;
  lg::WriteOptions w;
  w.quoted = true;
  auto text = [&](const char* var) {
    const auto t = q.value(var);
    std::string out;
    for (char c : lg::term_to_string(t.arena, t.root, ops, w))
      if (c != ' ') out += c;
    return out;
  };
  std::set<Move> out;
  while (q.next()) {
    const auto p = I.index_of_piece.find(text("P__"));
    const auto f = I.index_of_place.find(text("F__"));
    const auto t = I.index_of_place.find(text("T__"));
    // An answer that names no piece or place of the game is no move anyone can make.
    if (p == I.index_of_piece.end() || f == I.index_of_place.end() || t == I.index_of_place.end())
      continue;
    out.insert({p->second, f->second, t->second});
  }
  if (q.outcome() == lg::Outcome::Error)
    throw GameError("the theory raised an error on legal/4: " + q.error_text());
  return {out.begin(), out.end()};
}

bool LearnedRules::goal_holds(const State& s) { return impl_->holds("goal", s); }
bool LearnedRules::start_holds(const State& s) { return impl_->holds("start", s); }

std::vector<std::string> LearnedRules::move_predicates() const {
  std::vector<std::string> out;
  if (impl_->has_legal) out.push_back("legal/4");
  if (impl_->has_on) out.push_back("on/2");
  if (impl_->has_fromto) out.push_back("fromto/5");
  if (impl_->has_move) out.push_back("move/3");
  return out;
}

std::string LearnedRules::move_text(const Move& m) const {
  return impl_->piece_names[m.piece] + ": " + impl_->place_terms[m.from] + " -> " +
         impl_->place_terms[m.to];
}

std::vector<std::string> LearnedRules::solutions(const std::string& goal, size_t max,
                                                 const State* in) {
  if (in) impl_->assert_state(*in);
  std::vector<std::string> out;
  lg::Query q = impl_->engine.query("G__ = (" + goal + "), catch(G__, _, fail)", impl_->limits);
  lg::OperatorTable ops;
  lg::WriteOptions w;
  w.quoted = true;
  std::set<std::string> seen;
  while (out.size() < max && q.next()) {
    const auto t = q.value("G__");
    std::string s = lg::term_to_string(t.arena, t.root, ops, w);
    if (seen.insert(s).second) out.push_back(s);
  }
  if (q.outcome() == lg::Outcome::Error)  // a limit (errors of the goal itself are failures)
    throw GameError("the background raised an error on " + goal + ": " + q.error_text());
  return out;
}

double CheckReport::precision() const { return tp + fp ? double(tp) / double(tp + fp) : (fn ? 0.0 : 1.0); }
double CheckReport::recall() const { return tp + fn ? double(tp) / double(tp + fn) : 1.0; }

CheckReport check_theory(const Game& g, LearnedRules& rules, const CheckOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  CheckReport r;
  // Every reachable state, breadth first, while the candidate count stays under the cap.
  std::vector<State> states;
  BreadthFirst bfs(g, g.start(), [&](const State& s) { return g.legal_moves(s); });
  size_t cands = 0;
  bfs.run({}, SIZE_MAX, [&](const State& s) {
    cands += rules.candidates(s).size();
    return cands <= o.max_candidates;
  });
  if (!bfs.stopped()) {
    states = bfs.states();
    r.reachable = states.size();
  } else {
    // Too many: seeded random walks from the start, restarted now and then, until the
    // candidate budget is spent (distinct states only).
    r.sampled = true;
    SplitMix64 rng(o.seed);
    std::set<State> picked;
    State s = g.start();
    cands = 0;
    size_t steps = 0, misses = 0;
    while (cands < o.max_candidates && misses < 100000) {
      if (picked.insert(s).second) {
        cands += rules.candidates(s).size();
        states.push_back(s);
        misses = 0;
      } else {
        ++misses;
      }
      const auto legal = g.legal_moves(s);
      if (legal.empty() || ++steps % 50 == 0 || (g.has_goal() && g.is_goal(s)))
        s = g.start();
      else
        s = g.apply(s, legal[rng.below(legal.size())]);
    }
  }
  r.states = states.size();
  r.reads_state = rules.reads_state();
  for (const State& s : states) {
    const auto legal = g.legal_moves(s);
    for (const Move& m : rules.candidates(s)) {
      const bool truth = std::binary_search(legal.begin(), legal.end(), m);
      const bool said = rules.allows(s, m);
      ++r.candidates;
      if (truth && said) ++r.tp;
      if (!truth && said) ++r.fp;
      if (truth && !said) ++r.fn;
      if (!truth && !said) ++r.tn;
      if (truth != said && r.wrong.size() < o.show) r.wrong.push_back({s, m, said});
    }
  }
  r.goal = compare_with_model(g, rules, "goal/1", states, !r.sampled);
  r.start = compare_with_model(g, rules, "start/1", states, !r.sampled);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace onlooker::games
