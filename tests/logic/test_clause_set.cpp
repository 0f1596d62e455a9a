// Clause sets: Progol-convention .pl reading, the JSON codec, error paths, and lossless
// round trips (.pl -> set -> .json -> set -> .pl).
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "onlooker/logic/clause_set.hpp"
#include "onlooker/logic/writer.hpp"

using namespace onlooker::logic;

namespace {

const char* kHanoi = R"(% Towers of Hanoi, CProgol style
:- set(noise, 0)?
:- set(c, 3).
:- modeh(1, on(+disc, +disc))?
:- modeb(*, greatersize(+disc, -disc)).
:- determination(on/2, greatersize/2).
:- dynamic seen/1.
greatersize(b, a).
greatersize(c, b).
greatersize(X, Y) :- bigger(X, Z), greatersize(Z, Y).
on(a, b).
on(b, c).
:- on(c, a).
p(X) :- X = [1, 2.0, 'a b' | _], \+ q(X), !, ( a -> b ; c ).
q(-1, - 1, 1.0e10, "ab", f(-), 0'a, [], {x, y}, 'it''s', -(-)).
)";

std::string text_of(const ClauseSet& s, ast::NodeId id) {
  OperatorTable ops;
  WriteOptions q;
  q.quoted = true;
  return term_to_string(s.arena, id, ops, q);
}

std::string json_errors(const std::string& json) {
  Diagnostics d;
  clause_set_from_json(json, "x.json", d);
  std::string out;
  for (const Diagnostic& e : d.all()) {
    if (e.severity != Severity::Error) continue;
    out += e.message;
    out += '\n';
  }
  return out;
}

std::string wrap(const std::string& body) {
  return R"({"format": "onlooker-clauses", "version": 1, )" + body + "}";
}

}  // namespace

TEST_CASE("clause sets: Progol conventions classify the clauses of a .pl file") {
  OperatorTable ops;
  Diagnostics d;
  ClauseSet s = clause_set_from_prolog(kHanoi, "hanoi.pl", ops, d);
  CHECK(d.empty());
  REQUIRE(s.settings.size() == 2);
  CHECK(s.settings[0].first == "noise");
  CHECK(text_of(s, s.settings[0].second) == "0");
  REQUIRE(s.modes.size() == 2);
  CHECK(s.modes[0].head);
  CHECK(s.modes[0].recall == 1);
  CHECK(text_of(s, s.modes[0].atom) == "on(+disc,+disc)");
  CHECK(s.modes[0].pos.line == 4);
  CHECK(!s.modes[1].head);
  CHECK(s.modes[1].recall == -1);
  REQUIRE(s.determinations.size() == 1);
  CHECK(text_of(s, s.determinations[0]) == "determination(on/2,greatersize/2)");
  REQUIRE(s.directives.size() == 1);
  CHECK(text_of(s, s.directives[0]) == "dynamic seen/1");
  REQUIRE(s.positives.size() == 2);
  CHECK(text_of(s, s.positives[1]) == "on(b,c)");
  REQUIRE(s.negatives.size() == 1);
  CHECK(text_of(s, s.negatives[0]) == "on(c,a)");
  REQUIRE(s.background.size() == 5);
  REQUIRE(s.background_pos.size() == 5);
  CHECK(s.background_pos[2].line == 10);
  CHECK(text_of(s, s.background[2]) == "greatersize(X,Y):-bigger(X,Z),greatersize(Z,Y)");
}

TEST_CASE("clause sets: modes may follow their examples; op/3 directives apply to later clauses") {
  OperatorTable ops;
  Diagnostics d;
  ClauseSet s = clause_set_from_prolog(
      "on(a,b).\n:- on(b,a).\n:- op(700, xfx, likes).\nmary likes wine.\n"
      ":- modeh(1, on(+d,+d)).\n",
      "t.pl", ops, d);
  CHECK(d.empty());
  CHECK(s.positives.size() == 1);
  CHECK(s.negatives.size() == 1);
  REQUIRE(s.background.size() == 1);
  CHECK(s.arena.is_compound(s.background[0], "likes", 2));
  REQUIRE(s.directives.size() == 1);
  CHECK(!ops.infix(intern("likes")));  // the caller's table is not changed
}

