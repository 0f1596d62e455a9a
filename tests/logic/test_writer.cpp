// The writer: writeq/print/write/write_canonical output (compared with SWI-Prolog 9's in
// ISO-relevant cases), quoting, floats, and the property read(writeq(T)) == T over a
// large set of random terms.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "onlooker/logic/reader.hpp"
#include "onlooker/logic/writer.hpp"

using namespace onlooker::logic;

namespace {

// Reads `text` and writes it back with `opts` (writeq by default).
std::string rewrite(std::string_view text, WriteOptions opts = {true, false, false, 0}) {
  OperatorTable ops;
  ast::Arena a;
  Diagnostics d;
  auto t = read_one(text, a, ops, d);
  if (!t) return "ERROR: " + d.all().at(0).message;
  return term_to_string(a, t->term, ops, opts);
}

std::string canonical(const ast::Arena& a, ast::NodeId id, const OperatorTable& ops) {
  WriteOptions w;
  w.quoted = true;
  w.ignore_ops = true;
  return term_to_string(a, id, ops, w);
}

}  // namespace

TEST_CASE("writer: writeq matches SWI-Prolog on operator terms") {
  // Pairs taken from `swipl -g "writeq(T)"` where the two systems agree by design.
  const char* cases[][2] = {
      {"- 1", "- 1"},           {"-(1)", "- 1"},          {"-(-1)", "- -1"},
      {"a- -1", "a- -1"},       {"1 - -1", "1- -1"},      {"a=(\\+b)", "a=(\\+b)"},
      {"-(-(a))", "- -a"},      {"-(2.0)", "- 2.0"},      {"f(:-, -)", "f(:-,-)"},
      {"[:-|a]", "[:-|a]"},     {"f((a:-b))", "f((a:-b))"}, {"\\+ (a,b)", "\\+ (a,b)"},
      {"- (1+2)", "- (1+2)"},   {"1 = :-", "1=(:-)"},     {"1 - (-(1))", "1- - 1"},
      {"2-(-(a))", "2- -a"},    {"f(a;b)", "f((a;b))"},   {"'{}'(x)", "{x}"},
      {"-(-(1))", "- - 1"},     {"- (1)^2", "- 1^2"},     {"(-1)^2", "-1^2"},
      {"-(a)^2", "(-a)^2"},     {"1 rem 2", "1 rem 2"},   {"a:b:c", "a:b:c"},
      {"(a:-b,c;d->e)", "a:-b,c;d->e"}, {"'hello'(world)", "hello(world)"},
      {"\\+ (\\+a)", "\\+ \\+a"}, {"f(;)", "f(;)"},       {"(2**3)**4", "(2**3)**4"},
      {"2^3^4", "2^3^4"},       {"(2^3)^4", "(2^3)^4"},   {"f(- 1)", "f(- 1)"},
      {"(:- a)", ":-a"},        {"f((:- a))", "f((:-a))"}, {"dynamic(a)", "dynamic a"},
      {"(a:-dynamic)", "a:-(dynamic)"}, {"- dynamic", "- (dynamic)"},
      {"dynamic - a", "dynamic-a"}, {"-(-)", "- (-)"},    {"\\+(-)", "\\+ (-)"},
      {"a-(-)", "a-(-)"},       {"(-)-(-)", "(-)-(-)"},   {"- - -", "- - (-)"},
      {"- (a,b)", "- (a,b)"},   {"1-(-(-(1)))", "1- - - 1"}, {"-[1]", "-[1]"},
      {"-(3)-2", "- 3-2"},      {"(a=b)=c", "(a=b)=c"},   {"1 =.. 2", "1=..2"},
      {"[a:-b]", "[(a:-b)]"},   {"{a:-b}", "{a:-b}"},     {"* = *", "(*)=(*)"},
      {"1*(-1)", "1* -1"},      {"1*(- 1)", "1* - 1"},    {"2*(-a)", "2* -a"},
      {"-(1)+2", "- 1+2"},      {"a*(b+c)", "a*(b+c)"},   {"(a*b)+c", "a*b+c"},
      {"X is 1+2", "X is 1+2"}, {"[a,b|c]", "[a,b|c]"},   {"[a|[]]", "[a]"},
      {"(a,b)", "a,b"},         {"f((a,b))", "f((a,b))"}, {"(a->b;c)", "a->b;c"},
      {"\\+ \\+ a", "\\+ \\+a"}, {"- (-(1))", "- - 1"},   {"f(a, (b:-c))", "f(a,(b:-c))"},
      {"a- (-1)", "a- -1"},     {"'\\\\'", "\\"},          {"- a", "-a"},
  };
  for (const auto& c : cases) {
    INFO(c[0]);
    CHECK(rewrite(c[0]) == c[1]);
  }
}

