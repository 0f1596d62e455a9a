// Atoms, characters and numbers as text: atom_codes, atom_chars, char_code, atom_length,
// atom_concat, sub_atom, number_codes, number_chars, atom_number, atomic_list_concat,
// upcase_atom, term_to_atom. Text is UTF-8; lengths and positions count characters.
#include <algorithm>
#include <cstdio>
#include <cstring>

#include "engine/builtins.hpp"

namespace onlooker::logic::engine {

// ---------------------------------------------------------------------------------------
// UTF-8

std::vector<uint32_t> utf8_decode(std::string_view s) {
  std::vector<uint32_t> out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size();) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    uint32_t cp;
    size_t n;
    if (c < 0x80) { cp = c; n = 1; }
    else if ((c >> 5) == 6 && i + 1 < s.size()) { cp = c & 0x1f; n = 2; }
    else if ((c >> 4) == 14 && i + 2 < s.size()) { cp = c & 0x0f; n = 3; }
    else if ((c >> 3) == 30 && i + 3 < s.size()) { cp = c & 0x07; n = 4; }
    else { cp = c; n = 1; }
    for (size_t k = 1; k < n; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3f);
    out.push_back(cp);
    i += n;
  }
  return out;
}

void utf8_append(std::string& out, uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xc0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3f));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xe0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
    out += static_cast<char>(0x80 | (cp & 0x3f));
  } else {
    out += static_cast<char>(0xf0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3f));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3f));
    out += static_cast<char>(0x80 | (cp & 0x3f));
  }
}

size_t utf8_length(std::string_view s) {
  size_t n = 0;
  for (char c : s)
    if ((static_cast<unsigned char>(c) & 0xc0) != 0x80) ++n;
  return n;
}

namespace {
std::string_view char_atom_text(uint32_t cp, std::string& buf) {
  buf.clear();
  utf8_append(buf, cp);
  return buf;
}
// Byte offset of character index `ci` in s.
size_t byte_offset(std::string_view s, size_t ci) {
  size_t i = 0, n = 0;
  while (i < s.size() && n < ci) {
    ++i;
    while (i < s.size() && (static_cast<unsigned char>(s[i]) & 0xc0) == 0x80) ++i;
    ++n;
  }
  return i;
}
}  // namespace

Cell codes_of(Machine& m, std::string_view s) {
  std::vector<uint32_t> cps = utf8_decode(s);
  return m.build_list(cps.size(), kNil, [&](size_t i, Cell*) { return make_small(cps[i]); });
}

Cell chars_of(Machine& m, std::string_view s) {
  std::vector<uint32_t> cps = utf8_decode(s);
  std::string buf;
  return m.build_list(cps.size(), kNil, [&](size_t i, Cell*) {
    return make_atom(intern(char_atom_text(cps[i], buf)));
  });
}

std::string number_text(Machine& m, Cell n) {
  n = deref(n);
  if (is_float(n)) return format_float(m.float_value(n));
  int64_t v;
  m.get_integer(n, v);
  return std::to_string(v);
}

std::string text_of(Machine& m, Cell a, const char* what) {
  a = deref(a);
  if (is_var(a)) m.instantiation_error();
  if (is_atom(a)) return std::string(atom_name(atom_of(a)));
  if (is_number(a)) return number_text(m, a);
  if (is_functor(a, functors::dot2)) {
    std::string out;
    Cell tail = for_each_list(a, [&](Cell e) {
      if (is_var(e)) m.instantiation_error();
      if (is_int(e)) {
        int64_t c;
        m.get_integer(e, c);
        if (c < 0 || c > 0x10ffff) m.representation_error("character_code");
        utf8_append(out, static_cast<uint32_t>(c));
      } else if (is_atom(e) && utf8_length(atom_name(atom_of(e))) == 1) {
        out += atom_name(atom_of(e));
      } else {
        m.type_error(what, a);
      }
    });
    if (is_var(tail)) m.instantiation_error();
    if (tail != kNil) m.type_error(what, a);
    return out;
  }
  m.type_error(what, a);
}