TEST_CASE("clause sets: malformed directives and syntax errors are reported with positions") {
  OperatorTable ops;
  Diagnostics d;
  ClauseSet s = clause_set_from_prolog(
      ":- modeh(0, on(+d)).\n:- modeb(1, 42).\n:- determination(on, x).\nbad(.\nok(1).\n", "t.pl",
      ops, d);
  REQUIRE(d.error_count() == 4);
  CHECK(d.all()[0].message == "modeh: recall must be a positive integer or `*`");
  CHECK(d.all()[0].loc.line == 1);
  CHECK(d.all()[1].message == "modeb: the template must be an atom or compound term");
  CHECK(d.all()[2].message == "determination/2 expects two Name/Arity indicators");
  CHECK(d.all()[3].loc.line == 4);
  CHECK(s.background.size() == 1);
}

TEST_CASE("clause sets: .pl -> set -> .json -> set -> .pl is lossless") {
  OperatorTable ops;
  Diagnostics d;
  ClauseSet s1 = clause_set_from_prolog(kHanoi, "hanoi.pl", ops, d);
  REQUIRE(d.empty());
  std::string pl1 = clause_set_to_prolog(s1, ops);
  std::string js1 = clause_set_to_json(s1);
  ClauseSet s2 = clause_set_from_json(js1, "hanoi.json", d);
  REQUIRE(d.empty());
  std::string pl2 = clause_set_to_prolog(s2, ops);
  CHECK(pl1 == pl2);
  ClauseSet s3 = clause_set_from_prolog(pl2, "again.pl", ops, d);
  REQUIRE(d.empty());
  CHECK(clause_set_to_json(s3) == js1);
  CHECK(clause_set_to_prolog(s3, ops) == pl1);
  // Spot checks of the encoding.
  CHECK(js1.find(R"({"f":"on","args":["a","b"]})") != std::string::npos);
  CHECK(js1.find(R"({"kind": "modeb", "recall": "*")") != std::string::npos);
  CHECK(js1.find(R"({"list":[1,2.0,"a b"],"tail":{"var":"_"}})") != std::string::npos);
  CHECK(js1.find(R"("head":{"f":"greatersize")") != std::string::npos);
  CHECK(js1.find(R"(10000000000.0)") != std::string::npos);
  CHECK(pl1.find("greatersize(X,Y) :-\n    bigger(X,Z),\n    greatersize(Z,Y).\n") != std::string::npos);
  CHECK(pl1.find("-(-).") == std::string::npos);  // a final symbol char never glues to the dot
}

TEST_CASE("clause sets: a `?` query of a modeh predicate stays a directive (found by fuzzing)") {
  OperatorTable ops;
  Diagnostics d;
  ClauseSet s = clause_set_from_prolog(":- modeh(1, on(+d,+d)).\non(c,a)?\n", "q.pl", ops, d);
  REQUIRE(s.directives.size() == 1);
  CHECK(s.negatives.empty());
  std::string pl = clause_set_to_prolog(s, ops);
  CHECK(pl.find(":- on(c,a)?\n") != std::string::npos);
  ClauseSet back = clause_set_from_prolog(pl, "q2.pl", ops, d);
  CHECK(d.empty());
  CHECK(back.directives.size() == 1);
  CHECK(back.negatives.empty());
}

