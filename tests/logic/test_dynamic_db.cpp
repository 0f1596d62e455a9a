// The dynamic database: the logical update view while clauses are asserted and retracted
// under running calls (also from a second engine while a query is open), index
// correctness against a brute-force model in C++ over random sequences of asserta,
// assertz, retract, retractall and queries, retracted clauses reclaimed, work linear in
// the number of updates (counted in inferences), and engines in two threads.
#include <doctest/doctest.h>

#include <cstdint>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "onlooker/logic/engine.hpp"
#include "onlooker/logic/reader.hpp"
#include "onlooker/logic/writer.hpp"

#include "helpers.hpp"

using namespace onlooker::logic;
using namespace onlooker::logic::test;

namespace {

// Inferences of `goal` run to its first solution.
uint64_t inferences_of(Engine& e, std::string_view goal) {
  Query q = e.query(goal);
  REQUIRE(q.next());
  return q.inferences();
}

ast::OwnedTerm parse_term(Engine& e, std::string_view text) {
  ast::OwnedTerm t;
  Diagnostics d;
  auto r = read_one(text, t.arena, e.program().ops(), d);
  REQUIRE(r);
  t.root = r->term;
  return t;
}

}  // namespace

TEST_CASE("dynamic db: a running call sees the clauses of the moment it started") {
  Engine e;
  load(e, ":- dynamic p/1.\np(1).\np(2).\np(3).\n");
  // asserta/assertz/retract during the iteration: the call still yields 1, 2, 3.
  CHECK(first(e, "findall(X, (p(X), (X == 1 -> retract(p(2)), asserta(p(0)), "
                    "assertz(p(4)) ; true)), L)", "L") == "[1,2,3]");
  CHECK(first(e, "findall(X, p(X), L)", "L") == "[0,1,3,4]");
  // retract/1 backtracking over its own changes: the clauses asserted meanwhile stay out.
  CHECK(first(e, "findall(X, (retract(p(X)), Y is X + 10, assertz(p(Y))), L)", "L") ==
        "[0,1,3,4]");
  CHECK(first(e, "findall(X, p(X), L)", "L") == "[10,11,13,14]");
  // clause/2 too.
  CHECK(first(e, "findall(X, (clause(p(X), true), retractall(p(_))), L)", "L") ==
        "[10,11,13,14]");
  CHECK(first(e, "findall(X, p(X), L)", "L") == "[]");
}

TEST_CASE("dynamic db: a call holding a choicepoint survives mass retracts and compaction") {
  Engine e;
  std::string text = ":- dynamic q/1, junk/1.\n";
  for (int i = 1; i <= 100; ++i) text += "q(" + std::to_string(i) + ").\n";
  load(e, text);
  // While q(X) is open, every q clause is retracted and thousands of others come and go
  // (enough for compaction to be due several times); backtracking into q(X) goes on.
  std::string goal =
      "findall(X, (q(X), (X =:= 1 -> forall(between(1, 100, I), retract(q(I))), "
      "forall(between(1, 5000, J), (assertz(q(J)), retract(q(J)))), "
      "forall(between(1, 300, K), assertz(q(K))) ; true)), L), length(L, N), last(L, Z)";
  CHECK(first(e, goal, "N") == "100");
  CHECK(first(e, "findall(X, q(X), L), length(L, N)", "N") == "300");
  // After the call, the next update compacts: the store holds about the live clauses.
  REQUIRE(holds(e, "forall(between(1, 400, I), (assertz(junk(I)), retract(junk(I))))"));
  auto s = e.program().store_stats();
  CHECK(s.compactions > 0);
  CHECK(s.stored < s.live + 200);
}

