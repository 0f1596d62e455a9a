// Runtime term cells: one 64-bit word per cell, 3 tag bits at the bottom.
//
// Heap cells hold absolute pointers (the heap is one reserved region that never moves).
// Stored cells — clause templates, findall results, thrown balls — use the same tags, but
// STR/FLT/BIG hold offsets into their own array and variables are VAR n, so they can be
// copied anywhere and instantiated against a frame of fresh variables.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

#include "onlooker/logic/atoms.hpp"

namespace onlooker::logic::engine {

using Cell = uint64_t;

enum Tag : uint64_t {
  kRef = 0,  // pointer to a cell; an unbound variable points to itself
  kAtm = 1,  // atom id << 3
  kInt = 2,  // 61-bit signed integer << 3
  kStr = 3,  // pointer (heap) or offset (stored) to a FUN header followed by the arguments
  kFun = 4,  // header of a compound term: arity << 35 | functor id << 3
  kFlt = 5,  // pointer/offset to one raw cell holding a double
  kBig = 6,  // pointer/offset to one raw cell holding an int64 outside the 61-bit range
  kVar = 7,  // stored terms only: variable number << 3
};

inline constexpr Cell kTagMask = 7;
inline constexpr int64_t kSmallMax = (int64_t(1) << 60) - 1;
inline constexpr int64_t kSmallMin = -(int64_t(1) << 60);

inline Tag tag_of(Cell c) { return static_cast<Tag>(c & kTagMask); }
inline Cell* ptr_of(Cell c) { return reinterpret_cast<Cell*>(c & ~kTagMask); }
inline uint64_t payload(Cell c) { return c >> 3; }

inline Cell make_ref(Cell* p) { return reinterpret_cast<Cell>(p); }
inline Cell make_str(Cell* p) { return reinterpret_cast<Cell>(p) | kStr; }
constexpr Cell make_atom(Atom a) { return (Cell(a.id) << 3) | kAtm; }
constexpr Cell make_fun(Functor f, uint32_t arity) {
  return (Cell(arity) << 35) | (Cell(f.id) << 3) | kFun;
}
constexpr Cell make_small(int64_t v) { return (static_cast<Cell>(v) << 3) | kInt; }
inline Cell make_var(uint64_t n) { return (n << 3) | kVar; }
inline Cell make_offset(Tag t, uint64_t off) { return (off << 3) | t; }

inline bool fits_small(int64_t v) { return v >= kSmallMin && v <= kSmallMax; }
inline int64_t small_value(Cell c) { return static_cast<int64_t>(c) >> 3; }
inline Atom atom_of(Cell c) { return Atom{static_cast<uint32_t>(c >> 3)}; }
/// The functor of a FUN header cell.
inline Functor functor_of(Cell c) { return Functor{static_cast<uint32_t>((c >> 3) & 0xffffffffu)}; }
/// The arity of a FUN header cell.
inline uint32_t arity_of(Cell c) { return static_cast<uint32_t>(c >> 35); }

inline double raw_to_double(Cell raw) { return std::bit_cast<double>(raw); }
inline Cell double_to_raw(double d) { return std::bit_cast<Cell>(d); }

inline bool is_atomic_tag(Tag t) { return t == kAtm || t == kInt || t == kFlt || t == kBig; }

/// Follows reference chains on the heap. Stops at an unbound variable (a self-reference) or
/// at a non-reference cell.
inline Cell deref(Cell c) {
  while (tag_of(c) == kRef) {
    Cell next = *ptr_of(c);
    if (next == c) return c;
    c = next;
  }
  return c;
}

inline constexpr Cell kDotFun = make_fun(functors::dot2, 2);
inline constexpr Cell kNil = make_atom(atoms::nil);
inline constexpr Cell kTrue = make_atom(atoms::true_);

inline bool is_unbound(Cell c) { return tag_of(c) == kRef; }  // after deref

}  // namespace onlooker::logic::engine
