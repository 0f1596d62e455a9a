// Stream inspection and byte I/O (ISO 8.11-8.13): stream_property/2,
// set_stream_position/2, get_byte/1,2, peek_byte/1,2, put_byte/1,2, put_code/1,2.
//
// Byte predicates need a binary stream and code predicates a text one
// (permission_error(input|output, text_stream|binary_stream, S) otherwise), as ISO says.
// A stream position is '$stream_position'(Chars, Line, LinePos, Bytes).
#include <fstream>
#include <iostream>
#include <sstream>

#include "engine/builtins.hpp"

namespace onlooker::logic::engine {

namespace {

// Resolves a stream term or alias of either direction; raises as ISO's stream_property
// does (domain_error(stream, S) for a non-stream, existence_error for a closed one).
int any_stream(Machine& m, Cell s) {
  s = deref(s);
  if (is_var(s)) m.instantiation_error();
  if (is_atom(s)) {
    std::string_view name = atom_name(atom_of(s));
    for (size_t i = 0; i < m.streams.size(); ++i)
      if (m.streams[i] && m.streams[i]->open && m.streams[i]->alias == name)
        return static_cast<int>(i);
    m.existence_error("stream", s);
  }
  if (is_compound(s) && compound_arity(s) == 1 &&
      atom_name(functor_name(compound_functor(s))) == "$stream") {
    int64_t v;
    if (m.get_integer(deref(arg_of(s, 1)), v) && v >= 0 &&
        v < static_cast<int64_t>(m.streams.size())) {
      if (!m.streams[v] || !m.streams[v]->open) m.existence_error("stream", s);
      return static_cast<int>(v);
    }
  }
  m.domain_error("stream", s);
}

// The name a stream goes by in error terms and answers.
Cell stream_name(Machine& m, int idx) {
  if (idx <= 2) return make_atom(intern(m.streams[idx]->alias));
  return m.stream_term(idx);
}


// Characters, line and column at a byte offset of an input stream's text.
Cell input_position(Machine& m, const Stream& st) {
  size_t end = std::min(st.offset, st.text.size());
  int64_t chars = 0, line = 1, col = 0;
  for (size_t i = 0; i < end; ++i) {
    unsigned char c = static_cast<unsigned char>(st.text[i]);
    if ((c & 0xC0) == 0x80) continue;  // UTF-8 continuation byte
    ++chars;
    if (c == '\n') {
      ++line;
      col = 0;
    } else {
      ++col;
    }
  }
  return m.make_compound("$stream_position", {make_small(chars), make_small(line), make_small(col),
                                              make_small(static_cast<int64_t>(end))});
}

Cell output_position(Machine& m, const Stream& st) {
  return m.make_compound("$stream_position",
                         {make_small(static_cast<int64_t>(st.chars_out)), make_small(st.line),
                          make_small(st.col), make_small(static_cast<int64_t>(st.bytes_out))});
}

// Every property of stream idx, in the order SWI lists them.
std::vector<Cell> properties_of(Machine& m, int idx) {
  Stream& st = *m.streams[idx];
  std::vector<Cell> props;
  auto atom = [](const char* a) { return make_atom(intern(a)); };
  auto prop = [&](const char* name, Cell v) { props.push_back(m.make_compound(name, {v})); };
  if (!st.is_std && !st.path.empty()) prop("file_name", make_atom(intern(st.path)));
  std::string mode = st.mode.empty() ? (st.input ? "read" : "write") : st.mode;
  prop("mode", make_atom(intern(mode)));
  props.push_back(atom(st.input ? "input" : "output"));
  if (!st.alias.empty()) prop("alias", make_atom(intern(st.alias)));
  bool pending_stdin = idx == 0 && !st.eof_seen && st.text.empty();
  if (!st.input) prop("position", output_position(m, st));
  else if (!pending_stdin) prop("position", input_position(m, st));
  if (st.input) {
    const char* eos = pending_stdin || st.offset < st.text.size() ? "not"
                      : st.past_eof                                ? "past"
                                                                   : "at";
    prop("end_of_stream", atom(eos));
  }
  prop("eof_action", atom(st.eof_action_error ? "error" : "eof_code"));
  prop("reposition", atom(st.reposition && !st.is_std ? "true" : "false"));
  prop("type", atom(st.binary ? "binary" : "text"));
  return props;
}

bool known_property(Cell p) {
  static const char* unary[] = {"file_name", "mode", "alias", "position", "end_of_stream",
                                "eof_action", "reposition", "type"};
  if (is_atom(p)) {
    std::string_view n = atom_name(atom_of(p));
    return n == "input" || n == "output";
  }
  if (!is_compound(p) || compound_arity(p) != 1) return false;
  std::string_view n = atom_name(functor_name(compound_functor(p)));
  for (const char* u : unary)
    if (n == u) return true;
  return false;
}

// state: stream index << 8 | property index, both of the next candidate.
int bi_stream_property(Machine& m, Cell* a, uint64_t& state) {
  Cell s = deref(a[0]), p = deref(a[1]);
  int only = -1;
  if (!is_var(s)) {
    // An alias is accepted too (as SWI does); any other atom is not a stream.
    bool alias = false;
    if (is_atom(s))
      for (auto& st : m.streams) alias = alias || (st && st->open && st->alias == atom_name(atom_of(s)));
    if (!alias && (!is_compound(s) || atom_name(functor_name(compound_functor(s))) != "$stream"))
      m.domain_error("stream", s);
    only = any_stream(m, s);
  }
  if (!is_var(p) && !known_property(p)) m.domain_error("stream_property", p);
  size_t idx = only >= 0 ? static_cast<size_t>(only) : static_cast<size_t>(state >> 8);
  size_t k = static_cast<size_t>(state & 0xff);
  for (; idx < m.streams.size(); ++idx, k = 0) {
    if (!m.streams[idx] || !m.streams[idx]->open) {
      if (only >= 0) return kFail;
      continue;
    }
    Cell* mark = m.top();
    std::vector<Cell> props = properties_of(m, static_cast<int>(idx));
    for (; k < props.size(); ++k) {
      Cell name = stream_name(m, static_cast<int>(idx));
      if (only >= 0) name = s;
      if (!m.unify_probe(s, name) || !m.unify_probe(p, props[k])) continue;
      m.unify(s, name);
      m.unify(p, props[k]);
      state = (static_cast<uint64_t>(idx) << 8) | (k + 1);
      return kMore;
    }
    if (only >= 0) return kFail;
    m.h_ = mark;
  }
  return kFail;
}

bool bi_set_stream_position(Machine& m, Cell* a) {
  int idx = any_stream(m, a[0]);
  Cell pos = deref(a[1]);
  if (is_var(pos)) m.instantiation_error();
  int64_t f[4];
  bool ok = is_compound(pos) && compound_arity(pos) == 4 &&
            atom_name(functor_name(compound_functor(pos))) == "$stream_position";
  for (uint32_t i = 0; ok && i < 4; ++i) ok = m.get_integer(deref(arg_of(pos, i + 1)), f[i]) && f[i] >= 0;
  if (!ok) m.domain_error("stream_position", pos);
  Stream& st = *m.streams[idx];
  if (!st.reposition || st.is_std) m.permission_error("reposition", "stream", deref(a[0]));
  if (st.input) {
    if (static_cast<uint64_t>(f[3]) > st.text.size()) m.domain_error("stream_position", pos);
    st.offset = static_cast<size_t>(f[3]);
    st.past_eof = false;
  } else {
    if (st.out) {
      st.out->flush();
      st.out->seekp(static_cast<std::streamoff>(f[3]));
      if (!*st.out) {
        st.out->clear();
        m.domain_error("stream_position", pos);
      }
    }
    st.chars_out = static_cast<uint64_t>(f[0]);
    st.bytes_out = static_cast<uint64_t>(f[3]);
  }
  st.line = static_cast<uint32_t>(f[1]);
  st.col = static_cast<uint32_t>(f[2]);
  return true;
}

// --- bytes

int input_of(Machine& m, Cell s, bool binary) {
  int idx = m.stream_of(s, false);
  if (m.streams[idx]->binary != binary)
    m.permission_error("input", binary ? "text_stream" : "binary_stream", stream_name(m, idx));
  return idx;
}

int output_of(Machine& m, Cell s, bool binary) {
  int idx = m.stream_of(s, true);
  if (m.streams[idx]->binary != binary)
    m.permission_error("output", binary ? "text_stream" : "binary_stream", stream_name(m, idx));
  return idx;
}

int64_t next_byte(Machine& m, int idx, bool consume) {
  Stream& st = input_stream(m, idx);
  if (st.offset >= st.text.size()) {
    if (st.past_eof && st.eof_action_error)
      m.permission_error("input", "past_end_of_stream", stream_name(m, idx));
    if (consume) st.past_eof = true;
    return -1;
  }
  int64_t b = static_cast<unsigned char>(st.text[st.offset]);
  if (consume) ++st.offset;
  return b;
}

void check_in_byte(Machine& m, Cell b) {
  b = deref(b);
  if (is_var(b)) return;
  int64_t v;
  if (!m.get_integer(b, v) || v < -1 || v > 255) m.type_error("in_byte", b);
}

bool get_byte_impl(Machine& m, Cell s, Cell b, bool consume) {
  int idx = input_of(m, s, true);
  check_in_byte(m, b);
  return m.unify(b, make_small(next_byte(m, idx, consume)));
}

Cell current_in(Machine& m) { return stream_name(m, m.cur_in); }
Cell current_out(Machine& m) { return stream_name(m, m.cur_out); }

bool bi_get_byte1(Machine& m, Cell* a) { return get_byte_impl(m, current_in(m), a[0], true); }
bool bi_get_byte2(Machine& m, Cell* a) { return get_byte_impl(m, a[0], a[1], true); }
bool bi_peek_byte1(Machine& m, Cell* a) { return get_byte_impl(m, current_in(m), a[0], false); }
bool bi_peek_byte2(Machine& m, Cell* a) { return get_byte_impl(m, a[0], a[1], false); }

bool put_byte_impl(Machine& m, Cell s, Cell b) {
  int idx = m.stream_of(s, true);
  Cell v = deref(b);
  if (is_var(v)) m.instantiation_error();
  int64_t x;
  if (!m.get_integer(v, x) || x < 0 || x > 255) m.type_error("byte", v);
  if (!m.streams[idx]->binary)
    m.permission_error("output", "text_stream", stream_name(m, idx));
  char c = static_cast<char>(static_cast<unsigned char>(x));
  m.write_out(idx, std::string_view(&c, 1));
  return true;
}

bool bi_put_byte1(Machine& m, Cell* a) { return put_byte_impl(m, current_out(m), a[0]); }
bool bi_put_byte2(Machine& m, Cell* a) { return put_byte_impl(m, a[0], a[1]); }

bool put_code_impl(Machine& m, Cell s, Cell c) {
  int idx = m.stream_of(s, true);
  Cell v = deref(c);
  if (is_var(v)) m.instantiation_error();
  int64_t x;
  if (!m.get_integer(v, x)) m.type_error("integer", v);
  if (x < 0 || x > 0x10FFFF) m.representation_error("character_code");
  output_of(m, s, false);
  std::string text;
  utf8_append(text, static_cast<uint32_t>(x));
  m.write_out(idx, text);
  return true;
}

bool bi_put_code1(Machine& m, Cell* a) { return put_code_impl(m, current_out(m), a[0]); }
bool bi_put_code2(Machine& m, Cell* a) { return put_code_impl(m, a[0], a[1]); }

}  // namespace

void register_stream_builtins(std::vector<BuiltinDef>& t) {
  auto det = [&](const char* name, uint32_t arity, DetFn fn, const char* mode, const char* doc) {
    t.push_back({name, arity, fn, nullptr, Control::None, mode, doc});
  };
  t.push_back({"stream_property", 2, nullptr, bi_stream_property, Control::None,
               "?stream, ?property",
               "file_name(F), mode(M), input, output, alias(A), position(P), end_of_stream(E), "
               "eof_action(A), reposition(B), type(T)."});
  det("set_stream_position", 2, bi_set_stream_position, "+stream, +position",
      "Moves a file stream to a position from stream_property(S, position(P)).");
  det("get_byte", 1, bi_get_byte1, "?in_byte", "Next byte of the (binary) current input; -1 at the end.");
  det("get_byte", 2, bi_get_byte2, "+stream, ?in_byte", "Next byte of a binary stream; -1 at the end.");
  det("peek_byte", 1, bi_peek_byte1, "?in_byte", "Next byte of the current input, not consumed.");
  det("peek_byte", 2, bi_peek_byte2, "+stream, ?in_byte", "Next byte of a binary stream, not consumed.");
  det("put_byte", 1, bi_put_byte1, "+byte", "Writes a byte to the (binary) current output.");
  det("put_byte", 2, bi_put_byte2, "+stream, +byte", "Writes a byte to a binary stream.");
  det("put_code", 1, bi_put_code1, "+code", "Writes the character with this code.");
  det("put_code", 2, bi_put_code2, "+stream, +code", "Writes the character with this code to a stream.");
}

}  // namespace onlooker::logic::engine