TEST_CASE("dynamic db: an open query of one engine keeps its view while another updates") {
  auto prog = std::make_shared<Program>();
  Engine a(prog), b(prog);
  std::string text = ":- dynamic r/2.\n";
  for (int i = 0; i < 50; ++i) text += "r(" + std::to_string(i) + ", " + std::to_string(i % 5) + ").\n";
  load(a, text);
  Query q = a.query("r(X, 3)");  // indexed on the second argument
  std::vector<std::string> seen;
  REQUIRE(q.next());
  seen.push_back(text_of(q.value("X"), a));
  // b retracts everything (twice over, through the index) and asserts anew.
  REQUIRE(holds(b, "retractall(r(_, _))"));
  REQUIRE(holds(b, "forall(between(1, 3000, I), (assertz(r(I, 3)), retract(r(I, 3))))"));
  REQUIRE(holds(b, "forall(between(1, 20, I), assertz(r(I, 3)))"));
  while (q.next()) seen.push_back(text_of(q.value("X"), a));
  std::string got;
  for (auto& s : seen) got += s + " ";
  CHECK(got == "3 8 13 18 23 28 33 38 43 48 ");
  q.close();
  CHECK(first(b, "aggregate_all(count, r(_, 3), N)", "N") == "20");
  CHECK(first(a, "findall(X, r(X, 3), L), length(L, N)", "N") == "20");
}

namespace {

// A brute-force model of the dynamic predicate r(A, B, Id): A and B are small integers or
// variables (nullopt), Id is unique. Solutions of r(PA, PB, I) are the ids, in order.
struct ModelClause {
  std::optional<int> a, b;
  int id;
};
using Pattern = std::optional<int>;

bool matches(const ModelClause& c, Pattern pa, Pattern pb) {
  auto ok = [](std::optional<int> v, Pattern p) { return !p || !v || *v == *p; };
  return ok(c.a, pa) && ok(c.b, pb);
}

std::string arg_text(Pattern p, const char* var) { return p ? std::to_string(*p) : std::string(var); }

std::string ids_of(const std::vector<ModelClause>& m, Pattern pa, Pattern pb) {
  std::string s = "[";
  bool first = true;
  for (const ModelClause& c : m) {
    if (!matches(c, pa, pb)) continue;
    s += (first ? "" : ",") + std::to_string(c.id);
    first = false;
  }
  return s + "]";
}

}  // namespace

