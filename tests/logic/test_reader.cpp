// The reader: ISO syntax details, operators, diagnostics and recovery, limits, the ISO
// conformance-suite files and the corpus of malformed inputs in tests/data/bad_syntax/.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "onlooker/logic/reader.hpp"
#include "onlooker/logic/writer.hpp"

using namespace onlooker::logic;

namespace {

std::string slurp(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The canonical text (write_canonical) of the single term in `text`, or "ERROR: msg".
std::string canon(std::string_view text, const OperatorTable& ops = OperatorTable(),
                  ReaderFlags flags = {}) {
  ast::Arena a;
  Diagnostics d;
  auto t = read_one(text, a, ops, d, flags);
  if (!t) return "ERROR: " + (d.all().empty() ? std::string("?") : d.all()[0].message);
  WriteOptions w;
  w.quoted = true;
  w.ignore_ops = true;
  return term_to_string(a, t->term, ops, w);
}

std::string first_error(std::string_view text, const std::string& file = "t.pl") {
  ast::Arena a;
  Diagnostics d;
  OperatorTable ops;
  read_all(text, file, a, ops, d);
  if (d.all().empty()) return "";
  const Diagnostic& e = d.all()[0];
  return std::to_string(e.loc.line) + ":" + std::to_string(e.loc.col) + ": " + e.message;
}

}  // namespace

TEST_CASE("reader: negative numeric literals and prefix minus") {
  CHECK(canon("-1") == "-1");
  CHECK(canon("- 1") == "-(1)");
  CHECK(canon("-(1)") == "-(1)");
  CHECK(canon("- (1)") == "-(1)");
  CHECK(canon("a- -1") == "-(a,-1)");
  CHECK(canon("a - 1") == "-(a,1)");
  CHECK(canon("a-1") == "-(a,1)");
  CHECK(canon("-(-1)") == "-(-1)");
  CHECK(canon("- - a") == "-(-(a))");
  CHECK(canon("-1.5e3") == "-1500.0");
  CHECK(canon("-9223372036854775808") == "-9223372036854775808");
  CHECK(canon("9223372036854775807") == "9223372036854775807");
  CHECK(canon("9223372036854775808") == "ERROR: integer too large");
  CHECK(canon("123456789012345678901234567890") == "ERROR: integer too large");
  CHECK(canon("-9223372036854775809") == "ERROR: integer too large");
  CHECK(canon("(-1)^2") == "^(-1,2)");
  CHECK(canon("- 1^2") == "-(^(1,2))");
  CHECK(canon("-a^2") == "-(^(a,2))");
}

TEST_CASE("reader: numbers") {
  CHECK(canon("0x1F") == "31");
  CHECK(canon("0o17") == "15");
  CHECK(canon("0b101") == "5");
  CHECK(canon("0'a") == "97");
  CHECK(canon("0'''") == "39");
  CHECK(canon("0''") == "39");
  CHECK(canon("0'\\n") == "10");
  CHECK(canon("0'\\\\") == "92");
  CHECK(canon("0' ") == "32");
  CHECK(canon("0'\\x41\\") == "65");
  CHECK(canon("0'é") == "233");
  CHECK(canon("1.0e10") == "10000000000.0");
  CHECK(canon("1e10") == "10000000000.0");  // accepted as a float, as SWI-Prolog does
  CHECK(canon("1.5E-3") == "0.0015");
  CHECK(canon("1.0e+2") == "100.0");
  CHECK(canon("0.1") == "0.1");
  CHECK(canon("1.e5") == "ERROR: operator expected");
  CHECK(canon("1.0e400") == "ERROR: float too large");
  CHECK(canon("0xFFFFFFFFFFFFFFFFF") == "ERROR: integer too large");
  CHECK(canon("1.0Inf") == "1.0Inf");
  CHECK(canon("-1.0Inf") == "-1.0Inf");
  CHECK(canon("1.5NaN") == "1.5NaN");
  CHECK(canon("1Inf") == "ERROR: operator expected");
  CHECK(canon("007") == "7");
}

TEST_CASE("reader: quoted atoms and escapes") {
  CHECK(canon("'hello world'") == "'hello world'");
  CHECK(canon("'\\n'") == "'\\n'");
  CHECK(canon("'\\x41\\'") == "'A'");
  CHECK(canon("'\\101\\'") == "'A'");
  CHECK(canon("'\\\\'") == "\\");
  CHECK(canon("'\\''") == "'\\''");
  CHECK(canon("''''") == "'\\''");
  CHECK(canon("'don''t'") == "'don\\'t'");
  CHECK(canon("'a\\\nb'") == "ab");  // continuation
  CHECK(canon("'\\a\\b\\f\\t\\v\\r\\0\\'") == "'\\a\\b\\f\\t\\v\\r\\0\\'");
  CHECK(canon("'\\e'") == "'\\x1B\\'");
  CHECK(canon("'\\z'") == "ERROR: undefined escape sequence `\\z`");
  CHECK(canon("'\\x41'") == "ERROR: missing closing `\\` in numeric escape");
  CHECK(canon("'\\x110000\\'") == "ERROR: character code in escape is too large");
  CHECK(canon("'abc") == "ERROR: unexpected end of file in quoted atom");
  CHECK(canon("[]") == "[]");
  CHECK(canon("'[]'") == "[]");
  CHECK(canon("[ ]") == "[]");
  CHECK(canon("{}") == "{}");
  CHECK(canon("'{}'(x)") == "{}(x)");
  CHECK(canon("'hello'(world)") == "hello(world)");
}

TEST_CASE("reader: strings follow the double_quotes flag; back quotes give codes") {
  CHECK(canon("\"ab\"") == "[97,98]");
  CHECK(canon("\"\"") == "[]");
  ReaderFlags chars;
  chars.double_quotes = DoubleQuotes::Chars;
  CHECK(canon("\"ab\"", OperatorTable(), chars) == "[a,b]");
  ReaderFlags atom;
  atom.double_quotes = DoubleQuotes::Atom;
  CHECK(canon("\"a b\"", OperatorTable(), atom) == "'a b'");
  CHECK(canon("`ab`") == "[97,98]");
  CHECK(canon("\"a\"\"b\"") == "[97,34,98]");
  CHECK(canon("\"é\"") == "[233]");
  CHECK(canon("\"abc") == "ERROR: unexpected end of file in string");
}

TEST_CASE("reader: operators, brackets and functional notation") {
  CHECK(canon("a:-b,c;d->e") == ":-(a,;(','(b,c),->(d,e)))");
  CHECK(canon("a=b") == "=(a,b)");
  CHECK(canon("a = b = c") == "ERROR: operator priority clash");
  CHECK(canon("2**3**4") == "ERROR: operator priority clash");
  CHECK(canon("2^3^4") == "^(2,^(3,4))");
  CHECK(canon("1+2+3") == "+(+(1,2),3)");
  CHECK(canon("1+2*3") == "+(1,*(2,3))");
  CHECK(canon("(1+2)*3") == "*(+(1,2),3)");
  CHECK(canon("a:b:c") == ":(a,:(b,c))");
  CHECK(canon("\\+ (a,b)") == "\\+(','(a,b))");
  CHECK(canon("\\+(a,b)") == "\\+(a,b)");
  CHECK(canon("- (1+2)") == "-(+(1,2))");
  CHECK(canon("f(a;b)") == "f(;(a,b))");
  CHECK(canon("f((a,b))") == "f(','(a,b))");
  CHECK(canon("f(a:-b)") == "f(:-(a,b))");  // SWI-style leniency in arguments
  CHECK(canon("[a:-b]") == "[:-(a,b)]");
  CHECK(canon("X is 1 rem 2") == "is(X,rem(1,2))");
  CHECK(canon("X=..Y") == "=..(X,Y)");
  CHECK(canon(":- dynamic foo/1") == ":-(dynamic(/(foo,1)))");
  CHECK(canon("a-->b,{c}") == "-->(a,','(b,{}(c)))");
  CHECK(canon("(a|b)") == ";(a,b)");
  CHECK(canon("a=(\\+b)") == "=(a,\\+(b))");
  CHECK(canon("a= \\+b") == "ERROR: operator priority clash");
  CHECK(canon("X = a.b") == "ERROR: operator expected");
  CHECK(canon("f (a)") == "ERROR: operator expected");
}

TEST_CASE("reader: operators as atoms") {
  CHECK(canon("f(+, -)") == "f(+,-)");
  CHECK(canon("[-]") == "[-]");
  CHECK(canon("- (-)") == "-(-)");
  CHECK(canon("- - -") == "-(-(-))");
  CHECK(canon("- = x") == "=(-,x)");
  CHECK(canon("(*) = (*)") == "=(*,*)");
  CHECK(canon("f(:-)") == "f(:-)");
  CHECK(canon("[:-|a]") == "[:-|a]");
  CHECK(canon("f(;, '|', !)") == "f(;,'|',!)");
  CHECK(canon("dynamic - a") == "dynamic(-(a))");
  CHECK(canon("- dynamic") == "-(dynamic)");
  CHECK(canon("(dynamic)") == "dynamic");
  CHECK(canon("f(',')") == "f(',')");
}

TEST_CASE("reader: lists and curly terms") {
  CHECK(canon("[a,b|T]") == "[a,b|T]");
  CHECK(canon("[a|[]]") == "[a]");
  CHECK(canon("'.'(a,[])") == "[a]");
  CHECK(canon("{a,b}") == "{}(','(a,b))");
  CHECK(canon("[a|b|c]") == "ERROR: expected `]` after the tail of a list");
  CHECK(canon("[a,]") == "ERROR: unexpected `]`");
  CHECK(canon("[a") == "ERROR: unexpected end of clause");
  CHECK(canon("f(a,)") == "ERROR: unexpected `)`");
}

TEST_CASE("reader: comments and layout") {
  CHECK(canon("/* c */ f( /* d */ a % e\n , b)") == "f(a,b)");
  CHECK(canon("a /* unterminated") == "ERROR: unexpected end of file in block comment");
  ast::Arena a;
  Diagnostics d;
  OperatorTable ops;
  auto ts = read_all("a. % one\nb.%two\nc./*x*/\nd.", "t.pl", a, ops, d);
  CHECK(ts.size() == 4);
  CHECK(d.empty());
  CHECK(canon("X = './*'") == "=(X,'./*')");
}

TEST_CASE("reader: end of clause needs layout, % or end of file after the dot") {
  ast::Arena a;
  Diagnostics d;
  OperatorTable ops;
  auto ts = read_all("x('.').\ny(a).z(b).", "t.pl", a, ops, d);
  CHECK(d.error_count() == 1);
  REQUIRE(ts.size() == 1);
  CHECK(first_error("p :- q.r.") == "1:7: operator expected");
  CHECK(first_error("p.") == "");
  CHECK(first_error("p") == "1:2: unexpected end of file (missing `.` at the end of the clause?)");
}

TEST_CASE("reader: variables, singletons and positions") {
  ast::Arena a;
  Diagnostics d;
  OperatorTable ops;
  Reader r("p(X, Y, _Z, _, X) :-\n  q(Y, W).\nr(X).", "t.pl", ops);
  ReadTerm t;
  REQUIRE(r.next(a, t, d) == ReadStatus::Term);
  REQUIRE(t.var_names.size() == 4);
  CHECK(t.var_names[0].first == "X");
  CHECK(t.var_names[1].first == "Y");
  CHECK(t.var_names[2].first == "_Z");
  CHECK(t.var_names[3].first == "W");
  CHECK(t.singletons == std::vector<std::string>{"W"});
  CHECK(t.start.line == 1);
  CHECK(t.start.col == 1);
  // The neck is the principal functor; its node carries the operator's position.
  CHECK(a.node(t.term).pos.line == 1);
  CHECK(a.node(t.term).pos.col == 19);
  ast::NodeId body = a.arg(t.term, 1);
  CHECK(a.node(body).pos.line == 2);
  CHECK(a.node(body).pos.col == 3);
  ast::NodeId x1 = a.arg(a.arg(t.term, 0), 0), x2 = a.arg(a.arg(t.term, 0), 4);
  CHECK(a.node(x1).var == a.node(x2).var);
  ast::NodeId anon = a.arg(a.arg(t.term, 0), 3);
  CHECK(a.node(anon).var != a.node(x1).var);
  ReadTerm t2;
  REQUIRE(r.next(a, t2, d) == ReadStatus::Term);
  CHECK(t2.start.line == 3);
  // Variables are scoped per clause.
  CHECK(a.node(a.arg(t2.term, 0)).var != a.node(x1).var);
  CHECK(t2.singletons == std::vector<std::string>{"X"});
  CHECK(r.next(a, t2, d) == ReadStatus::End);
  CHECK(d.empty());
}

TEST_CASE("reader: op/3 changes take effect at the next clause") {
  OperatorTable ops;
  ast::Arena a;
  Diagnostics d;
  Reader r("x. a likes b. c likes d.", "t.pl", ops);
  ReadTerm t;
  REQUIRE(r.next(a, t, d) == ReadStatus::Term);
  CHECK(r.next(a, t, d) == ReadStatus::Error);  // `likes` is not yet an operator
  ops.add(intern("likes"), 700, OpType::xfx);
  REQUIRE(r.next(a, t, d) == ReadStatus::Term);
  CHECK(a.is_compound(t.term, "likes", 2));
  ops.add(intern("likes"), 0, OpType::xfx);
  CHECK(!ops.infix(intern("likes")));
  ops.add(intern("done"), 100, OpType::xf);
  CHECK(canon("a done", ops) == "done(a)");
  ops.add(intern("~~"), 100, OpType::fx);
  CHECK(canon("~~ a", ops) == "~~(a)");
  CHECK(canon("~~ ~~ a", ops) == "ERROR: operator priority clash");
}

TEST_CASE("reader: CProgol `?` endings") {
  ast::Arena a;
  Diagnostics d;
  OperatorTable ops;
  Reader r(":- modeh(1,on(+d,+d))?\n:- set(i, 2)?\np(a).\nq(?).", "t.pl", ops);
  ReadTerm t;
  REQUIRE(r.next(a, t, d) == ReadStatus::Term);
  CHECK(t.ended_with_question);
  CHECK(a.is_compound(t.term, ":-", 1));
  REQUIRE(r.next(a, t, d) == ReadStatus::Term);
  CHECK(t.ended_with_question);
  REQUIRE(r.next(a, t, d) == ReadStatus::Term);
  CHECK(!t.ended_with_question);
  REQUIRE(r.next(a, t, d) == ReadStatus::Term);
  CHECK(a.is_compound(t.term, "q", 1));
  CHECK(d.empty());
  ReaderFlags iso;
  iso.progol_queries = false;
  Diagnostics d2;
  auto ts = read_all("p(a)?\n", "t.pl", a, ops, d2, iso);
  CHECK(ts.empty());
  CHECK(d2.error_count() == 1);
}

TEST_CASE("reader: errors carry file, line, column and the source line; reading recovers") {
  ast::Arena a;
  Diagnostics d;
  OperatorTable ops;
  std::string text = "good(1).\nbad(1 2).\ngood(2).\nworse(]).\nx('a.b'). y(\"c.d\"). /* ok. */ z.\n";
  auto ts = read_all(text, "f.pl", a, ops, d);
  CHECK(ts.size() == 5);
  REQUIRE(d.all().size() == 2);
  const Diagnostic& e = d.all()[0];
  CHECK(e.loc.file == "f.pl");
  CHECK(e.loc.line == 2);
  CHECK(e.loc.col == 7);
  CHECK(e.message == "expected `,` or `)` after argument");
  CHECK(e.source_line == "bad(1 2).");
  CHECK(format_diagnostic(e) ==
        "f.pl:2:7: error: expected `,` or `)` after argument\n  bad(1 2).\n        ^\n");
  CHECK(d.all()[1].loc.line == 4);
  CHECK(d.all()[1].message == "unexpected `]`");
}

TEST_CASE("reader: deep nesting is an error, not a crash; long lists and conjunctions iterate") {
  std::string deep(50000, '(');
  deep += "a";
  deep += std::string(50000, ')');
  CHECK(canon(deep) == "ERROR: term too deeply nested");
  std::string deep_f;
  for (int i = 0; i < 30000; ++i) deep_f += "f(";
  deep_f += "a";
  deep_f += std::string(30000, ')');
  CHECK(canon(deep_f) == "ERROR: term too deeply nested");
  std::string deep_l(30000, '[');
  deep_l += std::string(30000, ']');
  CHECK(canon(deep_l).rfind("ERROR: term too deeply nested", 0) == 0);
  std::string prefix;
  for (int i = 0; i < 30000; ++i) prefix += "- ";
  prefix += "a";
  CHECK(canon(prefix) == "ERROR: term too deeply nested");
  // Within the limit: fine.
  std::string ok;
  for (int i = 0; i < 1000; ++i) ok += "f(";
  ok += "a";
  ok += std::string(1000, ')');
  CHECK(canon(ok).size() == 1000 * 3 + 1);

  std::string list = "[";
  for (int i = 0; i < 200000; ++i) list += (i ? ",x" : "x");
  list += "]";
  ast::Arena a;
  Diagnostics d;
  OperatorTable ops;
  auto t = read_one(list, a, ops, d);
  REQUIRE(t);
  size_t n = 0;
  for (ast::NodeId c = t->term; a.is_compound(c, ".", 2); c = a.arg(c, 1)) ++n;
  CHECK(n == 200000);

  std::string conj = "p :- ";
  for (int i = 0; i < 100000; ++i) conj += (i ? ", q" : "q");
  t = read_one(conj, a, ops, d);
  REQUIRE(t);
  size_t goals = 1;
  for (ast::NodeId c = a.arg(t->term, 1); a.is_compound(c, ",", 2); c = a.arg(c, 1)) ++goals;
  CHECK(goals == 100000);
}

TEST_CASE("reader: read_one takes a term with or without the final dot") {
  OperatorTable ops;
  ast::Arena a;
  Diagnostics d;
  CHECK(canon("member(X, [1,2])") == "member(X,[1,2])");
  CHECK(canon("member(X, [1,2]).") == "member(X,[1,2])");
  CHECK(canon("X = '.'") == "=(X,'.')");
  CHECK(canon("X =.. Y") == "=..(X,Y)");
  CHECK(canon("a. b") == "ERROR: text after the end of the term");
  CHECK(canon("") == "ERROR: empty term");
  CHECK(canon("  % nothing\n") == "ERROR: empty term");
  auto t = read_one("foo(X, Y, X)", a, ops, d);
  REQUIRE(t);
  CHECK(t->var_names.size() == 2);
  CHECK(t->singletons == std::vector<std::string>{"Y"});
}

TEST_CASE("reader: every file of the ISO conformance suite reads without a syntax error") {
  std::filesystem::path dir = std::filesystem::path(ONLOOKER_CONFORMANCE_DIR);
  REQUIRE(std::filesystem::is_directory(dir));
  OperatorTable ops;
  ops.add(intern("<--"), 700, OpType::xfx);  // the suite's driver declares this
  size_t files = 0, terms = 0;
  std::vector<std::filesystem::path> paths;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename() != "README") paths.push_back(e.path());
  std::sort(paths.begin(), paths.end());
  for (const auto& p : paths) {
    ast::Arena a;
    Diagnostics d;
    auto ts = read_all(slurp(p), p.string(), a, ops, d);
    INFO(p.string());
    if (!d.empty()) INFO(format_diagnostic(d.all()[0]));
    CHECK(d.empty());
    ++files;
    terms += ts.size();
  }
  CHECK(files >= 60);
  CHECK(terms > 400);
}

