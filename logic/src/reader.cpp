// The Prolog reader: a hand-written tokenizer over the source bytes and an
// operator-precedence parser that builds ast::Arena terms.
//
// Decisions (SWI-Prolog 9 is the reference where ISO leaves room):
// - `-` immediately followed by a number (no layout) is a negative literal; `- 1` is -(1).
// - `1e10` and `1.0e10` are floats; `1.e5` is not (it is `1` followed by `.`).
// - Arguments and list elements may hold operators above 999 (`f(a:-b)`), as SWI allows;
//   `,` and `|` still separate them.
// - Infix `|` (priority 1100) reads as `;`, as in Edinburgh Prolog, so `(a | b)` is a
//   disjunction wherever it is written.
// - Quoted atoms may contain raw newlines; `\e` (ESC) and `\s` (space) are accepted as in
//   SWI-Prolog, besides the ISO escapes. Bytes >= 0x80 count as lower-case letters.
// - Integers must fit in 64 bits; larger literals are a syntax error "integer too large".
// Lists, argument lists and `a,b,c,...` chains of xfy operators are read by iteration;
// other nesting recurses, bounded by kMaxDepth.
#include "onlooker/logic/reader.hpp"

#include <pthread.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

namespace onlooker::logic {
namespace {

constexpr uint32_t kMaxDepth = 10000;

enum class Tok : uint8_t { Name, Var, Int, Float, Str, BackStr, Punct, End, Eof, Error };

struct Token {
  Tok kind = Tok::Eof;
  char punct = 0;           // Punct: ( ) [ ] { } , |
  bool functional = false;  // Name immediately followed by '('
  bool layout_before = false;
  bool quoted = false;      // Name written in quotes (or Str/BackStr)
  bool question = false;    // End: CProgol's `?`
  std::string_view text;    // Name/Var (unquoted): view into the source
  std::string buf;          // decoded text of quoted names and strings
  uint64_t ival = 0;        // Int magnitude
  double fval = 0;
  SourcePos pos;
  size_t offset = 0;        // byte offset of the token start
  std::string error;        // Error: message
  Atom atom;                // the interned name, once has_atom
  bool has_atom = false;

