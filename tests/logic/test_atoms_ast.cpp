// Atoms, functors and the parse-time arena.
#include <doctest/doctest.h>

#include <thread>
#include <vector>

#include "onlooker/logic/ast.hpp"
#include "onlooker/logic/atoms.hpp"
#include "onlooker/logic/diagnostics.hpp"

using namespace onlooker::logic;

TEST_CASE("fixed atoms have their documented names") {
  CHECK(atom_name(atoms::nil) == "[]");
  CHECK(atom_name(atoms::dot) == ".");
  CHECK(atom_name(atoms::neck) == ":-");
  CHECK(intern("[]") == atoms::nil);
  CHECK(intern("true") == atoms::true_);
}

TEST_CASE("interning is idempotent and thread-safe") {
  std::vector<std::thread> threads;
  std::vector<std::vector<Atom>> got(4);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([t, &got] {
      for (int i = 0; i < 5000; ++i) got[t].push_back(intern("atom_" + std::to_string(i)));
    });
  for (auto& th : threads) th.join();
  for (int t = 1; t < 4; ++t) CHECK(got[t] == got[0]);
  CHECK(atom_name(got[0][4321]) == "atom_4321");
  Functor f = intern_functor(intern("on"), 2);
  CHECK(intern_functor(intern("on"), 2) == f);
  CHECK(intern_functor(intern("on"), 3) != f);
  CHECK(functor_arity(f) == 2);
  CHECK(atom_name(functor_name(f)) == "on");
}

TEST_CASE("arena builds, imports and compares terms") {
  ast::Arena a;
  auto x = a.new_var("X");
  auto t = a.compound("f", {a.atom("a"), x, a.var(a.node(x).var)});
  CHECK(a.kind(t) == ast::Kind::Compound);
  CHECK(a.args(t).size() == 3);
  CHECK(a.is_compound(t, "f", 3));
  ast::Arena b;
  auto u = b.import(a, t);
  CHECK(b.node(b.arg(u, 1)).var == b.node(b.arg(u, 2)).var);
  CHECK(b.var_name(b.node(b.arg(u, 1)).var) == "X");
  // A long list imports without recursion.
  std::vector<ast::NodeId> items;
  for (int i = 0; i < 200000; ++i) items.push_back(a.integer(i));
  auto l = a.list(items);
  auto l2 = b.import(a, l);
  CHECK(b.node(b.arg(l2, 0)).integer == 0);
  auto l3 = a.import(a, l);
  CHECK(a.equal(l, l3));
}

TEST_CASE("diagnostics print file:line:col with a caret") {
  Diagnostic d{Severity::Error, "operator expected", {"x.pl", 3, 5}, "foo bar."};
  CHECK(format_diagnostic(d) == "x.pl:3:5: error: operator expected\n  foo bar.\n      ^\n");
}
