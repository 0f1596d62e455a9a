// What the other tools print about a recording, as typed data for `vision report`: the
// theory `ilp learn` writes (its Prolog text with statistics comments, or `--json`), the
// report of `games check --json` and the solution of `games play --json`. Readers only: the
// writers are those tools. Errors name the file and, for JSON, the line and column of a
// syntax error or the JSON path of a value of the wrong kind.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "onlooker/obs/error.hpp"

namespace onlooker::obs {

/// A learned theory with the statistics `ilp learn` prints beside its clauses.
struct LearnedTheory {
  struct Rule {
    std::string clause;          // Prolog text, one clause ending with '.'
    std::string target;          // name/arity of its head
    int line = 0;                // where the clause starts in the file (1-based; JSON: 0)
    bool has_stats = false;      // false for a clause without a statistics comment
    int64_t positives = 0;       // positives it covered when it was found
    int64_t negatives = 0;       // negatives (posonly: random examples; exact: tuples)
    std::string negatives_kind;  // "neg", "random" or "tuples"
    int64_t length = 0, nodes = 0;
    double score = 0;
    std::string seed;  // the example its bottom clause came from
  };
  std::string evalfn;                         // "posonly", "coverage", ... ("" when not stated)
  std::string setting;                        // the header's description of the setting
  std::optional<int64_t> covered, positives;  // positives covered of all, when stated
  std::vector<Rule> rules;
  std::vector<std::string> uncovered;  // positives no rule covers, as text ending with '.'
  std::vector<std::string> notes;
};

/// Reads the theory text `ilp learn` prints (`% learned by ...`, `% pos N, ...` before each
/// clause, `% uncovered positives (N):`, `% note: ...`): the clauses with logic's reader,
/// the statistics from the comments. Other comments and directives are ignored, a clause
/// without statistics is kept without them. Throws ObsError "FILE:LINE:COL: error: ..." for
/// text that is not Prolog, "FILE:LINE: error: ..." for a statistics comment that cannot be
/// read.
LearnedTheory theory_from_prolog(const std::string& text, const std::string& file);
/// Reads `ilp learn --json` output ({"format": "onlooker-theory", "version": 1}).
LearnedTheory theory_from_json(const std::string& text, const std::string& file);
/// Reads either, by its first non-blank character ('{': JSON).
LearnedTheory read_theory(const std::string& path);

/// `games check --json`: the learned rules against the true legal moves.
struct CheckResult {
  struct Wrong {
    std::string state;           // the game's state text: {{a,b},{},{c}} per place
    std::string move;            // "piece: from -> to" in the theory's vocabulary
    bool theory_allows = false;  // true: a false positive; false: a missed legal move
  };
  std::string game, theory;
  std::vector<std::pair<std::string, int64_t>> params;
  int64_t states = 0, candidates = 0, tp = 0, fp = 0, fn = 0, tn = 0;
  bool sampled = false;
  double precision = 0, recall = 0;
  std::vector<Wrong> wrong;
};

/// Parses `games check --json` output; `file` names it in errors.
CheckResult check_from_json(const std::string& text, const std::string& file);
CheckResult read_check(const std::string& path);

/// `games play --json`: a solution found with the learned rules.
struct PlayResult {
  std::string game, verdict;
  bool solved = false, verified = false;
  std::optional<int64_t> optimal;  // the length of a shortest solution, when known
  std::vector<std::string> moves;
};

PlayResult play_from_json(const std::string& text, const std::string& file);
PlayResult read_play(const std::string& path);

/// A game state text as `games` prints it ({{a,b},{},{c}}: places, each bottom to top).
/// Throws ObsError naming `what` when it is not of that shape.
std::vector<std::vector<std::string>> parse_state_text(const std::string& text,
                                                       const std::string& what);

}  // namespace onlooker::obs