TEST_CASE("dynamic db: random asserts and retracts agree with a brute-force model") {
  for (uint32_t seed : {1u, 2u, 3u, 4u, 5u, 6u}) {
    CAPTURE(seed);
    auto prog = std::make_shared<Program>();
    Engine e(prog), other(prog);
    load(e, ":- dynamic r/3.\n");
    std::mt19937 rng(seed);
    auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<uint32_t>(n)); };
    int keys = 2 + pick(6);  // few keys: long key lists; many: short ones
    auto maybe = [&](int var_pct) -> Pattern {
      if (pick(100) < var_pct) return std::nullopt;
      return pick(keys);
    };
    std::vector<ModelClause> model;
    int next_id = 1;
    // An open query of the other engine: its expected solutions, taken when it opened.
    std::optional<Query> open;
    std::vector<std::string> open_expected;
    size_t open_pos = 0;
    for (int step = 0; step < 2500; ++step) {
      CAPTURE(step);
      int op = pick(100);
      // Grow early, shrink late, so that stores fill, empty and compact.
      int grow = step < 1200 ? 45 : 25;
      if (op < grow) {
        ModelClause c{maybe(10), maybe(10), next_id++};
        bool front = pick(3) == 0;
        std::string t = "r(" + arg_text(c.a, "_") + ", " + arg_text(c.b, "_") + ", " +
                        std::to_string(c.id) + ")";
        REQUIRE(holds(e, std::string(front ? "asserta(" : "assertz(") + t + ")"));
        if (front) model.insert(model.begin(), c); else model.push_back(c);
      } else if (op < grow + 30) {
        Pattern pa = maybe(40), pb = maybe(40);
        std::string g = "retract(r(" + arg_text(pa, "_") + ", " + arg_text(pb, "_") + ", I))";
        std::string expect = "<fail>";
        for (size_t i = 0; i < model.size(); ++i) {
          if (!matches(model[i], pa, pb)) continue;
          expect = std::to_string(model[i].id);
          model.erase(model.begin() + static_cast<std::ptrdiff_t>(i));
          break;
        }
        CHECK(first(e, g, "I") == expect);
      } else if (op < grow + 33) {
        Pattern pa = maybe(30), pb = maybe(30);
        REQUIRE(holds(e, "retractall(r(" + arg_text(pa, "_") + ", " + arg_text(pb, "_") + ", _))"));
        std::vector<ModelClause> rest;
        for (const ModelClause& c : model)
          if (!matches(c, pa, pb)) rest.push_back(c);
        model = rest;
      } else if (op < grow + 48) {
        Pattern pa = maybe(50), pb = maybe(50);
        std::string args = arg_text(pa, "A") + ", " + arg_text(pb, "B");
        bool via_clause = pick(4) == 0;
        std::string g = via_clause ? "findall(I, clause(r(" + args + ", I), true), L)"
                                   : "findall(I, r(" + args + ", I), L)";
        CHECK(first(e, g, "L") == ids_of(model, pa, pb));
      } else if (!open && op < grow + 53) {
        // Open a query in the other engine and walk it slowly across later updates.
        Pattern pa = maybe(50), pb = maybe(50);
        open_expected.clear();
        for (const ModelClause& c : model)
          if (matches(c, pa, pb)) open_expected.push_back(std::to_string(c.id));
        open_pos = 0;
        // The call starts (and takes its generation) at the first next().
        open.emplace(other.query("r(" + arg_text(pa, "_") + ", " + arg_text(pb, "_") + ", I)"));
        if (open->next()) {
          REQUIRE(!open_expected.empty());
          CHECK(text_of(open->value("I"), other) == open_expected[0]);
          open_pos = 1;
        } else {
          CHECK(open_expected.empty());
          open.reset();
        }
      } else if (open) {
        if (open->next()) {
          REQUIRE(open_pos < open_expected.size());
          CHECK(text_of(open->value("I"), other) == open_expected[open_pos]);
          ++open_pos;
        } else {
          CHECK(open->outcome() == Outcome::Failure);
          CHECK(open_pos == open_expected.size());
          open.reset();
        }
      }
    }
    open.reset();
    CHECK(first(e, "findall(I, r(_, _, I), L)", "L") == ids_of(model, std::nullopt, std::nullopt));
    auto s = prog->store_stats();
    CHECK(s.compactions > 0);
  }
}

TEST_CASE("clause selection: stores of every size from 1 to 40 clauses agree with the model") {
  // Around the sizes where a call stops scanning the store and opens an index (with a bound
  // first argument a call scans up to kScanFrom clauses, unbound it indexes from
  // kIndexFrom), consulted and asserted stores alike: every call pattern's solutions, in
  // order, are the model's.
  for (uint32_t seed : {11u, 12u, 13u}) {
    std::mt19937 rng(seed);
    auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<uint32_t>(n)); };
    for (int n = 1; n <= 40; ++n) {
      CAPTURE(seed);
      CAPTURE(n);
      int keys = 1 + pick(6);
      auto maybe = [&](int var_pct) -> Pattern {
        if (pick(100) < var_pct) return std::nullopt;
        return pick(keys);
      };
      std::vector<ModelClause> model;
      std::string text = ":- dynamic r/3.\n";
      for (int i = 0; i < n; ++i) {
        model.push_back(ModelClause{maybe(15), maybe(15), i + 1});
        text += "s(" + arg_text(model.back().a, "_") + ", " + arg_text(model.back().b, "_") + ", " +
                std::to_string(i + 1) + ").\n";
      }
      Engine e;
      load(e, text);
      for (const ModelClause& c : model)
        REQUIRE(holds(e, "assertz(r(" + arg_text(c.a, "_") + ", " + arg_text(c.b, "_") + ", " +
                             std::to_string(c.id) + "))"));
      for (int q = 0; q < 12; ++q) {
        Pattern pa = maybe(30), pb = maybe(40);
        std::string args = arg_text(pa, "_") + ", " + arg_text(pb, "_");
        std::string want = ids_of(model, pa, pb);
        CHECK(first(e, "findall(I, s(" + args + ", I), L)", "L") == want);
        CHECK(first(e, "findall(I, r(" + args + ", I), L)", "L") == want);
        // The first solution alone, with the choicepoint the call may leave cut.
        std::string one = want == "[]" ? "<fail>" : want.substr(1, want.find_first_of(",]") - 1);
        CHECK(first(e, "once(s(" + args + ", I))", "I") == one);
      }
    }
  }
}

