// The learning bias as kb/ files: a clause set names its bias with `:- ensure_loaded(...)`
// (as `vision extract` writes it), `ilp learn` finds the file beside an earlier input
// (kb/games.pl -> kb/bias/), in JSON clause sets as in Prolog ones, and the kb/bias files
// leave no head-mode type without its type predicate.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <algorithm>
#include <sstream>

#include "onlooker/logic/learn/session.hpp"

using namespace onlooker::logic;
using namespace onlooker::logic::learn;

namespace {

namespace fs = std::filesystem;

std::string kb(const char* name) { return std::string(ONLOOKER_SOURCE_DIR) + "/kb/" + name; }

fs::path temp_dir() {
  auto dir = fs::temp_directory_path() / "onlooker_test_learn_bias";
  fs::create_directories(dir);
  return dir;
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = temp_dir() / name;
  fs::create_directories(p.parent_path());
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// A learning session over `inputs` and its diagnostics as printed.
struct Run {
  explicit Run(const std::vector<std::string>& inputs) {
    LearnRequest request;
    request.inputs = inputs;
    s = learn_from_files(request);
    std::ostringstream printed;
    s->diags.print(printed);
    diags = printed.str();
  }
  bool learned(const std::string& clause) const {
    const auto& cs = s->theory.clauses;
    return std::any_of(cs.begin(), cs.end(), [&](const auto& c) { return c.text == clause; });
  }
  std::unique_ptr<LearnSession> s;
  std::string diags;
};

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Observations of a three-disk Towers of Hanoi as `vision extract` writes them: facts,
// examples and the bias directives, no modes.
const char* kHanoiFacts =
    "piece(a). piece(b). piece(c).\n"
    "x(1). x(2). x(3).\n"
    "colour(a,red). colour(b,green). colour(c,blue).\n"
    "size(a,60). size(b,45). size(c,30).\n"
    "height(a,15). height(b,15). height(c,15).\n"
    "stack([a,b,c]). stack([c]). stack([a,b]). stack([b]). stack([b,c]).\n";
const char* kHanoiExamples =
    "on(b,a). on(c,b). on(c,a).\n"
    "move(c,1,3). move(b,1,2). move(c,3,2).\n"
    "fromto(1,[a,b,c],c,3,[c]). fromto(1,[a,b],b,2,[b]). fromto(3,[c],c,2,[b,c]).\n";

}  // namespace

TEST_CASE("a Prolog clause set's bias directives find kb/bias/ beside kb/games.pl") {
  const std::string obs = write("pl/clauses.pl", std::string(":- ensure_loaded(bias/stacks).\n"
                                                             ":- ensure_loaded(bias/board_1d).\n") +
                                                     kHanoiFacts + kHanoiExamples);
  Run r({kb("games.pl"), obs});
  INFO(r.diags);
  CHECK_FALSE(r.s->diags.has_errors());
  CHECK(r.learned("on(A,B) :- greatersize(B,A)."));
  CHECK_FALSE(has(r.diags, "type predicate"));
  // Both bias files were read, each once: stacks' on/2 head and body modes and board_1d's
  // sixteen (eight of the thesis' targets, eight of the state-reading legal/4).
  CHECK(r.s->problem.modes.size() == 18);
}

TEST_CASE("a JSON clause set's bias directives are followed too, and modes come in bias order") {
  const std::string json = write("json/clauses.json", R"({
  "format": "onlooker-clauses",
  "version": 1,
  "directives": [
    {"f": "ensure_loaded", "args": [{"f": "/", "args": ["bias", "stacks"]}]},
    {"f": "ensure_loaded", "args": [{"f": "/", "args": ["bias", "board_1d"]}]}
  ],
  "background": [{"f": "piece", "args": ["a"]}, {"f": "piece", "args": ["b"]},
                 {"f": "size", "args": ["a", 50]}, {"f": "size", "args": ["b", 30]},
                 {"f": "colour", "args": ["a", "red"]}, {"f": "colour", "args": ["b", "red"]},
                 {"f": "x", "args": [1]}, {"f": "x", "args": [2]},
                 {"f": "stack", "args": [{"list": ["a", "b"]}]}, {"f": "stack", "args": [{"list": ["b"]}]}],
  "positive": [{"f": "on", "args": ["b", "a"]},
               {"f": "fromto", "args": [1, {"list": ["a", "b"]}, "b", 2, {"list": ["b"]}]}]
})");
  Run r({kb("games.pl"), json});
  INFO(r.diags);
  CHECK_FALSE(r.s->diags.has_errors());
  CHECK_FALSE(has(r.diags, "type predicate"));
  const auto& modes = r.s->problem.modes;
  REQUIRE(modes.size() >= 4);
  CHECK(modes[0].text == "modeh(*,on(+piece,+piece))");
  CHECK(modes[1].text == "modeb(*,on(+piece,+piece))");  // for legal/4 (stacks.pl)
  CHECK(modes[2].text == "modeh(*,move(+piece,+loc,+loc))");
  CHECK(modes[3].text == "modeh(*,fromto(+loc,+stack,+piece,+loc,+stack))");
}

TEST_CASE("a bias file that is nowhere to be found is an error naming where it was looked for") {
  const std::string obs = write("missing/clauses.pl", ":- ensure_loaded(bias/board_9d).\npiece(a).\n");
  Run r({kb("games.pl"), obs});
  CHECK(r.s->diags.has_errors());
  CHECK(has(r.diags, "consulted file 'bias/board_9d' not found"));
  CHECK(has(r.diags, (fs::path(kb("games.pl")).parent_path() / "bias" / "board_9d").string()));
}

TEST_CASE("every kb/bias file declares type predicates for its head modes' types") {
  // 2-D: chess-like observations on a 2 x 2 board.
  const std::string obs = write("twod/clauses.pl",
                                ":- ensure_loaded(bias/board_2d).\n"
                                "piece(n). x(1). x(2). y(1). y(2). colour(n,orange). size(n,30). height(n,40).\n"
                                "stack([n]).\n"
                                "move(n,pos(1,1),pos(2,2)). move(n,pos(2,2),pos(1,1)).\n"
                                "fromto(pos(1,1),[n],n,pos(2,2),[n]). fromto(pos(2,2),[n],n,pos(1,1),[n]).\n");
  Run r({kb("games.pl"), obs});
  INFO(r.diags);
  CHECK_FALSE(r.s->diags.has_errors());
  CHECK_FALSE(has(r.diags, "type predicate"));
}
