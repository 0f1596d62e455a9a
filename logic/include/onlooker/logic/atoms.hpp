// Interned atoms and functors, shared by every engine in the process.
//
// An Atom is a 32-bit handle to a unique name; a Functor is a handle to a unique
// (name, arity) pair. Interning is thread-safe; looking a name up by handle is lock-free,
// because names live in fixed chunks that never move once written.
#pragma once

#include <cstdint>
#include <functional>
#include <string_view>

namespace onlooker::logic {

/// Handle to an interned atom name.
struct Atom {
  uint32_t id = 0;
  friend bool operator==(Atom a, Atom b) { return a.id == b.id; }
  friend bool operator!=(Atom a, Atom b) { return a.id != b.id; }
};

/// Handle to an interned name/arity pair.
struct Functor {
  uint32_t id = 0;
  friend bool operator==(Functor a, Functor b) { return a.id == b.id; }
  friend bool operator!=(Functor a, Functor b) { return a.id != b.id; }
};

/// Returns the atom for `name`, creating it on first use.
Atom intern(std::string_view name);
/// The text of an atom. The view stays valid for the life of the process.
std::string_view atom_name(Atom a);
/// Number of atoms interned so far.
uint32_t atom_count();

/// Returns the functor name/arity, creating it on first use.
Functor intern_functor(Atom name, uint32_t arity);
Atom functor_name(Functor f);
uint32_t functor_arity(Functor f);
uint32_t functor_count();

/// Atoms the engine, reader and writer use, interned at start-up with fixed ids so they
/// can be compared without a lookup. Order here is the order of interning.
#define ONLOOKER_FIXED_ATOMS(X)                                                          \
  X(nil, "[]") X(dot, ".") X(comma, ",") X(curly, "{}") X(minus, "-") X(plus, "+")        \
  X(true_, "true") X(fail, "fail") X(false_, "false") X(cut, "!") X(semicolon, ";")       \
  X(arrow, "->") X(soft_arrow, "*->") X(neck, ":-") X(query, "?-") X(not_provable, "\\+") \
  X(call, "call") X(bar, "|") X(empty, "") X(error, "error") X(end_of_file, "end_of_file") \
  X(slash, "/") X(var_functor, "$VAR") X(eq, "=") X(caret, "^") X(catch_, "catch")         \
  X(findall, "findall") X(on, "on") X(off, "off") X(user, "user") X(star, "*")            \
  X(question, "?") X(backquote, "`") X(dcg_arrow, "-->")

namespace atoms {
enum : uint32_t {
#define ONLOOKER_ATOM_ENUM(id, text) id##_id,
  ONLOOKER_FIXED_ATOMS(ONLOOKER_ATOM_ENUM)
#undef ONLOOKER_ATOM_ENUM
  fixed_count
};
#define ONLOOKER_ATOM_CONST(id, text) inline constexpr Atom id{id##_id};
ONLOOKER_FIXED_ATOMS(ONLOOKER_ATOM_CONST)
#undef ONLOOKER_ATOM_CONST
}  // namespace atoms

/// Functors interned right after the fixed atoms, with fixed ids.
#define ONLOOKER_FIXED_FUNCTORS(X)                                                         \
  X(dot2, dot, 2) X(comma2, comma, 2) X(semicolon2, semicolon, 2) X(arrow2, arrow, 2)     \
  X(soft_arrow2, soft_arrow, 2) X(neck2, neck, 2) X(neck1, neck, 1) X(not1, not_provable, 1) \
  X(call1, call, 1) X(error2, error, 2) X(slash2, slash, 2) X(minus2, minus, 2)           \
  X(plus2, plus, 2) X(minus1, minus, 1) X(plus1, plus, 1) X(var1, var_functor, 1)         \
  X(eq2, eq, 2) X(caret2, caret, 2) X(curly1, curly, 1) X(query1, query, 1)               \
  X(dcg2, dcg_arrow, 2) X(bar2, bar, 2) X(catch3, catch_, 3) X(findall3, findall, 3)

namespace functors {
enum : uint32_t {
#define ONLOOKER_FUNCTOR_ENUM(id, atom, arity) id##_id,
  ONLOOKER_FIXED_FUNCTORS(ONLOOKER_FUNCTOR_ENUM)
#undef ONLOOKER_FUNCTOR_ENUM
  fixed_count
};
#define ONLOOKER_FUNCTOR_CONST(id, atom, arity) inline constexpr Functor id{id##_id};
ONLOOKER_FIXED_FUNCTORS(ONLOOKER_FUNCTOR_CONST)
#undef ONLOOKER_FUNCTOR_CONST
}  // namespace functors

}  // namespace onlooker::logic

template <>
struct std::hash<onlooker::logic::Atom> {
  size_t operator()(onlooker::logic::Atom a) const noexcept { return a.id; }
};
template <>
struct std::hash<onlooker::logic::Functor> {
  size_t operator()(onlooker::logic::Functor f) const noexcept { return f.id; }
};
