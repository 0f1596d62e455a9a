// Runs the INRIA ISO Prolog conformance suite (shared/conformance/inriasuite) against the
// engine and prints passed/failed per file and in total.
//
// Each entry is [Goal, Expected]: success, failure, an error term (Goal must raise
// error(Expected, _)), or a list of substitutions, one per solution in order. Every entry
// runs in a fresh engine (the suite changes flags and the database) with t_foo.pl loaded
// and a run_tests/1 predicate, as the original driver provides.
//
// Usage: conformance SUITE_DIR [--min N] [--verbose]   exit 1 if fewer than N passed.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "onlooker/logic/engine.hpp"
#include "onlooker/logic/reader.hpp"
#include "onlooker/logic/writer.hpp"

using namespace onlooker::logic;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void collect_vars(const ast::Arena& a, ast::NodeId id, std::vector<uint32_t>& out) {
  std::vector<ast::NodeId> todo{id};
  while (!todo.empty()) {
    ast::NodeId n = todo.back();
    todo.pop_back();
    const ast::Node& node = a.node(n);
    if (node.kind == ast::Kind::Var) {
      if (std::find(out.begin(), out.end(), node.var) == out.end()) out.push_back(node.var);
    } else if (node.kind == ast::Kind::Compound) {
      auto args = a.args(n);
      for (size_t i = args.size(); i > 0; --i) todo.push_back(args[i - 1]);
    }
  }
}

bool list_items(const ast::Arena& a, ast::NodeId id, std::vector<ast::NodeId>& out) {
  while (a.is_compound(id, ".", 2)) {
    out.push_back(a.arg(id, 0));
    id = a.arg(id, 1);
  }
  return a.is_atom(id, atoms::nil);
}

// Variant check between terms of two arenas: a consistent bijection of variables.
bool variant(const ast::Arena& a, ast::NodeId x, const ast::Arena& b, ast::NodeId y,
             std::unordered_map<uint32_t, uint32_t>& ab, std::unordered_map<uint32_t, uint32_t>& ba) {
  std::vector<std::pair<ast::NodeId, ast::NodeId>> todo{{x, y}};
  while (!todo.empty()) {
    auto [p, q] = todo.back();
    todo.pop_back();
    const ast::Node& n = a.node(p);
    const ast::Node& m = b.node(q);
    if (n.kind != m.kind) return false;
    switch (n.kind) {
      case ast::Kind::Var: {
        auto i = ab.find(n.var);
        auto j = ba.find(m.var);
        if (i == ab.end() && j == ba.end()) {
          ab[n.var] = m.var;
          ba[m.var] = n.var;
        } else if (i == ab.end() || j == ba.end() || i->second != m.var) {
          return false;
        }
        break;
      }
      case ast::Kind::Atom: if (n.atom != m.atom) return false; break;
      case ast::Kind::Int: if (n.integer != m.integer) return false; break;
      case ast::Kind::Float: if (n.real != m.real) return false; break;
      case ast::Kind::Compound: {
        if (n.atom != m.atom || n.arity != m.arity) return false;
        for (uint32_t k = 0; k < n.arity; ++k) todo.emplace_back(a.arg(p, k), b.arg(q, k));
        break;
      }
    }
  }
  return true;
}

// One-way matching: does `pattern` (arena a) subsume `term` (arena b)?
bool subsumes(const ast::Arena& a, ast::NodeId pattern, const ast::Arena& b, ast::NodeId term) {
  std::unordered_map<uint32_t, ast::NodeId> bound;
  std::vector<std::pair<ast::NodeId, ast::NodeId>> todo{{pattern, term}};
  while (!todo.empty()) {
    auto [p, q] = todo.back();
    todo.pop_back();
    const ast::Node& n = a.node(p);
    if (n.kind == ast::Kind::Var) {
      auto it = bound.find(n.var);
      if (it == bound.end()) {
        bound[n.var] = q;
      } else {
        std::unordered_map<uint32_t, uint32_t> x, y;
        if (!variant(b, it->second, b, q, x, y)) return false;
      }
      continue;
    }
    const ast::Node& m = b.node(q);
    if (n.kind != m.kind) return false;
    switch (n.kind) {
      case ast::Kind::Atom: if (n.atom != m.atom) return false; break;
      case ast::Kind::Int: if (n.integer != m.integer) return false; break;
      case ast::Kind::Float: if (n.real != m.real) return false; break;
      case ast::Kind::Compound:
        if (n.atom != m.atom || n.arity != m.arity) return false;
        for (uint32_t k = 0; k < n.arity; ++k) todo.emplace_back(a.arg(p, k), b.arg(q, k));
        break;
      default: break;
    }
  }
  return true;
}

