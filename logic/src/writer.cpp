// The Prolog writer: operators with the fewest brackets that read back correctly, quoting
// only where needed, and spaces only where two tokens would otherwise glue together.
//
// It runs on an explicit work stack, so terms of any depth (long lists, long
// conjunctions, deeply nested s(s(...))) print without C++ recursion.
#include "onlooker/logic/writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>

namespace onlooker::logic {
namespace {

bool is_symbol_char(unsigned char c) { return c && std::strchr("+-*/\\^<>=~:.?@#&$", c) != nullptr; }
bool is_alnum_char(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c >= 0x80;
}
bool is_digit(unsigned char c) { return c >= '0' && c <= '9'; }

enum class AtomForm { Letters, Symbols, Solo, Quoted };

AtomForm atom_form(std::string_view s) {
  if (s.empty()) return AtomForm::Quoted;
  if (s == "[]" || s == "{}" || s == "!" || s == ";") return AtomForm::Solo;
  unsigned char c0 = static_cast<unsigned char>(s[0]);
  if (c0 >= 'a' && c0 <= 'z') {
    for (unsigned char c : s)
      if (!is_alnum_char(c)) return AtomForm::Quoted;
    return AtomForm::Letters;
  }
  if (is_symbol_char(c0)) {
    for (unsigned char c : s)
      if (!is_symbol_char(c)) return AtomForm::Quoted;
    if (s == "." || s.find("/*") != std::string_view::npos) return AtomForm::Quoted;
    return AtomForm::Symbols;
  }
  return AtomForm::Quoted;
}

void append_quoted(std::string& out, std::string_view s) {
  out += '\'';
  for (unsigned char c : s) {
    switch (c) {
      case '\'': out += "\\'"; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      case '\a': out += "\\a"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\v': out += "\\v"; break;
      case 0: out += "\\0\\"; break;
      default:
        if (c < 0x20 || c == 0x7f) {
          static const char* hex = "0123456789ABCDEF";
          out += "\\x";
          out += hex[c >> 4];
          out += hex[c & 15];
          out += '\\';
        } else {
          out += static_cast<char>(c);
        }
    }
  }
  out += '\'';
}

class Writer {
 public:
  Writer(std::string& out, const ast::Arena& arena, const OperatorTable& ops, const WriteOptions& o)
      : out_(out), arena_(arena), ops_(ops), opt_(o) {}

  void run(ast::NodeId root) {
    stack_.push_back(Item{ItemKind::Term, root, 1200, false, 1, {}, nullptr});
    while (!stack_.empty()) {
      Item it = stack_.back();
      stack_.pop_back();
      switch (it.kind) {
        case ItemKind::Text: emit(it.text); break;
        case ItemKind::RawOpen: out_ += '('; last_ = '('; prefix_pending_ = false; break;
        case ItemKind::Infix: write_infix_op(it.atom); break;
        case ItemKind::Prefix: write_prefix_op(it.atom); break;
        case ItemKind::ListTail: list_tail(it); break;
        case ItemKind::Term: term(it); break;
      }
    }
  }

 private:
  enum class ItemKind : uint8_t { Term, Text, RawOpen, Infix, Prefix, ListTail };
  struct Item {
    ItemKind kind;
    ast::NodeId id;
    uint16_t max;
    bool operand;  // an operand of an operator: operator atoms need brackets
    uint32_t depth;
    Atom atom;
    const char* text;
  };

  void push_text(const char* t) { stack_.push_back(Item{ItemKind::Text, 0, 0, false, 0, {}, t}); }
  void push_term(ast::NodeId id, uint16_t max, bool operand, uint32_t depth) {
    stack_.push_back(Item{ItemKind::Term, id, max, operand, depth, {}, nullptr});
  }

  // Appends a token, inserting a space when it would otherwise glue onto the previous one.
  void emit(std::string_view s) {
    if (s.empty()) return;
    unsigned char f = static_cast<unsigned char>(s[0]);
    bool space = false;
    if (last_) {
      if (is_alnum_char(last_) && is_alnum_char(f)) space = true;
      else if (is_symbol_char(last_) && is_symbol_char(f)) space = true;
      else if (is_digit(last_) && f == '\'') space = true;
      else if (prefix_pending_ && (f == '(' || is_digit(f))) space = true;
    }
    if (space) out_ += ' ';
    out_ += s;
    last_ = static_cast<unsigned char>(s.back());
    prefix_pending_ = false;
  }

