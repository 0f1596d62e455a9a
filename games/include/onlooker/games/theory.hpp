// Using a learned theory: the learned clauses (with kb/games.pl and, for a recording, the
// background facts `vision extract` wrote) become a move generator for a game model; it is
// checked against the model's true legal-move relation, used to solve the puzzle, and
// exported as Game Description Language. The mapping from a theory to moves is in
// docs/e2e.md ("From a theory to a move generator").
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "onlooker/games/game.hpp"

namespace onlooker::games {

/// Where the theory's vocabulary comes from.
struct TheorySources {
  std::string theory_path;             // the learned clauses (.pl, as `ilp learn` prints them)
  std::string kb_path = "kb/games.pl"; // shared background (top/2, diff/3, greatersize/2, ...)
  std::string obs_dir;                 // a `vision extract` folder: its background facts and
                                       // piece names are used ("" = the game's own facts)
  uint64_t inference_limit = 1000000;  // per candidate move; exceeding it is an error
  std::vector<std::string> use;        // move predicates to use ("legal/4", or some of "on/2",
                                       // "fromto/5", "move/3"); empty = every one the theory
                                       // defines (legal/4 alone when it defines legal/4)
};

/// A learned theory turned into a move generator for one game.
class LearnedRules {
 public:
  /// Loads kb, facts and theory into a fresh engine; throws GameError naming the file (and
  /// line:column) on unreadable or malformed input, or when the theory defines none of
  /// legal/4, on/2, move/3, fromto/5. A theory that defines legal/4 (and is not restricted
  /// by `use` to the others) reads the state: legal(State, Piece, From, To) over the state's
  /// at/4 facts (kb/games.pl) decides alone, and every (piece, from, to) is a candidate.
  LearnedRules(const Game& g, const TheorySources& src);
  ~LearnedRules();
  LearnedRules(const LearnedRules&) = delete;
  LearnedRules& operator=(const LearnedRules&) = delete;

  /// Whether the theory allows moving piece m.piece from place m.from to place m.to in `s`.
  /// Throws GameError when the engine raises an error (e.g. the inference limit).
  bool allows(const State& s, const Move& m);
  /// Every move the theory allows in `s` (candidates in legal_moves() order).
  std::vector<Move> moves(const State& s);
  /// The moves asked about in `s`: reading the state, every (piece, from, to), none left
  /// out; state-free, the physically possible ones (a top piece to any other place).
  std::vector<Move> candidates(const State& s) const;
  /// True when legal/4 generates the moves from the state (no filter).
  bool reads_state() const;

  /// The name piece `i` has in the theory's vocabulary (the game label, or vision's name).
  const std::string& piece_name(int i) const;
  /// Place `i` as the theory sees it: 1D a number along the board, 2D pos(Row,Col).
  const std::string& place_term(int i) const;
  /// "legal/4", or "on/2", "fromto/5", "move/3" — the move predicates in use, in that order.
  std::vector<std::string> move_predicates() const;
  /// The learned clauses as read (writeq text, one per clause).
  const std::vector<std::string>& clauses() const;
  /// How the game was mapped onto the theory's vocabulary (for printing).
  const std::vector<std::string>& notes() const;
  /// A move in the theory's vocabulary: "c: 1 -> 3".
  std::string move_text(const Move& m) const;
  /// Whether the theory defines goal/1 (where play ends) and start/1 (where it begins),
  /// learned from the final and first states of recordings (kb/bias/goal.pl).
  bool defines_goal() const;
  bool defines_start() const;
  /// Whether the learned goal(State) or start(State) holds in `s`: asked in the engine with
  /// the state's at/4 facts, as legal/4 is. Throws GameError when the engine raises an error.
  bool goal_holds(const State& s);
  bool start_holds(const State& s);

  /// Two-player games (kb/grid.pl is loaded beside the kb, the state's turn/2 asserted with
  /// its at/4 facts): the moves legal/4 generates in `s`, asked once with piece, from and to
  /// open (the engine enumerates them); answers that name no piece or place are dropped.
  std::vector<Move> generated_moves(const State& s);
  /// Whether the theory defines wins/2 and draw/1 (learned from the ends of games).
  bool defines_wins() const;
  bool defines_draw() const;
  /// The players (in turn order) for whom the learned wins(State, Player) holds.
  std::vector<int> learned_winners(const State& s);
  /// Whether the learned draw(State) holds (false when the theory defines no draw/1).
  bool draw_holds(const State& s);