TEST_CASE("reader: the bad-syntax corpus gives the expected first diagnostic") {
  std::filesystem::path dir = std::filesystem::path(ONLOOKER_SOURCE_DIR) / "tests" / "data" / "bad_syntax";
  REQUIRE(std::filesystem::is_directory(dir));
  std::vector<std::filesystem::path> paths;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".pl") paths.push_back(e.path());
  std::sort(paths.begin(), paths.end());
  CHECK(paths.size() >= 25);
  OperatorTable ops;
  for (const auto& p : paths) {
    std::filesystem::path exp = p;
    exp.replace_extension(".expected");
    REQUIRE_MESSAGE(std::filesystem::exists(exp), exp.string());
    std::string expected = slurp(exp);
    while (!expected.empty() && (expected.back() == '\n' || expected.back() == '\r')) expected.pop_back();
    ast::Arena a;
    Diagnostics d;
    std::string name = p.filename().string();
    std::string text = slurp(p);
    Reader r(text, name, ops);
    ReadTerm t;
    size_t steps = 0;
    ReadStatus s;
    // Reading terminates: each call consumes input, so a file of N bytes ends in <= N+1 calls.
    while ((s = r.next(a, t, d)) != ReadStatus::End && steps < 100000) ++steps;
    CHECK_MESSAGE(s == ReadStatus::End, name);
    REQUIRE_MESSAGE(!d.empty(), name);
    std::string first = format_diagnostic(d.all()[0]);
    first = first.substr(0, first.find('\n'));
    CHECK_MESSAGE(first == expected, name);
    CHECK(d.all()[0].loc.line > 0);
    CHECK(d.all()[0].loc.col > 0);
  }
}
