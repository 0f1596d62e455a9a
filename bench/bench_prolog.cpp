// bench_prolog: the engine's speed and memory against SWI-Prolog, in one run.
//
// Runs the classic programs of bench/programs/ (nrev, queens, tak, zebra, crypt, deriv;
// dbupdate and sieve for the dynamic database)
// with our engine in-process (Engine::query on bench(N)) and with `swipl` as a child
// process on the same files and the same N, then prints a Markdown table: seconds per
// system, the ratio ours/SWI, the geometric mean of the non-nrev ratios, LIPS on nrev30
// and the memory a 1,000,000-element list takes. A benchmark, never a pass/fail test.
#include <CLI/CLI.hpp>

#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "onlooker/logic/engine.hpp"
#include "swi_suite.hpp"

using namespace onlooker::logic;

namespace {

#ifndef ONLOOKER_BENCH_PROGRAMS
#define ONLOOKER_BENCH_PROGRAMS "bench/programs"
#endif

constexpr double kNrevInferences = 496;  // logical inferences of one nrev30 call

struct Options {
  std::string programs_dir = ONLOOKER_BENCH_PROGRAMS;
  std::string swipl = "swipl";
  bool no_swipl = false;
  double seconds = 1.0;
  int repeat = 3;
  std::vector<std::string> only;
  bool no_memory = false;
};

// Process CPU seconds (user + system). CPU time rather than wall time, because the
// machines this runs on are often shared and a descheduled process is not a slow one.
double cpu_now() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + double(ts.tv_nsec) * 1e-9;
}

// Runs a goal once to its first solution in `engine`; returns CPU seconds, or nullopt
// (with a message on stderr) if it failed or raised.
std::optional<double> time_goal(Engine& engine, const std::string& goal) {
  double t0 = cpu_now();
  Query q = engine.query(goal);
  bool ok = q.next();
  double t1 = cpu_now();
  if (!ok) {
    std::cerr << "bench_prolog: our engine: goal " << goal << " "
              << (q.outcome() == Outcome::Error ? "raised " + q.error_text() : std::string("failed"))
              << "\n";
    return std::nullopt;
  }
  return t1 - t0;
}

// The least CPU time of `repeat` runs of `goal`.
std::optional<double> best_of(Engine& engine, const std::string& goal, int repeat) {
  std::optional<double> best;
  for (int i = 0; i < repeat; ++i) {
    auto t = time_goal(engine, goal);
    if (!t) return std::nullopt;
    if (!best || *t < *best) best = t;
  }
  return best;
}

// Single-quotes a string for /bin/sh.
std::string shell_quote(const std::string& s) {
  std::string r = "'";
  for (char c : s) r += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return r + "'";
}

// Runs `swipl -q -g GOAL -t halt FILE` and returns its standard output, or nullopt.
std::optional<std::string> run_swipl(const Options& o, const std::string& file,
                                     const std::string& goal) {
  // Options go before the file: swipl passes whatever follows the script to it as argv.
  std::string cmd = shell_quote(o.swipl) + " -q -g " + shell_quote(goal) + " -t halt " +
                    shell_quote(file) + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return std::nullopt;
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  int rc = pclose(p);
  if (rc != 0) {
    std::cerr << "bench_prolog: swipl exited with " << rc << " on " << file << ":\n" << out;
    return std::nullopt;
  }
  return out;
}

struct SwiTimes {
  double run = 0;   // bench(N)
  double loop = 0;  // the empty between/fail loop of N iterations
};

