// Shared helpers for builtin predicates: argument checks that raise ISO error terms, and
// small term utilities. Every builtin file registers its entries in the one table
// (builtin_table()), with name, arity, mode and a one-line doc.
#pragma once

#include <string>
#include <vector>

#include "engine/machine.hpp"

namespace onlooker::logic::engine {

/// The max_arity flag: compound terms up to this arity.
inline constexpr int64_t kMaxArity = 1 << 20;

/// BuiltinDef::arith kinds after the arithmetic ones (1-7): builtins that a clause body
/// runs from its stored arguments (Machine::quick_arith, quick_unify, quick_builtin).
enum QuickKind : uint8_t {
  kQuickUnify = 8,     // =/2 (occurs_check flag false)
  kQuickIdentical,     // ==/2
  kQuickNotIdentical,  // \==/2
  kQuickArg,           // arg/3, N a small integer, T a compound
  kQuickFunctor,       // functor/3 of a term, or building one from an atom and a small N
  // Type tests: a function of the tag of the dereferenced argument (quick_arith).
  kQuickVar,
  kQuickNonvar,
  kQuickAtom,
  kQuickNumber,
  kQuickInteger,
  kQuickAtomic,
  kQuickCompound,
  kQuickCallable,
  kQuickEnd
};

/// Input stream `idx`, its text ready (user_input is read whole on first use).
Stream& input_stream(Machine& m, int idx);

// --- classification (argument already dereferenced)
inline bool is_var(Cell c) { return tag_of(c) == kRef; }
inline bool is_atom(Cell c) { return tag_of(c) == kAtm; }
inline bool is_int(Cell c) { return tag_of(c) == kInt || tag_of(c) == kBig; }
inline bool is_float(Cell c) { return tag_of(c) == kFlt; }
inline bool is_number(Cell c) { return is_int(c) || is_float(c); }
inline bool is_compound(Cell c) { return tag_of(c) == kStr; }
inline bool is_atomic(Cell c) { return is_atom(c) || is_number(c); }
inline bool is_callable(Cell c) { return is_atom(c) || is_compound(c); }
inline bool is_functor(Cell c, Functor f) {
  return tag_of(c) == kStr && *ptr_of(c) == make_fun(f, functor_arity(f));
}
inline Cell arg_of(Cell c, uint32_t i) { return ptr_of(c)[i]; }  // 1-based
inline Functor compound_functor(Cell c) { return functor_of(*ptr_of(c)); }
inline uint32_t compound_arity(Cell c) { return arity_of(*ptr_of(c)); }

// --- checks: dereference, raise the ISO error when the argument does not fit
Atom need_atom(Machine& m, Cell a);
int64_t need_int(Machine& m, Cell a);
int64_t need_nonneg_int(Machine& m, Cell a);  // type_error(integer) / domain_error(not_less_than_zero)
Cell need_callable(Machine& m, Cell a);
Cell need_nonvar(Machine& m, Cell a);
/// A proper list's elements; instantiation_error for a partial list, type_error(list) else.
std::vector<Cell> need_list(Machine& m, Cell a);
/// True if `a` is a proper list (elements appended to out when given).
bool proper_list(Cell a, std::vector<Cell>* out = nullptr);
/// Name/Arity predicate indicator: fills name and arity or raises.
void need_indicator(Machine& m, Cell a, Atom& name, int64_t& arity);

/// Text of an atom, number, code list or char list (for atom_length and kin).
/// `what` names the expected type for errors.
std::string text_of(Machine& m, Cell a, const char* what);
/// The text of a number as write/1 prints it.
std::string number_text(Machine& m, Cell n);
/// Parses Prolog number syntax (as number_codes/2 does); raises syntax_error when it is
/// not a number.
Cell parse_number(Machine& m, const std::string& text);

/// Code list / char list of a UTF-8 string.
Cell codes_of(Machine& m, std::string_view s);
Cell chars_of(Machine& m, std::string_view s);
/// UTF-8 helpers.
std::vector<uint32_t> utf8_decode(std::string_view s);
void utf8_append(std::string& out, uint32_t code);
size_t utf8_length(std::string_view s);

/// Arithmetic evaluation, for builtins elsewhere (e.g. format's ~d).
struct Number {
  bool is_float = false;
  int64_t i = 0;
  double f = 0;
};
Number eval_arith(Machine& m, Cell expr);
Cell number_cell(Machine& m, const Number& n);

}  // namespace onlooker::logic::engine