  std::string_view name() const { return quoted ? std::string_view(buf) : text; }
};

enum CharClass : uint8_t { C_OTHER, C_LAYOUT, C_LOWER, C_UPPER, C_DIGIT, C_SYMBOL, C_SOLO,
                           C_PUNCT };

struct ClassTable {
  uint8_t t[256];
  constexpr ClassTable() : t{} {
    for (int c = 0; c < 256; ++c) t[c] = C_OTHER;
    t[int(' ')] = t[int('\t')] = t[int('\n')] = t[int('\r')] = t[int('\f')] = t[int('\v')] =
        C_LAYOUT;
    for (int c = 'a'; c <= 'z'; ++c) t[c] = C_LOWER;
    for (int c = 0x80; c < 256; ++c) t[c] = C_LOWER;
    for (int c = 'A'; c <= 'Z'; ++c) t[c] = C_UPPER;
    t[int('_')] = C_UPPER;
    for (int c = '0'; c <= '9'; ++c) t[c] = C_DIGIT;
    for (const char* s = "+-*/\\^<>=~:.?@#&$"; *s; ++s) t[static_cast<uint8_t>(*s)] = C_SYMBOL;
    t[int('!')] = t[int(';')] = C_SOLO;
    for (const char* s = "()[]{},|"; *s; ++s) t[static_cast<uint8_t>(*s)] = C_PUNCT;
  }
};
constexpr ClassTable kClass;

inline uint8_t cls(unsigned char c) { return kClass.t[c]; }
inline bool is_alnum(unsigned char c) {
  uint8_t k = cls(c);
  return k == C_LOWER || k == C_UPPER || k == C_DIGIT;
}

void append_utf8(std::string& s, uint32_t cp) {
  if (cp < 0x80) {
    s += static_cast<char>(cp);
  } else if (cp < 0x800) {
    s += static_cast<char>(0xC0 | (cp >> 6));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    s += static_cast<char>(0xE0 | (cp >> 12));
    s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    s += static_cast<char>(0xF0 | (cp >> 18));
    s += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    s += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    s += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// Decodes one UTF-8 sequence at p (p < end); malformed bytes decode as themselves.
uint32_t decode_utf8(const char*& p, const char* end) {
  unsigned char c = static_cast<unsigned char>(*p++);
  if (c < 0x80) return c;
  int extra = c >= 0xF0 ? 3 : c >= 0xE0 ? 2 : c >= 0xC0 ? 1 : 0;
  uint32_t cp = extra == 3 ? (c & 0x07) : extra == 2 ? (c & 0x0F) : (c & 0x1F);
  if (extra == 0) return c;
  const char* q = p;
  for (int i = 0; i < extra; ++i) {
    if (q >= end || (static_cast<unsigned char>(*q) & 0xC0) != 0x80) return c;
    cp = (cp << 6) | (static_cast<unsigned char>(*q++) & 0x3F);
  }
  p = q;
  return cp;
}

class Lexer {
 public:
  Lexer(std::string_view text) : begin_(text.data()), p_(text.data()), end_(text.data() + text.size()) {
    line_start_ = begin_;
  }

  size_t offset() const { return static_cast<size_t>(p_ - begin_); }
  bool at_eof() const { return p_ >= end_; }
  const char* begin() const { return begin_; }
  const char* end() const { return end_; }
  bool progol = true;

  // The text of the line containing byte `offset`.
  std::string line_text(size_t offset) const {
    const char* p = begin_ + std::min(offset, static_cast<size_t>(end_ - begin_));
    const char* a = p;
    while (a > begin_ && a[-1] != '\n') --a;
    const char* b = p;
    while (b < end_ && *b != '\n') ++b;
    if (b > a && b[-1] == '\r') --b;
    return std::string(a, b);
  }

  SourcePos pos_at(const char* p) const {
    return SourcePos{line_, static_cast<uint32_t>(p - line_start_) + 1};
  }

  // Reads the next token into `t`.
  void next(Token& t) {
    t.layout_before = skip_layout(t);
    if (t.kind == Tok::Error) return;
    t.functional = false;
    t.quoted = false;
    t.question = false;
    t.has_atom = false;
    t.offset = offset();
    t.pos = pos_at(p_);
    if (p_ >= end_) {
      t.kind = Tok::Eof;
      return;
    }
    const char* s = p_;
    unsigned char c = static_cast<unsigned char>(*p_);
    switch (cls(c)) {
      case C_LOWER: {
        ++p_;
        while (p_ < end_ && is_alnum(static_cast<unsigned char>(*p_))) ++p_;
        name_token(t, s);
        return;
      }
      case C_UPPER: {
        ++p_;
        while (p_ < end_ && is_alnum(static_cast<unsigned char>(*p_))) ++p_;
        t.kind = Tok::Var;
        t.text = std::string_view(s, static_cast<size_t>(p_ - s));
        return;
      }
      case C_DIGIT: number(t); return;
      case C_SYMBOL: {
        ++p_;
        while (p_ < end_ && cls(static_cast<unsigned char>(*p_)) == C_SYMBOL) ++p_;
        size_t n = static_cast<size_t>(p_ - s);
        if (c == '.' && end_followed_by_comment(s)) {
          p_ = s + 1;  // `./*`: the end token, then a comment
          t.kind = Tok::End;
          return;
        }
        if (n == 1 && (c == '.' || (c == '?' && progol)) && end_follows()) {
          t.kind = Tok::End;
          t.question = c == '?';
          return;
        }
        name_token(t, s);
        return;
      }
      case C_SOLO: ++p_; name_token(t, s); return;
      case C_PUNCT: {
        ++p_;
        if (c == '[' && p_ < end_ && *p_ == ']') {
          ++p_;
          name_token(t, s);
          return;
        }
        if (c == '{' && p_ < end_ && *p_ == '}') {
          ++p_;
          name_token(t, s);
          return;
        }
        t.kind = Tok::Punct;
        t.punct = static_cast<char>(c);
        return;
      }
      default: break;
    }
    if (c == '\'') {
      if (!quoted(t, '\'')) return;
      t.kind = Tok::Name;
      t.quoted = true;
      t.functional = p_ < end_ && *p_ == '(';
      return;
    }
    if (c == '"' || c == '`') {
      if (!quoted(t, static_cast<char>(c))) return;
      t.kind = c == '"' ? Tok::Str : Tok::BackStr;
      t.quoted = true;
      return;
    }
    ++p_;
    error(t, c < 0x20 || c == 0x7f ? "illegal control character in source"
                                   : std::string("illegal character `") + static_cast<char>(c) + "`");
  }

 private:
  void name_token(Token& t, const char* s) {
    t.kind = Tok::Name;
    t.text = std::string_view(s, static_cast<size_t>(p_ - s));
    t.functional = p_ < end_ && *p_ == '(';
  }

  void error(Token& t, std::string msg) {
    t.kind = Tok::Error;
    t.error = std::move(msg);
  }

  // After a lone '.' (or '?'): the end token needs layout, '%' or end of file next.
  bool end_follows() const {
    return p_ >= end_ || cls(static_cast<unsigned char>(*p_)) == C_LAYOUT || *p_ == '%';
  }

  // `.` directly followed by a block comment also ends a clause (`p./* c */`).
  bool end_followed_by_comment(const char* dot) const {
    return dot + 2 < end_ && dot[1] == '/' && dot[2] == '*';
  }

  void newline_at(const char* p) {
    ++line_;
    line_start_ = p + 1;
  }

  // Skips layout and comments; returns whether anything was skipped.
  bool skip_layout(Token& t) {
    const char* start = p_;
    t.kind = Tok::Eof;
    while (p_ < end_) {
      char c = *p_;
      if (c == '\n') {
        newline_at(p_);
        ++p_;
      } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        ++p_;
      } else if (c == '%') {
        while (p_ < end_ && *p_ != '\n') ++p_;
      } else if (c == '/' && p_ + 1 < end_ && p_[1] == '*') {
        const char* open = p_;
        SourcePos open_pos = pos_at(p_);
        p_ += 2;
        for (;;) {
          if (p_ >= end_) {
            t.offset = static_cast<size_t>(open - begin_);
            t.pos = open_pos;
            error(t, "unexpected end of file in block comment");
            return true;
          }
          if (*p_ == '*' && p_ + 1 < end_ && p_[1] == '/') {
            p_ += 2;
            break;
          }
          if (*p_ == '\n') newline_at(p_);
          ++p_;
        }
      } else {
        break;
      }
    }
    return p_ != start;
  }

  static int digit_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'z') return c - 'a' + 10;
    if (c >= 'A' && c <= 'Z') return c - 'A' + 10;
    return 99;
  }

