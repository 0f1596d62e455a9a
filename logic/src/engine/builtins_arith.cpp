// Arithmetic: is/2, the comparisons, and the ISO evaluable functors (plus the common
// extras). Integers are 64-bit: overflow raises evaluation_error(int_overflow), never wraps.
#include <array>
#include <cmath>
#include <limits>

#include "engine/builtins.hpp"

namespace onlooker::logic::engine {

namespace {

[[noreturn]] void not_evaluable(Machine& m, Atom name, uint32_t arity) {
  Cell pi[2] = {make_atom(name), make_small(arity)};
  m.type_error("evaluable", m.make_compound(functors::slash2, pi));
}

Number mk_int(int64_t v) { return Number{false, v, 0}; }

Number mk_float(Machine& m, double v) {
  if (std::isnan(v)) m.evaluation_error("undefined");
  if (std::isinf(v)) m.evaluation_error("float_overflow");
  return Number{true, 0, v};
}

double as_double(const Number& n) { return n.is_float ? n.f : static_cast<double>(n.i); }

int64_t need_int_value(Machine& m, const Number& n) {
  if (n.is_float) m.type_error("integer", m.make_float(n.f));
  return n.i;
}

int64_t to_int_checked(Machine& m, double d) {
  if (std::isnan(d) || d >= 9.2233720368547758e18 || d < -9.2233720368547758e18)
    m.evaluation_error("int_overflow");
  return static_cast<int64_t>(d);
}

int64_t floor_div(Machine& m, int64_t x, int64_t y) {
  if (y == 0) m.evaluation_error("zero_divisor");
  if (x == INT64_MIN && y == -1) m.evaluation_error("int_overflow");
  int64_t q = x / y;
  if ((x % y != 0) && ((x < 0) != (y < 0))) --q;
  return q;
}

int64_t ipow(Machine& m, int64_t base, int64_t exp) {
  if (exp < 0) {
    if (base == 1) return 1;
    if (base == -1) return exp % 2 == 0 ? 1 : -1;
    if (base == 0) m.evaluation_error("zero_divisor");
    m.type_error("float", m.make_integer(base));
  }
  int64_t r = 1;
  while (exp > 0) {
    if (exp & 1)
      if (__builtin_mul_overflow(r, base, &r)) m.evaluation_error("int_overflow");
    exp >>= 1;
    if (exp && __builtin_mul_overflow(base, base, &base)) m.evaluation_error("int_overflow");
  }
  return r;
}

Number eval(Machine& m, Cell t, int depth);

Number eval_atom(Machine& m, Atom a) {
  std::string_view n = atom_name(a);
  if (n == "pi") return Number{true, 0, M_PI};
  if (n == "e") return Number{true, 0, M_E};
  if (n == "inf" || n == "infinite") return Number{true, 0, std::numeric_limits<double>::infinity()};
  if (n == "nan") return Number{true, 0, std::numeric_limits<double>::quiet_NaN()};
  if (n == "epsilon") return Number{true, 0, std::numeric_limits<double>::epsilon()};
  if (n == "max_tagged_integer") return mk_int(kSmallMax);
  if (n == "min_tagged_integer") return mk_int(kSmallMin);
  if (n == "random") return mk_int(static_cast<int64_t>(m.random_state >> 1));
  if (n == "random_float") {
    m.random_state = m.random_state * 6364136223846793005ull + 1442695040888963407ull;
    return Number{true, 0, static_cast<double>(m.random_state >> 11) * 0x1.0p-53};
  }
  if (n == "cputime") return Number{true, 0, static_cast<double>(clock()) / CLOCKS_PER_SEC};
  if (n == "realtime") return mk_int(static_cast<int64_t>(time(nullptr)));
  if (n == "[]" ) not_evaluable(m, a, 0);
  // A one-character atom evaluates to its code ("a" in X is "a" style), as SWI does for [X].
  not_evaluable(m, a, 0);
}

Number eval_unary(Machine& m, Atom name, const Number& x) {
  std::string_view n = atom_name(name);
  switch (n.size() ? n[0] : 0) {
    default: break;
  }
  if (n == "-") {
    if (x.is_float) return Number{true, 0, -x.f};
    if (x.i == INT64_MIN) m.evaluation_error("int_overflow");
    return mk_int(-x.i);
  }
  if (n == "+") return x;
  if (n == "abs") {
    if (x.is_float) return Number{true, 0, std::fabs(x.f)};
    if (x.i == INT64_MIN) m.evaluation_error("int_overflow");
    return mk_int(x.i < 0 ? -x.i : x.i);
  }
  if (n == "sign") {
    if (x.is_float) return Number{true, 0, x.f > 0 ? 1.0 : (x.f < 0 ? -1.0 : 0.0)};
    return mk_int(x.i > 0 ? 1 : (x.i < 0 ? -1 : 0));
  }
  if (n == "min" || n == "max") not_evaluable(m, name, 1);
  if (n == "sqrt") {
    double d = as_double(x);
    if (d < 0) m.evaluation_error("undefined");
    return mk_float(m, std::sqrt(d));
  }
  if (n == "sin") return mk_float(m, std::sin(as_double(x)));
  if (n == "cos") return mk_float(m, std::cos(as_double(x)));
  if (n == "tan") return mk_float(m, std::tan(as_double(x)));
  if (n == "asin") {
    double d = as_double(x);
    if (d < -1 || d > 1) m.evaluation_error("undefined");
    return mk_float(m, std::asin(d));
  }
  if (n == "acos") {
    double d = as_double(x);
    if (d < -1 || d > 1) m.evaluation_error("undefined");
    return mk_float(m, std::acos(d));
  }
  if (n == "atan") return mk_float(m, std::atan(as_double(x)));
  if (n == "sinh") return mk_float(m, std::sinh(as_double(x)));
  if (n == "cosh") return mk_float(m, std::cosh(as_double(x)));
  if (n == "tanh") return mk_float(m, std::tanh(as_double(x)));
  if (n == "asinh") return mk_float(m, std::asinh(as_double(x)));
  if (n == "acosh") return mk_float(m, std::acosh(as_double(x)));
  if (n == "atanh") return mk_float(m, std::atanh(as_double(x)));
  if (n == "exp") return mk_float(m, std::exp(as_double(x)));
  if (n == "log") {
    double d = as_double(x);
    if (d <= 0) {
      if (!x.is_float && x.i == 0) m.evaluation_error("undefined");
      m.evaluation_error("undefined");
    }
    return mk_float(m, std::log(d));
  }
  if (n == "log2") {
    double d = as_double(x);
    if (d <= 0) m.evaluation_error("undefined");
    return mk_float(m, std::log2(d));
  }
  if (n == "float") return Number{true, 0, as_double(x)};
  if (n == "integer") {
    if (!x.is_float) return x;
    return mk_int(to_int_checked(m, std::round(x.f)));
  }
  if (n == "float_integer_part") {
    if (!x.is_float) m.type_error("float", m.make_integer(x.i));
    return Number{true, 0, std::trunc(x.f)};
  }
  if (n == "float_fractional_part") {
    if (!x.is_float) m.type_error("float", m.make_integer(x.i));
    return Number{true, 0, x.f - std::trunc(x.f)};
  }
  if (n == "truncate" || n == "round" || n == "ceiling" || n == "floor") {
    if (!x.is_float) return x;
    double d = n == "truncate" ? std::trunc(x.f)
             : n == "round"    ? std::round(x.f)
             : n == "ceiling"  ? std::ceil(x.f)
                               : std::floor(x.f);
    return mk_int(to_int_checked(m, d));
  }
  if (n == "\\") return mk_int(~need_int_value(m, x));
  if (n == "msb") {
    int64_t v = need_int_value(m, x);
    if (v <= 0) m.type_error("not_less_than_one", m.make_integer(v));
    return mk_int(63 - __builtin_clzll(static_cast<uint64_t>(v)));
  }
  if (n == "succ") {
    int64_t v = need_int_value(m, x);
    if (v == INT64_MAX) m.evaluation_error("int_overflow");
    return mk_int(v + 1);
  }
  if (n == "random") {
    int64_t v = need_int_value(m, x);
    if (v <= 0) m.evaluation_error("undefined");
    m.random_state = m.random_state * 6364136223846793005ull + 1442695040888963407ull;
    return mk_int(static_cast<int64_t>((m.random_state >> 33) % static_cast<uint64_t>(v)));
  }
  if (n == "random_float") return mk_float(m, as_double(x));
  not_evaluable(m, name, 1);
}

Number eval_binary(Machine& m, Atom name, const Number& x, const Number& y) {
  std::string_view n = atom_name(name);
  bool ints = !x.is_float && !y.is_float;
  int64_t r;
  if (n == "+") {
    if (ints) {
      if (__builtin_add_overflow(x.i, y.i, &r)) m.evaluation_error("int_overflow");
      return mk_int(r);
    }
    return mk_float(m, as_double(x) + as_double(y));
  }
  if (n == "-") {
    if (ints) {
      if (__builtin_sub_overflow(x.i, y.i, &r)) m.evaluation_error("int_overflow");
      return mk_int(r);
    }
    return mk_float(m, as_double(x) - as_double(y));
  }
  if (n == "*") {
    if (ints) {
      if (__builtin_mul_overflow(x.i, y.i, &r)) m.evaluation_error("int_overflow");
      return mk_int(r);
    }
    return mk_float(m, as_double(x) * as_double(y));
  }
  if (n == "/") {
    if (ints) {
      if (y.i == 0) m.evaluation_error("zero_divisor");
      if (x.i == INT64_MIN && y.i == -1) m.evaluation_error("int_overflow");
      if (x.i % y.i == 0) return mk_int(x.i / y.i);
      return mk_float(m, static_cast<double>(x.i) / static_cast<double>(y.i));
    }
    if (as_double(y) == 0.0) m.evaluation_error("zero_divisor");
    return mk_float(m, as_double(x) / as_double(y));
  }
  if (n == "//") {
    int64_t a = need_int_value(m, x), b = need_int_value(m, y);
    if (b == 0) m.evaluation_error("zero_divisor");
    if (a == INT64_MIN && b == -1) m.evaluation_error("int_overflow");
    return mk_int(a / b);
  }
  if (n == "rem") {
    int64_t a = need_int_value(m, x), b = need_int_value(m, y);
    if (b == 0) m.evaluation_error("zero_divisor");
    if (b == -1) return mk_int(0);
    return mk_int(a % b);
  }
  if (n == "mod") {
    int64_t a = need_int_value(m, x), b = need_int_value(m, y);
    if (b == 0) m.evaluation_error("zero_divisor");
    if (b == -1) return mk_int(0);
    int64_t v = a % b;
    if (v != 0 && ((v < 0) != (b < 0))) v += b;
    return mk_int(v);
  }
  if (n == "div") return mk_int(floor_div(m, need_int_value(m, x), need_int_value(m, y)));
  if (n == "min" || n == "max") {
    bool less;
    if (ints) less = x.i < y.i;
    else less = as_double(x) < as_double(y);
    if (n == "min") return less ? x : (as_double(x) == as_double(y) && !ints ? x : y);
    return less ? y : x;
  }
  if (n == "**") {
    // As SWI-Prolog (prefer_rationals false): integers to a natural power stay integers,
    // to a negative power give a float (2 ** -1 =:= 0.5) except for the bases 1 and -1.
    if (ints && (y.i >= 0 || x.i == 1 || x.i == -1)) return mk_int(ipow(m, x.i, y.i));
    double b = as_double(x), e = as_double(y);
    if (b == 0.0 && e < 0) m.evaluation_error("zero_divisor");
    if (b < 0 && e != std::floor(e)) m.evaluation_error("undefined");
    return mk_float(m, std::pow(b, e));
  }
  if (n == "^") {
    if (ints) return mk_int(ipow(m, x.i, y.i));
    double b = as_double(x), e = as_double(y);
    if (b == 0.0 && e < 0) m.evaluation_error("zero_divisor");
    if (b < 0 && e != std::floor(e)) m.evaluation_error("undefined");
    return mk_float(m, std::pow(b, e));
  }
  if (n == "atan2" || n == "atan") {
    if (as_double(x) == 0 && as_double(y) == 0) m.evaluation_error("undefined");
    return mk_float(m, std::atan2(as_double(x), as_double(y)));
  }
  if (n == "copysign") return mk_float(m, std::copysign(as_double(x), as_double(y)));
  if (n == "log") {
    double b = as_double(x), v = as_double(y);
    if (b <= 0 || v <= 0) m.evaluation_error("undefined");
    return mk_float(m, std::log(v) / std::log(b));
  }
  if (n == ">>" || n == "<<") {
    int64_t a = need_int_value(m, x), b = need_int_value(m, y);
    bool left = (n == "<<") == (b >= 0);
    uint64_t s = static_cast<uint64_t>(b < 0 ? -b : b);
    if (left) {
      if (s >= 63 || (a != 0 && (a > (INT64_MAX >> s) || a < (INT64_MIN >> s))))
        m.evaluation_error("int_overflow");
      return mk_int(static_cast<int64_t>(static_cast<uint64_t>(a) << s));
    }
    return mk_int(s >= 64 ? (a < 0 ? -1 : 0) : (a >> s));
  }
  if (n == "/\\") return mk_int(need_int_value(m, x) & need_int_value(m, y));
  if (n == "\\/") return mk_int(need_int_value(m, x) | need_int_value(m, y));
  if (n == "xor") return mk_int(need_int_value(m, x) ^ need_int_value(m, y));
  if (n == "gcd") {
    int64_t a = need_int_value(m, x), b = need_int_value(m, y);
    if (a == INT64_MIN || b == INT64_MIN) m.evaluation_error("int_overflow");
    a = a < 0 ? -a : a;
    b = b < 0 ? -b : b;
    while (b) {
      int64_t t = a % b;
      a = b;
      b = t;
    }
    return mk_int(a);
  }
  if (n == "truncate") not_evaluable(m, name, 2);
  not_evaluable(m, name, 2);
}

// The integer + - * of two small integers without the by-name dispatch: the common case.
inline bool quick_binary(Functor f, const Number& x, const Number& y, Number& out) {
  if (x.is_float || y.is_float) return false;
  static const Functor kMul = intern_functor(intern("*"), 2);
  int64_t r;
  if (f == functors::plus2) {
    if (__builtin_add_overflow(x.i, y.i, &r)) return false;
  } else if (f == functors::minus2) {
    if (__builtin_sub_overflow(x.i, y.i, &r)) return false;
  } else if (f == kMul) {
    if (__builtin_mul_overflow(x.i, y.i, &r)) return false;
  } else {
    return false;
  }
  out = mk_int(r);
  return true;
}

// A leaf of an expression, or false for a compound.
inline bool eval_leaf(Machine& m, Cell t, Number& out) {
  switch (tag_of(t)) {
    case kRef: m.instantiation_error();
    case kInt: out = mk_int(small_value(t)); return true;
    case kBig: out = mk_int(static_cast<int64_t>(*ptr_of(t))); return true;
    case kFlt: out = Number{true, 0, m.float_value(t)}; return true;
    case kAtm: out = eval_atom(m, atom_of(t)); return true;
    case kStr: return false;
    default: m.type_error("evaluable", t);
  }
}

// Evaluation runs on an explicit stack (no C++ recursion with the expression's depth):
// items are subterms to evaluate or operators to apply to the values on top of `vals`.
// Past a few thousand compounds the expression is checked once for a cycle (X = X+1):
// a cyclic expression raises type_error(expression, E) as in SWI-Prolog. Work is charged
// as inferences, so a small expression that shares subterms a lot cannot run unbounded.
Number eval(Machine& m, Cell t, int /*depth*/) {
  t = deref(t);
  Number leaf;
  if (eval_leaf(m, t, leaf)) return leaf;
  if (compound_arity(t) == 2) {
    Cell a = deref(arg_of(t, 1)), b = deref(arg_of(t, 2));
    if (tag_of(a) == kInt && tag_of(b) == kInt &&
        quick_binary(compound_functor(t), mk_int(small_value(a)), mk_int(small_value(b)), leaf))
      return leaf;
  }
  struct Item {
    Cell t;     // 0: apply `f`
    Functor f;
  };
  thread_local std::vector<Item> pending;
  thread_local std::vector<Number> vals;
  pending.clear();
  vals.clear();
  pending.push_back({t, Functor{}});
  size_t steps = 0;
  while (!pending.empty()) {
    Item it = pending.back();
    pending.pop_back();
    if (it.t == 0) {
      uint32_t n = functor_arity(it.f);
      Atom name = functor_name(it.f);
      if (n == 1) {
        vals.back() = eval_unary(m, name, vals.back());
      } else {
        Number y = vals.back();
        vals.pop_back();
        Number x = vals.back();
        if (!quick_binary(it.f, x, y, vals.back())) vals.back() = eval_binary(m, name, x, y);
      }
      continue;
    }
    Cell x = deref(it.t);
    if (eval_leaf(m, x, leaf)) {
      vals.push_back(leaf);
      continue;
    }
    if ((++steps & 4095) == 0) {
      if (steps == 4096 && !m.is_acyclic(t)) m.type_error("expression", t);
      m.charge_checked(256);  // an inference per 16 compounds
    }
    Functor f = compound_functor(x);
    uint32_t n = functor_arity(f);
    if (f == functors::dot2 && deref(arg_of(x, 2)) == kNil) {
      pending.push_back({arg_of(x, 1), Functor{}});
      continue;
    }
    if (n == 1) {
      pending.push_back({0, f});
      pending.push_back({arg_of(x, 1), Functor{}});
      continue;
    }
    if (n == 2) {
      pending.push_back({0, f});
      pending.push_back({arg_of(x, 2), Functor{}});
      pending.push_back({arg_of(x, 1), Functor{}});
      continue;
    }
    not_evaluable(m, functor_name(f), n);
  }
  return vals.back();
}

int num_compare(const Number& x, const Number& y) {
  if (!x.is_float && !y.is_float) return x.i < y.i ? -1 : (x.i > y.i ? 1 : 0);
  double a = as_double(x), b = as_double(y);
  return a < b ? -1 : (a > b ? 1 : 0);
}

bool bi_is(Machine& m, Cell* a) { return m.unify(a[0], number_cell(m, eval(m, a[1], 0))); }

// Both sides small integers already: compare without evaluating.
inline bool small_pair(Cell* a, int64_t& x, int64_t& y) {
  Cell p = deref(a[0]), q = deref(a[1]);
  if (tag_of(p) != kInt || tag_of(q) != kInt) return false;
  x = small_value(p);
  y = small_value(q);
  return true;
}
bool bi_eq(Machine& m, Cell* a) {
  int64_t x, y;
  if (small_pair(a, x, y)) return x == y;
  return num_compare(eval(m, a[0], 0), eval(m, a[1], 0)) == 0;
}
bool bi_ne(Machine& m, Cell* a) {
  int64_t x, y;
  if (small_pair(a, x, y)) return x != y;
  return num_compare(eval(m, a[0], 0), eval(m, a[1], 0)) != 0;
}
bool bi_lt(Machine& m, Cell* a) {
  int64_t x, y;
  if (small_pair(a, x, y)) return x < y;
  return num_compare(eval(m, a[0], 0), eval(m, a[1], 0)) < 0;
}
bool bi_gt(Machine& m, Cell* a) {
  int64_t x, y;
  if (small_pair(a, x, y)) return x > y;
  return num_compare(eval(m, a[0], 0), eval(m, a[1], 0)) > 0;
}
bool bi_le(Machine& m, Cell* a) {
  int64_t x, y;
  if (small_pair(a, x, y)) return x <= y;
  return num_compare(eval(m, a[0], 0), eval(m, a[1], 0)) <= 0;
}
bool bi_ge(Machine& m, Cell* a) {
  int64_t x, y;
  if (small_pair(a, x, y)) return x >= y;
  return num_compare(eval(m, a[0], 0), eval(m, a[1], 0)) >= 0;
}

}  // namespace

Number eval_arith(Machine& m, Cell expr) { return eval(m, expr, 0); }

Cell number_cell(Machine& m, const Number& n) {
  return n.is_float ? m.make_float(n.f) : m.make_integer(n.i);
}

void register_arith_builtins(std::vector<BuiltinDef>& t) {
  auto det = [&](const char* name, uint32_t arity, DetFn fn, const char* mode, const char* doc) {
    t.push_back({name, arity, fn, nullptr, Control::None, mode, doc});
  };
  det("is", 2, bi_is, "?number, +evaluable", "Evaluates the expression and unifies the result.");
  det("=:=", 2, bi_eq, "+evaluable, +evaluable", "Arithmetic equality.");
  det("=\\=", 2, bi_ne, "+evaluable, +evaluable", "Arithmetic inequality.");
  det("<", 2, bi_lt, "+evaluable, +evaluable", "Arithmetic less than.");
  det(">", 2, bi_gt, "+evaluable, +evaluable", "Arithmetic greater than.");
  det("=<", 2, bi_le, "+evaluable, +evaluable", "Arithmetic less or equal.");
  det(">=", 2, bi_ge, "+evaluable, +evaluable", "Arithmetic greater or equal.");
  uint8_t kind = 1;
  for (size_t i = t.size() - 7; i < t.size(); ++i) t[i].arith = kind++;
}

namespace {
// A stored operand that is a small integer, or a clause variable bound to one.
inline bool quick_leaf(Cell s, Cell* env, int64_t& out) {
  if (tag_of(s) == kVar) s = deref(env[payload(s)]);
  if (tag_of(s) != kInt) return false;
  out = small_value(s);
  return true;
}

// Interned when the program starts (the atom tables are ready on first use), so that the
// fast path below has no guard to test on each call.
const Functor kMul = intern_functor(atoms::star, 2);

// A stored expression: a small-integer leaf, or X+Y, X-Y, X*Y of two leaves whose result
// fits a small integer. Anything else (floats, bigger terms, overflow, errors) is left to
// the general evaluator, so results and errors are the same either way.
inline bool quick_value(const Cell* base, Cell s, Cell* env, int64_t& out) {
  if (tag_of(s) != kStr) return quick_leaf(s, env, out);
  const Cell* p = base + payload(s);
  if (arity_of(p[0]) != 2) return false;
  int64_t x, y;
  if (!quick_leaf(p[1], env, x) || !quick_leaf(p[2], env, y)) return false;
  Functor f = functor_of(p[0]);
  bool overflow;
  if (f == functors::plus2) overflow = __builtin_add_overflow(x, y, &out);
  else if (f == functors::minus2) overflow = __builtin_sub_overflow(x, y, &out);
  else if (f == kMul) overflow = __builtin_mul_overflow(x, y, &out);
  else return false;
  return !overflow && fits_small(out);
}
}  // namespace

namespace {
// For each type test (QuickKind from kQuickVar), bit t set when the test holds for a
// dereferenced cell of tag t: the builtins' own classification, tabled.
const std::array<uint8_t, kQuickEnd - kQuickVar> kTestMasks = [] {
  std::array<uint8_t, kQuickEnd - kQuickVar> masks{};
  for (Cell t = 0; t < 8; ++t) {
    bool holds[] = {is_var(t), !is_var(t),   is_atom(t),     is_number(t),
                    is_int(t), is_atomic(t), is_compound(t), is_callable(t)};
    static_assert(std::size(holds) == kQuickEnd - kQuickVar);
    for (size_t k = 0; k < std::size(holds); ++k)
      if (holds[k]) masks[k] |= static_cast<uint8_t>(1u << t);
  }
  return masks;
}();
}  // namespace

// The kinds from kQuickUnify on: the type tests here (a leaf: no call, no saved register),
// =/2 and the others by tail calls.
bool Machine::quick_other(const BuiltinDef* b, const Cell* base, const Cell* sub, Cell* env,
                          bool& result) {
  uint8_t kind = b->arith;
  if (kind >= kQuickVar) {
    // A type test of a clause variable, an atom or a small integer (anything else stored,
    // a compound or a float, is left to the builtin).
    Cell s = sub[0];
    Cell t;
    if (tag_of(s) == kVar)
      t = deref(env[payload(s)]);
    else if (tag_of(s) == kAtm || tag_of(s) == kInt)
      t = s;
    else
      return false;
    result = (kTestMasks[kind - kQuickVar] >> tag_of(t)) & 1;
    return true;
  }
  if (kind == kQuickUnify) return quick_unify(base, sub, env, result);
  return quick_builtin(b, base, sub, env, result);
}

bool Machine::quick_arith(const BuiltinDef* b, const Cell* base, const Cell* sub, Cell* env,
                          bool& result) {
  if (b->arith >= kQuickUnify) return quick_other(b, base, sub, env, result);
  int64_t x, y;
  if (b->arith == 1) {
    if (!quick_value(base, sub[1], env, y)) return false;
    Cell v = make_small(y);
    Cell lhs = tag_of(sub[0]) == kVar ? deref(env[payload(sub[0])]) : sub[0];
    if (tag_of(lhs) == kRef) {
      bind_quick(ptr_of(lhs), v);
      result = true;
    } else if (tag_of(lhs) == kInt || tag_of(lhs) == kAtm) {
      result = lhs == v;
    } else {
      return false;  // a compound, float or big integer on the left: the general path
    }
    return true;
  }
  if (!quick_value(base, sub[0], env, x) || !quick_value(base, sub[1], env, y)) return false;
  switch (b->arith) {
    case 2: result = x == y; break;
    case 3: result = x != y; break;
    case 4: result = x < y; break;
    case 5: result = x > y; break;
    case 6: result = x <= y; break;
    default: result = x >= y; break;
  }
  return true;
}

}  // namespace onlooker::logic::engine
