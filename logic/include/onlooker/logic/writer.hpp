// The Prolog writer: write/1, writeq/1, print/1 and write_canonical/1 output for
// parse-time terms, with operators, brackets and quoting such that reading writeq's
// output gives the same term back.
#pragma once

#include <string>

#include "onlooker/logic/ast.hpp"
#include "onlooker/logic/operators.hpp"

namespace onlooker::logic {

struct WriteOptions {
  bool quoted = false;        // writeq: quote atoms that need it, escape characters
  bool ignore_ops = false;    // write_canonical: f(x, y) form, lists still as [a,b]
  bool numbervars = false;    // '$VAR'(N) printed as A, B, ..., Z, A1, ...
  uint32_t max_depth = 0;     // 0 = no limit; deeper parts print as ...
  bool anonymous_as_underscore = false;  // variables named "_" print as `_` (each distinct)
};

/// Appends the text of term `id` to `out`. Variables print by their arena name when it is a
/// real name, else as `_G<index>`.
void write_term(std::string& out, const ast::Arena& arena, ast::NodeId id,
                const OperatorTable& ops, const WriteOptions& options);
std::string term_to_string(const ast::Arena& arena, ast::NodeId id, const OperatorTable& ops,
                           const WriteOptions& options = {});

/// An atom as writeq prints it (quoted only when needed).
std::string quote_atom_if_needed(std::string_view name);
/// A float in Prolog syntax: shortest text that reads back to the same double, always
/// with a '.' or exponent (1.0, 1.5e-10).
std::string format_float(double v);

}  // namespace onlooker::logic