Cell parse_number(Machine& m, const std::string& text) {
  // Leading layout is allowed; a sign may precede the number.
  ast::Arena arena;
  Diagnostics diags;
  size_t i = 0;
  while (i < text.size() && (text[i] == ' ' || text[i] == '\t' || text[i] == '\n' || text[i] == '\r')) ++i;
  std::string body = text.substr(i);
  bool neg = false;
  if (!body.empty() && body[0] == '-') {
    neg = true;
    body = body.substr(1);
  } else if (!body.empty() && body[0] == '+') {
    body = body.substr(1);
  }
  if (body.empty() || !(body[0] >= '0' && body[0] <= '9')) m.syntax_error("illegal_number");
  char last = body.back();
  if (last == ' ' || last == '\t' || last == '\n' || last == '\r') m.syntax_error("illegal_number");
  auto t = read_one(body, arena, m.prog().ops, diags);
  if (!t || diags.has_errors()) m.syntax_error("illegal_number");
  const ast::Node& n = arena.node(t->term);
  if (n.kind == ast::Kind::Int) {
    if (neg && n.integer == INT64_MIN) return m.make_integer(n.integer);
    return m.make_integer(neg ? -n.integer : n.integer);
  }
  if (n.kind == ast::Kind::Float) return m.make_float(neg ? -n.real : n.real);
  m.syntax_error("illegal_number");
}

