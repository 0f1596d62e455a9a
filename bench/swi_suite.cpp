// bench_prolog --swi-bench DIR: SWI-Prolog's classic benchmark programs on our engine and on
// swipl, each program in a fresh child process per system, so that the child's peak resident
// set size (wait4's ru_maxrss) is that program's peak memory.
//
// The programs are third-party and not in this repository: DIR is a checkout of
// github:SWI-Prolog/bench (or its programs/ folder). Both systems load our driver
// (bench/programs/swi/driver.pl) and the program file unchanged and run
// ob_bench(Clock, N, Repeats): N iterations of \+ \+ top, as the suite's run.pl does, with
// the suite's iteration count for the program (scaled by --factor); the driver prints the
// least CPU time of the loop and of the same loop over an empty goal, and the difference
// is the program's time. A benchmark: it prints figures, and a program that cannot run is a
// row saying why, never a test failure.
#include "swi_suite.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>
#include <thread>

namespace onlooker::bench {

namespace {

namespace fs = std::filesystem;

// One program of the table. `suite` programs come from the suite's programs/ folder; the
// others from ours (bench/programs/swi/). `iterations` are the suite's programs.pl counts
// (calibrated there for about 1 s each on SWI-Prolog 8.5.2 on an AMD 3950X).
struct SuiteProgram {
  const char* name;
  const char* file;  // base name without .pl
  bool suite;
  long iterations;
};

// The table's rows, in the order printed.
const SuiteProgram kPrograms[] = {
    {"boyer", "boyer", true, 47},
    {"browse", "browse", true, 32},
    {"chat_parser", "chat_parser", true, 128},
    {"derive", "derive", true, 279547},
    {"flatten", "flatten", true, 33146},
    {"log10", "log10", true, 1199682},
    {"mu", "mu", true, 23549},
    {"ops8", "ops8", true, 744744},
    {"poly_10", "poly_10", true, 420},
    {"prover", "prover", true, 21909},
    {"qsort", "qsort", true, 27207},
    {"query", "query", true, 4192},
    {"reducer", "reducer", true, 567},
    {"sendmore", "sendmore", true, 127},
    {"serialise", "serialise", true, 53129},
    {"sieve", "sieve", true, 56},
    {"simple_analyzer", "simple_analyzer", true, 1144},
    {"times10", "times10", true, 704988},
    {"unify", "unify", true, 8363},
    {"count", "count", false, 1},  // ours: count(0, 10^7), tail recursion
};

// What one child process did.
struct ChildRun {
  bool started = false;
  bool timed_out = false;
  int status = 0;         // wait status
  long max_rss_kib = 0;   // ru_maxrss
  std::string out, err;   // standard output and error
};

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A temporary file for a child's output; returns its path and an open descriptor.
std::pair<std::string, int> temp_file(const char* tag) {
  std::string pattern = (fs::temp_directory_path() / (std::string("bench_prolog_") + tag + "_XXXXXX")).string();
  std::vector<char> buf(pattern.begin(), pattern.end());
  buf.push_back('\0');
  int fd = mkstemp(buf.data());
  return {std::string(buf.data()), fd};
}

// Runs argv[0] with argv (searched in PATH), stdin from /dev/null, stdout and stderr to
// temporary files; kills it after `timeout` wall seconds. Peak RSS from wait4.
ChildRun run_child(const std::vector<std::string>& argv, double timeout) {
  ChildRun r;
  auto [out_path, out_fd] = temp_file("out");
  auto [err_path, err_fd] = temp_file("err");
  if (out_fd < 0 || err_fd < 0) {
    if (out_fd >= 0) close(out_fd), std::remove(out_path.c_str());
    if (err_fd >= 0) close(err_fd), std::remove(err_path.c_str());
    r.err = "cannot create a temporary file";
    return r;
  }
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  std::cout.flush();
  std::cerr.flush();
  pid_t pid = fork();
  if (pid == 0) {
    int in = open("/dev/null", O_RDONLY);
    if (in >= 0) dup2(in, 0);
    dup2(out_fd, 1);
    dup2(err_fd, 2);
    execvp(args[0], args.data());
    std::fprintf(stderr, "cannot run %s: %s\n", args[0], std::strerror(errno));
    _exit(127);
  }
  close(out_fd);
  close(err_fd);
  if (pid > 0) {
    r.started = true;
    auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
    rusage ru{};
    for (;;) {
      pid_t w = wait4(pid, &r.status, WNOHANG, &ru);
      if (w == pid) break;
      if (w < 0 && errno != EINTR) break;
      if (!r.timed_out && std::chrono::steady_clock::now() > deadline) {
        kill(pid, SIGKILL);
        r.timed_out = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    r.max_rss_kib = ru.ru_maxrss;
  }
  r.out = slurp(out_path);
  r.err += slurp(err_path);
  std::remove(out_path.c_str());
  std::remove(err_path.c_str());
  return r;
}

// One system's figures for one program.
struct Measure {
  std::optional<double> seconds;  // loop minus empty loop, least of the repeats
  long iterations = 0;            // the iterations run (the budget may lower them)
  double peak_mb = 0;             // peak RSS of the whole process, 10^6 bytes
  std::string failure;            // why there is no time
  std::string load_error;         // an error reported while loading, the run went on
};

// One line of text fit for a Markdown table cell.
std::string cell_text(std::string s, size_t max = 200) {
  for (char& c : s)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  std::string r;
  for (char c : s) {
    if (c == '|') r += '\\';
    r += c;
  }
  size_t b = r.find_first_not_of(' ');
  r = b == std::string::npos ? std::string() : r.substr(b);
  if (r.size() > max) r = r.substr(0, max - 3) + "...";
  return r;
}

// The first line of `text` that reports an error, if any, without its file:line:col:
// prefix (which names this machine's folders).
std::string first_error_line(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    for (const char* tag : {"error: ", "ERROR: "}) {
      size_t at = line.find(tag);
      if (at != std::string::npos) return line.substr(at);
    }
    if (line.find("rror") != std::string::npos) return line;
  }
  return "";
}

// Reads the driver's answer out of a child's run.
Measure interpret(const ChildRun& r) {
  Measure m;
  m.peak_mb = double(r.max_rss_kib) * 1024 / 1e6;
  m.load_error = first_error_line(r.err);
  if (!r.started) {
    m.failure = r.err;
    return m;
  }
  if (r.timed_out) {
    m.failure = "timeout (killed)";
    return m;
  }
  size_t p = r.out.find("ob_result(");
  if (p != std::string::npos) {
    // ob_result(Iterations, TopSeconds, EmptySeconds)
    const char* s = r.out.c_str() + p + std::strlen("ob_result(");
    double v[3];
    int got = 0;
    for (; got < 3; ++got) {
      char* end = nullptr;
      v[got] = std::strtod(s, &end);
      if (end == s || *end != (got < 2 ? ',' : ')')) break;
      s = end + 1;
    }
    if (got == 3) {
      m.iterations = std::lround(v[0]);
      m.seconds = std::max(v[1] - v[2], 0.0);
      return m;
    }
  }
  size_t f = r.out.find("ob_failed(");
  if (f != std::string::npos) {
    size_t e = r.out.find('\n', f);
    m.failure = r.out.substr(f, e == std::string::npos ? std::string::npos : e - f);
    if (!m.load_error.empty()) m.failure += "; loading: " + m.load_error;
    return m;
  }
  if (!m.load_error.empty()) {
    m.failure = m.load_error;
  } else if (WIFSIGNALED(r.status)) {
    m.failure = "killed by signal " + std::to_string(WTERMSIG(r.status));
  } else {
    std::istringstream in(r.err);
    std::string line;
    std::getline(in, line);
    m.failure = "exit status " + std::to_string(WEXITSTATUS(r.status)) + (line.empty() ? "" : ": " + line);
  }
  return m;
}

std::string fixed(double v, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

bool is_file(const std::string& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

}  // namespace

std::vector<std::string> swi_suite_programs() {
  std::vector<std::string> names;
  for (const SuiteProgram& p : kPrograms) names.push_back(p.name);
  return names;
}

int run_swi_suite(const SwiSuiteOptions& o) {
  std::string suite_dir = o.dir;
  if (is_file(o.dir + "/programs/boyer.pl")) suite_dir = o.dir + "/programs";
  if (!is_file(suite_dir + "/boyer.pl")) {
    std::cerr << "bench_prolog: " << o.dir
              << " is not a checkout of github:SWI-Prolog/bench (no programs/boyer.pl)\n";
    return 2;
  }
  std::string ours_dir = o.programs_dir + "/swi";
  std::string driver = ours_dir + "/driver.pl";
  if (!is_file(driver)) {
    std::cerr << "bench_prolog: no driver " << driver << " (see --programs)\n";
    return 2;
  }
  std::string reps = std::to_string(o.repeat);

  auto goal = [&](const char* clock, long n, double budget) {
    return std::string("ob_bench(") + clock + ", " + std::to_string(n) + ", " + reps + ", " +
           fixed(budget, 3) + ")";
  };
  auto ours = [&](const std::string& file, long n, double budget) {
    return interpret(
        run_child({o.ilp, "run", "-q", driver, file, "-g", goal("cputime", n, budget)}, o.timeout));
  };
  auto swi = [&](const std::string& file, long n, double budget) {
    return interpret(run_child(
        {o.swipl, "-q", "-g", goal("process_cputime", n, budget), "-t", "halt", driver, file},
        o.timeout));
  };

  std::cout << "| program | iterations | ours (CPU s) | SWI-Prolog (CPU s) | ours/SWI | ours peak MB "
               "| SWI peak MB | notes |\n|---|---:|---:|---:|---:|---:|---:|---|\n";

  // The systems started with the driver and a program whose top/0 is `true`: the floor
  // under every peak figure.
  {
    std::string empty = ours_dir + "/empty.pl";
    Measure a = ours(empty, 1, 0);
    std::optional<Measure> b;
    if (!o.no_swipl) b = swi(empty, 1, 0);
    std::cout << "| (start-up: empty top/0) | 1 | - | - | - | " << fixed(a.peak_mb, 1) << " | "
              << (b ? fixed(b->peak_mb, 1) : "-") << " | process floor |\n";
  }

  double log_sum = 0;
  int log_n = 0;
  for (const SuiteProgram& p : kPrograms) {
    if (!o.only.empty() && std::find(o.only.begin(), o.only.end(), p.name) == o.only.end())
      continue;
    std::string file = (p.suite ? suite_dir : ours_dir) + "/" + p.file + ".pl";
    long n = p.suite ? std::max(1L, std::lround(double(p.iterations) * o.factor)) : p.iterations;
    if (!is_file(file)) {
      std::cout << "| " << p.name << " | " << n << " | - | - | - | - | - | fails: "
                << cell_text(file + " not found") << " |\n";
      continue;
    }
    std::cerr << "bench_prolog: " << p.name << " (" << n << " iterations) ..." << std::flush;
    // Ours first, within the budget; SWI then runs the same number of iterations.
    Measure a = ours(file, n, o.budget);
    std::vector<std::string> notes;
    long used = a.seconds ? a.iterations : n;
    if (used != n)
      notes.push_back("iterations cut from " + std::to_string(n) + " to keep ours within " +
                      fixed(o.budget, 0) + " CPU s");
    std::optional<Measure> b;
    if (!o.no_swipl) b = swi(file, used, a.seconds ? 0 : o.budget);
    std::cerr << " done\n";
    std::cout << "| " << p.name << " | " << (b && b->seconds && !a.seconds ? b->iterations : used)
              << " | ";
    if (!a.seconds) notes.push_back("fails: " + cell_text(a.failure));
    else if (!a.load_error.empty()) notes.push_back("ours, loading: " + cell_text(a.load_error));
    if (b && !b->seconds) notes.push_back("SWI fails: " + cell_text(b->failure));

    std::cout << (a.seconds ? fixed(*a.seconds, 3) : "-") << " | "
              << (b && b->seconds ? fixed(*b->seconds, 3) : "-") << " | ";
    if (a.seconds && b && b->seconds && *b->seconds > 0) {
      double ratio = *a.seconds / *b->seconds;
      std::cout << fixed(ratio, 2);
      if (*a.seconds > 0) {
        log_sum += std::log(ratio);
        ++log_n;
      }
    } else {
      std::cout << "-";
    }
    std::cout << " | " << fixed(a.peak_mb, 1) << " | " << (b ? fixed(b->peak_mb, 1) : "-") << " | ";
    for (size_t i = 0; i < notes.size(); ++i) std::cout << (i ? "; " : "") << notes[i];
    std::cout << " |\n";
  }
  if (log_n)
    std::cout << "| geometric mean (" << log_n << " programs) | | | | "
              << fixed(std::exp(log_sum / log_n), 2) << " | | | |\n";
  std::cout << "\nTimes: process CPU seconds of N iterations of `\\+ \\+ top` minus the same loop "
               "over an empty goal, least of "
            << o.repeat << (o.repeat == 1 ? " run" : " runs") << " in one process (loading excluded). Peak MB: the child "
               "process's peak resident set size (ru_maxrss), start-up and loading included. "
               "Ratios below 1: we are faster.\n";
  return 0;
}

}  // namespace onlooker::bench