TEST_CASE("writer: quoting") {
  CHECK(quote_atom_if_needed("a") == "a");
  CHECK(quote_atom_if_needed("aB_1") == "aB_1");
  CHECK(quote_atom_if_needed("Hello") == "'Hello'");
  CHECK(quote_atom_if_needed("_x") == "'_x'");
  CHECK(quote_atom_if_needed("hello world") == "'hello world'");
  CHECK(quote_atom_if_needed("") == "''");
  CHECK(quote_atom_if_needed("[]") == "[]");
  CHECK(quote_atom_if_needed("{}") == "{}");
  CHECK(quote_atom_if_needed("!") == "!");
  CHECK(quote_atom_if_needed(";") == ";");
  CHECK(quote_atom_if_needed(",") == "','");
  CHECK(quote_atom_if_needed("|") == "'|'");
  CHECK(quote_atom_if_needed("+") == "+");
  CHECK(quote_atom_if_needed("=..") == "=..");
  CHECK(quote_atom_if_needed(".") == "'.'");
  CHECK(quote_atom_if_needed("/*") == "'/*'");
  CHECK(quote_atom_if_needed("-/*-") == "'-/*-'");
  CHECK(quote_atom_if_needed("\n") == "'\\n'");
  CHECK(quote_atom_if_needed("don't") == "'don\\'t'");
  CHECK(quote_atom_if_needed("a\\b") == "'a\\\\b'");
  CHECK(quote_atom_if_needed(std::string("\x7f", 1)) == "'\\x7F\\'");
  CHECK(quote_atom_if_needed(std::string("\0", 1)) == "'\\0\\'");
  CHECK(quote_atom_if_needed("été") == "'été'");
  CHECK(quote_atom_if_needed("café") == "café");
  CHECK(rewrite("f('A', b, 'b c', [])") == "f('A',b,'b c',[])");
  WriteOptions plain;
  CHECK(rewrite("f('A', 'b c', '\\n')", plain) == "f(A,b c,\n)");
}

TEST_CASE("writer: floats") {
  CHECK(format_float(1.0) == "1.0");
  CHECK(format_float(-0.0) == "-0.0");
  CHECK(format_float(0.1) == "0.1");
  CHECK(format_float(1e10) == "10000000000.0");
  CHECK(format_float(1e15) == "1.0e15");
  CHECK(format_float(1.5e-10) == "1.5e-10");
  CHECK(format_float(0.0001) == "0.0001");
  CHECK(format_float(0.00001) == "1.0e-5");
  CHECK(format_float(123456789012345.0) == "123456789012345.0");
  CHECK(format_float(3.141592653589793) == "3.141592653589793");
  CHECK(format_float(5e-324) == "5.0e-324");
  CHECK(format_float(1.7976931348623157e308) == "1.7976931348623157e308");
  // Every output reads back to the same double.
  std::mt19937_64 rng(42);
  OperatorTable ops;
  for (int i = 0; i < 20000; ++i) {
    uint64_t bits = rng();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (!std::isfinite(v)) continue;
    std::string s = format_float(v);
    CHECK((s.find('.') != std::string::npos));
    ast::Arena a;
    Diagnostics d;
    auto t = read_one(s, a, ops, d);
    REQUIRE_MESSAGE(t, s);
    const ast::Node& n = a.node(t->term);
    REQUIRE(n.kind == ast::Kind::Float);
    CHECK_MESSAGE(std::memcmp(&n.real, &v, sizeof v) == 0, s);
  }
}

