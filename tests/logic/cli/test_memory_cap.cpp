// `ilp run --memory MB` bounds the process's real memory. Programs that grow without end —
// findall/3 and bagof/3 over an endless generator (of atoms, integers, long code lists from
// atom_codes/2), a deep non-tail recursion, long lists built by length/2 and by a recursion — each
// run in a child process under a 64 MB cap: resource_error(memory) is raised and caught by catch/3,
// the engine goes on working after it (a findall of 1000 solutions and length/2 afterwards), and
// the child's peak resident memory (wait4's ru_maxrss) stays below the cap plus what the cap does
// not count (below). The peak is not checked under AddressSanitizer, whose shadow memory and
// quarantine inflate it.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#if defined(__SANITIZE_ADDRESS__)
#define ONLOOKER_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ONLOOKER_TEST_ASAN 1
#endif
#endif

namespace {

namespace fs = std::filesystem;

constexpr long kCapMb = 64;

const char* kProgram = R"PL(
d(N) :- N > 0, M is N - 1, d(M), true.
d(0).
mk(N, [N|T]) :- N > 0, !, M is N - 1, mk(M, T).
mk(_, []).
probe(G) :-
    catch((G, write(finished)), error(E, _), write(E)), nl,
    findall(y, between(1, 1000, _), L), length(L, N), write(N), nl.
)PL";

fs::path work_dir() {
  fs::path dir = fs::temp_directory_path() / ("onlooker_memory_cap_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct Child {
  int status = -1;
  std::string out;
  long peak_kb = 0;  // ru_maxrss (kilobytes on Linux)
};

// Runs `ilp run -q PROGRAM --memory CAP -g GOAL` in a child; its output and peak memory.
Child run_goal(const std::string& goal, const std::string& tag) {
  const fs::path prog = work_dir() / "prog.pl";
  if (!fs::exists(prog)) std::ofstream(prog) << kProgram;
  const fs::path out = work_dir() / (tag + ".out");
  const std::string cap = std::to_string(kCapMb);
  pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd < 0) ::_exit(126);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execl(ONLOOKER_ILP, ONLOOKER_ILP, "run", "-q", prog.c_str(), "--memory", cap.c_str(), "-g",
            goal.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int st = 0;
  rusage ru{};
  REQUIRE(::wait4(pid, &st, 0, &ru) == pid);
  Child c;
  c.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  c.out = slurp(out);
  c.peak_kb = ru.ru_maxrss;
  return c;
}

// What the cap does not count, beside the process as it starts (measured: `-g true`):
// the garbage collector's bitmaps (three words per 64 heap cells, 3/64 of the heap) and its
// trail map (half the trail's bytes) stay below an eighth of the cap; the heap pages kept
// resident above the heap's end (1 MiB at most), the margin for building the error term
// (512 KiB) and the small blocks (below 1 MiB each) reallocated by copying, six stacks
// with both copies alive for a moment, stay below 8 MiB.
long bound_kb(long baseline_kb) {
  return baseline_kb + kCapMb * 1024 * 9 / 8 + 8 * 1024;
}

void check_bounded(const std::string& goal, const std::string& tag, long baseline_kb) {
  CAPTURE(goal);
  Child c = run_goal("probe((" + goal + "))", tag);
  CHECK(c.status == 0);
  CHECK(c.out == "resource_error(memory)\n1000\n");
#ifndef ONLOOKER_TEST_ASAN
  CAPTURE(c.peak_kb);
  CHECK(c.peak_kb < bound_kb(baseline_kb));
#else
  (void)baseline_kb;
#endif
}

}  // namespace

TEST_CASE("ilp run --memory 64: endless growth raises resource_error(memory) within the cap") {
  Child base = run_goal("probe(true)", "baseline");
  REQUIRE(base.status == 0);
  REQUIRE(base.out == "finished\n1000\n");
  const long baseline_kb = base.peak_kb;
  CAPTURE(baseline_kb);

  SUBCASE("findall over repeat") {
    check_bounded("findall(x, repeat, _)", "findall", baseline_kb);
  }
  SUBCASE("findall of fresh integers") {
    check_bounded("findall(X, between(1, inf, X), _)", "findall_int", baseline_kb);
  }
  SUBCASE("bagof") {
    check_bounded("bagof(X, between(1, inf, X), _)", "bagof", baseline_kb);
  }
  SUBCASE("deep non-tail recursion") {
    check_bounded("d(100000000)", "deep", baseline_kb);
  }
  SUBCASE("length/2 of a long list") {
    check_bounded("length(L, 100000000), L = [_|_]", "length", baseline_kb);
  }
  SUBCASE("a long list built by a recursion") {
    check_bounded("mk(100000000, L), L = [_|_]", "mk", baseline_kb);
  }
  SUBCASE("findall of long code lists from atom_codes/2") {
    check_bounded(
        "length(L, 1000000), maplist(=(0'a), L), atom_codes(A, L), "
        "findall(C, (repeat, atom_codes(A, C)), _)",
        "codes", baseline_kb);
  }
}
