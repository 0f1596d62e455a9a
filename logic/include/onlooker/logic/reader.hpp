// The Prolog reader: text to parse-time terms (ast.hpp), with ISO syntax, the operator
// table, and diagnostics that name file, line and column. On a syntax error it reports,
// skips to the end of the clause, and can go on reading the rest.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "onlooker/logic/ast.hpp"
#include "onlooker/logic/diagnostics.hpp"
#include "onlooker/logic/operators.hpp"

namespace onlooker::logic {

enum class DoubleQuotes : uint8_t { Codes, Chars, Atom };

struct ReaderFlags {
  DoubleQuotes double_quotes = DoubleQuotes::Codes;
  /// Accept CProgol's `?`-terminated directives (`:- modeh(1, on(+d,+d))?`).
  bool progol_queries = true;
};

/// One term read from the text.
struct ReadTerm {
  ast::NodeId term = 0;
  /// Named variables of this term, in order of first appearance ("_" excluded).
  std::vector<std::pair<std::string, uint32_t>> var_names;
  /// Variables that occur once ("singletons"), by name, excluding those starting with `_`.
  std::vector<std::string> singletons;
  SourcePos start;
  /// True when the clause ended with `?` (CProgol style) instead of `.`.
  bool ended_with_question = false;
};

enum class ReadStatus { Term, End, Error };

class Reader {
 public:
  /// `ops` is consulted at every term, so op/3 directives take effect for the next clause.
  Reader(std::string_view text, std::string file_name, const OperatorTable& ops,
         ReaderFlags flags = {});
  /// Reads the next clause into `arena`. On Error a diagnostic has been added to `diags`
  /// and the reader stands after the end of the bad clause, ready to read the next.
  ReadStatus next(ast::Arena& arena, ReadTerm& out, Diagnostics& diags);
  /// Byte offset just after the last term read (or the bad clause skipped).
  size_t offset() const;
  void set_flags(ReaderFlags flags);
  const std::string& file_name() const;

  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

 private:
  struct Impl;
  Impl* impl_;
};

/// Convenience: reads every clause of `text`; errors go to `diags`.
std::vector<ReadTerm> read_all(std::string_view text, const std::string& file_name,
                               ast::Arena& arena, const OperatorTable& ops, Diagnostics& diags,
                               ReaderFlags flags = {});

/// True when the calling thread has less than `reserve` bytes of stack left. Recursive
/// code over user input (the reader, the JSON decoder) checks it to fail cleanly instead of
/// overflowing; it adapts to small thread stacks and to sanitizer builds' larger frames.
bool stack_exhausted(size_t reserve = 256 * 1024);

/// Parses a single term (no final `.` needed) — for goals typed on a command line.
std::optional<ReadTerm> read_one(std::string_view text, ast::Arena& arena,
                                 const OperatorTable& ops, Diagnostics& diags,
                                 ReaderFlags flags = {});

}  // namespace onlooker::logic