TEST_CASE("writer: canonical, numbervars, depth limit and variables") {
  WriteOptions canon{true, true, false, 0};
  CHECK(rewrite("a:-b,c", canon) == ":-(a,','(b,c))");
  CHECK(rewrite("[1,2|X]", canon) == "[1,2|X]");
  CHECK(rewrite("{a}", canon) == "{}(a)");
  CHECK(rewrite("- 1", canon) == "-(1)");
  CHECK(rewrite("-(-1)", canon) == "-(-1)");
  CHECK(rewrite("f(-)", canon) == "f(-)");
  CHECK(rewrite("'$VAR'(1)", canon) == "'$VAR'(1)");
  WriteOptions nv{true, false, true, 0};
  CHECK(rewrite("f('$VAR'(0), '$VAR'(25), '$VAR'(26), '$VAR'(53))", nv) == "f(A,Z,A1,B2)");
  CHECK(rewrite("'$VAR'(x)", nv) == "'$VAR'(x)");
  WriteOptions depth{true, false, false, 3};
  // As SWI-Prolog's max_depth(3).
  CHECK(rewrite("f(g(h(i(j))))", depth) == "f(g(h(...)))");
  CHECK(rewrite("[1,2,3,4,5,6]", depth) == "[1,2|...]");
  CHECK(rewrite("f([1,2,3,4,5,6])", depth) == "f([1|...])");
  CHECK(rewrite("[a,[b,[c,[d]]]]", depth) == "[a,[...|...]]");
  ast::Arena a;
  ast::NodeId v = a.new_var("_");
  ast::NodeId w = a.new_var("Abc");
  ast::NodeId f = a.compound("f", {v, w, v});
  OperatorTable ops;
  CHECK(term_to_string(a, f, ops) == "f(_G0,Abc,_G0)");
  WriteOptions under;
  under.anonymous_as_underscore = true;
  CHECK(term_to_string(a, f, ops, under) == "f(_,Abc,_)");
}

TEST_CASE("writer: a `|` infix term is written canonically (the reader turns infix | into ;)") {
  ast::Arena a;
  OperatorTable ops;
  ast::NodeId t = a.compound("|", {a.atom("a"), a.atom("b")});
  CHECK(term_to_string(a, t, ops, {true, false, false, 0}) == "'|'(a,b)");
}

TEST_CASE("writer: deep terms print without recursion") {
  ast::Arena a;
  ast::NodeId t = a.atom("z");
  for (int i = 0; i < 300000; ++i) {
    ast::NodeId args[1] = {t};
    t = a.compound(intern("s"), args);
  }
  OperatorTable ops;
  std::string s = term_to_string(a, t, ops);
  CHECK(s.size() == 300000 * 3 + 1);
  ast::NodeId c = a.atom("end");
  for (int i = 0; i < 300000; ++i) c = a.compound(",", {a.atom("g"), c});
  std::string cs = term_to_string(a, c, ops);
  CHECK(cs.size() == 300000 * 2 + 3);
}

namespace {

// Random terms over atoms chosen to stress quoting, operators and spacing.
class TermGen {
 public:
  explicit TermGen(uint64_t seed) : rng_(seed) {}