  // Reads digits of `base` into t.ival; false (with error) on overflow past 2^64.
  bool digits(Token& t, int base) {
    uint64_t v = 0;
    bool overflow = false;
    while (p_ < end_) {
      int d = digit_value(*p_);
      if (d >= base) break;
      if (v > (std::numeric_limits<uint64_t>::max() - static_cast<uint64_t>(d)) /
                  static_cast<uint64_t>(base))
        overflow = true;
      v = v * static_cast<uint64_t>(base) + static_cast<uint64_t>(d);
      ++p_;
    }
    t.ival = v;
    if (overflow || v > (uint64_t(1) << 63)) {
      error(t, "integer too large");
      return false;
    }
    return true;
  }

  void number(Token& t) {
    const char* s = p_;
    t.kind = Tok::Int;
    if (*p_ == '0' && p_ + 1 < end_) {
      char k = p_[1];
      int base = k == 'x' ? 16 : k == 'o' ? 8 : k == 'b' ? 2 : 0;
      if (base && p_ + 2 < end_ && digit_value(p_[2]) < base) {
        p_ += 2;
        digits(t, base);
        return;
      }
      if (k == '\'') {
        char_code(t);
        return;
      }
    }
    while (p_ < end_ && *p_ >= '0' && *p_ <= '9') ++p_;
    const char* int_end = p_;
    bool is_float = false;
    if (p_ + 1 < end_ && *p_ == '.' && p_[1] >= '0' && p_[1] <= '9') {
      is_float = true;
      p_ += 2;
      while (p_ < end_ && *p_ >= '0' && *p_ <= '9') ++p_;
    }
    if (p_ < end_ && (*p_ == 'e' || *p_ == 'E')) {
      const char* q = p_ + 1;
      if (q < end_ && (*q == '+' || *q == '-')) ++q;
      if (q < end_ && *q >= '0' && *q <= '9') {
        while (q < end_ && *q >= '0' && *q <= '9') ++q;
        p_ = q;
        is_float = true;
      }
    }
    if (!is_float) {
      p_ = s;
      digits(t, 10);
      (void)int_end;
      return;
    }
    t.kind = Tok::Float;
    // SWI-Prolog's spelling of the IEEE specials, which the writer uses: 1.0Inf, 1.5NaN.
    if (p_ + 3 <= end_ && std::memchr(s, '.', static_cast<size_t>(p_ - s)) &&
        (std::memcmp(p_, "Inf", 3) == 0 || std::memcmp(p_, "NaN", 3) == 0) &&
        (p_ + 3 == end_ || !is_alnum(static_cast<unsigned char>(p_[3])))) {
      t.fval = *p_ == 'I' ? std::numeric_limits<double>::infinity()
                          : std::numeric_limits<double>::quiet_NaN();
      p_ += 3;
      return;
    }
    double v = 0;
    auto r = std::from_chars(s, p_, v);
    if (r.ec == std::errc::result_out_of_range) {
      // from_chars leaves v untouched here; strtod tells overflow (HUGE_VAL) from
      // underflow (0 or a subnormal, which is fine).
      v = std::strtod(std::string(s, p_).c_str(), nullptr);
    } else if (r.ec != std::errc() || r.ptr != p_) {
      error(t, "malformed float");
      return;
    }
    if (std::isinf(v)) {
      error(t, "float too large");
      return;
    }
    t.fval = v;
  }

  // 0'c: the code of one character, an escape, or a quote (written `''` or `'`).
  void char_code(Token& t) {
    p_ += 2;  // "0'"
    if (p_ >= end_) {
      error(t, "unexpected end of file after `0'`");
      return;
    }
    if (*p_ == '\\') {
      if (p_ + 1 < end_ && p_[1] == '\n') {
        error(t, "line continuation is not a character in `0'`");
        p_ += 1;
        return;
      }
      uint32_t cp = 0;
      std::string msg;
      if (!escape(cp, msg)) {
        error(t, msg);
        return;
      }
      t.ival = cp;
      return;
    }
    if (*p_ == '\'') {
      ++p_;
      if (p_ < end_ && *p_ == '\'') ++p_;  // 0''' (ISO) or 0'' (common usage)
      t.ival = '\'';
      return;
    }
    if (*p_ == '\n') {
      error(t, "newline is not allowed after `0'` (write 0'\\n)");
      return;
    }
    t.ival = decode_utf8(p_, end_);
  }