  /// Distinct instances (writeq text) of `goal` proved in the theory's engine, up to `max`;
  /// an error raised by the goal counts as failure. With `in`, that state's at/4 (and turn/2)
  /// facts are the state `game_state`'s while the goal runs.
  std::vector<std::string> solutions(const std::string& goal, size_t max = 100000,
                                     const State* in = nullptr);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A learned goal/1 or start/1 against the model's goal test or start state over a set of
/// states (every reachable one, or the first found / a sample when there are too many).
struct Agreement {
  std::string predicate;        // "goal/1" or "start/1"
  bool learned = false;         // the theory defines it
  bool model = true;            // the model has one (chess has no goal: free play)
  size_t states = 0;            // states compared
  bool all_reachable = true;    // they are every reachable state
  size_t learned_holds = 0;     // states where the learned predicate holds
  size_t model_holds = 0;       // ... where the model's goal holds / that are its start
  size_t differ = 0;            // states where the two disagree
  std::vector<std::pair<State, bool>> differing;  // the first few, with the learned verdict
  /// One line: "learned goal/1 agrees with the model's goal in all 27 reachable states", "...
  /// differs from the model's goal in 3 of 216 reachable states, e.g. ...", "the theory
  /// defines no goal/1: the model's goal is used", "chess has no goal (free play); ...".
  std::string text(const Game& g) const;
  /// True when the theory defines it, the model has one, and they agree in every state.
  bool agrees() const { return learned && model && differ == 0; }
};

/// Compares the theory's goal/1 (predicate "goal/1") or start/1 ("start/1") with the model's
/// over `states`.
Agreement compare_with_model(const Game& g, LearnedRules& rules, const std::string& predicate,
                             const std::vector<State>& states, bool all_reachable);

/// The states reachable from the model's start by its true moves, breadth first, at most
/// `cap` (`*all` false when there are more).
std::vector<State> reachable_states(const Game& g, size_t cap, bool* all);

/// What to check.
struct CheckOptions {
  size_t max_candidates = 200000;  // above this many candidate moves, sample states
  uint64_t seed = 1;               // of the state sample
  size_t show = 10;                // wrong moves to keep for printing
};

/// A candidate move the theory classifies differently from the true rules.
struct WrongMove {
  State state;
  Move move;
  bool theory_allows = false;  // true: a false positive; false: a legal move it misses
};

/// The confusion matrix of the learned legal-move relation against the true one.
struct CheckReport {
  bool reads_state = false;   // legal/4 generated the moves, with no filter
  size_t states = 0;          // states examined
  size_t reachable = 0;       // reachable states (0 = not counted: too many)
  bool sampled = false;       // states were a seeded sample
  size_t candidates = 0;      // candidate moves examined
  size_t tp = 0, fp = 0, fn = 0, tn = 0;
  std::vector<WrongMove> wrong;  // the first CheckOptions::show of fp + fn
  Agreement goal, start;         // the learned goal/1 and start/1 over the states examined
  double seconds = 0;
  /// tp / (tp + fp); 1 when the theory allows nothing and nothing is legal.
  double precision() const;
  /// tp / (tp + fn); 1 when nothing is legal.
  double recall() const;
};

/// Runs the theory on every candidate move (LearnedRules::candidates: with legal/4 every
/// (piece, from, to), no filter) of every reachable state (or a seeded sample).
CheckReport check_theory(const Game& g, LearnedRules& rules, const CheckOptions& o);

/// What play found.
struct PlayReport {
  bool solved = false;             // a goal was reached with the theory's moves
  bool verified = false;           // every move legal by the true rules, and the end a goal
  std::vector<Move> moves;         // the solution
  size_t expanded = 0;             // states expanded by the search
  size_t optimal = 0;              // length of a true shortest solution (0 = unknown)
  size_t impossible = 0;           // moves the theory allowed that no hand can make (skipped)
  bool learned_goal = false;       // the search stopped at the theory's goal/1 (else the model's)
  Agreement goal, start;           // the learned goal/1 and start/1 over the reachable states
  std::string verdict;             // one line for the user: solved, or why not
  double seconds = 0;
};

/// Breadth-first search from the start state with the theory's moves only (a state-reading
/// theory's moves that no hand can make are skipped and counted); the goal test is the
/// theory's goal/1 when it defines one, else the game's. Verifies the solution with the true
/// rules (moves legal, and the end a goal of the model's where it has one), and compares the
/// learned goal/1 and start/1 with the model's over the reachable states (at most
/// `max_states`). Never throws for an unsolvable theory: the verdict says why it is not
/// enough to play.
PlayReport play_with_theory(const Game& g, LearnedRules& rules, size_t max_states = 500000);

/// The theory as GDL (KIF syntax) for the game `g`: role, init, legal, next, goal and terminal.
/// A theory that defines legal/4 (and `rules` reads the state) gives legal from legal/4 over
/// fluents (at Piece Place Level), with kb/games.pl's state predicates as GDL rules; otherwise
/// the state-free export builds legal from on/2, fromto/5, move/3 over (stack Place List)
/// fluents. Background predicates are ground facts over the game's pieces and places. Without
/// `g` and `rules` only the rules are written. Throws GameError on an unreadable theory or a
/// state used where GDL cannot follow it.
std::string theory_to_gdl(const std::string& theory_path, const Game* g, LearnedRules* rules);

/// A Prolog term's text (a, pos(2,3), -1) as the GDL export writes it: a, (pos 2 3), -1.
std::string gdl_term(const std::string& prolog_text);

}  // namespace onlooker::games