// Checks verify/0, then times bench(N) and the bare loop inside one swipl process: the
// least process CPU time of `repeat` runs each, like ours.
std::optional<SwiTimes> time_swipl(const Options& o, const std::string& file, uint64_t n) {
  std::string ns = std::to_string(n), rs = std::to_string(o.repeat);
  std::string goal =
      "( verify -> true ; format('verify/0 failed~n'), halt(1) ), garbage_collect, "
      "findall(D, (between(1, " + rs + ", _), statistics(process_cputime, T0), bench(" + ns +
      "), statistics(process_cputime, T1), D is T1 - T0), Ds), min_list(Ds, R), "
      "findall(D, (between(1, " + rs + ", _), statistics(process_cputime, T0), "
      "(between(1, " + ns + ", _), fail ; true), statistics(process_cputime, T1), "
      "D is T1 - T0), Ls), min_list(Ls, L), format('~12f ~12f~n', [R, L])";
  auto out = run_swipl(o, file, goal);
  if (!out) return std::nullopt;
  SwiTimes t;
  std::istringstream in(*out);
  if (!(in >> t.run >> t.loop)) {
    std::cerr << "bench_prolog: unexpected swipl output on " << file << ":\n" << *out;
    return std::nullopt;
  }
  return t;
}

struct Row {
  std::string name;
  uint64_t iterations = 0;
  double ours = 0, ours_loop = 0;
  std::optional<SwiTimes> swi;
};

// Chooses N so that bench(N) runs about `seconds` on our engine, then times it.
std::optional<Row> run_program(const Options& o, const std::string& name) {
  std::string file = o.programs_dir + "/" + name + ".pl";
  Engine engine;
  Diagnostics diags;
  if (!engine.consult_file(file, diags)) {
    diags.print(std::cerr);
    return std::nullopt;
  }
  if (!time_goal(engine, "verify")) {
    std::cerr << "bench_prolog: " << name << ": verify/0 failed on our engine\n";
    return std::nullopt;
  }
  Row row;
  row.name = name;
  uint64_t n = 1;
  double t = 0;
  for (;;) {
    auto tn = time_goal(engine, "bench(" + std::to_string(n) + ")");
    if (!tn) return std::nullopt;
    t = *tn;
    if (t >= o.seconds * 0.25 || n >= (uint64_t(1) << 40)) break;
    n *= t < o.seconds * 0.01 ? 16 : 4;
  }
  if (t < o.seconds) n = static_cast<uint64_t>(std::ceil(n * o.seconds / std::max(t, 1e-9)));
  auto run = best_of(engine, "bench(" + std::to_string(n) + ")", o.repeat);
  auto loop = best_of(engine, "between(1, " + std::to_string(n) + ", _), fail ; true", o.repeat);
  if (!run || !loop) return std::nullopt;
  row.iterations = n;
  row.ours = *run;
  row.ours_loop = *loop;
  if (!o.no_swipl) row.swi = time_swipl(o, file, n);
  return row;
}

