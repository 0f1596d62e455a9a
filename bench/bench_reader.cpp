// bench_reader: clauses per second through the reader (and writer and JSON codec) on
// synthetic knowledge bases shaped like the learner's: many small ground facts, some rules.
// Prints figures; never pass/fail.
//
//   bench_reader [N]      N clauses (default 1000000; 3/4 facts, 1/4 rules)
//
// "read" accumulates every clause in one arena, so on a machine where first-touch page
// faults are slow it measures memory growth as much as parsing; "read/1" gives each
// clause a fresh arena.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include "onlooker/logic/clause_set.hpp"
#include "onlooker/logic/reader.hpp"
#include "onlooker/logic/writer.hpp"

using namespace onlooker::logic;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string make_facts(long n) {
  std::string s;
  s.reserve(static_cast<size_t>(n) * 28);
  for (long i = 0; i < n; ++i) {
    switch (i % 4) {
      case 0: s += "on(d" + std::to_string(i % 97) + ", d" + std::to_string(i % 89) + ").\n"; break;
      case 1: s += "colour(p" + std::to_string(i % 1000) + ", red).\n"; break;
      case 2: s += "pos(p" + std::to_string(i % 1000) + ", " + std::to_string(i % 8) + ", " +
                   std::to_string(i % 7) + ").\n"; break;
      default: s += "move(X, Y, Z) :- diff(Y, Z, -1), colour(X, blue).\n"; break;
    }
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  long n = argc > 1 ? std::atol(argv[1]) : 1000000;
  if (n <= 0) {
    std::fprintf(stderr, "usage: bench_reader [N]   (N facts, default 1000000)\n");
    return 2;
  }
  std::string text = make_facts(n);
  OperatorTable ops;

  // 1. Reader::next into one arena.
  {
    auto t0 = std::chrono::steady_clock::now();
    ast::Arena arena;
    Diagnostics diags;
    Reader r(text, "bench.pl", ops);
    ReadTerm t;
    long count = 0;
    while (r.next(arena, t, diags) == ReadStatus::Term) ++count;
    double s = seconds_since(t0);
    std::printf("read      %9ld clauses  %6.3f s  %8.0f clauses/s  %6.1f MB/s  (%zu nodes)\n", count,
                s, count / s, text.size() / s / 1e6, arena.size());
    if (diags.has_errors()) diags.print(std::cerr);
  }
  // 1b. A fresh arena per clause (how a consult that converts each clause to engine cells
  // reads): no growth of one huge arena, so this isolates the reader's own cost.
  {
    auto t0 = std::chrono::steady_clock::now();
    Diagnostics diags;
    Reader r(text, "bench.pl", ops);
    ReadTerm t;
    long count = 0;
    for (;;) {
      ast::Arena arena;
      if (r.next(arena, t, diags) != ReadStatus::Term) break;
      ++count;
    }
    double s = seconds_since(t0);
    std::printf("read/1    %9ld clauses  %6.3f s  %8.0f clauses/s  %6.1f MB/s  (arena per clause)\n",
                count, s, count / s, text.size() / s / 1e6);
  }
  // 2. writeq of every clause.
  {
    ast::Arena arena;
    Diagnostics diags;
    auto terms = read_all(text, "bench.pl", arena, ops, diags);
    WriteOptions q;
    q.quoted = true;
    auto t0 = std::chrono::steady_clock::now();
    std::string out;
    out.reserve(text.size());
    for (const ReadTerm& t : terms) {
      write_term(out, arena, t.term, ops, q);
      out += ".\n";
    }
    double s = seconds_since(t0);
    std::printf("writeq    %9zu clauses  %6.3f s  %8.0f clauses/s\n", terms.size(), s,
                terms.size() / s);
  }
  // 3. Clause set from .pl, to JSON, back from JSON.
  {
    auto t0 = std::chrono::steady_clock::now();
    Diagnostics diags;
    ClauseSet set = clause_set_from_prolog(text, "bench.pl", ops, diags);
    double s1 = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    std::string js = clause_set_to_json(set);
    double s2 = seconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    ClauseSet back = clause_set_from_json(js, "bench.json", diags);
    double s3 = seconds_since(t0);
    std::printf("set<-pl   %9zu clauses  %6.3f s  %8.0f clauses/s\n", set.background.size(), s1,
                set.background.size() / s1);
    std::printf("set->json %9zu clauses  %6.3f s  %8.0f clauses/s  (%.1f MB)\n",
                set.background.size(), s2, set.background.size() / s2, js.size() / 1e6);
    std::printf("set<-json %9zu clauses  %6.3f s  %8.0f clauses/s\n", back.background.size(), s3,
                back.background.size() / s3);
    if (diags.has_errors()) diags.print(std::cerr);
  }
  return 0;
}
