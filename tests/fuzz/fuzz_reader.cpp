// libFuzzer target: the reader on arbitrary bytes. Every input must end in a bounded number
// of next() calls, with diagnostics that carry a position; what was read must survive
// writeq -> read unchanged, and the clause-set reader and printers must not crash.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "onlooker/logic/clause_set.hpp"
#include "onlooker/logic/reader.hpp"
#include "onlooker/logic/writer.hpp"

using namespace onlooker::logic;

namespace {

[[noreturn]] void die(const char* what) {
  __builtin_trap();
  (void)what;
}

std::string canonical(const ast::Arena& a, ast::NodeId id, const OperatorTable& ops) {
  WriteOptions w;
  w.quoted = true;
  w.ignore_ops = true;
  return term_to_string(a, id, ops, w);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  static const OperatorTable ops;
  ast::Arena arena;
  Diagnostics diags;
  Reader reader(text, "fuzz.pl", ops);
  ReadTerm t;
  size_t calls = 0;
  for (;;) {
    ReadStatus s = reader.next(arena, t, diags);
    if (++calls > size + 2) die("reader did not terminate");
    if (s == ReadStatus::End) break;
    if (s == ReadStatus::Error) {
      const Diagnostic& d = diags.all().back();
      if (d.loc.line == 0 || d.loc.col == 0) die("diagnostic without a position");
      (void)format_diagnostic(d);
      continue;
    }
    // Round trip: writeq's text reads back as the same term.
    WriteOptions q;
    q.quoted = true;
    std::string w = term_to_string(arena, t.term, ops, q);
    ast::Arena b;
    Diagnostics d2;
    auto back = read_one(w, b, ops, d2);
    if (!back) die("writeq output does not read back");
    if (canonical(b, back->term, ops) != canonical(arena, t.term, ops)) die("writeq round trip changed the term");
    WriteOptions c;
    c.quoted = true;
    c.ignore_ops = true;
    std::string cw = term_to_string(arena, t.term, ops, c);
    Diagnostics d3;
    ast::Arena b3;
    if (!read_one(cw, b3, ops, d3)) die("write_canonical output does not read back");
  }
  // The clause-set layer over the same text: .pl -> set -> .pl must be stable.
  Diagnostics cd;
  ClauseSet set = clause_set_from_prolog(text, "fuzz.pl", ops, cd);
  std::string pl = clause_set_to_prolog(set, ops);
  std::string js = clause_set_to_json(set);
  Diagnostics cd2;
  ClauseSet again = clause_set_from_prolog(pl, "again.pl", ops, cd2);
  if (cd2.has_errors()) die("printed clause set does not read back");
  if (clause_set_to_prolog(again, ops) != pl) die("clause set .pl round trip is not stable");
  return 0;
}