TEST_CASE("dynamic db: 100,000 clauses asserted and retracted leave a small store") {
  Engine e;
  load(e, ":- dynamic m/1, rule/1.\nkeep(1).\n");
  size_t before = e.program().store_stats().stored;
  REQUIRE(holds(e, "forall(between(1, 100000, I), (assertz(m(I)), retract(m(I))))"));
  REQUIRE(holds(e, "forall(between(1, 50000, I), assertz(m(I))), "
                    "forall(between(1, 50000, I), retract(m(I)))"));
  // Rules: retracted ones leave their stores, and are freed once no query runs.
  REQUIRE(holds(e, "forall(between(1, 20000, I), (assertz((rule(I) :- I > 0, true)), "
                    "retract((rule(I) :- _)))), rule(_) -> fail ; true"));
  auto s = e.program().store_stats();
  CHECK(s.stored < before + 200);
  CHECK(s.retired == 0);
  CHECK(first(e, "aggregate_all(count, m(_), N)", "N") == "0");
  // The API's add/remove path compacts too.
  std::vector<ClauseId> ids;
  for (int i = 0; i < 20000; ++i) {
    ast::OwnedTerm t = parse_term(e, "api(" + std::to_string(i) + ", x)");
    ids.push_back(e.add_clause(t.arena, t.root, true));
  }
  CHECK(first(e, "api(12345, X)", "X") == "x");
  for (ClauseId id : ids) CHECK(e.remove_clause(id));
  CHECK(first(e, "api(12345, X)", "X") == "<fail>");
  CHECK(e.program().store_stats().stored < before + 200);
}

TEST_CASE("dynamic db: retract-by-key updates and the sieve take work linear in their size") {
  Engine e;
  load(e, R"(
    :- dynamic f/2, cand/1.
    fill(N) :- forall(between(1, N, I), assertz(f(I, 0))).
    upd(N) :- forall(between(1, N, I), (retract(f(I, V)), V1 is V + 1, assertz(f(I, V1)))).
    run(N) :- retractall(f(_, _)), fill(N), upd(N), upd(N).
    primes(N, Ps) :- retractall(cand(_)), forall(between(2, N, I), assertz(cand(I))), sieve(N, Ps).
    sieve(N, [P|Ps]) :- retract(cand(P)), !, P2 is P * P, strike(P2, P, N), sieve(N, Ps).
    sieve(_, []).
    strike(M, _, N) :- M > N, !.
    strike(M, P, N) :- ( retract(cand(M)) -> true ; true ), M1 is M + P, strike(M1, P, N).
  )");
  // Every clause retract/1 looks at counts as an inference: a scan of the store would
  // make these quadratic.
  uint64_t small = inferences_of(e, "run(2000)");
  uint64_t large = inferences_of(e, "run(16000)");
  CHECK(large < small * 9);
  CHECK(first(e, "findall(V, f(_, V), L), sort(L, S)", "S") == "[2]");
  CHECK(first(e, "f(7777, V)", "V") == "2");
  uint64_t s1 = inferences_of(e, "primes(5000, _)");
  uint64_t s2 = inferences_of(e, "primes(40000, _)");
  CHECK(s2 < s1 * 10);
  CHECK(first(e, "primes(20000, Ps), length(Ps, N)", "N") == "2262");
}

