// libFuzzer target: the solver and its builtins on goals built from the fuzzer's bytes.
//
// An input whose first byte is '?' is goal text as it stands (the seed corpus keeps the
// probes that once crashed or hung this way). Any other input drives a small generator:
// bindings X = Term over four variables — X0 = f(X0) and the like make cyclic terms, nested
// constructors make deep ones — followed by calls of builtins that walk terms (unify,
// compare, copy, findall, assert, arithmetic, lists, sorting, writing, ...), each inside
// catch/3 so that one error does not end the rest. Every goal runs under small inference,
// heap and time limits and must end — with a solution, a failure or an error — without
// crashing (ASan/UBSan) and without leaking (LeakSanitizer at exit).
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

#include "onlooker/logic/engine.hpp"

using namespace onlooker::logic;

namespace {

class Bytes {
 public:
  Bytes(const uint8_t* d, size_t n) : d_(d), n_(n) {}
  bool empty() const { return i_ >= n_; }
  uint32_t next(uint32_t mod) {
    if (mod == 0) return 0;
    uint32_t v = i_ < n_ ? d_[i_++] : 0;
    return v % mod;
  }

 private:
  const uint8_t* d_;
  size_t n_;
  size_t i_ = 0;
};

std::string var(Bytes& b) { return "X" + std::to_string(b.next(4)); }

// A term of bounded size (no C++ recursion worth mentioning: depth <= 4).
std::string term(Bytes& b, int depth) {
  static const char* atoms[] = {"a", "b", "[]", "f", "'hello world'", "\"ab\"", "1.5", "-3",
                                "0", "1", "2", "100000", "9223372036854775807", "1.0e300"};
  uint32_t k = b.next(depth > 0 ? 12 : 3);
  switch (k) {
    case 0: return var(b);
    case 1: return atoms[b.next(sizeof atoms / sizeof atoms[0])];
    case 2: return "_";
    case 3: return "f(" + term(b, depth - 1) + ")";
    case 4: return "g(" + term(b, depth - 1) + ", " + term(b, depth - 1) + ")";
    case 5: return "[" + term(b, depth - 1) + "|" + term(b, depth - 1) + "]";
    case 6: return "(" + term(b, depth - 1) + " + " + term(b, depth - 1) + ")";
    case 7: return "(" + term(b, depth - 1) + " * " + term(b, depth - 1) + ")";
    case 8: return "-(" + term(b, depth - 1) + ")";
    case 9: return "[" + term(b, depth - 1) + ", " + term(b, depth - 1) + "]";
    case 10: return "(" + term(b, depth - 1) + " ** " + term(b, depth - 1) + ")";
    default: return "h(" + var(b) + ", " + term(b, depth - 1) + ")";
  }
}

// One goal over the variables; most walk their arguments.
std::string goal(Bytes& b) {
  std::string x = var(b), y = var(b), t = term(b, 3);
  switch (b.next(44)) {
    case 0: return x + " = " + t;
    case 1: return x + " = " + y;
    case 2: return x + " == " + y;
    case 3: return "compare(_, " + x + ", " + y + ")";
    case 4: return "copy_term(" + x + ", " + y + ")";
    case 5: return "findall(" + x + ", member(" + x + ", [" + t + ", " + y + "]), _)";
    case 6: return "ground(" + x + ")";
    case 7: return "term_variables(" + x + ", _)";
    case 8: return "assertz(fz(" + x + "))";
    case 9: return "retract(fz(" + x + "))";
    case 10: return "format(atom(_), \"~w\", [" + x + "])";
    case 11: return "format(atom(_), \"~w ~q ~p ~a\", [" + x + ", " + y + ", " + t + ", " + x + "])";
    case 12: return "length(" + x + ", _)";
    case 13: return "length(" + x + ", " + y + ")";
    case 14: return "msort(" + x + ", _)";
    case 15: return "sort(" + x + ", " + y + ")";
    case 16: return "_ is " + x;
    case 17: return x + " =.. " + y;
    case 18: return "functor(" + x + ", _, _)";
    case 19: return "arg(1, " + x + ", " + y + ")";
    case 20: return "atom_codes(" + x + ", " + y + ")";
    case 21: return "atom_length(" + x + ", _)";
    case 22: return "catch(throw(" + x + "), _, true)";
    case 23: return "nb_setval(fz, " + x + "), nb_getval(fz, " + y + ")";
    case 24: return "acyclic_term(" + x + ")";
    case 25: return x + " =@= " + y;
    case 26: return "unify_with_occurs_check(" + x + ", " + y + ")";
    case 27: return "numbervars(" + x + ", 0, _)";
    case 28: return "keysort(" + x + ", _)";
    case 29: return "term_to_atom(" + x + ", _)";
    case 30: return "atomic_list_concat(" + x + ", _)";
    case 31: return x + " \\= " + y;
    case 32: return "\\+ " + x + " = " + y;
    case 33: return "setof(" + x + ", member(" + x + ", [" + t + "]), _)";
    case 34: return x + " @< " + y;
    case 35: return "_ is " + x + " + " + y;
    case 36: return x + " =:= " + y;
    case 37: return "sub_atom(" + x + ", _, _, _, _)";
    case 38: return "copy_term(" + x + ", C), C == " + x;
    case 39: return "sum_list(" + x + ", _)";
    case 40: return "call(" + x + ")";
    case 41: return "append(" + x + ", " + y + ", _)";
    case 42: return "number_codes(" + x + ", " + y + ")";
    default: return "between(1, 3, " + x + ")";
  }
}

std::string generate(Bytes& b) {
  std::string g;
  int n = 0;
  while (!b.empty() && n < 12) {
    if (n++) g += ", ";
    if (b.next(4) == 0) g += goal(b);  // unprotected: an error ends the query
    else g += "catch((" + goal(b) + "), _, true)";
  }
  return g.empty() ? "true" : g;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return 0;
  std::string text;
  if (size > 0 && data[0] == '?') {
    text.assign(reinterpret_cast<const char*>(data) + 1, size - 1);
  } else {
    Bytes b(data, size);
    text = generate(b);
  }
  Engine e;
  std::ostringstream out, err;
  e.set_output(&out);
  e.set_error_output(&err);
  Diagnostics d;
  e.consult_string(":- dynamic(fz/1).\n", "fuzz.pl", d);
  Limits lim;
  lim.inferences = 200'000;
  lim.heap_cells = 1 << 20;
  lim.seconds = 5;
  Query q = e.query(text, lim);
  for (int i = 0; i < 4 && q.next(); ++i) {
    (void)q.bindings();  // the answer's text: finite even for cyclic bindings
  }
  if (q.outcome() == Outcome::Error) (void)q.error_text();
  return 0;
}