  std::string atom_text(Atom a) {
    std::string_view name = atom_name(a);
    if (!opt_.quoted) return std::string(name);
    if (atom_form(name) != AtomForm::Quoted) return std::string(name);
    std::string q;
    append_quoted(q, name);
    return q;
  }

  void write_infix_op(Atom a) {
    if (a == atoms::comma) {
      emit(",");
      return;
    }
    std::string t = atom_text(a);
    unsigned char f = static_cast<unsigned char>(t[0]);
    if (is_alnum_char(f)) {
      // `X is Y`, `A rem B`: spaces on both sides.
      out_ += ' ';
      out_ += t;
      out_ += ' ';
      last_ = ' ';
      prefix_pending_ = false;
      return;
    }
    emit(t);
  }

  void write_prefix_op(Atom a) {
    emit(atom_text(a));
    prefix_pending_ = true;
  }

  void var_name(std::string& s, uint32_t v) {
    const std::string& n = arena_.var_name(v);
    if (!n.empty() && n != "_") {
      s = n;
    } else if (opt_.anonymous_as_underscore && n == "_") {
      s = "_";
    } else {
      s = "_G" + std::to_string(v);
    }
  }

  void list_tail(const Item& it) {
    ast::NodeId t = it.id;
    if (arena_.is_compound(t, ".", 2) || (arena_.kind(t) == ast::Kind::Compound &&
                                          arena_.name(t) == atoms::dot && arena_.node(t).arity == 2)) {
      if (opt_.max_depth && it.depth > opt_.max_depth) {
        emit("|");
        emit("...");
        emit("]");
        return;
      }
      // Element i of a list at depth D prints at depth D+i+1 (SWI-Prolog's max_depth).
      stack_.push_back(Item{ItemKind::ListTail, arena_.arg(t, 1), 0, false, it.depth + 1, {}, nullptr});
      push_term(arena_.arg(t, 0), 999, false, it.depth);
      push_text(",");
      return;
    }
    if (arena_.is_atom(t, atoms::nil)) {
      emit("]");
      return;
    }
    push_text("]");
    push_term(t, 999, false, it.depth);
    push_text("|");
  }

  // Opens a bracket; after a prefix operator, `(` must be separated from it.
  void open_bracket() { emit("("); }

  void term(const Item& it) {
    ast::NodeId id = it.id;
    const ast::Node& n = arena_.node(id);
    if (opt_.max_depth && it.depth > opt_.max_depth) {
      emit("...");
      return;
    }
    switch (n.kind) {
      case ast::Kind::Var: {
        std::string s;
        var_name(s, n.var);
        emit(s);
        return;
      }
      case ast::Kind::Int: {
        char buf[32];
        auto r = std::to_chars(buf, buf + sizeof buf, n.integer);
        emit(std::string_view(buf, static_cast<size_t>(r.ptr - buf)));
        return;
      }
      case ast::Kind::Float: emit(format_float(n.real)); return;
      case ast::Kind::Atom: {
        std::string t = atom_text(n.atom);
        if (it.operand && ops_.is_op(n.atom) && n.atom != atoms::nil && n.atom != atoms::curly) {
          open_bracket();
          emit(t);
          emit(")");
          return;
        }
        emit(t);
        return;
      }
      case ast::Kind::Compound: break;
    }
    Atom name = n.atom;
    uint32_t arity = n.arity;
    if (name == atoms::dot && arity == 2) {
      emit("[");
      stack_.push_back(Item{ItemKind::ListTail, arena_.arg(id, 1), 0, false, it.depth + 2, {}, nullptr});
      push_term(arena_.arg(id, 0), 999, false, it.depth + 1);
      return;
    }
    if (opt_.numbervars && name == atoms::var_functor && arity == 1) {
      const ast::Node& a = arena_.node(arena_.arg(id, 0));
      if (a.kind == ast::Kind::Int && a.integer >= 0) {
        std::string s(1, static_cast<char>('A' + a.integer % 26));
        if (a.integer >= 26) s += std::to_string(a.integer / 26);
        emit(s);
        return;
      }
    }
    if (!opt_.ignore_ops) {
      if (name == atoms::curly && arity == 1) {
        emit("{");
        push_text("}");
        push_term(arena_.arg(id, 0), 1200, false, it.depth + 1);
        return;
      }
      if (arity == 2 && name != atoms::bar) {
        if (auto d = ops_.infix(name)) {
          uint16_t p = d->priority;
          uint16_t la = d->type == OpType::yfx ? p : static_cast<uint16_t>(p - 1);
          uint16_t ra = d->type == OpType::xfy ? p : static_cast<uint16_t>(p - 1);
          bool br = p > it.max;
          if (br) {
            open_bracket();
            push_text(")");
          }
          push_term(arena_.arg(id, 1), ra, true, it.depth + 1);
          stack_.push_back(Item{ItemKind::Infix, 0, 0, false, 0, name, nullptr});
          push_term(arena_.arg(id, 0), la, true, it.depth + 1);
          return;
        }
      }
      if (arity == 1) {
        if (auto d = ops_.prefix(name)) {
          uint16_t p = d->priority;
          uint16_t amax = d->type == OpType::fy ? p : static_cast<uint16_t>(p - 1);
          bool br = p > it.max;
          if (br) {
            open_bracket();
            push_text(")");
          }
          push_term(arena_.arg(id, 0), amax, true, it.depth + 1);
          stack_.push_back(Item{ItemKind::Prefix, 0, 0, false, 0, name, nullptr});
          return;
        }
        if (auto d = ops_.postfix(name)) {
          uint16_t p = d->priority;
          uint16_t amax = d->type == OpType::yf ? p : static_cast<uint16_t>(p - 1);
          bool br = p > it.max;
          if (br) {
            open_bracket();
            push_text(")");
          }
          stack_.push_back(Item{ItemKind::Infix, 0, 0, false, 0, name, nullptr});
          push_term(arena_.arg(id, 0), amax, true, it.depth + 1);
          return;
        }
      }
    }
    // Canonical form: name(arg, ...).
    emit(atom_text(name));
    stack_.push_back(Item{ItemKind::Text, 0, 0, false, 0, {}, ")"});
    for (uint32_t i = arity; i-- > 0;) {
      push_term(arena_.arg(id, i), 999, false, it.depth + 1);
      if (i > 0) push_text(",");
    }
    stack_.push_back(Item{ItemKind::RawOpen, 0, 0, false, 0, {}, nullptr});
  }