  // p_ at a backslash inside quotes. Decodes one escape into cp; cp = UINT32_MAX for a
  // line continuation. False with `msg` on a bad escape (p_ left past it).
  bool escape(uint32_t& cp, std::string& msg) {
    ++p_;  // the backslash
    if (p_ >= end_) {
      msg = "unexpected end of file in escape sequence";
      return false;
    }
    char c = *p_++;
    switch (c) {
      case 'a': cp = 7; return true;
      case 'b': cp = 8; return true;
      case 'f': cp = 12; return true;
      case 'n': cp = 10; return true;
      case 'r': cp = 13; return true;
      case 't': cp = 9; return true;
      case 'v': cp = 11; return true;
      case 'e': cp = 27; return true;
      case 's': cp = ' '; return true;
      case '0': case '1': case '2': case '3': case '4': case '5': case '6': case '7':
      case 'x': {
        int base = c == 'x' ? 16 : 8;
        uint64_t v = c == 'x' ? 0 : static_cast<uint64_t>(c - '0');
        int n = c == 'x' ? 0 : 1;
        while (p_ < end_ && digit_value(*p_) < base) {
          v = v * static_cast<uint64_t>(base) + static_cast<uint64_t>(digit_value(*p_));
          if (v > 0x10FFFF) v = 0x110000;
          ++p_;
          ++n;
        }
        if (n == 0) {
          msg = "`\\x` needs hexadecimal digits";
          return false;
        }
        if (p_ >= end_ || *p_ != '\\') {
          msg = "missing closing `\\` in numeric escape";
          return false;
        }
        ++p_;
        if (v > 0x10FFFF) {
          msg = "character code in escape is too large";
          return false;
        }
        cp = static_cast<uint32_t>(v);
        return true;
      }
      case '\\': case '\'': case '"': case '`': cp = static_cast<unsigned char>(c); return true;
      case '\n':
        newline_at(p_ - 1);
        cp = UINT32_MAX;
        return true;
      default: {
        msg = "undefined escape sequence `\\";
        const char* q = p_ - 1;
        uint32_t u = decode_utf8(q, end_);
        p_ = q;
        append_utf8(msg, u);
        msg += "`";
        return false;
      }
    }
  }

  // Reads a quoted item ('...', "...", `...`) into t.buf. On error the lexer stands after
  // the closing quote (or at end of file) and t is an Error token.
  bool quoted(Token& t, char q) {
    ++p_;
    t.buf.clear();
    std::string bad;
    const char* bad_at = nullptr;
    SourcePos bad_pos;
    for (;;) {
      if (p_ >= end_) {
        const char* what = q == '\'' ? "quoted atom" : q == '"' ? "string" : "back-quoted string";
        error(t, std::string("unexpected end of file in ") + what);
        return false;
      }
      char c = *p_;
      if (c == q) {
        if (p_ + 1 < end_ && p_[1] == q) {
          t.buf += q;
          p_ += 2;
          continue;
        }
        ++p_;
        break;
      }
      if (c == '\\') {
        const char* at = p_;
        SourcePos at_pos = pos_at(p_);
        uint32_t cp = 0;
        std::string msg;
        if (!escape(cp, msg)) {
          if (!bad_at) {
            bad = msg;
            bad_at = at;
            bad_pos = at_pos;
          }
          continue;
        }
        if (cp != UINT32_MAX) append_utf8(t.buf, cp);
        continue;
      }
      if (c == '\n') newline_at(p_);
      t.buf += c;
      ++p_;
    }
    if (bad_at) {
      t.offset = static_cast<size_t>(bad_at - begin_);
      t.pos = bad_pos;
      error(t, bad);
      return false;
    }
    return true;
  }

  const char* begin_;
  const char* p_;
  const char* end_;
  const char* line_start_;
  uint32_t line_ = 1;
};

struct SyntaxError {
  std::string message;
  SourcePos pos;
  size_t offset;
};

}  // namespace

struct Reader::Impl {
  Impl(std::string_view text, std::string file, const OperatorTable& o, ReaderFlags f)
      : lex(text), file_name(std::move(file)), ops(o), flags(f) {
    lex.progol = flags.progol_queries;
    if (text.size() >= 16384) cache.resize(kCacheSize);
  }

  Lexer lex;
  std::string file_name;
  const OperatorTable& ops;
  ReaderFlags flags;
  ast::Arena* arena = nullptr;

  Token slots[2];
  Token* tokp = &slots[0];   // the current token (already read)
  Token* peekp = &slots[1];  // one token of look-ahead, when has_peek
  bool has_peek = false;
  size_t last_offset = 0;
  uint32_t depth = 0;
  bool failed = false;
  SyntaxError err;

  struct VarEntry {
    std::string_view name;
    uint32_t index;
    uint32_t count;
  };
  std::vector<VarEntry> vars;
  std::vector<ast::NodeId> arg_stack;  // shared scratch for arguments and list items
  std::vector<std::pair<Atom, SourcePos>> op_stack;  // scratch for xfy chains
  std::vector<ast::NodeId> operand_stack;

  void advance() {
    if (has_peek) {
      std::swap(tokp, peekp);
      has_peek = false;
    } else {
      lex.next((*tokp));
    }
  }
  Token& peek() {
    if (!has_peek) {
      lex.next((*peekp));
      has_peek = true;
    }
    return (*peekp);
  }