TEST_CASE("clause sets: JSON keeps 1 and 1.0 apart, scopes variables per clause") {
  Diagnostics d;
  ClauseSet s = clause_set_from_json(
      wrap(R"("background": [{"f":"p","args":[1, 1.0, -0.0, {"var":"X"}, {"var":"X"}, {"var":"_"}, {"var":"_"}]},
                              {"f":"q","args":[{"var":"X"}]},
                              {"head": "r", "body": ["a", {"f":",","args":["b","c"]}, "d"]}],
              "positive": [{"f":"e","args":[{"list":[]}, {"list":["x"],"tail":{"var":"T"}}, {"float":"inf"}]}])"),
      "t.json", d);
  REQUIRE(d.empty());
  REQUIRE(s.background.size() == 3);
  const ast::Arena& a = s.arena;
  ast::NodeId p = s.background[0];
  CHECK(a.kind(a.arg(p, 0)) == ast::Kind::Int);
  CHECK(a.kind(a.arg(p, 1)) == ast::Kind::Float);
  CHECK(std::signbit(a.node(a.arg(p, 2)).real));
  CHECK(a.node(a.arg(p, 3)).var == a.node(a.arg(p, 4)).var);
  CHECK(a.node(a.arg(p, 5)).var != a.node(a.arg(p, 6)).var);
  CHECK(a.node(a.arg(s.background[1], 0)).var != a.node(a.arg(p, 3)).var);
  CHECK(text_of(s, s.background[2]) == "r:-a,(b,c),d");
  CHECK(text_of(s, s.positives[0]) == "e([],[x|T],1.0Inf)");
  std::string js = clause_set_to_json(s);
  CHECK(js.find(R"({"f":"p","args":[1,1.0,-0.0,{"var":"X"},{"var":"X"},{"var":"_"},{"var":"_"}]})") !=
        std::string::npos);
  CHECK(js.find(R"({"float":"inf"})") != std::string::npos);
  ClauseSet s2 = clause_set_from_json(js, "t2.json", d);
  CHECK(d.empty());
  CHECK(clause_set_to_json(s2) == js);
}

TEST_CASE("clause sets: sets from JSON without modes survive a .pl round trip") {
  // Observations have positives but no modeh; .pl tags such examples explicitly.
  Diagnostics d;
  std::string js = clause_set_to_json(clause_set_from_json(
      wrap(R"("background": ["fact", {"f":"on","args":["a","b"]}], "positive": [{"f":"move","args":[1,2]}],
              "negative": [{"f":"move","args":[2,1]}], "directives": [{"f":"dynamic","args":[{"f":"/","args":["x",1]}]}])"),
      "o.json", d));
  REQUIRE(d.empty());
  OperatorTable ops;
  ClauseSet s = clause_set_from_json(js, "o.json", d);
  std::string pl = clause_set_to_prolog(s, ops);
  CHECK(pl.find(":- example(pos,move(1,2)).") != std::string::npos);
  ClauseSet back = clause_set_from_prolog(pl, "o.pl", ops, d);
  CHECK(d.empty());
  CHECK(clause_set_to_json(back) == js);
  // With a modeh, a background fact of the head predicate is tagged instead.
  ClauseSet m = clause_set_from_json(
      wrap(R"("modes": [{"kind":"modeh","recall":1,"atom":{"f":"on","args":[{"f":"+","args":["d"]}]}}],
              "background": [{"f":"on","args":["a"]}], "positive": [{"f":"on","args":["b"]}])"),
      "m.json", d);
  REQUIRE(d.empty());
  std::string mpl = clause_set_to_prolog(m, ops);
  CHECK(mpl.find(":- background(on(a)).") != std::string::npos);
  ClauseSet mback = clause_set_from_prolog(mpl, "m.pl", ops, d);
  CHECK(clause_set_to_json(mback) == clause_set_to_json(m));
}