  std::string& out_;
  const ast::Arena& arena_;
  const OperatorTable& ops_;
  const WriteOptions& opt_;
  std::vector<Item> stack_;
  unsigned char last_ = 0;
  bool prefix_pending_ = false;
};

}  // namespace

void write_term(std::string& out, const ast::Arena& arena, ast::NodeId id,
                const OperatorTable& ops, const WriteOptions& options) {
  Writer w(out, arena, ops, options);
  w.run(id);
}

std::string term_to_string(const ast::Arena& arena, ast::NodeId id, const OperatorTable& ops,
                           const WriteOptions& options) {
  std::string s;
  write_term(s, arena, id, ops, options);
  return s;
}

std::string quote_atom_if_needed(std::string_view name) {
  if (atom_form(name) != AtomForm::Quoted) return std::string(name);
  std::string q;
  append_quoted(q, name);
  return q;
}

std::string format_float(double v) {
  if (std::isnan(v)) return "1.5NaN";
  if (std::isinf(v)) return v > 0 ? "1.0Inf" : "-1.0Inf";
  // Shortest round-trip digits, then laid out like SWI-Prolog: plain notation for
  // exponents -4..14 (0.0001, 10000000000.0), otherwise d.ddde[-]X (1.0e15, 1.5e-10).
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  std::string_view sci(buf, static_cast<size_t>(r.ptr - buf));
  bool neg = sci[0] == '-';
  if (neg) sci.remove_prefix(1);
  size_t e = sci.find('e');
  std::string digits;
  for (char c : sci.substr(0, e))
    if (c != '.') digits += c;
  int exp = std::atoi(std::string(sci.substr(e + 1)).c_str());
  std::string out = neg ? "-" : "";
  if (exp >= -4 && exp < 15) {
    if (exp < 0) {
      out += "0.";
      out.append(static_cast<size_t>(-exp - 1), '0');
      out += digits;
    } else {
      size_t int_len = static_cast<size_t>(exp) + 1;
      if (digits.size() <= int_len) {
        out += digits;
        out.append(int_len - digits.size(), '0');
        out += ".0";
      } else {
        out += digits.substr(0, int_len);
        out += '.';
        out += digits.substr(int_len);
      }
    }
    return out;
  }
  out += digits[0];
  out += '.';
  out += digits.size() > 1 ? digits.substr(1) : "0";
  out += 'e';
  out += std::to_string(exp);
  return out;
}

}  // namespace onlooker::logic