  void fail(const std::string& msg, Token& at) {
    if (failed) return;
    failed = true;
    err = SyntaxError{msg, at.pos, at.offset};
  }

  // Interned name of a Name token, computed once per token. Unquoted names are views into
  // the source, so a small direct-mapped cache keyed by those views avoids the global
  // (locked) atom table for the names that repeat in a knowledge base.
  struct CacheEntry {
    const char* p = nullptr;
    uint32_t len = 0;
    Atom atom;
  };
  static constexpr size_t kCacheSize = 4096;
  std::vector<CacheEntry> cache;  // allocated for texts long enough to repay it

  Atom atom_of(Token& t) {
    if (t.has_atom) return t.atom;
    std::string_view n = t.name();
    if (!t.quoted && !cache.empty()) {
      uint32_t h = 2166136261u;
      for (unsigned char c : n) h = (h ^ c) * 16777619u;
      CacheEntry& e = cache[h & (kCacheSize - 1)];
      if (e.len == n.size() && e.p && std::memcmp(e.p, n.data(), n.size()) == 0) {
        t.atom = e.atom;
      } else {
        t.atom = intern(n);
        e = CacheEntry{n.data(), static_cast<uint32_t>(n.size()), t.atom};
      }
    } else {
      t.atom = intern(n);
    }
    t.has_atom = true;
    return t.atom;
  }

  // True when the current token `t` cannot start a term: what follows a prefix operator
  // used as an atom.
  bool ends_term(Token& t) {
    switch (t.kind) {
      case Tok::End: case Tok::Eof: case Tok::Error: return true;
      case Tok::Punct: return t.punct == ')' || t.punct == ']' || t.punct == '}' ||
                              t.punct == ',' || t.punct == '|';
      case Tok::Name: {
        if (t.functional) return false;
        Atom a = atom_of(t);
        return ops.infix(a).has_value() && !ops.prefix(a).has_value();
      }
      default: return false;
    }
  }

  ast::NodeId make_var(Token& t) {
    std::string_view name = t.text;
    if (name == "_") return arena->new_var("_", t.pos);
    for (VarEntry& v : vars) {
      if (v.name == name) {
        ++v.count;
        return arena->var(v.index, t.pos);
      }
    }
    ast::NodeId id = arena->new_var(std::string(name), t.pos);
    vars.push_back({name, arena->node(id).var, 1});
    return id;
  }

  ast::NodeId make_string(Token& t) {
    DoubleQuotes mode = t.kind == Tok::BackStr ? DoubleQuotes::Codes : flags.double_quotes;
    if (mode == DoubleQuotes::Atom) return arena->atom(intern(t.buf), t.pos);
    size_t base = arg_stack.size();
    const char* p = t.buf.data();
    const char* e = p + t.buf.size();
    while (p < e) {
      const char* s = p;
      uint32_t cp = decode_utf8(p, e);
      if (mode == DoubleQuotes::Codes) {
        arg_stack.push_back(arena->integer(cp, t.pos));
      } else {
        arg_stack.push_back(arena->atom(intern(std::string_view(s, static_cast<size_t>(p - s))), t.pos));
      }
    }
    std::span<const ast::NodeId> items(arg_stack.data() + base, arg_stack.size() - base);
    ast::NodeId list = arena->list(items, arena->atom(atoms::nil, t.pos));
    arg_stack.resize(base);
    return list;
  }

  // Reads comma-separated arguments after `(` (already consumed) up to `)`.
  bool parse_args(Atom name, SourcePos pos, ast::NodeId& out) {
    size_t base = arg_stack.size();
    for (;;) {
      ast::NodeId a;
      uint16_t pr;
      if (!parse(1200, true, a, pr)) return false;
      arg_stack.push_back(a);
      advance();
      if ((*tokp).kind == Tok::Punct && (*tokp).punct == ',') continue;
      if ((*tokp).kind == Tok::Punct && (*tokp).punct == ')') break;
      unexpected((*tokp), "expected `,` or `)` after argument");
      return false;
    }
    std::span<const ast::NodeId> args(arg_stack.data() + base, arg_stack.size() - base);
    out = arena->compound(name, args, pos);
    arg_stack.resize(base);
    return true;
  }

  bool parse_list(SourcePos pos, ast::NodeId& out) {
    size_t base = arg_stack.size();
    ast::NodeId tail = 0;
    bool has_tail = false;
    for (;;) {
      ast::NodeId a;
      uint16_t pr;
      if (!parse(1200, true, a, pr)) return false;
      arg_stack.push_back(a);
      advance();
      if ((*tokp).kind == Tok::Punct && (*tokp).punct == ',') continue;
      if ((*tokp).kind == Tok::Punct && (*tokp).punct == '|') {
        if (!parse(1200, true, tail, pr)) return false;
        has_tail = true;
        advance();
        if (!((*tokp).kind == Tok::Punct && (*tokp).punct == ']')) {
          unexpected((*tokp), "expected `]` after the tail of a list");
          return false;
        }
        break;
      }
      if ((*tokp).kind == Tok::Punct && (*tokp).punct == ']') break;
      unexpected((*tokp), "expected `,`, `|` or `]` in list");
      return false;
    }
    if (!has_tail) tail = arena->atom(atoms::nil, pos);
    // Build the cells back to front; the first cell carries the `[` position.
    ast::NodeId acc = tail;
    for (size_t i = arg_stack.size(); i-- > base;) {
      ast::NodeId pair[2] = {arg_stack[i], acc};
      acc = arena->compound(atoms::dot, pair, i == base ? pos : arena->node(arg_stack[i]).pos);
    }
    arg_stack.resize(base);
    out = acc;
    return true;
  }