  ast::NodeId gen(ast::Arena& a, int depth) {
    int k = pick(depth <= 0 ? 5 : 10);
    switch (k) {
      case 0: return a.atom(intern(kAtoms[pick(sizeof kAtoms / sizeof *kAtoms)]));
      case 1: {
        static const int64_t special[] = {0, 1, -1, 7, -7, 100, INT64_MAX, INT64_MIN, 39, 48};
        return a.integer(pick(3) ? special[pick(10)] : static_cast<int64_t>(rng_()));
      }
      case 2: {
        static const double special[] = {0.0, -0.0, 1.0, -1.0, 0.5, 1e10, 1e-10, -2.5e300, 1e15, 3.25};
        if (pick(3)) return a.real(special[pick(10)]);
        uint64_t bits = rng_();
        double v;
        std::memcpy(&v, &bits, sizeof v);
        return a.real(std::isfinite(v) ? v : 2.0);
      }
      case 3: {
        if (vars_.empty() || pick(3) == 0) {
          ast::NodeId v = a.new_var("V" + std::to_string(vars_.size()));
          vars_.push_back(a.node(v).var);
          return v;
        }
        return a.var(vars_[pick(static_cast<int>(vars_.size()))]);
      }
      case 4: return a.atom(intern(kAtoms[pick(sizeof kAtoms / sizeof *kAtoms)]));
      case 5: case 6: {  // operator terms
        const char* op = kOps[pick(sizeof kOps / sizeof *kOps)];
        if (pick(3) == 0) return a.compound(op, {gen(a, depth - 1)});
        return a.compound(op, {gen(a, depth - 1), gen(a, depth - 1)});
      }
      case 7: {  // lists, sometimes partial
        std::vector<ast::NodeId> items;
        int n = pick(4);
        for (int i = 0; i < n; ++i) items.push_back(gen(a, depth - 1));
        if (items.empty()) return a.atom(atoms::nil);
        return pick(3) == 0 ? a.list(items, gen(a, depth - 1)) : a.list(items);
      }
      case 8: return a.compound("{}", {gen(a, depth - 1)});
      default: {
        const char* f = kAtoms[pick(sizeof kAtoms / sizeof *kAtoms)];
        std::vector<ast::NodeId> args;
        int n = 1 + pick(3);
        for (int i = 0; i < n; ++i) args.push_back(gen(a, depth - 1));
        return a.compound(intern(f), args);
      }
    }
  }
  void new_term() { vars_.clear(); }

 private:
  int pick(int n) { return static_cast<int>(rng_() % static_cast<uint64_t>(n)); }
  static constexpr const char* kAtoms[] = {
      "a", "foo", "Bar", "[]", "{}", "!", ";", ",", "|", "-", "+", "*", "\\+", ":-", "-->",
      "dynamic", "is", "rem", "mod", "xor", "=", "=..", ".", "/*", "'", "\\", "a b", "",
      "\n", "é", "hello_World1", "^", "**", "?-", "->", "$VAR", "{x}", "0", "_", "[a]", "e10"};
  static constexpr const char* kOps[] = {
      ":-", "-->", "?-", ";", "|", "->", ",", "\\+", "=", "is", "<", "=..", ":", "+", "-",
      "*", "/", "//", "rem", "mod", "**", "^", "\\", "dynamic", "xor", ">>", "@<", "*->",
      "=:=", "\\=="};
  std::mt19937_64 rng_;
  std::vector<uint32_t> vars_;
};

}  // namespace

TEST_CASE("writer: read(writeq(T)) == T for 20000 random terms (fixed seed)") {
  OperatorTable ops;
  TermGen gen(20261214);
  WriteOptions q;
  q.quoted = true;
  WriteOptions canon_opts;
  canon_opts.quoted = true;
  canon_opts.ignore_ops = true;
  int failures = 0;
  for (int i = 0; i < 20000 && failures < 10; ++i) {
    ast::Arena a;
    gen.new_term();
    ast::NodeId t = gen.gen(a, 1 + i % 6);
    std::string expect = canonical(a, t, ops);
    for (const WriteOptions& o : {q, canon_opts}) {
      std::string text = term_to_string(a, t, ops, o);
      ast::Arena b;
      Diagnostics d;
      auto back = read_one(text, b, ops, d);
      bool ok = back && canonical(b, back->term, ops) == expect;
      if (!ok) {
        ++failures;
        INFO("written: " << text);
        INFO("expected: " << expect);
        INFO("got: " << (back ? canonical(b, back->term, ops) : d.all().at(0).message));
        CHECK(ok);
      }
    }
  }
  CHECK(failures == 0);
}