TEST_CASE("clause sets: JSON errors name the path; syntax errors give line and column") {
  CHECK(json_errors(R"({"format": "other", "version": 1})") ==
        "format: expected \"onlooker-clauses\", found \"other\"\n");
  CHECK(json_errors(R"({"version": 1})") == "format: expected \"onlooker-clauses\" (key missing)\n");
  CHECK(json_errors(R"({"format": "onlooker-clauses", "version": 2})") ==
        "version: unsupported version 2; this build reads version 1\n");
  CHECK(json_errors("[1]") == "the top level must be a JSON object, found an array\n");
  CHECK(json_errors(wrap(R"("background": ["ok", {"f":"p","args":[1, {"f":"q","args":[]}]}])")) ==
        "background[1].args[1].args: \"args\" must be a non-empty array (write an atom as a plain "
        "string)\n");
  CHECK(json_errors(wrap(R"("positive": [{"f":"p","args":[true]}])")) ==
        "positive[0].args[0]: expected a term (string, number or object), found a boolean\n");
  CHECK(json_errors(wrap(R"("positive": [{"var":"x"}])")) ==
        "positive[0].var: `x` is not a variable name (capital letter or _ first)\n");
  CHECK(json_errors(wrap(R"("positive": [18446744073709551615])")) ==
        "positive[0]: integer too large (terms hold 64-bit integers)\n");
  CHECK(json_errors(wrap(R"("positive": [{"list":[], "tail":"x"}])")) ==
        "positive[0].list: a list with a \"tail\" needs at least one item\n");
  CHECK(json_errors(wrap(R"("background": [{"head":"p","body":[]}])")) ==
        "background[0].body: \"body\" must be a non-empty array of goals\n");
  CHECK(json_errors(wrap(R"("modes": [{"kind":"mode","atom":"p"}])")) ==
        "modes[0].kind: expected \"modeh\" or \"modeb\"\n");
  CHECK(json_errors(wrap(R"("modes": [{"kind":"modeh","recall":0,"atom":"p"}])")) ==
        "modes[0].recall: expected a positive integer or \"*\"\n");
  CHECK(json_errors(wrap(R"("determinations": [{"target":{"name":"p","arity":1},"body":"q"}])")) ==
        "determinations[0].body: expected {\"name\": STRING, \"arity\": N}\n");
  CHECK(json_errors(wrap(R"("settings": [{"name":"noise"}])")) ==
        "settings[0]: a setting is {\"name\": NAME, \"value\": TERM}\n");
  CHECK(json_errors(wrap(R"("background": {"a": 1})")) == "background: expected an array, found an object\n");
  Diagnostics d;
  clause_set_from_json("{\n  \"format\": \"onlooker-clauses\",\n  \"version\": 1,\n  \"background\": [1,,2]\n}",
                       "bad.json", d);
  REQUIRE(d.error_count() == 1);
  CHECK(d.all()[0].loc.file == "bad.json");
  CHECK(d.all()[0].loc.line == 4);
  CHECK(d.all()[0].loc.col == 20);
  CHECK(d.all()[0].message ==
        "JSON syntax error: syntax error while parsing value - unexpected ','; expected '[', '{', "
        "or a literal");
  CHECK(d.all()[0].source_line == "  \"background\": [1,,2]");
  // Unknown top-level keys are warnings, and bad items do not stop the others.
  Diagnostics d2;
  ClauseSet s = clause_set_from_json(wrap(R"("extra": 1, "positive": ["a", null, "b"])"), "w.json", d2);
  CHECK(d2.error_count() == 1);
  CHECK(d2.all().size() == 2);
  CHECK(s.positives.size() == 2);
}

TEST_CASE("clause sets: deep JSON terms are an error, not a crash") {
  std::string deep;
  for (int i = 0; i < 20000; ++i) deep += R"({"f":"s","args":[)";
  deep += "0";
  for (int i = 0; i < 20000; ++i) deep += "]}";
  CHECK(json_errors(wrap(R"("positive": [)" + deep + "]")).find("term too deeply nested") !=
        std::string::npos);
  std::string long_list = R"({"list":[)";
  for (int i = 0; i < 100000; ++i) long_list += i ? ",1" : "1";
  long_list += "]}";
  Diagnostics d;
  ClauseSet s = clause_set_from_json(wrap(R"("positive": [)" + long_list + "]"), "l.json", d);
  CHECK(d.empty());
  std::string js = clause_set_to_json(s);
  CHECK(js.size() > 200000);
}