TEST_CASE("dynamic db: engines in two threads update their programs and read a shared one") {
  // A shared program built by assert (indexes kept incrementally, retracted clauses
  // pending): both threads query it at once, building its indexes lazily in parallel.
  auto shared = std::make_shared<Program>();
  {
    Engine loader(shared);
    load(loader, ":- dynamic s/2.\n");
    REQUIRE(holds(loader, "forall(between(1, 3000, I), (K is I mod 10, assertz(s(I, K)))), "
                           "forall(between(1, 1000, I), retract(s(I, _)))"));
  }
  auto worker = [&](int id, std::vector<std::string>& out) {
    Engine own;  // a program of its own, updated heavily
    load(own, ":- dynamic t/2.\n");
    Engine reader(shared);
    for (int round = 0; round < 20; ++round) {
      std::string n = std::to_string(1000 + 100 * id + round);
      out.push_back(first(own, "forall(between(1, " + n + ", I), assertz(t(I, 0))), "
                                  "forall(between(1, " + n + ", I), (retract(t(I, V)), W is V + 1, "
                                  "assertz(t(I, W)))), aggregate_all(count, t(_, 1), C), "
                                  "retractall(t(_, _))", "C"));
      out.push_back(first(reader, "aggregate_all(count, s(_, " + std::to_string(round % 10) +
                                         "), C)", "C"));
      out.push_back(first(reader, "s(2500, K)", "K"));
    }
  };
  std::vector<std::string> r1, r2;
  std::thread t1(worker, 1, std::ref(r1));
  std::thread t2(worker, 2, std::ref(r2));
  t1.join();
  t2.join();
  REQUIRE(r1.size() == 60);
  REQUIRE(r2.size() == 60);
  for (int round = 0; round < 20; ++round) {
    CHECK(r1[3 * round] == std::to_string(1100 + round));
    CHECK(r2[3 * round] == std::to_string(1200 + round));
    CHECK(r1[3 * round + 1] == "200");
    CHECK(r2[3 * round + 1] == "200");
    CHECK(r1[3 * round + 2] == "0");
    CHECK(r2[3 * round + 2] == "0");
  }
}

TEST_CASE("dynamic db: an index over thousands of keys stays exact while keys come and go") {
  // Keys of three kinds (integers, atoms, compounds) in one first-argument index, so that
  // its table grows through many sizes and keys leave it in scattered order.
  Engine e;
  load(e, ":- dynamic k/2.\n");
  constexpr int kKeys = 3000;
  auto key = [](int i) {
    switch (i % 3) {
      case 0: return std::to_string(i);
      case 1: return "a" + std::to_string(i);
      default: return "g" + std::to_string(i) + "(x)";  // the key is the functor
    }
  };
  std::vector<int> count(kKeys, 0);  // clauses per key in the model
  std::mt19937 rng(7);
  for (int i = 0; i < kKeys; ++i) {
    REQUIRE(holds(e, "assertz(k(" + key(i) + ", " + std::to_string(i) + "))"));
    count[static_cast<size_t>(i)] = 1;
  }
  for (int step = 0; step < 6000; ++step) {
    CAPTURE(step);
    int i = static_cast<int>(rng() % kKeys);
    auto idx = static_cast<size_t>(i);
    switch (rng() % 3) {
      case 0:
        if (count[idx] > 0) {
          REQUIRE(holds(e, "retract(k(" + key(i) + ", _))"));
          --count[idx];
        }
        break;
      case 1:
        REQUIRE(holds(e, "assertz(k(" + key(i) + ", " + std::to_string(i) + "))"));
        ++count[idx];
        break;
      default: {
        std::string expect = "[";
        for (int n = 0; n < count[idx]; ++n) expect += (n ? "," : "") + std::to_string(i);
        CHECK(first(e, "findall(V, k(" + key(i) + ", V), L)", "L") == expect + "]");
      }
    }
  }
  // Every key once more, and one that never was.
  for (int i = 0; i < kKeys; ++i)
    CHECK(first(e, "aggregate_all(count, k(" + key(i) + ", _), N)", "N") ==
          std::to_string(count[static_cast<size_t>(i)]));
  CHECK(first(e, "findall(V, k(nokey, V), L)", "L") == "[]");
}
