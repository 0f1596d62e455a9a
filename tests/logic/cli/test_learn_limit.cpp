// `ilp learn --node-limit N` and `--time-limit SECONDS` through the real CLI: a run a limit
// stops exits 3, says on stderr which limit stopped it (also with --quiet), and still writes
// the theory so far to -o, a file `ilp check` accepts; a run within its limits exits 0 and
// writes what the unlimited run writes. The time limit used is far below what the problem
// needs (a microsecond for kb/chess.pl), so no assertion depends on the machine's speed.
#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "onlooker/logic/files.hpp"

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::string text;
  onlooker::logic::read_whole_file(p.string(), text);
  return text;
}

struct Result {
  int status = -1;  // exit status
  std::string err;  // stderr
};

fs::path work_dir() {
  fs::path dir = fs::temp_directory_path() / ("onlooker_learn_limit_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

// Runs `ilp ARGS`, stderr to a file.
Result ilp(const std::string& args, const std::string& tag) {
  const fs::path err = work_dir() / (tag + ".err");
  const std::string cmd =
      std::string("'") + ONLOOKER_ILP + "' " + args + " > /dev/null 2> '" + err.string() + "'";
  const int rc = std::system(cmd.c_str());
  Result r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.err = slurp(err);
  return r;
}

const std::string kChess = std::string("'") + ONLOOKER_SOURCE_DIR + "/kb/chess.pl'";

}  // namespace

TEST_CASE("ilp learn --node-limit: exit 3, the message, and the theory so far in -o") {
  const fs::path out = work_dir() / "nodes.pl";
  fs::remove(out);
  Result r = ilp("learn " + kChess + " --node-limit 100 -q -o '" + out.string() + "'", "nodes");
  CHECK(r.status == 3);
  CHECK(r.err.find("ilp learn: stopped by the node budget (total_nodes=100) before learning "
                   "finished; the theory so far") != std::string::npos);
  REQUIRE(fs::exists(out));
  const std::string theory = slurp(out);
  CHECK(theory.find("% note: learning stopped at total_nodes=100") != std::string::npos);
  CHECK(theory.find("% uncovered positives") != std::string::npos);
  CHECK(ilp("check '" + out.string() + "'", "nodes_check").status == 0);
}

TEST_CASE("ilp learn --time-limit: exit 3, the message, and a valid theory in -o") {
  const fs::path out = work_dir() / "time.pl";
  fs::remove(out);
  Result r = ilp("learn " + kChess + " --time-limit 0.000001 -o '" + out.string() + "'", "time");
  CHECK(r.status == 3);
  CHECK(r.err.find("ilp learn: stopped by the time limit (timelimit=1e-06 s)") !=
        std::string::npos);
  CHECK(r.err.find("was written to " + out.string()) != std::string::npos);
  REQUIRE(fs::exists(out));
  CHECK(ilp("check '" + out.string() + "'", "time_check").status == 0);
}

TEST_CASE("ilp learn within its limits: exit 0 and the unlimited run's theory") {
  const fs::path plain = work_dir() / "plain.pl", limited = work_dir() / "limited.pl";
  CHECK(ilp("learn " + kChess + " -q -o '" + plain.string() + "'", "plain").status == 0);
  Result r = ilp("learn " + kChess + " -q --time-limit 1000000 --node-limit 100000000 -o '" +
                     limited.string() + "'",
                 "limited");
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  CHECK(slurp(limited) == slurp(plain));
}

TEST_CASE("ilp learn --time-limit: a value outside the setting's domain is an input error") {
  Result r = ilp("learn " + kChess + " --time-limit -5", "bad");
  CHECK(r.status == 1);
  CHECK(r.err.find("timelimit") != std::string::npos);
}