namespace {

// The text of a code list (codes = true) or char list, with ISO's errors per element.
std::string list_text(Machine& m, Cell l, bool codes) {
  std::string out;
  Cell tail = for_each_list(l, [&](Cell e) {
    if (is_var(e)) m.instantiation_error();
    if (codes) {
      if (!is_int(e)) m.representation_error("character_code");
      int64_t c;
      m.get_integer(e, c);
      if (c < 0 || c > 0x10ffff) m.representation_error("character_code");
      utf8_append(out, static_cast<uint32_t>(c));
    } else {
      if (!is_atom(e) || utf8_length(atom_name(atom_of(e))) != 1) m.type_error("character", e);
      out += atom_name(atom_of(e));
    }
  });
  if (is_var(tail)) m.instantiation_error();
  if (tail != kNil) m.type_error("list", deref(l));
  return out;
}

bool atom_text_pred(Machine& m, Cell* a, bool codes) {
  Cell x = deref(a[0]);
  if (!is_var(x)) {
    if (!is_atomic(x)) m.type_error("atom", x);
    std::string s = text_of(m, x, "atom");
    return m.unify(a[1], codes ? codes_of(m, s) : chars_of(m, s));
  }
  return m.unify(x, make_atom(intern(list_text(m, a[1], codes))));
}

bool bi_atom_codes(Machine& m, Cell* a) { return atom_text_pred(m, a, true); }
bool bi_atom_chars(Machine& m, Cell* a) { return atom_text_pred(m, a, false); }

bool bi_char_code(Machine& m, Cell* a) {
  Cell c = deref(a[0]);
  if (!is_var(c)) {
    if (!is_atom(c) || utf8_length(atom_name(atom_of(c))) != 1) m.type_error("character", c);
    Cell k = deref(a[1]);
    if (!is_var(k) && !is_int(k)) m.type_error("integer", k);
    return m.unify(a[1], make_small(utf8_decode(atom_name(atom_of(c)))[0]));
  }
  Cell k = deref(a[1]);
  if (is_var(k)) m.instantiation_error();
  if (!is_int(k)) m.representation_error("character_code");
  int64_t v;
  m.get_integer(k, v);
  if (v < 0 || v > 0x10ffff) m.representation_error("character_code");
  std::string buf;
  return m.unify(c, make_atom(intern(char_atom_text(static_cast<uint32_t>(v), buf))));
}

bool bi_atom_length(Machine& m, Cell* a) {
  Cell x = deref(a[0]);
  if (is_var(x)) m.instantiation_error();
  if (!is_atom(x)) m.type_error("atom", x);
  Cell l = deref(a[1]);
  if (!is_var(l)) {
    if (!is_int(l)) m.type_error("integer", l);
    int64_t v;
    m.get_integer(l, v);
    if (v < 0) m.domain_error("not_less_than_zero", l);
  }
  return m.unify(l, make_small(static_cast<int64_t>(utf8_length(text_of(m, x, "atom")))));
}

int bi_atom_concat(Machine& m, Cell* a, uint64_t& state) {
  Cell x = deref(a[0]), y = deref(a[1]);
  if (!is_var(x) && !is_var(y)) {
    if (!is_atomic(x)) m.type_error("atom", x);
    if (!is_atomic(y)) m.type_error("atom", y);
    return m.unify(a[2], make_atom(intern(text_of(m, x, "atomic") + text_of(m, y, "atomic"))))
               ? kLast : kFail;
  }
  Cell z = deref(a[2]);
  if (is_var(z)) m.instantiation_error();
  if (!is_atomic(z)) m.type_error("atom", z);
  if (!is_var(x) && !is_atomic(x)) m.type_error("atom", x);
  if (!is_var(y) && !is_atomic(y)) m.type_error("atom", y);
  std::string s = text_of(m, z, "atomic");
  size_t len = utf8_length(s);
  for (size_t i = state; i <= len; ++i) {
    size_t b = byte_offset(s, i);
    Cell l = make_atom(intern(s.substr(0, b)));
    Cell r = make_atom(intern(s.substr(b)));
    if (m.unify_probe(x, l) && m.unify_probe(y, r)) {
      m.unify(x, l);
      m.unify(y, r);
      state = i + 1;
      return i == len ? kLast : kMore;
    }
  }
  return kFail;
}

// sub_atom(+Atom, ?Before, ?Length, ?After, ?Sub): enumerates (B, L) pairs in order.
int bi_sub_atom(Machine& m, Cell* a, uint64_t& state) {
  Cell x = deref(a[0]);
  if (is_var(x)) m.instantiation_error();
  if (!is_atom(x)) m.type_error("atom", x);
  Cell bc = deref(a[1]), lc = deref(a[2]), ac = deref(a[3]), sc = deref(a[4]);
  auto check_int = [&](Cell c) {
    if (!is_var(c)) {
      if (!is_int(c)) m.type_error("integer", c);
      int64_t v;
      m.get_integer(c, v);
      if (v < 0) m.domain_error("not_less_than_zero", c);
    }
  };
  check_int(bc);
  check_int(lc);
  check_int(ac);
  if (!is_var(sc) && !is_atom(sc)) m.type_error("atom", sc);
  std::string_view s = atom_name(atom_of(x));
  std::vector<uint32_t> cps = utf8_decode(s);
  int64_t n = static_cast<int64_t>(cps.size());
  auto sub_text = [&](int64_t b, int64_t l) {
    std::string out;
    for (int64_t i = b; i < b + l; ++i) utf8_append(out, cps[static_cast<size_t>(i)]);
    return out;
  };
  // Known Sub: search for its occurrences.
  if (!is_var(sc)) {
    std::vector<uint32_t> sub = utf8_decode(atom_name(atom_of(sc)));
    int64_t l = static_cast<int64_t>(sub.size());
    for (int64_t b = static_cast<int64_t>(state); b + l <= n; ++b) {
      if (!std::equal(sub.begin(), sub.end(), cps.begin() + b)) continue;
      Cell vb = make_small(b), vl = make_small(l), va = make_small(n - b - l);
      if (m.unify_probe(bc, vb) && m.unify_probe(lc, vl) && m.unify_probe(ac, va)) {
        m.unify(bc, vb);
        m.unify(lc, vl);
        m.unify(ac, va);
        state = static_cast<uint64_t>(b + 1);
        return kMore;
      }
    }
    return kFail;
  }
  int64_t b_known = -1, l_known = -1, a_known = -1;
  if (!is_var(bc)) m.get_integer(bc, b_known);
  if (!is_var(lc)) m.get_integer(lc, l_known);
  if (!is_var(ac)) m.get_integer(ac, a_known);
  // state encodes b * (n + 2) + l.
  int64_t b0 = static_cast<int64_t>(state) / (n + 2), l0 = static_cast<int64_t>(state) % (n + 2);
  for (int64_t b = b0; b <= n; ++b, l0 = 0) {
    if (b_known >= 0 && b != b_known) continue;
    for (int64_t l = l0; b + l <= n; ++l) {
      if (l_known >= 0 && l != l_known) continue;
      if (a_known >= 0 && n - b - l != a_known) continue;
      Cell vb = make_small(b), vl = make_small(l), va = make_small(n - b - l);
      Cell vs = make_atom(intern(sub_text(b, l)));
      m.unify(bc, vb);
      m.unify(lc, vl);
      m.unify(ac, va);
      m.unify(sc, vs);
      state = static_cast<uint64_t>(b * (n + 2) + l + 1);
      return kMore;
    }
  }
  return kFail;
}

bool number_from_text(Machine& m, Cell n, Cell list, const char* what) {
  Cell l = deref(list);
  std::string s;
  bool partial = false;
  // A partial list with a bound number is fine: compare through the generated text.
  Cell tail = for_each_list(l, [&](Cell e) {
    if (is_var(e)) partial = true;
  });
  if (is_var(tail)) partial = true;
  Cell num = deref(n);
  if (partial || is_var(l)) {
    if (is_var(num)) m.instantiation_error();
    if (!is_number(num)) m.type_error("number", num);
    std::string t = number_text(m, num);
    return m.unify(list, std::string_view(what) == "codes" ? codes_of(m, t) : chars_of(m, t));
  }
  if (tail != kNil) m.type_error("list", l);
  for_each_list(l, [&](Cell e) {
    if (std::string_view(what) == "codes") {
      if (!is_int(e)) m.representation_error("character_code");
    } else if (!is_atom(e) || utf8_length(atom_name(atom_of(e))) != 1) {
      m.type_error("character", e);
    }
  });
  s = list_text(m, l, std::string_view(what) == "codes");
  if (!is_var(num) && !is_number(num)) m.type_error("number", num);
  return m.unify(num, parse_number(m, s));
}

bool bi_number_codes(Machine& m, Cell* a) {
  Cell n = deref(a[0]);
  if (!is_var(n) && !is_number(n)) m.type_error("number", n);
  return number_from_text(m, a[0], a[1], "codes");
}
bool bi_number_chars(Machine& m, Cell* a) {
  Cell n = deref(a[0]);
  if (!is_var(n) && !is_number(n)) m.type_error("number", n);
  return number_from_text(m, a[0], a[1], "chars");
}

bool bi_atom_number(Machine& m, Cell* a) {
  Cell x = deref(a[0]);
  if (is_var(x)) {
    Cell n = deref(a[1]);
    if (is_var(n)) m.instantiation_error();
    if (!is_number(n)) m.type_error("number", n);
    return m.unify(x, make_atom(intern(number_text(m, n))));
  }
  if (!is_atom(x)) m.type_error("atom", x);
  std::string s(atom_name(atom_of(x)));
  try {
    return m.unify(a[1], parse_number(m, s));
  } catch (PrologThrow&) {
    return false;
  }
}

bool bi_upcase(Machine& m, Cell* a) {
  std::string s = text_of(m, a[0], "atom");
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return m.unify(a[1], make_atom(intern(s)));
}
bool bi_downcase(Machine& m, Cell* a) {
  std::string s = text_of(m, a[0], "atom");
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return m.unify(a[1], make_atom(intern(s)));
}

bool bi_atomic_list_concat2(Machine& m, Cell* a) {
  std::string out;
  for (Cell e : need_list(m, a[0])) {
    e = deref(e);
    if (is_var(e)) m.instantiation_error();
    if (!is_atomic(e)) m.type_error("atomic", e);
    out += text_of(m, e, "atomic");
  }
  return m.unify(a[1], make_atom(intern(out)));
}

bool bi_atomic_list_concat3(Machine& m, Cell* a) {
  std::string sep = text_of(m, a[1], "atomic");
  Cell l = deref(a[0]);
  // Split mode: the list is partial and the result known.
  bool ground = true;
  Cell tail = for_each_list(l, [&](Cell e) {
    if (is_var(e)) ground = false;
  });
  if (!ground || is_var(tail)) {
    if (sep.empty()) m.domain_error("non_empty_atom", deref(a[1]));
    std::string whole = text_of(m, a[2], "atomic");
    std::vector<Cell> parts;
    size_t start = 0;
    for (;;) {
      size_t at = whole.find(sep, start);
      if (at == std::string::npos) {
        parts.push_back(make_atom(intern(whole.substr(start))));
        break;
      }
      parts.push_back(make_atom(intern(whole.substr(start, at - start))));
      start = at + sep.size();
    }
    return m.unify(l, m.make_list(parts, kNil));
  }
  std::string out;
  bool first = true;
  for (Cell e : need_list(m, l)) {
    if (!first) out += sep;
    first = false;
    e = deref(e);
    if (!is_atomic(e)) m.type_error("atomic", e);
    out += text_of(m, e, "atomic");
  }
  return m.unify(a[2], make_atom(intern(out)));
}

bool bi_term_to_atom(Machine& m, Cell* a) {
  Cell t = deref(a[0]);
  if (!is_var(t)) return m.unify(a[1], make_atom(intern(m.format_q(t))));
  std::string text = text_of(m, a[1], "atom");
  ast::Arena arena;
  Diagnostics diags;
  auto r = read_one(text, arena, m.prog().ops, diags);
  if (!r || diags.has_errors())
    m.syntax_error(diags.all().empty() ? "cannot_parse" : diags.all()[0].message);
  std::vector<Cell> vars;
  return m.unify(t, m.from_ast(arena, r->term, vars));
}

bool bi_char_type_alpha(Machine& m, Cell* a) {
  Cell c = deref(a[0]);
  if (!is_atom(c)) m.type_error("character", c);
  std::string_view s = atom_name(atom_of(c));
  return s.size() == 1 && (std::isalnum(static_cast<unsigned char>(s[0])) || s[0] == '_');
}

}  // namespace

