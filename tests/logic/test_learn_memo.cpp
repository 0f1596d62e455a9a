// The literal memo's walk against the engine's proofs, at every inference limit.
#include <doctest/doctest.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "onlooker/logic/atoms.hpp"
#include "onlooker/logic/engine.hpp"
#include "onlooker/logic/learn/engine_prover.hpp"
#include "onlooker/logic/learn/memo.hpp"

using namespace onlooker::logic;
using namespace onlooker::logic::learn;

namespace {

// e1 has four p-answers and two r-answers, none of which s holds for; e2 has three
// p-answers, s holds for its third r-answer, t for the third p-answer only.
const char* kBackground =
    "p(e1,b1). p(e1,b2). p(e1,b3). p(e1,b4). p(e2,b1). p(e2,b2). p(e2,b3).\n"
    "r(e1,c1). r(e1,c2). r(e2,c1). r(e2,c2). r(e2,c3).\n"
    "s(C) :- u(C), v(C).\nu(c1). u(c2). u(c3). v(c3).\n"
    "t(B) :- w(B).\nw(b3). w(b9).\n";

Pat lit(const char* name, std::vector<Pat> args) { return Pat::structure(intern(name), std::move(args)); }

}  // namespace

TEST_CASE("the memo's walk gives the engine's verdict at every inference limit") {
  // Bodies whose later literals do not read what p/2 binds (the walk of the rest stands
  // for every p-answer) and bodies where they do, or do only on some paths.
  const Pat A = Pat::var(0), B = Pat::var(1), C = Pat::var(2);
  const std::vector<std::vector<Pat>> bodies = {
      {lit("p", {A, B}), lit("r", {A, C}), lit("s", {C})},
      {lit("p", {A, B}), lit("r", {A, C}), lit("s", {C}), lit("t", {B})},
      {lit("p", {A, B}), lit("t", {B}), lit("r", {A, C}), lit("s", {C})},
      {lit("r", {A, C}), lit("p", {A, B}), lit("s", {C}), lit("t", {B})},
  };
  size_t decided = 0, limits = 0, proved = 0, failed = 0;
  for (uint64_t limit = 1; limit <= 80; ++limit) {
    ProofLimits pl;
    pl.inferences = limit;
    auto program = std::make_shared<Program>();
    EngineProver prover(program, pl, 1);
    Diagnostics d;
    REQUIRE(prover.engine().consult_string(kBackground, "<memo>", d));
    TermBank bank;
    LiteralMemo memo(prover, bank, pl);
    REQUIRE(memo.usable());
    for (const auto& body : bodies) {
      Clause c;
      c.head = lit("h", {A});
      c.body = body;
      std::vector<TermId> examples;
      for (const char* e : {"e1", "e2"}) {
        std::vector<TermId> args = {bank.atom(e)};
        examples.push_back(bank.compound(intern("h"), args));
      }
      std::vector<Proof> engine;
      prover.test(c, examples, bank, engine);
      std::vector<const Pat*> ptrs;
      for (const Pat& p : c.body) ptrs.push_back(&p);
      const LiteralMemo::Body mb = memo.prepare(ptrs, {true, false, false});
      for (size_t k = 0; k < examples.size(); ++k) {
        std::vector<TermId> values = {bank.atom(k == 0 ? "e1" : "e2"), UINT32_MAX, UINT32_MAX};
        std::optional<Proof> v = memo.covers(mb, values);
        CAPTURE(limit);
        CAPTURE(k);
        if (!v) continue;  // a success whose open calls may or may not fit: the engine decides
        CHECK(*v == engine[k]);
        ++decided;
        limits += *v == Proof::Limit;
        proved += *v == Proof::Proved;
        failed += *v == Proof::Failed;
      }
    }
  }
  // Every kind of verdict was compared, and most walks decided.
  CHECK(limits > 0);
  CHECK(proved > 0);
  CHECK(failed > 0);
  CHECK(decided > 80 * 8 / 2);
}
