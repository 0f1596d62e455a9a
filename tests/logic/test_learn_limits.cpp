// The run-wide limits of a learning run: total_nodes (a budget of clauses evaluated, the same
// stopping point on every machine) and timelimit (seconds). A run stopped by one keeps the
// clauses accepted before it, says which limit stopped it, and its theory is valid Prolog; a
// run that ends within its limits is exactly the unlimited run. No assertion reads a clock:
// the time limits used are far below what the problem needs, or far above it.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "onlooker/logic/engine.hpp"
#include "onlooker/logic/learn/settings.hpp"

#include "learn_run.hpp"

using namespace onlooker::logic;
using namespace onlooker::logic::learn;
using namespace onlooker::logic::learn::testing;

namespace {

std::string kb(const char* name) {
  return std::string(ONLOOKER_SOURCE_DIR) + "/kb/" + name;
}

// Clauses the run evaluated in all: the covering searches' and the revision's.
uint64_t evaluated(const Run& r) {
  return r.s->theory.nodes + r.s->theory.revision_nodes;
}

// The theory text is a Prolog program: it consults without errors.
void consults(const std::string& theory) {
  Engine e;
  onlooker::logic::test::load(e, theory, "theory.pl");
}

}  // namespace

TEST_CASE("limits: both are in the settings table, unset by default, 0 meaning none") {
  Settings s;
  CHECK(setting_value(s, "timelimit") == "0.0");
  CHECK(setting_value(s, "total_nodes") == "0");
  CHECK(apply_setting(s, "timelimit", "2.5").empty());
  CHECK(s.timelimit == 2.5);
  CHECK(apply_setting(s, "total_nodes", "1000").empty());
  CHECK(s.total_nodes == 1000);
  CHECK(apply_setting(s, "timelimit", "-1").find("float >= 0") != std::string::npos);
  CHECK(apply_setting(s, "total_nodes", "many").find("integer >= 0") != std::string::npos);
  const std::string table = format_settings_table(s);
  CHECK(table.find("timelimit") != std::string::npos);
  CHECK(table.find("total_nodes") != std::string::npos);
}

TEST_CASE("total_nodes: a budget the run ends within changes nothing") {
  const Run full = run({kb("chess.pl")});
  REQUIRE(full.s->ok);
  CHECK(full.s->theory.stopped.empty());
  const uint64_t used = evaluated(full);
  REQUIRE(used > 10);
  const Run within = run({kb("chess.pl")}, {"total_nodes=" + std::to_string(used + 1)});
  CHECK(within.s->theory.stopped.empty());
  CHECK(within.text == full.text);
  CHECK(evaluated(within) == used);
}

TEST_CASE(
    "total_nodes: a smaller budget stops at the same point every time, with the theory so far") {
  const Run full = run({kb("chess.pl")});
  REQUIRE(full.s->ok);
  const std::string budget = "total_nodes=" + std::to_string(evaluated(full) / 2);
  const Run a = run({kb("chess.pl")}, {budget});
  const Run b = run({kb("chess.pl")}, {budget});
  REQUIRE(a.s->ok);
  CHECK(a.s->theory.stopped == "total_nodes");
  CHECK(a.text == b.text);  // deterministic: the same clauses, the same uncovered positives
  CHECK(!a.s->theory.uncovered.empty());
  CHECK(a.s->theory.clauses.size() < full.s->theory.clauses.size());
  // Each clause kept is one the unlimited run learns too (the budget cut the later ones).
  for (const std::string& c : a.clauses) CHECK(full.clauses.count(c) == 1);
  CHECK(a.text.find("% note: learning stopped at " + budget) != std::string::npos);
  consults(a.text);
}

TEST_CASE("timelimit: a limit far below what the problem needs stops it with a valid theory") {
  // kb/chess.pl counts 8,192 head tuples and searches hundreds of clauses: a microsecond
  // ends it at the first check, before or at its first seed.
  const Run r = run({kb("chess.pl")}, {"timelimit=0.000001"});
  REQUIRE(r.s->ok);
  CHECK(r.s->theory.stopped == "timelimit");
  CHECK(r.s->theory.clauses.empty());
  CHECK(r.s->theory.uncovered.size() == r.s->theory.positives);
  CHECK(r.text.find("% note: learning stopped at timelimit=1e-06 s") != std::string::npos);
  consults(r.text);
  CHECK(theory_to_json(r.s->theory, r.s->problem).find("\"stopped\": \"timelimit\"") !=
        std::string::npos);
}

TEST_CASE("timelimit: a limit far above what the problem needs changes nothing") {
  const Run full = run({kb("hanoi.pl")});
  const Run limited = run({kb("hanoi.pl")}, {"timelimit=1000000"});
  REQUIRE(limited.s->ok);
  CHECK(limited.s->theory.stopped.empty());
  CHECK(limited.text == full.text);
}

TEST_CASE("limits: set/2 in an input file sets them as --set does") {
  const std::string settings = temp_file("onlooker_test_learn_limits", "limits.pl",
                                         ":- set(total_nodes, 1).\n:- set(timelimit, 3600).\n");
  const Run r = run({kb("hanoi.pl"), settings});
  REQUIRE(r.s->ok);
  CHECK(r.s->problem.settings.timelimit == 3600);
  CHECK(r.s->problem.settings.total_nodes == 1);
  CHECK(r.s->theory.stopped == "total_nodes");
  CHECK(!r.s->theory.uncovered.empty());
  consults(r.text);
}