struct Result {
  bool pass = false;
  bool skipped = false;
  std::string detail;
};

const char* kHarness = "run_tests(_).\n";

Result run_entry(const ast::Arena& arena, ast::NodeId entry, const std::string& t_foo) {
  Result r;
  std::vector<ast::NodeId> parts;
  if (!list_items(arena, entry, parts) || parts.size() != 2) {
    r.skipped = true;
    r.detail = "entry needs stream set-up (not run)";
    return r;
  }
  ast::NodeId goal = parts[0], expected = parts[1];
  Engine engine;
  std::ostringstream sink;
  engine.set_output(&sink);
  engine.set_error_output(&sink);
  Diagnostics diags;
  engine.consult_string(t_foo, "t_foo.pl", diags);
  engine.consult_string(kHarness, "harness", diags);

  // findall(Vars, Goal, Solutions) in a copy of the arena.
  ast::Arena q;
  std::vector<int64_t> map;
  ast::NodeId g = q.import(arena, goal, map);
  std::vector<uint32_t> vars;
  collect_vars(q, g, vars);
  std::vector<ast::NodeId> var_nodes;
  for (uint32_t v : vars) var_nodes.push_back(q.var(v));
  ast::NodeId tuple = q.list(var_nodes);
  ast::NodeId sols = q.new_var("Sols__");
  ast::NodeId fa = q.compound("findall", {tuple, g, sols});
  Limits lim;
  lim.inferences = 5'000'000;
  lim.seconds = 10;
  Query query = engine.query(q, fa, lim);
  bool ok = query.next();
  Outcome outcome = query.outcome();
  ast::OwnedTerm result;
  if (ok) result = query.value(q.node(sols).var);
  ast::OwnedTerm ball;
  if (outcome == Outcome::Error) ball = query.error();
  std::string err_text = query.error_text();
  query.close();

  auto show = [&](const ast::Arena& a, ast::NodeId id) {
    WriteOptions o;
    o.quoted = true;
    return term_to_string(a, id, engine.program().ops(), o);
  };

  // Expected outcome
  if (arena.is_atom(expected, intern("success")) || arena.is_atom(expected, intern("failure"))) {
    bool want = arena.is_atom(expected, intern("success"));
    if (outcome == Outcome::Error) {
      r.detail = "raised " + show(ball.arena, ball.root);
      return r;
    }
    std::vector<ast::NodeId> items;
    list_items(result.arena, result.root, items);
    r.pass = want == !items.empty();
    if (!r.pass) r.detail = want ? "failed" : "succeeded";
    return r;
  }
  std::vector<ast::NodeId> expected_sols;
  bool is_subst = list_items(arena, expected, expected_sols) &&
                  (expected_sols.empty() ||
                   std::all_of(expected_sols.begin(), expected_sols.end(), [&](ast::NodeId s) {
                     std::vector<ast::NodeId> b;
                     return list_items(arena, s, b);
                   }));
  if (!is_subst) {
    // An error term: the ball must be error(Expected, _).
    if (outcome != Outcome::Error) {
      r.detail = ok ? "no error; solutions " + show(result.arena, result.root) : "no error";
      return r;
    }
    const ast::Arena& ba = ball.arena;
    if (!ba.is_compound(ball.root, "error", 2)) {
      r.detail = "raised " + show(ba, ball.root);
      return r;
    }
    r.pass = subsumes(arena, expected, ba, ba.arg(ball.root, 0));
    if (!r.pass) r.detail = "raised " + show(ba, ball.root);
    return r;
  }
  if (outcome == Outcome::Error) {
    r.detail = "raised " + show(ball.arena, ball.root) + " (" + err_text + ")";
    return r;
  }
  std::vector<ast::NodeId> actual_sols;
  list_items(result.arena, result.root, actual_sols);
  if (actual_sols.size() != expected_sols.size()) {
    r.detail = "got " + std::to_string(actual_sols.size()) + " solutions: " +
               show(result.arena, result.root);
    return r;
  }
  // Goal variables of the entry, in the order of `vars` (indices of arena q == import map).
  for (size_t s = 0; s < expected_sols.size(); ++s) {
    std::vector<ast::NodeId> bindings, actual_vals;
    list_items(arena, expected_sols[s], bindings);
    list_items(result.arena, actual_sols[s], actual_vals);
    ast::Arena ea;  // expected values; actual values picked from the solution tuple
    std::vector<ast::NodeId> want, got;
    std::vector<int64_t> emap;
    ast::Arena ga;
    std::vector<int64_t> gmap;
    for (ast::NodeId b : bindings) {
      if (!arena.is_compound(b, "<--", 2)) continue;
      ast::NodeId var = arena.arg(b, 0);
      if (arena.kind(var) != ast::Kind::Var) continue;
      uint32_t src = arena.node(var).var;
      // Position of this var among the goal's vars.
      int64_t qv = src < map.size() ? map[src] : -1;
      auto pos = std::find(vars.begin(), vars.end(), static_cast<uint32_t>(qv));
      if (qv < 0 || pos == vars.end()) {
        r.detail = "expected binding for a variable not in the goal";
        return r;
      }
      want.push_back(ea.import(arena, arena.arg(b, 1), emap));
      got.push_back(ga.import(result.arena, actual_vals[static_cast<size_t>(pos - vars.begin())], gmap));
    }
    ast::NodeId wt = ea.list(want), gt = ga.list(got);
    std::unordered_map<uint32_t, uint32_t> x, y;
    if (!variant(ea, wt, ga, gt, x, y)) {
      r.detail = "solution " + std::to_string(s + 1) + ": got " + show(ga, gt) + ", expected " +
                 show(ea, wt);
      return r;
    }
  }
  r.pass = true;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: conformance SUITE_DIR [--min N] [--verbose]\n";
    return 2;
  }
  fs::path dir = argv[1];
  int min_pass = 0;
  bool verbose = false;
  for (int i = 2; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--min" && i + 1 < argc) min_pass = std::stoi(argv[++i]);
    else if (a == "--verbose") verbose = true;
  }
  if (!fs::is_directory(dir)) {
    std::cerr << "conformance: " << dir << " is not a directory\n";
    return 2;
  }
  std::string t_foo = slurp(dir / "t_foo.pl");
  std::vector<fs::path> files;
  for (auto& e : fs::directory_iterator(dir)) {
    std::string n = e.path().filename().string();
    if (n == "README" || n == "t_foo.pl") continue;
    files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  int total = 0, passed = 0, skipped = 0;
  OperatorTable ops;
  ops.add(intern("<--"), 700, OpType::xfx);  // the suite's substitution arrow, as its driver defines it
  std::vector<std::pair<std::string, std::string>> failures;
  for (const fs::path& f : files) {
    std::string text = slurp(f);
    ast::Arena arena;
    Diagnostics diags;
    // Read entry by entry, as a sequential driver does: an entry that sets double_quotes
    // changes how the following entries are read.
    Reader reader(text, f.filename().string(), ops);
    ReaderFlags flags;
    int fp = 0, ft = 0;
    for (;;) {
      ReadTerm t;
      ReadStatus st = reader.next(arena, t, diags);
      if (st == ReadStatus::End) break;
      if (st == ReadStatus::Error) continue;
      Result r = run_entry(arena, t.term, t_foo);
      std::vector<ast::NodeId> parts;
      if (r.pass && list_items(arena, t.term, parts) && !parts.empty() &&
          arena.is_compound(parts[0], "set_prolog_flag", 2) &&
          arena.is_atom(arena.arg(parts[0], 0), intern("double_quotes"))) {
        ast::NodeId v = arena.arg(parts[0], 1);
        if (arena.is_atom(v, intern("atom"))) flags.double_quotes = DoubleQuotes::Atom;
        if (arena.is_atom(v, intern("chars"))) flags.double_quotes = DoubleQuotes::Chars;
        if (arena.is_atom(v, intern("codes"))) flags.double_quotes = DoubleQuotes::Codes;
        reader.set_flags(flags);
      }
      ++ft;
      if (r.pass) ++fp;
      if (r.skipped) ++skipped;
      if (!r.pass) {
        WriteOptions o;
        o.quoted = true;
        failures.emplace_back(f.filename().string() + ":" + std::to_string(t.start.line),
                              term_to_string(arena, t.term, ops, o) + "\n      " + r.detail);
      }
    }
    ft += static_cast<int>(diags.error_count());  // entries that did not even read
    for (const Diagnostic& d : diags.all())
      failures.emplace_back(f.filename().string() + ":" + std::to_string(d.loc.line), "syntax: " + d.message);
    std::printf("%-22s %3d / %3d\n", f.filename().string().c_str(), fp, ft);
    total += ft;
    passed += fp;
  }
  std::printf("%-22s %3d / %3d  (%d entries need stream set-up and were not run)\n", "TOTAL", passed,
              total, skipped);
  if (verbose)
    for (auto& [where, what] : failures) std::printf("FAIL %s  %s\n", where.c_str(), what.c_str());
  if (passed < min_pass) {
    std::printf("conformance: %d passed, below the required %d\n", passed, min_pass);
    return 1;
  }
  return 0;
}
