// The start/1 and goal/1 examples vision writes from a recording's states
// (add_goal_examples): the first and final states positive, every other state negative; no
// goal when the recording ends in a state seen before; the bias file named.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "onlooker/logic/writer.hpp"
#include "onlooker/vision/clauses_text.hpp"
#include "onlooker/vision/extract.hpp"

using namespace onlooker::vision;

namespace {

// A recording whose states hold piece `a` at the given places, one state per entry.
Extraction walk(const std::vector<int>& places) {
  Extraction x;
  for (int p : places) {
    GameState s;
    s.stacks = {{{p, 0}, {"a"}}};
    s.frame_name = "frame_" + std::to_string(x.states.size());
    x.states.push_back(s);
  }
  x.clauses = make_clauses(x);
  return x;
}

std::vector<std::string> texts(const onlooker::logic::ClauseSet& cs,
                               const std::vector<onlooker::logic::ast::NodeId>& ids) {
  std::vector<std::string> out;
  onlooker::logic::OperatorTable ops;
  for (auto id : ids) out.push_back(onlooker::logic::term_to_string(cs.arena, id, ops, {}));
  return out;
}

}  // namespace

TEST_CASE("start and goal examples: the first and final states against every other") {
  Extraction x = walk({1, 2, 1, 3});  // s1 s2 s1 s3
  CHECK(state_ids(x) == std::vector<std::string>{"s1", "s2", "s1", "s3"});
  CHECK_FALSE(add_goal_examples(x, true).has_value());
  const auto pos = texts(x.clauses, x.clauses.positives);
  CHECK(pos == std::vector<std::string>{"start(s1)", "goal(s3)"});
  CHECK(texts(x.clauses, x.clauses.negatives) ==
        std::vector<std::string>{"start(s2)", "start(s3)", "goal(s1)", "goal(s2)"});
  const std::string text = clauses_prolog_text(x.clauses);
  CHECK(text.find(":- ensure_loaded(bias/goal).\n") != std::string::npos);
  CHECK(text.find("\n:- goal(s1).\n") != std::string::npos);  // negatives in Progol's form
  CHECK(x.warnings.empty());
}

TEST_CASE("no goal examples when play ends in a state seen before, or with --no-goal") {
  Extraction back = walk({1, 2, 1});  // ends where it began
  const auto w = add_goal_examples(back, true);
  REQUIRE(w.has_value());
  CHECK(w->kind == "final_state_seen_before");
  CHECK(w->file == "frame_2");
  CHECK(w->message.find("no goal/1 examples") != std::string::npos);
  REQUIRE(back.warnings.size() == 1);
  CHECK(texts(back.clauses, back.clauses.positives) == std::vector<std::string>{"start(s1)"});
  CHECK(texts(back.clauses, back.clauses.negatives) == std::vector<std::string>{"start(s2)"});

  Extraction free = walk({1, 2, 3});
  CHECK_FALSE(add_goal_examples(free, false).has_value());
  CHECK(texts(free.clauses, free.clauses.positives) == std::vector<std::string>{"start(s1)"});
  CHECK(free.warnings.empty());

  Extraction one = walk({1});  // one state only: extract() has said so (one_state)
  CHECK_FALSE(add_goal_examples(one, true).has_value());
  CHECK(texts(one.clauses, one.clauses.positives) == std::vector<std::string>{"start(s1)"});
  CHECK(one.warnings.empty());

  Extraction none = walk({});
  const size_t directives = none.clauses.directives.size();  // the board's bias files
  CHECK_FALSE(add_goal_examples(none, true).has_value());
  CHECK(none.clauses.positives.empty());
  CHECK(none.clauses.directives.size() == directives);
}
