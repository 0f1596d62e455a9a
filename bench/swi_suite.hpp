// bench_prolog --swi-bench: SWI-Prolog's benchmark suite (github:SWI-Prolog/bench), each
// program in a fresh child process of `ilp run` and of `swipl`, CPU time and peak memory.
#pragma once

#include <string>
#include <vector>

namespace onlooker::bench {

struct SwiSuiteOptions {
  std::string dir;           // the suite's checkout (or its programs/ folder)
  std::string programs_dir;  // ours: bench/programs (driver and count loop in swi/)
  std::string ilp;           // our engine's command-line program
  std::string swipl = "swipl";
  bool no_swipl = false;
  double factor = 1.0;       // scales the suite's iteration counts, as run.pl's run(Factor)
  int repeat = 3;            // timed runs inside each process; the least counts
  double budget = 60;        // CPU seconds of timed runs per program on ours; fewer iterations past it
  double timeout = 900;      // wall seconds per child process before it is killed
  std::vector<std::string> only;
};

/// The suite's program names in table order (the `--swi-only` choices).
std::vector<std::string> swi_suite_programs();

/// Runs the suite and prints the Markdown table to standard output; returns the exit code.
int run_swi_suite(const SwiSuiteOptions& o);

}  // namespace onlooker::bench
