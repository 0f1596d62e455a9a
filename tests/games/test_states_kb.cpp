// The state background of kb/games.pl (place/1, at/3, top_at/3, empty/2, occupied/2,
// strictly_between/3, path_clear/3, adjacent/2) on small hand-made states, 1-D and 2-D, run
// on Onlooker's own engine as `games check` and `ilp learn` run it.
#include <doctest/doctest.h>

#include <set>
#include <string>

#include "onlooker/logic/engine.hpp"
#include "onlooker/logic/operators.hpp"
#include "onlooker/logic/writer.hpp"

namespace logic = onlooker::logic;

namespace {

// An engine with kb/games.pl and `facts`.
struct Kb {
  logic::Engine e;
  explicit Kb(const std::string& facts) {
    logic::Diagnostics d;
    REQUIRE(e.consult_file(std::string(ONLOOKER_SOURCE_DIR) + "/kb/games.pl", d));
    REQUIRE(e.consult_string(facts, "state-facts", d));
    REQUIRE_FALSE(d.has_errors());
  }
  bool holds(const std::string& goal) {
    CAPTURE(goal);
    logic::Query q = e.query(goal);
    const bool yes = q.next();
    REQUIRE(q.outcome() != logic::Outcome::Error);
    return yes;
  }
  // Every distinct answer for X (writeq text).
  std::set<std::string> all(const std::string& goal) {
    CAPTURE(goal);
    std::set<std::string> out;
    logic::Query q = e.query(goal);
    logic::OperatorTable ops;
    logic::WriteOptions w;
    w.quoted = true;
    while (q.next()) {
      const auto t = q.value("X");
      out.insert(logic::term_to_string(t.arena, t.root, ops, w));
    }
    REQUIRE(q.outcome() != logic::Outcome::Error);
    return out;
  }
};

using Set = std::set<std::string>;

// 1-D: five places; a two-piece stack at 1 (a under b), c alone at 3.
const char* k1d =
    "x(1). x(2). x(3). x(4). x(5).\n"
    "at(s, a, 1, 1). at(s, b, 1, 2). at(s, c, 3, 1).\n";

// 2-D: a 3x3 board, a at pos(1,1), b in the centre, c at pos(1,3).
const char* k2d =
    "x(1). x(2). x(3). y(1). y(2). y(3).\n"
    "at(s, a, pos(1,1), 1). at(s, b, pos(2,2), 1). at(s, c, pos(1,3), 1).\n";

}  // namespace

TEST_CASE("state background, 1-D: what stands where, the top of a stack, empty places") {
  Kb k(k1d);
  CHECK(k.all("place(X)") == Set{"1", "2", "3", "4", "5"});
  CHECK(k.all("at(s, X, 1)") == Set{"a", "b"});
  CHECK(k.all("top_at(s, X, 1)") == Set{"b"});
  CHECK(k.all("top_at(s, c, X)") == Set{"3"});
  CHECK_FALSE(k.holds("top_at(s, a, 1)"));
  CHECK(k.all("empty(s, X)") == Set{"2", "4", "5"});
  CHECK(k.all("occupied(s, X)") == Set{"1", "3"});
  CHECK_FALSE(k.holds("empty(s, 6)"));  // not a place
  // Another state's facts are not this state's.
  CHECK(k.holds("empty(t, 1)"));
}

TEST_CASE("state background, 1-D: places between, path clear, adjacency") {
  Kb k(k1d);
  CHECK(k.all("strictly_between(1, 5, X)") == Set{"2", "3", "4"});
  CHECK(k.all("strictly_between(5, 1, X)") == Set{"2", "3", "4"});
  CHECK(k.all("strictly_between(2, 3, X)").empty());
  CHECK(k.all("strictly_between(2, 2, X)").empty());
  CHECK_FALSE(k.holds("path_clear(s, 1, 5)"));  // c stands at 3
  CHECK_FALSE(k.holds("path_clear(s, 5, 2)"));
  CHECK(k.holds("path_clear(s, 1, 3)"));  // nothing strictly between (the ends may be full)
  CHECK(k.holds("path_clear(s, 3, 5)"));
  CHECK(k.all("adjacent(3, X)") == Set{"2", "4"});
  CHECK(k.all("adjacent(1, X)") == Set{"2"});
  CHECK_FALSE(k.holds("adjacent(2, 4)"));
  CHECK_FALSE(k.holds("adjacent(2, 2)"));
}

TEST_CASE("state background, 2-D: squares, rows, columns and diagonals") {
  Kb k(k2d);
  CHECK(k.all("place(X)").size() == 9);
  CHECK_FALSE(k.holds("place(pos(4,1))"));
  CHECK(k.all("at(s, b, X)") == Set{"pos(2,2)"});
  CHECK(k.all("top_at(s, X, pos(1,3))") == Set{"c"});
  CHECK(k.all("empty(s, X)") ==
        Set{"pos(1,2)", "pos(2,1)", "pos(2,3)", "pos(3,1)", "pos(3,2)", "pos(3,3)"});
  // Strictly between on a diagonal, an anti-diagonal, a row, a column; none off the lines.
  CHECK(k.all("strictly_between(pos(1,1), pos(3,3), X)") == Set{"pos(2,2)"});
  CHECK(k.all("strictly_between(pos(3,1), pos(1,3), X)") == Set{"pos(2,2)"});
  CHECK(k.all("strictly_between(pos(1,1), pos(1,3), X)") == Set{"pos(1,2)"});
  CHECK(k.all("strictly_between(pos(3,2), pos(1,2), X)") == Set{"pos(2,2)"});
  CHECK(k.all("strictly_between(pos(1,1), pos(2,3), X)").empty());  // a knight's jump
  CHECK(k.all("strictly_between(pos(1,1), pos(2,2), X)").empty());  // neighbours
  // A bishop at pos(1,1) is blocked by b on the diagonal; the row to c is clear.
  CHECK_FALSE(k.holds("path_clear(s, pos(1,1), pos(3,3))"));
  CHECK_FALSE(k.holds("path_clear(s, pos(1,3), pos(3,1))"));
  CHECK(k.holds("path_clear(s, pos(1,1), pos(1,3))"));
  CHECK(k.holds("path_clear(s, pos(3,1), pos(3,3))"));
  CHECK(k.holds("path_clear(s, pos(1,1), pos(2,3))"));  // nothing lies between
  CHECK(k.all("adjacent(pos(2,2), X)").size() == 8);
  CHECK(k.all("adjacent(pos(1,1), X)") == Set{"pos(1,2)", "pos(2,1)", "pos(2,2)"});
  CHECK_FALSE(k.holds("adjacent(pos(1,1), pos(1,3))"));
}
