// Reading a learning problem from files: Prolog (.pl, Progol's conventions, CProgol's `?`
// directives), JSON clause sets (.json) and Aleph's STEM.b / STEM.f / STEM.n, mixed freely.
// Parts are merged into one InputSet; facts of any modeh predicate (from whichever file)
// are positives. Then the background goes into an Engine and the rest into a Problem.
#pragma once

#include <string>
#include <vector>

#include "onlooker/logic/ast.hpp"
#include "onlooker/logic/diagnostics.hpp"
#include "onlooker/logic/engine.hpp"
#include "onlooker/logic/learn/learner.hpp"

namespace onlooker::logic::learn {

/// Everything read from the input files, each item with where it came from.
struct InputSet {
  struct Item {
    ast::NodeId term = 0;
    Location loc;
    // A background fact of a modeh predicate that its own file placed in the background
    // (Aleph's begin_bg section, a JSON background, `:- background(F).`): never an example.
    bool pinned = false;
  };
  struct ModeItem {
    bool head = false;
    int64_t recall = 1;  // -1 = *
    ast::NodeId atom = 0;
    Location loc;
    bool aleph_mode = false;  // Aleph's mode/2: a head only where there are examples
  };
  ast::Arena arena;
  std::vector<Item> background, positives, negatives, determinations, directives;
  std::vector<ModeItem> modes;
  std::vector<std::pair<std::string, Item>> settings;
  std::vector<std::string> files;  // as read, in order
  std::vector<Recording> recordings;  // the renamed recordings' own constants, in read order
  // Some input is in Aleph's dialect (a STEM.b/.f/.n triple, an .f or .n file, or text with
  // Aleph's own constructs): evalfn `auto` then means Aleph's default, coverage.
  bool aleph = false;
};

/// Reads one input: `path` ending in .json is a clause set; .f / .n are Aleph positives /
/// negatives; any other existing file is Prolog text; a path that does not exist but
/// whose STEM.b does is an Aleph triple (STEM.b, STEM.f, optional STEM.n). Prolog text is
/// read with Aleph's single-file sections (begin_bg, begin_in_pos, begin_in_neg) and
/// CProgol's consult lists (`:- [file]?`, `:- consult(file).`), whose files are read as
/// further inputs, relative to the file that names them.
/// With `local_tag`, the constants of the input's own piece/1 and state/1 facts are renamed
/// TAG_NAME throughout it (not in the files it consults) and listed in into.recordings.
bool read_input(const std::string& path, const OperatorTable& ops, InputSet& into,
                Diagnostics& diags, const std::string& local_tag = {});

/// Reads every input. When two or more of them are recordings (clause sets with piece/1 or
/// state/1 facts, vision's observations), each recording's pieces and states are kept
/// apart: renamed rNNNNNNNN_NAME, the tag a hash of the file's text (a repeat of an identical
/// text gets _2, _3, ...); the other inputs are read first, in their order, then the
/// recordings in the order of their hashes, so the merged set does not depend on the order
/// or the names of the files. A ground fact that several recordings give (after renaming:
/// what they share, such as the players and the board's x/1 and y/1) is kept once, the first
/// recording's. With one recording or none: each input as read_input, in order.
/// Each file is parsed once.
bool read_inputs(const std::vector<std::string>& paths, const OperatorTable& ops, InputSet& into,
                 Diagnostics& diags);

/// After all inputs are read: facts (and `:- Atom.` negatives) of modeh predicates that
/// other files' background held move to the examples.
void classify_examples(InputSet& in);

/// Loads the background clauses into the engine's program and runs the directives that are
/// not the learner's own (set/1, generalise/1, ... are interpreted by build_problem).
bool load_background(const InputSet& in, Engine& engine, Diagnostics& diags);

/// Builds the problem: modes, determinations, settings (then `overrides`, NAME=VALUE),
/// examples. Errors name file and line.
bool build_problem(const InputSet& in, const std::vector<std::string>& overrides,
                   Problem& problem, Diagnostics& diags);

}  // namespace onlooker::logic::learn
