// Streams and term I/O: open/close, current/set input and output, write/print/writeq/
// write_canonical/write_term, nl, put_char, tab, format/1,2,3, read/read_term,
// get_char/peek_char/get_code/peek_code, at_end_of_stream, flush_output.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "engine/builtins.hpp"

namespace onlooker::logic::engine {

// ---------------------------------------------------------------------------------------
// stream table

Cell Machine::stream_term(int index) {
  return make_compound("$stream", {make_small(index)});
}

int Machine::stream_of(Cell s, bool output) {
  s = deref(s);
  if (is_var(s)) instantiation_error();
  int idx = -1;
  if (is_atom(s)) {
    std::string_view name = atom_name(atom_of(s));
    if (name == "user_input") idx = 0;
    else if (name == "user_output") idx = 1;
    else if (name == "user_error") idx = 2;
    else {
      for (size_t i = 0; i < streams.size(); ++i)
        if (streams[i] && streams[i]->open && streams[i]->alias == name) idx = static_cast<int>(i);
      if (idx < 0) existence_error("stream", s);
    }
  } else if (is_compound(s) && atom_name(functor_name(compound_functor(s))) == "$stream" &&
             compound_arity(s) == 1) {
    int64_t v;
    if (!get_integer(deref(arg_of(s, 1)), v) || v < 0 || v >= static_cast<int64_t>(streams.size()))
      domain_error("stream_or_alias", s);
    idx = static_cast<int>(v);
    if (!streams[idx] || !streams[idx]->open) existence_error("stream", s);
  } else {
    domain_error("stream_or_alias", s);
  }
  Stream& st = *streams[idx];
  if (output && st.input) permission_error("output", "stream", s);
  if (!output && !st.input) permission_error("input", "stream", s);
  return idx;
}

void Machine::write_out(int stream, std::string_view text) {
  Stream& st = *streams[stream];
  std::ostream* os = st.out;
  if (st.is_std) os = stream == 2 ? (user_err ? user_err : &std::cerr) : (user_out ? user_out : &std::cout);
  if (!os) return;
  os->write(text.data(), static_cast<std::streamsize>(text.size()));
  st.bytes_out += text.size();
  st.chars_out += utf8_length(text);
  for (char c : text) {
    if (c == '\n') {
      st.line++;
      st.col = 0;
    } else {
      st.col++;
    }
  }
}

// user_input is read whole on first use; every input builtin reads a stream through this.
Stream& input_stream(Machine& m, int idx) {
  Stream& st = *m.streams[idx];
  if (idx == 0 && !st.eof_seen && st.text.empty()) {
    // user_input: read what is available (whole input) on first use.
    std::ostringstream ss;
    ss << std::cin.rdbuf();
    st.text = ss.str();
    st.eof_seen = true;
  }
  return st;
}

namespace {

// ---------------------------------------------------------------------------------------
// write family

void write_with(Machine& m, int stream, Cell t, const WriteOptions& o) {
  m.write_out(stream, m.format(t, o));
}

WriteOptions opts(bool quoted, bool ignore_ops, bool numbervars) {
  WriteOptions o;
  o.quoted = quoted;
  o.ignore_ops = ignore_ops;
  o.numbervars = numbervars;
  return o;
}

bool bi_write1(Machine& m, Cell* a) { write_with(m, m.cur_out, a[0], opts(false, false, true)); return true; }
bool bi_write2(Machine& m, Cell* a) { write_with(m, m.stream_of(a[0], true), a[1], opts(false, false, true)); return true; }
bool bi_print1(Machine& m, Cell* a) { write_with(m, m.cur_out, a[0], opts(true, false, true)); return true; }
bool bi_print2(Machine& m, Cell* a) { write_with(m, m.stream_of(a[0], true), a[1], opts(true, false, true)); return true; }
bool bi_writeq1(Machine& m, Cell* a) { write_with(m, m.cur_out, a[0], opts(true, false, true)); return true; }
bool bi_writeq2(Machine& m, Cell* a) { write_with(m, m.stream_of(a[0], true), a[1], opts(true, false, true)); return true; }
bool bi_wcanon1(Machine& m, Cell* a) { write_with(m, m.cur_out, a[0], opts(true, true, false)); return true; }
bool bi_wcanon2(Machine& m, Cell* a) { write_with(m, m.stream_of(a[0], true), a[1], opts(true, true, false)); return true; }

WriteOptions parse_write_options(Machine& m, Cell list) {
  WriteOptions o;
  for (Cell e : need_list(m, list)) {
    e = deref(e);
    if (is_var(e)) m.instantiation_error();
    if (!is_compound(e) || compound_arity(e) != 1) m.domain_error("write_option", e);
    std::string_view name = atom_name(functor_name(compound_functor(e)));
    Cell v = deref(arg_of(e, 1));
    if (is_var(v)) m.instantiation_error();
    if (name == "max_depth") {
      o.max_depth = static_cast<uint32_t>(need_nonneg_int(m, v));
      continue;
    }
    if (!is_atom(v) || (atom_of(v) != atoms::true_ && atom_of(v) != atoms::false_))
      m.domain_error("write_option", e);
    bool b = atom_of(v) == atoms::true_;
    if (name == "quoted") o.quoted = b;
    else if (name == "ignore_ops") o.ignore_ops = b;
    else if (name == "numbervars") o.numbervars = b;
    else if (name == "portray" || name == "character_escapes") {}
    else m.domain_error("write_option", e);
  }
  return o;
}

bool bi_write_term2(Machine& m, Cell* a) {
  write_with(m, m.cur_out, a[0], parse_write_options(m, a[1]));
  return true;
}
bool bi_write_term3(Machine& m, Cell* a) {
  int s = m.stream_of(a[0], true);
  write_with(m, s, a[1], parse_write_options(m, a[2]));
  return true;
}

bool bi_nl0(Machine& m, Cell*) { m.write_out(m.cur_out, "\n"); return true; }
bool bi_nl1(Machine& m, Cell* a) { m.write_out(m.stream_of(a[0], true), "\n"); return true; }

std::string need_char(Machine& m, Cell c) {
  c = deref(c);
  if (is_var(c)) m.instantiation_error();
  if (!is_atom(c) || utf8_length(atom_name(atom_of(c))) != 1) m.type_error("character", c);
  return std::string(atom_name(atom_of(c)));
}

bool bi_put_char1(Machine& m, Cell* a) { m.write_out(m.cur_out, need_char(m, a[0])); return true; }
bool bi_put_char2(Machine& m, Cell* a) {
  int s = m.stream_of(a[0], true);
  m.write_out(s, need_char(m, a[1]));
  return true;
}
bool bi_tab1(Machine& m, Cell* a) {
  int64_t n = eval_arith(m, a[0]).i;
  m.write_out(m.cur_out, std::string(static_cast<size_t>(std::max<int64_t>(0, n)), ' '));
  return true;
}
bool bi_tab2(Machine& m, Cell* a) {
  int s = m.stream_of(a[0], true);
  int64_t n = eval_arith(m, a[1]).i;
  m.write_out(s, std::string(static_cast<size_t>(std::max<int64_t>(0, n)), ' '));
  return true;
}
bool bi_flush0(Machine& m, Cell*) {
  (m.user_out ? *m.user_out : std::cout).flush();
  return true;
}
bool bi_flush1(Machine& m, Cell* a) {
  Stream& st = *m.streams[m.stream_of(a[0], true)];
  if (st.out) st.out->flush();
  return true;
}

// ---------------------------------------------------------------------------------------
// format/1,2,3

std::string format_text(Machine& m, Cell fmt, Cell args_term, int stream) {
  std::string f = text_of(m, fmt, "text");
  std::vector<Cell> args;
  Cell at = deref(args_term);
  if (at == kNil || is_functor(at, functors::dot2)) {
    if (!proper_list(at, &args)) m.type_error("list", at);
  } else {
    args.push_back(at);
  }
  size_t next = 0;
  auto next_arg = [&]() -> Cell {
    if (next >= args.size()) m.domain_error("format", make_atom(intern("not enough arguments")));
    return args[next++];
  };
  std::string out;
  // Column handling: text since the last column stop, and fill points in it.
  size_t line_start_col = static_cast<size_t>(m.streams[stream]->col);
  size_t segment_start = 0;
  std::vector<std::pair<size_t, char>> fills;
  auto current_column = [&]() {
    size_t nl = out.rfind('\n');
    return nl == std::string::npos ? line_start_col + utf8_length(out) : utf8_length(out.substr(nl + 1));
  };
  std::vector<uint32_t> cps = utf8_decode(f);
  for (size_t i = 0; i < cps.size(); ++i) {
    uint32_t c = cps[i];
    if (c != '~') {
      utf8_append(out, c);
      continue;
    }
    if (++i >= cps.size()) m.domain_error("format", make_atom(intern("truncated format")));
    // Numeric argument: digits, `c (fill char) or *.
    int64_t num = -1;
    char fill = ' ';
    if (cps[i] == '*') {
      num = need_int(m, next_arg());
      ++i;
    } else if (cps[i] == '`' && i + 1 < cps.size()) {
      fill = static_cast<char>(cps[i + 1]);
      num = cps[i + 1];
      i += 2;
    } else {
      while (i < cps.size() && cps[i] >= '0' && cps[i] <= '9') {
        num = (num < 0 ? 0 : num * 10) + (cps[i] - '0');
        ++i;
      }
    }
    if (i >= cps.size()) m.domain_error("format", make_atom(intern("truncated format")));
    uint32_t d = cps[i];
    switch (d) {
      case 'w': out += m.format(next_arg(), opts(false, false, true)); break;
      case 'p': out += m.format(next_arg(), opts(true, false, true)); break;
      case 'q': out += m.format(next_arg(), opts(true, false, true)); break;
      case 'a': {
        Cell x = deref(next_arg());
        if (is_var(x)) m.instantiation_error();
        out += text_of(m, x, "atomic");
        break;
      }
      case 'd':
      case 'D': {
        Cell x = deref(next_arg());
        if (is_var(x)) m.instantiation_error();
        if (!is_int(x)) m.type_error("integer", x);
        int64_t v;
        m.get_integer(x, v);
        std::string s = std::to_string(v < 0 ? -(v + 1) + 1ull : static_cast<uint64_t>(v));
        if (v < 0) s = std::to_string(static_cast<uint64_t>(-(v + 1)) + 1);
        if (num > 0) {
          while (static_cast<int64_t>(s.size()) <= num) s.insert(s.begin(), '0');
          s.insert(s.end() - num, '.');
        }
        if (d == 'D') {
          size_t end = s.find('.');
          if (end == std::string::npos) end = s.size();
          for (int64_t k = static_cast<int64_t>(end) - 3; k > 0; k -= 3) s.insert(static_cast<size_t>(k), ",");
        }
        if (v < 0) s.insert(s.begin(), '-');
        out += s;
        break;
      }
      case 'f':
      case 'e':
      case 'g': {
        Number n = eval_arith(m, next_arg());
        double v = n.is_float ? n.f : static_cast<double>(n.i);
        char spec[16];
        std::snprintf(spec, sizeof spec, "%%.%d%c", static_cast<int>(num < 0 ? 6 : num), static_cast<char>(d));
        char buf[512];
        std::snprintf(buf, sizeof buf, spec, v);
        out += buf;
        break;
      }
      case 's': {
        Cell x = next_arg();
        out += text_of(m, x, "text");
        break;
      }
      case 'n':
        for (int64_t k = 0; k < std::max<int64_t>(1, num); ++k) out += '\n';
        break;
      case 'c': {
        int64_t code = need_int(m, next_arg());
        for (int64_t k = 0; k < std::max<int64_t>(1, num); ++k) utf8_append(out, static_cast<uint32_t>(code));
        break;
      }
      case 'r': {
        int64_t v = need_int(m, next_arg());
        if (num < 2 || num > 36) m.domain_error("format", make_atom(intern("radix")));
        bool neg = v < 0;
        uint64_t u = neg ? static_cast<uint64_t>(-(v + 1)) + 1 : static_cast<uint64_t>(v);
        std::string s;
        do {
          int digit = static_cast<int>(u % static_cast<uint64_t>(num));
          s.insert(s.begin(), static_cast<char>(digit < 10 ? '0' + digit : 'a' + digit - 10));
          u /= static_cast<uint64_t>(num);
        } while (u);
        if (neg) s.insert(s.begin(), '-');
        out += s;
        break;
      }
      case 'i': next_arg(); break;
      case '~': out += '~'; break;
      case 't':
        fills.emplace_back(out.size(), num >= 0 && cps[i - 1] != 't' ? static_cast<char>(num) : fill);
        break;
      case '|':
      case '+': {
        size_t col = current_column();
        size_t seg_col = col - utf8_length(out.substr(segment_start));
        size_t target = d == '+' ? seg_col + static_cast<size_t>(num < 0 ? 8 : num)
                                 : (num < 0 ? col : static_cast<size_t>(num));
        if (target > col) {
          std::string pad(target - col, ' ');
          if (fills.empty()) {
            if (d == '+') out.insert(segment_start, pad); else out += pad;
          } else {
            auto [pos, ch] = fills.front();
            out.insert(pos, std::string(target - col, ch == 0 ? ' ' : ch));
          }
        }
        fills.clear();
        segment_start = out.size();
        break;
      }
      default:
        m.domain_error("format", make_atom(intern(std::string("unknown directive ~") + static_cast<char>(d))));
    }
  }
  if (next < args.size()) m.domain_error("format", make_atom(intern("too many arguments")));
  return out;
}

bool bi_format1(Machine& m, Cell* a) {
  m.write_out(m.cur_out, format_text(m, a[0], kNil, m.cur_out));
  return true;
}
bool bi_format2(Machine& m, Cell* a) {
  m.write_out(m.cur_out, format_text(m, a[0], a[1], m.cur_out));
  return true;
}
bool bi_format3(Machine& m, Cell* a) {
  Cell s = deref(a[0]);
  if (is_compound(s) && compound_arity(s) == 1) {
    std::string_view kind = atom_name(functor_name(compound_functor(s)));
    if (kind == "atom" || kind == "codes" || kind == "chars" || kind == "string") {
      // Format into a sink, as SWI's format/3 with atom(A), codes(C), chars(C).
      std::string text = format_text(m, a[1], a[2], 1);
      Cell v = kind == "codes" ? codes_of(m, text)
             : kind == "chars" ? chars_of(m, text)
                               : make_atom(intern(text));
      return m.unify(arg_of(s, 1), v);
    }
  }
  int idx = m.stream_of(s, true);
  m.write_out(idx, format_text(m, a[1], a[2], idx));
  return true;
}

// ---------------------------------------------------------------------------------------
// opening and closing

bool open_impl(Machine& m, Cell* a, Cell options) {
  Cell src = deref(a[0]), mode = deref(a[1]), s = deref(a[2]);
  if (is_var(src) || is_var(mode)) m.instantiation_error();
  if (!is_var(s)) m.domain_error("stream", s);  // ISO: uninstantiation_error; closest we have
  if (!is_atom(mode)) m.type_error("atom", mode);
  std::string_view md = atom_name(atom_of(mode));
  if (md != "read" && md != "write" && md != "append") m.domain_error("io_mode", mode);
  if (!is_atom(src)) m.domain_error("source_sink", src);
  std::string path(atom_name(atom_of(src)));
  auto st = std::make_unique<Stream>();
  st->path = path;
  st->mode = std::string(md);
  st->reposition = true;  // files can be repositioned unless reposition(false) is given
  // Options: alias(A), type(text|binary), eof_action(...), reposition(B).
  for (Cell o : need_list(m, options)) {
    o = deref(o);
    if (is_var(o)) m.instantiation_error();
    if (is_compound(o) && compound_arity(o) == 1) {
      std::string_view name = atom_name(functor_name(compound_functor(o)));
      Cell v = deref(arg_of(o, 1));
      if (name == "alias") {
        if (!is_atom(v)) m.domain_error("stream_option", o);
        st->alias = std::string(atom_name(atom_of(v)));
        for (auto& other : m.streams)
          if (other && other->open && other->alias == st->alias)
            m.permission_error("open", "source_sink", o);
        continue;
      }
      if (name == "type") { st->binary = is_atom(v) && atom_name(atom_of(v)) == "binary"; continue; }
      if (name == "eof_action") { st->eof_action_error = is_atom(v) && atom_name(atom_of(v)) == "error"; continue; }
      if (name == "reposition") { st->reposition = is_atom(v) && atom_of(v) == atoms::true_; continue; }
      if (name == "encoding" || name == "bom") continue;
    }
    m.domain_error("stream_option", o);
  }
  if (md == "read") {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
      if (std::ifstream(path).good()) m.permission_error("open", "source_sink", src);
      m.existence_error("source_sink", src);
    }
    std::ostringstream ss;
    ss << in.rdbuf();
    st->text = ss.str();
    st->input = true;
  } else {
    auto out = std::make_unique<std::ofstream>(
        path, md == "append" ? std::ios::app | std::ios::binary : std::ios::trunc | std::ios::binary);
    if (!*out) m.permission_error("open", "source_sink", src);
    st->out = out.get();
    st->owned_out = std::move(out);
  }
  int idx = -1;
  for (size_t i = 3; i < m.streams.size(); ++i)
    if (!m.streams[i]) idx = static_cast<int>(i);
  if (idx < 0) {
    m.streams.push_back(nullptr);
    idx = static_cast<int>(m.streams.size() - 1);
  }
  m.streams[idx] = std::move(st);
  return m.unify(s, m.stream_term(idx));
}

bool bi_open3(Machine& m, Cell* a) { return open_impl(m, a, kNil); }
bool bi_open4(Machine& m, Cell* a) {
  return open_impl(m, a, a[3]);  // open(Source, Mode, Stream, Options)
}

bool close_impl(Machine& m, Cell s) {
  Cell d = deref(s);
  if (is_var(d)) m.instantiation_error();
  int idx;
  {
    // close/1 works on input and output streams alike.
    Cell t = d;
    if (is_atom(t)) {
      std::string_view n = atom_name(atom_of(t));
      idx = n == "user_input" ? 0 : n == "user_output" ? 1 : n == "user_error" ? 2 : -1;
      if (idx < 0) {
        for (size_t i = 0; i < m.streams.size(); ++i)
          if (m.streams[i] && m.streams[i]->open && m.streams[i]->alias == n) idx = static_cast<int>(i);
        if (idx < 0) m.existence_error("stream", t);
      }
    } else {
      bool input = false;
      try {
        idx = m.stream_of(t, true);
      } catch (PrologThrow&) {
        input = true;
        idx = m.stream_of(t, false);
      }
      (void)input;
    }
  }
  if (idx <= 2) return true;  // standard streams stay open
  Stream& st = *m.streams[idx];
  if (st.out) st.out->flush();
  if (m.cur_in == idx) m.cur_in = 0;
  if (m.cur_out == idx) m.cur_out = 1;
  m.streams[idx].reset();
  return true;
}

bool bi_close1(Machine& m, Cell* a) { return close_impl(m, a[0]); }
bool bi_close2(Machine& m, Cell* a) {
  need_list(m, a[1]);
  return close_impl(m, a[0]);
}

bool bi_current_input(Machine& m, Cell* a) {
  Cell s = deref(a[0]);
  if (!is_var(s) && !(is_compound(s) && atom_name(functor_name(compound_functor(s))) == "$stream"))
    m.domain_error("stream", s);
  return m.unify(s, m.cur_in == 0 ? make_atom(intern("user_input")) : m.stream_term(m.cur_in));
}
bool bi_current_output(Machine& m, Cell* a) {
  Cell s = deref(a[0]);
  if (!is_var(s) && !(is_compound(s) && atom_name(functor_name(compound_functor(s))) == "$stream"))
    m.domain_error("stream", s);
  return m.unify(s, m.cur_out == 1 ? make_atom(intern("user_output")) : m.stream_term(m.cur_out));
}
bool bi_set_input(Machine& m, Cell* a) { m.cur_in = m.stream_of(a[0], false); return true; }
bool bi_set_output(Machine& m, Cell* a) { m.cur_out = m.stream_of(a[0], true); return true; }

// ---------------------------------------------------------------------------------------
// reading

bool read_impl(Machine& m, int idx, Cell term, Cell options) {
  Stream& st = input_stream(m, idx);
  if (st.past_eof && st.eof_action_error) m.permission_error("input", "past_end_of_stream", m.stream_term(idx));
  ReaderFlags flags;
  flags.double_quotes = m.prog().flags.double_quotes;
  std::string_view rest = std::string_view(st.text).substr(std::min(st.offset, st.text.size()));
  ast::Arena arena;
  ReadTerm rt;
  Diagnostics diags;
  Reader reader(rest, st.path, m.prog().ops, flags);
  ReadStatus status = reader.next(arena, rt, diags);
  st.offset += reader.offset();
  if (status == ReadStatus::Error) {
    m.syntax_error(diags.all().empty() ? "syntax error" : diags.all()[0].message);
  }
  Cell value;
  std::vector<Cell> vars;
  if (status == ReadStatus::End) {
    value = make_atom(atoms::end_of_file);
    st.past_eof = true;
  } else {
    value = m.from_ast(arena, rt.term, vars);
  }
  // Options: variables(Vs), variable_names(VNs), singletons(Ss).
  for (Cell o : need_list(m, options)) {
    o = deref(o);
    if (is_var(o)) m.instantiation_error();
    if (!is_compound(o) || compound_arity(o) != 1) m.domain_error("read_option", o);
    std::string_view name = atom_name(functor_name(compound_functor(o)));
    std::vector<Cell> items;
    if (name == "variables") {
      m.term_vars(value, items);
    } else if (name == "variable_names" || name == "singletons") {
      for (auto& [vname, index] : rt.var_names) {
        if (name == "singletons" &&
            std::find(rt.singletons.begin(), rt.singletons.end(), vname) == rt.singletons.end())
          continue;
        if (index >= vars.size() || !vars[index]) continue;
        Cell pair[2] = {make_atom(intern(vname)), vars[index]};
        items.push_back(m.make_compound(functors::eq2, pair));
      }
    } else {
      m.domain_error("read_option", o);
    }
    if (!m.unify(arg_of(o, 1), m.make_list(items, kNil))) return false;
  }
  return m.unify(term, value);
}

bool bi_read1(Machine& m, Cell* a) { return read_impl(m, m.cur_in, a[0], kNil); }
bool bi_read2(Machine& m, Cell* a) { return read_impl(m, m.stream_of(a[0], false), a[1], kNil); }
bool bi_read_term2(Machine& m, Cell* a) { return read_impl(m, m.cur_in, a[0], a[1]); }
bool bi_read_term3(Machine& m, Cell* a) { return read_impl(m, m.stream_of(a[0], false), a[1], a[2]); }

// Character input: returns -1 at end of stream.
int64_t next_code(Machine& m, int idx, bool consume) {
  Stream& st = input_stream(m, idx);
  if (st.offset >= st.text.size()) {
    if (st.past_eof && st.eof_action_error)
      m.permission_error("input", "past_end_of_stream", m.stream_term(idx));
    if (consume) st.past_eof = true;
    return -1;
  }
  unsigned char c = static_cast<unsigned char>(st.text[st.offset]);
  size_t n = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : 4;
  std::string_view piece = std::string_view(st.text).substr(st.offset, n);
  auto cps = utf8_decode(piece);
  if (consume) {
    st.offset += piece.size();
    if (c == '\n') {
      st.line++;
      st.col = 0;
    } else {
      st.col++;
    }
  }
  return cps.empty() ? -1 : cps[0];
}

Cell char_cell(int64_t code) {
  if (code < 0) return make_atom(atoms::end_of_file);
  std::string s;
  utf8_append(s, static_cast<uint32_t>(code));
  return make_atom(intern(s));
}

void check_in_char(Machine& m, Cell c) {
  c = deref(c);
  if (is_var(c)) return;
  if (!is_atom(c) || (atom_of(c) != atoms::end_of_file && utf8_length(atom_name(atom_of(c))) != 1))
    m.type_error("in_character", c);
}
void check_in_code(Machine& m, Cell c) {
  c = deref(c);
  if (is_var(c)) return;
  if (!is_int(c)) m.type_error("integer", c);
}

bool bi_get_char1(Machine& m, Cell* a) { check_in_char(m, a[0]); return m.unify(a[0], char_cell(next_code(m, m.cur_in, true))); }
bool bi_get_char2(Machine& m, Cell* a) {
  int s = m.stream_of(a[0], false);
  check_in_char(m, a[1]);
  return m.unify(a[1], char_cell(next_code(m, s, true)));
}
bool bi_peek_char1(Machine& m, Cell* a) { check_in_char(m, a[0]); return m.unify(a[0], char_cell(next_code(m, m.cur_in, false))); }
bool bi_peek_char2(Machine& m, Cell* a) {
  int s = m.stream_of(a[0], false);
  check_in_char(m, a[1]);
  return m.unify(a[1], char_cell(next_code(m, s, false)));
}
bool bi_get_code1(Machine& m, Cell* a) { check_in_code(m, a[0]); return m.unify(a[0], make_small(next_code(m, m.cur_in, true))); }
bool bi_get_code2(Machine& m, Cell* a) {
  int s = m.stream_of(a[0], false);
  check_in_code(m, a[1]);
  return m.unify(a[1], make_small(next_code(m, s, true)));
}
bool bi_peek_code1(Machine& m, Cell* a) { check_in_code(m, a[0]); return m.unify(a[0], make_small(next_code(m, m.cur_in, false))); }
bool bi_peek_code2(Machine& m, Cell* a) {
  int s = m.stream_of(a[0], false);
  check_in_code(m, a[1]);
  return m.unify(a[1], make_small(next_code(m, s, false)));
}
bool bi_at_eos0(Machine& m, Cell*) {
  Stream& st = input_stream(m, m.cur_in);
  return st.offset >= st.text.size();
}
bool bi_at_eos1(Machine& m, Cell* a) {
  Stream& st = input_stream(m, m.stream_of(a[0], false));
  return st.offset >= st.text.size();
}

}  // namespace