  // Reports a token that is out of place, with the most helpful message.
  void unexpected(Token& t, const char* context) {
    switch (t.kind) {
      case Tok::Error: fail(t.error, t); return;
      case Tok::Eof: fail("unexpected end of file", t); return;
      case Tok::End: fail("unexpected end of clause", t); return;
      case Tok::Name:
        if (ops.infix(atom_of(t)) || ops.postfix(atom_of(t))) {
          fail("operator priority clash", t);
          return;
        }
        break;
      default: break;
    }
    fail(context, t);
  }

  // Parses a primary term (with prefix operators) whose priority is at most max.
  bool parse_primary(uint16_t max, bool arg, ast::NodeId& out, uint16_t& prio) {
    advance();
    prio = 0;
    Token& t = (*tokp);
    switch (t.kind) {
      case Tok::Int:
        if (t.ival > static_cast<uint64_t>(std::numeric_limits<int64_t>::max())) {
          fail("integer too large", t);
          return false;
        }
        out = arena->integer(static_cast<int64_t>(t.ival), t.pos);
        return true;
      case Tok::Float: out = arena->real(t.fval, t.pos); return true;
      case Tok::Var: out = make_var(t); return true;
      case Tok::Str: case Tok::BackStr: out = make_string(t); return true;
      case Tok::Punct: {
        SourcePos pos = t.pos;
        if (t.punct == '(') {
          uint16_t p;
          if (!parse(1200, false, out, p)) return false;
          advance();
          if (!((*tokp).kind == Tok::Punct && (*tokp).punct == ')')) {
            unexpected((*tokp), "expected `)`");
            return false;
          }
          return true;
        }
        if (t.punct == '[') {
          Token& n = peek();
          if (n.kind == Tok::Punct && n.punct == ']') {  // `[ ]`
            advance();
            out = arena->atom(atoms::nil, pos);
            return true;
          }
          return parse_list(pos, out);
        }
        if (t.punct == '{') {
          Token& n = peek();
          if (n.kind == Tok::Punct && n.punct == '}') {  // `{ }`
            advance();
            out = arena->atom(atoms::curly, pos);
            return true;
          }
          ast::NodeId inner;
          uint16_t p;
          if (!parse(1200, false, inner, p)) return false;
          advance();
          if (!((*tokp).kind == Tok::Punct && (*tokp).punct == '}')) {
            unexpected((*tokp), "expected `}`");
            return false;
          }
          ast::NodeId a[1] = {inner};
          out = arena->compound(atoms::curly, a, pos);
          return true;
        }
        fail(std::string("unexpected `") + t.punct + "`", t);
        return false;
      }
      case Tok::Name: break;
      case Tok::End: fail("unexpected end of clause", t); return false;
      case Tok::Eof: fail("unexpected end of file", t); return false;
      case Tok::Error: fail(t.error, t); return false;
    }
    // A name.
    Atom a = atom_of(t);
    SourcePos pos = t.pos;
    if (t.functional) {
      advance();  // the '('
      return parse_args(a, pos, out);
    }
    if (!t.quoted && a == atoms::minus) {
      Token& n = peek();
      if (!n.layout_before && (n.kind == Tok::Int || n.kind == Tok::Float)) {
        advance();
        if ((*tokp).kind == Tok::Int) {
          if ((*tokp).ival > (uint64_t(1) << 63)) {
            fail("integer too large", (*tokp));
            return false;
          }
          out = arena->integer(static_cast<int64_t>(0 - (*tokp).ival), pos);
        } else {
          out = arena->real(-(*tokp).fval, pos);
        }
        return true;
      }
    }
    std::optional<OpDef> pre = ops.prefix(a);
    if (pre && !t.quoted) {
      if (ends_term(peek())) {
        // An operator as an atom (`f(-)`, `[-]`, `- = x`): SWI-style leniency, priority 0.
        out = arena->atom(a, pos);
        return true;
      }
      uint16_t p = pre->priority;
      if (p > max) {
        // Too strong for this place: maybe `f(- , a)`-like; otherwise a clash.
        fail("operator priority clash", t);
        return false;
      }
      uint16_t amax = pre->type == OpType::fy ? p : static_cast<uint16_t>(p - 1);
      ast::NodeId operand;
      uint16_t op_prio;
      if (!parse(amax, arg, operand, op_prio)) return false;
      ast::NodeId args[1] = {operand};
      out = arena->compound(a, args, pos);
      prio = p;
      return true;
    }
    out = arena->atom(a, pos);
    return true;
  }

