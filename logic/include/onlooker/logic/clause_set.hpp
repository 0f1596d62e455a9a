// Clause sets: a learning problem or a body of observations as data — background clauses,
// positive and negative examples, mode declarations, settings — and its two encodings:
// Prolog text (.pl, Progol's conventions) and versioned JSON
// ({"format": "onlooker-clauses", "version": 1, ...}, structured terms, never Prolog text
// inside strings). A round trip between the two is lossless.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "onlooker/logic/ast.hpp"
#include "onlooker/logic/diagnostics.hpp"
#include "onlooker/logic/operators.hpp"

namespace onlooker::logic {

/// `:- modeh(Recall, Template).` or `:- modeb(Recall, Template).`
struct ModeDecl {
  bool head = false;         // modeh (true) or modeb (false)
  int64_t recall = 1;        // -1 stands for `*`
  ast::NodeId atom = 0;      // the template, with +type / -type / #type arguments
  SourcePos pos;
  bool aleph_mode = false;   // from Aleph's mode/2 (both a head and a body mode): a head only
                             // for a predicate with examples, as Aleph takes it
};

struct ClauseSet {
  ast::Arena arena;                        // owns every term below
  std::vector<ast::NodeId> background;     // clauses: facts `p(a).` and rules `(H :- B)`
  std::vector<ast::NodeId> positives;      // ground or non-ground atoms
  std::vector<ast::NodeId> negatives;
  std::vector<ModeDecl> modes;
  std::vector<ast::NodeId> determinations; // the two P/N terms as determination(P/N, Q/M)
  std::vector<std::pair<std::string, ast::NodeId>> settings;  // set(Name, Value), in order
  std::vector<ast::NodeId> directives;     // any other directive's goal, in order
  std::vector<SourcePos> background_pos;   // parallel to background, when read from text
  // Read from text that uses Aleph's own constructs (its sections, aleph_set/2, mode/2,
  // `:- aleph.`, `:- use_module(library(aleph))`): the learner then takes Aleph's defaults.
  // Not part of either encoding.
  bool aleph_syntax = false;
};

/// Parses Prolog text with Progol's conventions: facts of modeh predicates are positives,
/// `:- Atom.` directives of modeh predicates are negatives, modeh/modeb/determination/set
/// directives are recorded (both `.` and CProgol's `?` endings). Errors go to diags.
ClauseSet clause_set_from_prolog(std::string_view text, const std::string& file_name,
                                 const OperatorTable& ops, Diagnostics& diags);
/// Prints a clause set as Prolog text that clause_set_from_prolog reads back to the same set.
std::string clause_set_to_prolog(const ClauseSet& set, const OperatorTable& ops);

/// Parses the JSON encoding; errors (with the JSON path and, for syntax errors, line and
/// column) go to diags.
ClauseSet clause_set_from_json(std::string_view text, const std::string& file_name,
                               Diagnostics& diags);
/// The JSON encoding, pretty-printed, keys in a fixed order (deterministic output).
std::string clause_set_to_json(const ClauseSet& set);

}  // namespace onlooker::logic