void register_io_builtins(std::vector<BuiltinDef>& t) {
  auto det = [&](const char* name, uint32_t arity, DetFn fn, const char* mode, const char* doc) {
    t.push_back({name, arity, fn, nullptr, Control::None, mode, doc});
  };
  det("write", 1, bi_write1, "@term", "Writes a term (operators, no quotes).");
  det("write", 2, bi_write2, "+stream, @term", "Writes a term to a stream.");
  det("print", 1, bi_print1, "@term", "Writes a term as writeq does.");
  det("print", 2, bi_print2, "+stream, @term", "Writes a term as writeq does, to a stream.");
  det("writeq", 1, bi_writeq1, "@term", "Writes a term so that read/1 gives it back.");
  det("writeq", 2, bi_writeq2, "+stream, @term", "writeq/1 to a stream.");
  det("write_canonical", 1, bi_wcanon1, "@term", "Quoted, no operators.");
  det("write_canonical", 2, bi_wcanon2, "+stream, @term", "write_canonical/1 to a stream.");
  det("write_term", 2, bi_write_term2, "@term, +options", "quoted(B), ignore_ops(B), numbervars(B), max_depth(N).");
  det("write_term", 3, bi_write_term3, "+stream, @term, +options", "write_term/2 to a stream.");
  det("nl", 0, bi_nl0, "", "Writes a newline.");
  det("nl", 1, bi_nl1, "+stream", "Writes a newline to a stream.");
  det("put_char", 1, bi_put_char1, "+character", "Writes one character.");
  det("put_char", 2, bi_put_char2, "+stream, +character", "Writes one character to a stream.");
  det("tab", 1, bi_tab1, "+evaluable", "Writes N spaces.");
  det("tab", 2, bi_tab2, "+stream, +evaluable", "Writes N spaces to a stream.");
  det("flush_output", 0, bi_flush0, "", "Flushes the current output.");
  det("flush_output", 1, bi_flush1, "+stream", "Flushes a stream.");
  det("format", 1, bi_format1, "+text", "format/2 with no arguments.");
  det("format", 2, bi_format2, "+text, +args", "~w ~p ~q ~a ~d ~D ~f ~e ~g ~s ~n ~c ~r ~i ~* ~t ~| ~+ ~~.");
  det("format", 3, bi_format3, "+sink, +text, +args", "format/2 to a stream or to atom(A), codes(C), chars(C).");
  det("open", 3, bi_open3, "+source_sink, +mode, -stream", "Opens a file for read, write or append.");
  det("open", 4, bi_open4, "+source_sink, +mode, -stream, +options", "open/3 with alias(A), type(T), eof_action(A).");
  det("close", 1, bi_close1, "+stream", "Closes a stream.");
  det("close", 2, bi_close2, "+stream, +options", "Closes a stream.");
  det("current_input", 1, bi_current_input, "?stream", "The current input stream.");
  det("current_output", 1, bi_current_output, "?stream", "The current output stream.");
  det("set_input", 1, bi_set_input, "+stream", "Sets the current input stream.");
  det("set_output", 1, bi_set_output, "+stream", "Sets the current output stream.");
  det("read", 1, bi_read1, "-term", "Reads a term from the current input (end_of_file at the end).");
  det("read", 2, bi_read2, "+stream, -term", "Reads a term from a stream.");
  det("read_term", 2, bi_read_term2, "-term, +options", "variables(V), variable_names(VN), singletons(S).");
  det("read_term", 3, bi_read_term3, "+stream, -term, +options", "read_term/2 from a stream.");
  det("get_char", 1, bi_get_char1, "?char", "Next character (end_of_file at the end).");
  det("get_char", 2, bi_get_char2, "+stream, ?char", "Next character of a stream.");
  det("peek_char", 1, bi_peek_char1, "?char", "Next character, not consumed.");
  det("peek_char", 2, bi_peek_char2, "+stream, ?char", "Next character of a stream, not consumed.");
  det("get_code", 1, bi_get_code1, "?code", "Next character code (-1 at the end).");
  det("get_code", 2, bi_get_code2, "+stream, ?code", "Next character code of a stream.");
  det("peek_code", 1, bi_peek_code1, "?code", "Next character code, not consumed.");
  det("peek_code", 2, bi_peek_code2, "+stream, ?code", "Next code of a stream, not consumed.");
  det("at_end_of_stream", 0, bi_at_eos0, "", "The current input is exhausted.");
  det("at_end_of_stream", 1, bi_at_eos1, "+stream", "The stream is exhausted.");
}

}  // namespace onlooker::logic::engine