  // The infix/postfix operator the upcoming token stands for, if any.
  bool infix_of(Token& t, bool arg, Atom& name, OpDef& def, bool& postfix) {
    postfix = false;
    if (t.kind == Tok::Punct) {
      if (t.punct == ',') {
        if (arg) return false;
        name = atoms::comma;
      } else if (t.punct == '|') {
        if (arg) return false;
        auto d = ops.infix(atoms::bar);
        if (!d || d->priority < 1001) return false;
        name = atoms::semicolon;  // Edinburgh `|` is a disjunction
        def = *d;
        return true;
      } else {
        return false;
      }
    } else if (t.kind == Tok::Name) {
      name = atom_of(t);
    } else {
      return false;
    }
    if (auto d = ops.infix(name)) {
      def = *d;
      return true;
    }
    if (auto d = ops.postfix(name)) {
      def = *d;
      postfix = true;
      return true;
    }
    return false;
  }

  // Parses a term of priority <= max. `arg`: inside arguments or list items, where `,`
  // and `|` end the term. `stop`: the priority of an enclosing xfy chain; xfy operators of
  // exactly that priority are left for the chain (see parse_inner).
  bool parse(uint16_t max, bool arg, ast::NodeId& out, uint16_t& prio, uint16_t stop = 0) {
    if (++depth > kMaxDepth || stack_exhausted()) {
      fail("term too deeply nested", peek());
      --depth;
      return false;
    }
    bool ok = parse_inner(max, arg, stop, out, prio);
    --depth;
    return ok;
  }

  bool parse_inner(uint16_t max, bool arg, uint16_t stop, ast::NodeId& out, uint16_t& prio) {
    ast::NodeId left;
    uint16_t lp;
    if (!parse_primary(max, arg, left, lp)) return false;
    for (;;) {
      Token& n = peek();
      Atom name;
      OpDef def;
      bool postfix;
      if (!infix_of(n, arg, name, def, postfix)) break;
      uint16_t p = def.priority;
      uint16_t la = def.type == OpType::yfx || def.type == OpType::yf ? p : static_cast<uint16_t>(p - 1);
      if (p > max || lp > la) break;
      if (def.type == OpType::xfy && p == stop) break;
      SourcePos op_pos = n.pos;
      advance();
      if (postfix) {
        ast::NodeId a1[1] = {left};
        left = arena->compound(name, a1, op_pos);
        lp = p;
        continue;
      }
      if (def.type != OpType::xfy) {
        ast::NodeId right;
        uint16_t rp;
        uint16_t ra = def.type == OpType::xfx || def.type == OpType::yfx ? static_cast<uint16_t>(p - 1) : p;
        if (!parse(ra, arg, right, rp)) return false;
        ast::NodeId pair[2] = {left, right};
        left = arena->compound(name, pair, op_pos);
        lp = p;
        continue;
      }
      // An xfy chain `a op b op c ...` of one priority: operands are read by iteration
      // (each stops before the next xfy operator of this priority) and folded to the
      // right at the end, so long conjunctions do not recurse.
      size_t chain_base = op_stack.size();
      for (;;) {
        ast::NodeId right;
        uint16_t rp;
        if (!parse(p, arg, right, rp, p)) return false;
        operand_stack.push_back(left);
        op_stack.push_back({name, op_pos});
        left = right;
        Token& m = peek();
        OpDef d2;
        bool pf2;
        if (infix_of(m, arg, name, d2, pf2) && !pf2 && d2.priority == p &&
            d2.type == OpType::xfy) {
          op_pos = m.pos;
          advance();
          continue;
        }
        break;
      }
      while (op_stack.size() > chain_base) {
        auto [nm, ps] = op_stack.back();
        op_stack.pop_back();
        ast::NodeId pair[2] = {operand_stack.back(), left};
        operand_stack.pop_back();
        left = arena->compound(nm, pair, ps);
      }
      lp = p;
    }
    out = left;
    prio = lp;
    return true;
  }

  void reset_clause() {
    vars.clear();
    arg_stack.clear();
    op_stack.clear();
    operand_stack.clear();
    failed = false;
    depth = 0;
  }

  void report(Diagnostics& diags) {
    Diagnostic d;
    d.severity = Severity::Error;
    d.message = err.message;
    d.loc = Location{file_name, err.pos.line, err.pos.col};
    d.source_line = lex.line_text(err.offset);
    diags.add(std::move(d));
  }

  // After an error: skip tokens up to and including the next end token. The failing
  // token is `(*tokp)`, or the look-ahead token when has_peek.
  void recover() {
    if ((*tokp).kind == Tok::End || (*tokp).kind == Tok::Eof) return;
    if (has_peek) {
      std::swap(tokp, peekp);
      has_peek = false;
      if ((*tokp).kind == Tok::End || (*tokp).kind == Tok::Eof) return;
    }
    for (;;) {
      lex.next((*tokp));
      if ((*tokp).kind == Tok::End || (*tokp).kind == Tok::Eof) return;
    }
  }

  void fill_vars(ReadTerm& out) {
    out.var_names.clear();
    out.singletons.clear();
    for (const VarEntry& v : vars) {
      out.var_names.emplace_back(std::string(v.name), v.index);
      if (v.count == 1 && v.name[0] != '_') out.singletons.emplace_back(v.name);
    }
  }
};

