// libFuzzer target: the JSON clause-set loader on arbitrary bytes. It must never crash;
// whatever it accepts must print as JSON and .pl that read back to the same set.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "onlooker/logic/clause_set.hpp"

using namespace onlooker::logic;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  Diagnostics diags;
  ClauseSet set = clause_set_from_json(text, "fuzz.json", diags);
  if (diags.has_errors()) return 0;
  std::string js = clause_set_to_json(set);
  Diagnostics d2;
  ClauseSet back = clause_set_from_json(js, "again.json", d2);
  if (d2.has_errors()) __builtin_trap();           // our own output must load
  if (clause_set_to_json(back) != js) __builtin_trap();  // and be a fixed point
  static const OperatorTable ops;
  std::string pl = clause_set_to_prolog(back, ops);
  Diagnostics d3;
  ClauseSet from_pl = clause_set_from_prolog(pl, "again.pl", ops, d3);
  if (d3.has_errors()) __builtin_trap();
  if (clause_set_to_prolog(from_pl, ops) != pl) __builtin_trap();
  return 0;
}