// Resident set size of this process in KiB (Linux /proc/self/status VmRSS).
long rss_kib() {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

struct Memory {
  std::string goal;
  double ours_bisect_bytes = 0;  // smallest heap limit under which the goal succeeds
  double ours_rss_bytes = 0;     // VmRSS growth while the list is alive
  std::optional<double> swi_bytes;
};

// Goals that leave a 1,000,000-element list in L.
const std::vector<std::string> kMillionLists = {
    "numlist(1, 1000000, L)", "length(L, 1000000)", "findall(X, between(1, 1000000, X), L)"};

// Memory for a 1,000,000-element list built by `goal`: for our engine by bisection on
// Limits::heap_cells (exact term storage, everything the goal allocates on the heap) and by
// VmRSS growth; for SWI by statistics(globalused) growth (its global stack).
Memory measure_memory(const Options& o, const std::string& goal) {
  Memory m;
  m.goal = goal;
  {
    Engine engine;
    long before = rss_kib();
    Query q = engine.query(goal);
    if (q.next()) m.ours_rss_bytes = double(rss_kib() - before) * 1024;
  }
  Engine engine;
  uint64_t lo = 1, hi = uint64_t(1) << 27;  // lo fails, hi succeeds
  auto fits = [&](uint64_t cells) {
    Limits lim;
    lim.heap_cells = cells;
    Query q = engine.query(goal, lim);
    return q.next();
  };
  if (fits(hi)) {
    while (hi - lo > hi / 1000) {
      uint64_t mid = lo + (hi - lo) / 2;
      (fits(mid) ? hi : lo) = mid;
    }
    m.ours_bisect_bytes = double(hi) * 8;
  }
  if (!o.no_swipl) {
    std::string tmp = "/tmp/bench_prolog_empty_" + std::to_string(getpid()) + ".pl";
    { std::ofstream(tmp) << "% empty\n"; }
    auto out = run_swipl(o, tmp,
                         "garbage_collect, statistics(globalused, G0), " + goal +
                             ", statistics(globalused, G1), D is G1 - G0, format('~d~n', [D]), "
                             "length(L, _)");
    std::remove(tmp.c_str());
    double d;
    if (out && (std::istringstream(*out) >> d)) m.swi_bytes = d;
  }
  return m;
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

std::string mlips(double lips) { return fixed(lips / 1e6, 1) + " M"; }

#ifndef ONLOOKER_BENCH_ILP
#define ONLOOKER_BENCH_ILP "ilp"
#endif

// The options of the SWI-Prolog suite run (bench_prolog --swi-bench DIR, swi_suite.cpp).
void add_swi_suite_options(CLI::App& app, onlooker::bench::SwiSuiteOptions& s) {
  s.ilp = ONLOOKER_BENCH_ILP;
  app.add_option("--swi-bench", s.dir,
                 "run SWI-Prolog's benchmark suite from this checkout of "
                 "github:SWI-Prolog/bench (or its programs/ folder) instead, each program "
                 "in a child process of `ilp run` and of swipl; CPU time and peak memory");
  app.add_option("--factor", s.factor, "--swi-bench: scale the suite's iteration counts")
      ->check(CLI::PositiveNumber);
  app.add_option("--ilp", s.ilp, "--swi-bench: our engine's `ilp` program");
  app.add_option("--timeout", s.timeout, "--swi-bench: wall seconds per child process")
      ->check(CLI::PositiveNumber);
  app.add_option("--budget", s.budget,
                 "--swi-bench: CPU seconds of timed runs per program on our engine; a program "
                 "estimated (over a probe loop) to take longer runs fewer iterations, on both "
                 "systems; 0: no limit")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--swi-only", s.only, "--swi-bench: run just these programs (repeatable)")
      ->check(CLI::IsMember(onlooker::bench::swi_suite_programs()));
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{
      "Time the classic Prolog benchmarks (bench/programs/*.pl) on this engine and on "
      "SWI-Prolog in the same run and print a Markdown table of the figures."};
  app.footer(
      "Each program file defines bench(N), which runs its workload N times. N is chosen so\n"
      "that our engine takes about --seconds per program; SWI-Prolog runs the same N.\n"
      "Times are process CPU seconds of bench(N) alone (loading excluded), the least of\n"
      "--repeat runs. Each program's verify/0 must succeed first. nrev30 LIPS\n"
      "subtract the time of the empty between(1, N, _) loop. Memory: a 1,000,000-element\n"
      "list (numlist/3): ours by bisection on the query's heap limit, plus VmRSS growth;\n"
      "SWI's by statistics(globalused).\n"
      "Example:\n"
      "  bench_prolog --seconds 2\n"
      "  bench_prolog --only nrev --no-swipl     just our LIPS\n"
      "  bench_prolog --swi-bench bench          SWI-Prolog's suite from a clone of\n"
      "                                          github:SWI-Prolog/bench (docs/bench-prolog.md)");
  app.add_option("--programs", o.programs_dir, "folder of the benchmark .pl files");
  app.add_option("--swipl", o.swipl, "the SWI-Prolog executable");
  app.add_flag("--no-swipl", o.no_swipl, "run our engine only");
  app.add_option("--seconds", o.seconds, "target run time per program on our engine")
      ->check(CLI::PositiveNumber);
  app.add_option("--repeat", o.repeat, "timed runs per program and system; the least counts")
      ->check(CLI::PositiveNumber);
  app.add_option("--only", o.only, "run just these programs (repeatable)")
      ->check(CLI::IsMember({"nrev", "queens", "tak", "zebra", "crypt", "deriv", "dbupdate", "sieve"}));
  app.add_flag("--no-memory", o.no_memory, "skip the memory measurement");
  onlooker::bench::SwiSuiteOptions swi;
  add_swi_suite_options(app, swi);
  CLI11_PARSE(app, argc, argv);
  if (!swi.dir.empty()) {
    swi.programs_dir = o.programs_dir;
    swi.swipl = o.swipl;
    swi.no_swipl = o.no_swipl;
    swi.repeat = o.repeat;
    return onlooker::bench::run_swi_suite(swi);
  }

  std::vector<std::string> names = {"nrev", "queens", "tak", "zebra", "crypt", "deriv",
                                    "dbupdate", "sieve"};  // the last two: assert/retract
  if (!o.only.empty()) names = o.only;

  // Memory first, while the process has not yet touched much heap.
  std::vector<Memory> mems;
  if (!o.no_memory)
    for (const std::string& g : kMillionLists) mems.push_back(measure_memory(o, g));

  std::vector<Row> rows;
  int status = 0;
  for (const std::string& name : names) {
    auto r = run_program(o, name);
    if (!r) {
      status = 1;
      continue;
    }
    rows.push_back(*r);
  }

  std::cout << "| program | iterations | ours (CPU s) | SWI-Prolog (CPU s) | ours/SWI |\n"
            << "|---|---:|---:|---:|---:|\n";
  double log_sum = 0;
  int log_n = 0;
  for (const Row& r : rows) {
    std::cout << "| " << r.name << " | " << r.iterations << " | " << fixed(r.ours, 3) << " | ";
    if (r.swi) {
      double ratio = r.ours / r.swi->run;
      std::cout << fixed(r.swi->run, 3) << " | " << fixed(ratio, 2) << " |\n";
      if (r.name != "nrev" && r.name != "dbupdate" && r.name != "sieve") {  // the classic five
        log_sum += std::log(ratio);
        ++log_n;
      }
    } else {
      std::cout << "- | - |\n";
    }
  }
  if (log_n) std::cout << "| geometric mean (non-nrev) | | | | " << fixed(std::exp(log_sum / log_n), 2) << " |\n";
  std::cout << "\nRatios are time ours/SWI: below 1 we are faster.\n";

  for (const Row& r : rows) {
    if (r.name != "nrev") continue;
    double ours = kNrevInferences * r.iterations / std::max(r.ours - r.ours_loop, 1e-9);
    std::cout << "\n| nrev30 LIPS | ours | SWI-Prolog | ours/SWI speed |\n|---|---:|---:|---:|\n"
              << "| loop overhead subtracted | " << mlips(ours) << " | ";
    if (r.swi) {
      double swi = kNrevInferences * r.iterations / std::max(r.swi->run - r.swi->loop, 1e-9);
      std::cout << mlips(swi) << " | " << fixed(ours / swi, 2) << " |\n";
    } else {
      std::cout << "- | - |\n";
    }
    double gross = kNrevInferences * r.iterations / r.ours;
    std::cout << "| gross (loop included) | " << mlips(gross) << " | ";
    if (r.swi)
      std::cout << mlips(kNrevInferences * r.iterations / r.swi->run) << " | "
                << fixed(gross / (kNrevInferences * r.iterations / r.swi->run), 2) << " |\n";
    else
      std::cout << "- | - |\n";
  }

  if (!mems.empty()) {
    std::cout << "\n| bytes per list cell, 1,000,000-element list | ours: heap limit bisection | "
                 "ours: VmRSS growth | SWI-Prolog: globalused growth |\n|---|---:|---:|---:|\n";
    for (const Memory& m : mems) {
      // Bytes per element of the million = MB per million cells.
      std::cout << "| `" << m.goal << "` | "
                << (m.ours_bisect_bytes > 0 ? fixed(m.ours_bisect_bytes / 1e6, 1) : "> 1 GiB")
                << " | " << fixed(m.ours_rss_bytes / 1e6, 1) << " | "
                << (m.swi_bytes ? fixed(*m.swi_bytes / 1e6, 1) : "-") << " |\n";
    }
    std::cout << "\nBytes per cell = MB per million cells. The bisection counts every heap cell "
                 "the goal allocates (list and any garbage made building it); SWI's figure "
                 "is its global stack growth with the list alive.\n";
  }
  return status;
}