namespace {

// Lowest usable address of this thread's stack (0 if unknown), found once per thread.
uintptr_t thread_stack_low() {
  thread_local uintptr_t low = [] {
    pthread_attr_t attr;
    if (pthread_getattr_np(pthread_self(), &attr) != 0) return uintptr_t(0);
    void* addr = nullptr;
    size_t size = 0;
    int rc = pthread_attr_getstack(&attr, &addr, &size);
    pthread_attr_destroy(&attr);
    return rc == 0 ? reinterpret_cast<uintptr_t>(addr) : uintptr_t(0);
  }();
  return low;
}

}  // namespace

bool stack_exhausted(size_t reserve) {
  uintptr_t low = thread_stack_low();
  if (low == 0) return false;
  // The frame address is the real stack even when ASan moves locals to a fake stack.
  auto here = reinterpret_cast<uintptr_t>(__builtin_frame_address(0));
  return here < low + reserve;
}

Reader::Reader(std::string_view text, std::string file_name, const OperatorTable& ops,
               ReaderFlags flags)
    : impl_(new Impl(text, std::move(file_name), ops, flags)) {}

Reader::~Reader() { delete impl_; }

size_t Reader::offset() const { return impl_->last_offset; }
void Reader::set_flags(ReaderFlags flags) {
  impl_->flags = flags;
  impl_->lex.progol = flags.progol_queries;
}
const std::string& Reader::file_name() const { return impl_->file_name; }

ReadStatus Reader::next(ast::Arena& arena, ReadTerm& out, Diagnostics& diags) {
  Impl& r = *impl_;
  r.arena = &arena;
  r.reset_clause();
  // The error state of a previous clause never leaks: when we stopped at an end token
  // nothing is pending.
  Token& first = r.peek();
  if (first.kind == Tok::Eof) {
    r.advance();
    r.last_offset = r.lex.offset();
    return ReadStatus::End;
  }
  out.start = first.pos;
  out.ended_with_question = false;
  ast::NodeId term;
  uint16_t prio;
  bool ok = r.parse(1200, false, term, prio);
  if (ok) {
    r.advance();
    if ((*r.tokp).kind != Tok::End) {
      if ((*r.tokp).kind == Tok::Punct && ((*r.tokp).punct == ')' || (*r.tokp).punct == ']' ||
                                       (*r.tokp).punct == '}')) {
        r.fail(std::string("unbalanced `") + (*r.tokp).punct + "`", (*r.tokp));
      } else if ((*r.tokp).kind == Tok::Eof) {
        r.fail("unexpected end of file (missing `.` at the end of the clause?)", (*r.tokp));
      } else {
        r.unexpected((*r.tokp), "operator expected");
      }
      ok = false;
    } else {
      out.ended_with_question = (*r.tokp).question;
    }
  }
  if (!ok) {
    r.report(diags);
    r.recover();
    r.last_offset = r.lex.offset();
    return ReadStatus::Error;
  }
  out.term = term;
  r.fill_vars(out);
  r.last_offset = r.lex.offset();
  return ReadStatus::Term;
}

std::vector<ReadTerm> read_all(std::string_view text, const std::string& file_name,
                               ast::Arena& arena, const OperatorTable& ops, Diagnostics& diags,
                               ReaderFlags flags) {
  std::vector<ReadTerm> out;
  Reader reader(text, file_name, ops, flags);
  ReadTerm t;
  for (;;) {
    ReadStatus s = reader.next(arena, t, diags);
    if (s == ReadStatus::End) break;
    if (s == ReadStatus::Term) out.push_back(std::move(t));
  }
  return out;
}

std::optional<ReadTerm> read_one(std::string_view text, ast::Arena& arena,
                                 const OperatorTable& ops, Diagnostics& diags,
                                 ReaderFlags flags) {
  // Read the text followed by a synthetic end token; the term may also carry its own
  // final `.`, after which only layout and the synthetic end may follow.
  {
    Lexer probe(text);
    Token first;
    probe.next(first);
    if (first.kind == Tok::Eof) {
      diags.error(Location{"", 1, 1}, "empty term");
      return std::nullopt;
    }
  }
  std::string buf(text);
  buf += "\n.\n";
  Reader reader(buf, "", ops, flags);
  ReadTerm t;
  ReadStatus s = reader.next(arena, t, diags);
  if (s == ReadStatus::Error) return std::nullopt;
  if (s == ReadStatus::End) {
    diags.error(Location{"", 1, 1}, "empty term");
    return std::nullopt;
  }
  size_t off = reader.offset();
  if (off <= text.size()) {
    std::string_view rest = std::string_view(buf).substr(off);
    size_t i = rest.find_first_not_of(" \t\r\n");
    if (i == std::string_view::npos || rest.substr(i) != ".\n") {
      // Compute the line/column of the trailing text for the message.
      uint32_t line = 1, col = 1;
      for (size_t k = 0; k < off + i && k < buf.size(); ++k) {
        if (buf[k] == '\n') { ++line; col = 1; } else { ++col; }
      }
      diags.error(Location{"", line, col}, "text after the end of the term");
      return std::nullopt;
    }
  }
  return t;
}

}  // namespace onlooker::logic