void register_atom_builtins(std::vector<BuiltinDef>& t) {
  auto det = [&](const char* name, uint32_t arity, DetFn fn, const char* mode, const char* doc) {
    t.push_back({name, arity, fn, nullptr, Control::None, mode, doc});
  };
  auto nondet = [&](const char* name, uint32_t arity, NondetFn fn, const char* mode,
                    const char* doc) {
    t.push_back({name, arity, nullptr, fn, Control::None, mode, doc});
  };
  det("atom_codes", 2, bi_atom_codes, "?atom, ?codes", "Atom to and from a list of character codes.");
  det("atom_chars", 2, bi_atom_chars, "?atom, ?chars", "Atom to and from a list of one-character atoms.");
  det("char_code", 2, bi_char_code, "?character, ?integer", "Character to and from its code.");
  det("atom_length", 2, bi_atom_length, "+atom, ?integer", "Number of characters.");
  nondet("atom_concat", 3, bi_atom_concat, "?atom, ?atom, ?atom", "Concatenation; splits when the first two are unbound.");
  nondet("sub_atom", 5, bi_sub_atom, "+atom, ?int, ?int, ?int, ?atom", "Sub-atoms by Before, Length, After.");
  det("number_codes", 2, bi_number_codes, "?number, ?codes", "Number to and from its text as codes.");
  det("number_chars", 2, bi_number_chars, "?number, ?chars", "Number to and from its text as chars.");
  det("atom_number", 2, bi_atom_number, "?atom, ?number", "Atom holding a number's text; fails if it is not one.");
  det("upcase_atom", 2, bi_upcase, "+atom, -atom", "Upper-case copy (ASCII).");
  det("downcase_atom", 2, bi_downcase, "+atom, -atom", "Lower-case copy (ASCII).");
  det("atomic_list_concat", 2, bi_atomic_list_concat2, "+list, -atom", "Concatenates atomics.");
  det("atomic_list_concat", 3, bi_atomic_list_concat3, "?list, +separator, ?atom", "Joins with a separator, or splits.");
  det("term_to_atom", 2, bi_term_to_atom, "?term, ?atom", "Term to and from its writeq text.");
  det("char_alnum", 1, bi_char_type_alpha, "+character", "Letter, digit or underscore.");
}

}  // namespace onlooker::logic::engine
