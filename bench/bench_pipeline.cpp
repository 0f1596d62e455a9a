// bench_pipeline: the whole pipeline at full size (640x480, human pace) on each game, as
// separate processes — games render, vision extract, ilp learn, games check, games play —
// with the wall time of every stage, so the slowest stage is visible. Figures, not a test.
//   bench_pipeline [--out DIR] [--only GAME] [--keep]
// With --matrix N it runs render -> extract -> learn -> check on N recorder configurations
// drawn by the vision matrix's generator (tests/vision_matrix/matrix_configs.cpp, the same
// seeded sample bench_vision_matrix checks against the truth) and prints, per configuration,
// by failure class, by game and by factor, how often the learned rules are the true ones
// (tests/e2e/expected/), by two measures: syntactically (theory_equal: the same clauses) and
// semantically (games check: precision and recall 1.0 over every reachable state, with the
// state-free rules and with legal/4). With --recordings 2 each configuration also records a
// second game (random legal play, then a shortest way to the goal) and learns from both.
//   bench_pipeline --matrix N [--seed S] [--jobs J] [--games hanoi,peg,...] [--max-mpixels M]
//                  [--recordings 1|2] [--learn-nodes N] [--learn-time S]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include "onlooker/logic/workers.hpp"

namespace {

struct Case {
  const char* name;
  const char* game;
  const char* options;  // game options, for every stage
  const char* play;     // how it is played in the recording (render only)
  const char* use;      // move predicates games check/play use ("": all the theory defines)
  bool puzzle;
};

// As the e2e suite (tests/e2e/CMakeLists.txt), at full size and human pace.
const char* const kHanoiUse = "--use on/2 --use fromto/5";
const Case kCases[] = {
    {"hanoi3", "hanoi", "--disks 3", "", kHanoiUse, true},
    {"hanoi4", "hanoi", "--disks 4", "", kHanoiUse, true},
    {"peg2", "peg", "--pegs 2", "--moves random:40", "", true},
    {"peg3", "peg", "--pegs 3", "", "", true},
    {"coloured-hanoi", "coloured-hanoi", "--disks 5", "--moves random:30", kHanoiUse, true},
    {"chess", "chess", "--board 5", "--moves random:40", "", false},
};

// The first line of `path` that starts with `prefix`, without it ("" if none).
std::string find_line(const std::string& path, const std::string& prefix) {
  std::FILE* f = std::fopen(path.c_str(), "r");
  if (!f) return "";
  char buf[1024];
  std::string found;
  while (std::fgets(buf, sizeof buf, f)) {
    std::string line(buf);
    if (line.rfind(prefix, 0) == 0) {
      found = line.substr(prefix.size());
      while (!found.empty() && (found.back() == '\n' || found.back() == ' ')) found.pop_back();
      while (!found.empty() && found.front() == ' ') found.erase(found.begin());
      break;
    }
  }
  std::fclose(f);
  return found;
}

// Runs a shell command with its output in `log`; returns its exit status (-1: it did not
// exit normally), and its wall time in `seconds` when given.
int run_logged(const std::string& cmd, const std::string& log, double* seconds = nullptr) {
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system((cmd + " > '" + log + "' 2>&1").c_str());
  if (seconds)
    *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// Runs a shell command with its output in `log`; returns seconds, or -1 when it failed.
double timed(const std::string& cmd, const std::string& log) {
  double s = 0;
  return run_logged(cmd, log, &s) == 0 ? s : -1;
}

// Frames and states from vision extract's summary line in `log` ("817 frames (0 skipped),
// 4 pieces, 16 states, ..."); false when the log has none.
bool vision_summary(const std::string& log, std::string& frames, std::string& states) {
  std::FILE* f = std::fopen(log.c_str(), "r");
  if (!f) return false;
  bool found = false;
  char buf[1024];
  while (std::fgets(buf, sizeof buf, f)) {
    int fr = 0, sk = 0, pc = 0, sts = 0;
    if (std::sscanf(buf, "%d frames (%d skipped), %d pieces, %d states", &fr, &sk, &pc, &sts) == 4)
      frames = std::to_string(fr), states = std::to_string(sts), found = true;
  }
  std::fclose(f);
  return found;
}

std::string cell(double s) {
  if (s < 0) return "failed";
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", s);
  return b;
}

// The output of a shell command (stdout only), or "" when it could not run.
std::string output_of(const std::string& cmd) {
  std::string out;
  if (std::FILE* p = popen(cmd.c_str(), "r")) {
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
    pclose(p);
  }
  return out;
}

bool file_has(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "r");
  if (!f) return false;
  std::string all;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) all.append(buf, n);
  std::fclose(f);
  return all.find(text) != std::string::npos;
}

// One drawn configuration: `name|game|game options|render options` (vision_matrix_configs).
struct Config {
  std::string line, name, game, gopts, ropts;
};

// The least pixels vision takes for a piece (vision's --min-piece-points default): a refusal
// is right when the truth's least visible piece has fewer (run_matrix.sh's rule).
constexpr int kLeastPiecePixels = 20;

struct Paths {
  std::string games, vision, ilp, check, equal, kb, expected;
};

// How a matrix run learns: recordings per configuration (1, or 2 with a second game of
// random legal play) and ilp learn's run-wide limits (--node-limit, --time-limit).
struct MatrixOptions {
  int recordings = 1;
  long long learn_nodes = 0;
  double learn_time = 0;
};

// What one configuration's pipeline gave for one set of recordings.
struct Outcome {
  std::string cls;        // exact, refused, or the failure class (kClasses)
  bool semantic = false;  // games check gives precision = recall = 1.0, both rule sets
  std::string vision = "-", learn = "-", rules = "-", free_pr = "-", legal_pr = "-";
};

// The failure classes, in the order the summary prints them.
const char* const kClasses[] = {"vision wrong",  "vision refused",  "learned wrong, checks 1.0/1.0",
                                "learned wrong", "learned nothing", "pipeline error"};

// One recording of a configuration: render and extract into `dir`; "" when vision's output
// is usable (then `exact` says whether it matches the truth), else the failure class or
// "refused" (rightly: the truth's least visible piece is under kLeastPiecePixels).
std::string record(const Config& c, const Paths& p, const std::string& ropts,
                   const std::string& dir, bool& exact, std::string& frames, std::string& states) {
  std::filesystem::create_directories(dir);
  const std::string rec = dir + "/rec", obs = dir + "/obs";
  if (timed(p.games + " render " + c.game + " " + c.gopts + " " + ropts + " --quiet --out " + rec,
            dir + "/render.log") < 0)
    return "pipeline error";
  if (timed(p.vision + " extract " + rec + " -o " + obs, dir + "/extract.log") < 0) {
    if (!file_has(dir + "/extract.log", "refused:")) return "pipeline error";
    const std::string least =
        output_of(p.check + " --visibility " + rec + "/truth.json 2>/dev/null");
    const int px = least.empty() ? -1 : std::atoi(least.c_str());
    return px >= 0 && px < kLeastPiecePixels ? "refused" : "vision refused";
  }
  vision_summary(dir + "/extract.log", frames, states);
  exact =
      timed(p.check + " " + rec + "/truth.json " + obs + "/states.json", dir + "/truth.log") >= 0;
  return "";
}

// "P/R" from a games check log ("-" when it has none).
std::string precision_recall(const std::string& log) {
  const std::string pr = find_line(log, "precision"), rc = find_line(log, "recall");
  return pr.empty() || rc.empty() ? "-" : pr + "/" + rc;
}

// Learns from the recordings `obs` (vision output folders) and measures the theory: the
// true rules (theory_equal), and games check with the state-free rules and with legal/4.
Outcome learn_and_check(const Config& c, const Paths& p, const MatrixOptions& m,
                        const std::vector<std::string>& obs, bool vision_exact,
                        const std::string& dir) {
  Outcome o;
  o.vision = vision_exact ? "exact" : "wrong";
  std::filesystem::create_directories(dir);
  std::string inputs;
  for (const auto& f : obs) inputs += " " + f + "/clauses.json";
  std::string limits;
  if (m.learn_nodes > 0) limits += " --node-limit " + std::to_string(m.learn_nodes);
  if (m.learn_time > 0) {
    char b[32];
    std::snprintf(b, sizeof b, " --time-limit %g", m.learn_time);
    limits += b;
  }
  const std::string theory = dir + "/theory.pl";
  const int rc = run_logged(p.ilp + " learn " + p.kb + inputs + " -q" + limits + " -o " + theory,
                            dir + "/learn.log");
  // 3: a run-wide limit stopped learning; the theory so far is written and measured.
  o.learn = rc == 0   ? "ok"
            : rc == 3 ? (file_has(dir + "/learn.log", "node budget") ? "nodes" : "time")
                      : "failed";
  if (rc != 0 && rc != 3) {
    o.cls = vision_exact ? "learned nothing" : "vision wrong";
    return o;
  }
  const std::string expected =
      p.expected + "/" + (c.game == "coloured-hanoi" ? "coloured_hanoi" : c.game) + ".pl";
  const bool equal = timed(p.equal + " " + theory + " " + expected, dir + "/equal.log") >= 0;
  o.rules = equal ? "true" : "other";
  // The theory names no piece: it is checked in the vocabulary of the first recording.
  const std::string check = p.games + " check " + c.game + " " + theory + " " + c.gopts +
                            " --obs " + obs.front() + " --kb " + p.kb +
                            " --max-candidates 1000000 --min-precision 1 --min-recall 1";
  const bool hanoi_like = c.game == "hanoi" || c.game == "coloured-hanoi";
  const bool free_ok =
      timed(check + (hanoi_like ? " --use on/2 --use fromto/5" : " --use move/3 --use fromto/5"),
            dir + "/check.log") >= 0;
  const bool legal_ok = timed(check + " --use legal/4", dir + "/check_legal.log") >= 0;
  o.free_pr = precision_recall(dir + "/check.log");
  o.legal_pr = precision_recall(dir + "/check_legal.log");
  o.semantic = free_ok && legal_ok;
  // The rules are the true ones even where vision missed a detail.
  o.cls = equal           ? "exact"
          : !vision_exact ? "vision wrong"
          : o.semantic    ? "learned wrong, checks 1.0/1.0"
                          : "learned wrong";
  return o;
}

// The second recording's render options, in the order to try them: the first's camera and
// sensor, another seed, and random legal play as long as the first game (chess: its random
// moves; a puzzle: as many random moves as its optimal game, then a shortest way to the
// goal; when random play ends where the goal cannot be reached — peg solitaire — half as
// many, ..., one, and last the optimal game again).
std::vector<std::string> second_recording(const Config& c, const std::string& render_log) {
  std::stringstream in(c.ropts);
  std::string out, w;
  unsigned long long seed = 1;
  std::string moves;
  while (in >> w) {
    if (w == "--seed" && in >> w)
      seed = std::strtoull(w.c_str(), nullptr, 10);
    else if (w == "--moves" && in >> w)
      moves = w;
    else
      out += (out.empty() ? "" : " ") + w;
  }
  const std::string common = out + " --seed " + std::to_string(seed + 1) + " --moves ";
  if (!moves.empty()) return {common + moves};
  int n = 0;  // the optimal game's moves, from the render's summary line
  if (std::FILE* f = std::fopen(render_log.c_str(), "r")) {
    char buf[1024];
    while (std::fgets(buf, sizeof buf, f))
      if (const char* m = std::strstr(buf, " states, ")) n = std::atoi(m + 9);
    std::fclose(f);
  }
  std::vector<std::string> tries;
  for (int k = std::max(n, 1); k >= 1; k /= 2)
    tries.push_back(common + "random:" + std::to_string(k) + "+optimal");
  tries.push_back(common + "optimal");
  return tries;
}

// render -> extract -> (truth check) -> learn -> the learned rules against the true ones ->
// games check, with one recording and (m.recordings 2) with two. Fills `results` with the
// lines run_matrix.sh --summary reads, per measure (`exact|...|`, `refused|...|` or
// `FAIL|...|class`), `outcomes` with one Outcome per recording count, and `row`.
void run_config(const Config& c, const Paths& p, const MatrixOptions& m, const std::string& dir,
                bool keep, std::vector<Outcome>& outcomes, std::string& row) {
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto t0 = std::chrono::steady_clock::now();
  std::string frames = "-", states = "-";
  outcomes.clear();
  bool exact1 = false;
  const std::string cls1 = record(c, p, c.ropts, dir + "/r1", exact1, frames, states);
  if (!cls1.empty()) {
    Outcome o;
    o.cls = cls1;
    outcomes.assign(static_cast<size_t>(m.recordings), o);
  } else {
    outcomes.push_back(learn_and_check(c, p, m, {dir + "/r1/obs"}, exact1, dir + "/r1"));
    if (m.recordings > 1) {
      bool exact2 = false;
      std::string f2, s2;
      std::string cls2 = "pipeline error";
      for (const std::string& ropts2 : second_recording(c, dir + "/r1/render.log")) {
        std::filesystem::remove_all(dir + "/r2");
        cls2 = record(c, p, ropts2, dir + "/r2", exact2, f2, s2);
        if (cls2 != "pipeline error" || !file_has(dir + "/r2/render.log", "no goal can be reached"))
          break;
      }
      Outcome o;
      if (!cls2.empty())
        o.cls = cls2;
      else
        o = learn_and_check(c, p, m, {dir + "/r1/obs", dir + "/r2/obs"}, exact1 && exact2,
                            dir + "/both");
      outcomes.push_back(o);
      frames += "+" + f2, states += "+" + s2;
    }
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  char b[32];
  std::snprintf(b, sizeof b, "%.0f", s);
  row = "| " + c.name + " | " + c.gopts + " " + c.ropts + " | " + frames + " | " + states;
  for (const Outcome& o : outcomes)
    row += " | " + o.vision + " | " + o.learn + " | " + o.rules + " | " + o.free_pr + " | " +
           o.legal_pr + " | " + o.cls + (o.semantic && o.cls != "exact" ? " (1.0/1.0)" : "");
  row += std::string(" | ") + b + " |";
  if (!keep) {
    std::filesystem::remove_all(dir + "/r1/rec");
    std::filesystem::remove_all(dir + "/r2/rec");
  }
}

// The results line run_matrix.sh --summary reads for one measure: syntactic counts only the
// true rules as exact, semantic also rules games check finds right in every reachable state.
std::string result_line(const Config& c, const Outcome& o, bool semantic) {
  if (o.cls == "refused") return "refused|" + c.line + "|";
  if (o.cls == "exact" || (semantic && o.semantic)) return "exact|" + c.line + "|";
  return "FAIL|" + c.line + "|" + o.cls;
}

// The counts by failure class and by game of one recording count, both measures.
void print_classes(const std::vector<Config>& configs, const std::vector<std::vector<Outcome>>& all,
                   size_t k, const std::string& what) {
  std::map<std::string, int> by_class;
  struct Game {
    int n = 0, exact = 0, semantic = 0, refused = 0;
  };
  std::map<std::string, Game> by_game;
  int exact = 0, semantic = 0, refused = 0;
  for (size_t i = 0; i < configs.size(); ++i) {
    if (all[i].size() <= k) continue;
    const Outcome& o = all[i][k];
    std::stringstream g(configs[i].gopts);
    std::string flag, size;
    g >> flag >> size;
    Game& gm = by_game[configs[i].game + " " + size];
    ++gm.n;
    if (o.cls == "exact") ++exact, ++gm.exact;
    if (o.cls == "exact" || o.semantic) ++semantic, ++gm.semantic;
    if (o.cls == "refused") ++refused, ++gm.refused;
    if (o.cls != "exact" && o.cls != "refused") ++by_class[o.cls];
  }
  const size_t n = configs.size();
  std::printf(
      "\n%s: %d of %zu with the true rules (theory_equal), %d of %zu right in every reachable "
      "state (games check 1.0/1.0), %d rightly refused\n",
      what.c_str(), exact, n, semantic, n, refused);
  std::printf("| class | configs |\n|---|---:|\n| true rules | %d |\n| rightly refused | %d |\n",
              exact, refused);
  for (const char* cls : kClasses) std::printf("| %s | %d |\n", cls, by_class[cls]);
  std::printf(
      "\n| game | configs | true rules | right by games check | refused "
      "|\n|---|---:|---:|---:|---:|\n");
  for (const auto& [name, gm] : by_game)
    std::printf("| %s | %d | %d | %d | %d |\n", name.c_str(), gm.n, gm.exact, gm.semantic,
                gm.refused);
}

// bench_pipeline --matrix: N configurations of the vision matrix's sample (only the games in
// `only_games` when given: the first N of the sample that are), `jobs` at a time.
int run_matrix(int count, unsigned long long seed, int jobs, const std::string& only_games,
               double max_mpixels, const std::string& out, bool keep, const MatrixOptions& m) {
  Paths p{ONLOOKER_GAMES_BIN,
          ONLOOKER_VISION_BIN,
          ONLOOKER_ILP_BIN,
          ONLOOKER_TRUTH_CHECK_BIN,
          ONLOOKER_THEORY_EQUAL_BIN,
          std::string(ONLOOKER_SOURCE_DIR) + "/kb/games.pl",
          std::string(ONLOOKER_SOURCE_DIR) + "/tests/e2e/expected"};
  if (std::string(ONLOOKER_MATRIX_CONFIGS_BIN).empty())
    return std::fprintf(stderr,
                        "bench_pipeline: --matrix needs the tests (vision_matrix_configs, "
                        "vision_truth_check, "
                        "theory_equal); configure with them\n"),
           1;
  std::vector<std::string> allowed;
  {
    std::stringstream ss(only_games);
    std::string g;
    while (std::getline(ss, g, ','))
      if (!g.empty()) allowed.push_back(g);
  }
  // The generator's sample is prefix-stable (the first K of a larger draw are the K it draws),
  // so a restricted run takes the first N configurations of the allowed games from one draw.
  const long draw = allowed.empty() ? count : static_cast<long>(count) * 40;
  char cap[32];
  std::snprintf(cap, sizeof cap, "%g", max_mpixels);
  std::stringstream lines(output_of(std::string(ONLOOKER_MATRIX_CONFIGS_BIN) + " " +
                                    std::to_string(seed) + " " + std::to_string(draw) + " " + cap));
  std::vector<Config> configs;
  for (std::string line; std::getline(lines, line) && static_cast<int>(configs.size()) < count;) {
    Config c;
    c.line = line;
    std::stringstream f(line);
    std::getline(f, c.name, '|'), std::getline(f, c.game, '|'), std::getline(f, c.gopts, '|'),
        std::getline(f, c.ropts, '|');
    bool ok = allowed.empty();
    for (const auto& g : allowed) ok = ok || g == c.game;
    if (ok) configs.push_back(c);
  }
  if (configs.empty()) return std::fprintf(stderr, "bench_pipeline: no configuration drawn\n"), 1;
  const std::string work = out + "/matrix";
  std::filesystem::remove_all(work);
  std::filesystem::create_directories(work);
  const char* const measures[] = {"syntactic", "semantic"};
  std::string header = "| config | options | frames | states";
  std::string rule = "|---|---|---:|---:";
  for (int k = 1; k <= m.recordings; ++k) {
    const std::string r = m.recordings > 1 ? " (" + std::to_string(k) + " rec.)" : "";
    header += " | vision" + r + " | learn | rules | p/r state-free | p/r legal/4 | class";
    rule += "|---|---|---|---|---|---";
  }
  std::printf("%s | s |\n%s|---:|\n", header.c_str(), rule.c_str());
  std::fflush(stdout);
  std::vector<std::FILE*> partial;
  for (int k = 1; k <= m.recordings; ++k)
    for (const char* measure : measures) {
      const std::string d = work + "/" + measure + std::to_string(k);
      std::filesystem::create_directories(d);
      partial.push_back(std::fopen((d + "/results.partial").c_str(), "w"));
    }
  std::vector<std::vector<Outcome>> outcomes(configs.size());
  std::mutex mu;
  onlooker::logic::parallel_for(configs.size(), static_cast<unsigned>(std::max(1, jobs)),
                                [&](size_t i, unsigned) {
                                  std::string row;
                                  std::vector<Outcome> o;
                                  run_config(configs[i], p, m, work + "/" + configs[i].name, keep,
                                             o, row);
                                  std::lock_guard<std::mutex> lock(mu);
                                  outcomes[i] = o;
                                  std::printf("%s\n", row.c_str());
                                  std::fflush(stdout);
                                  for (size_t k = 0; k < o.size(); ++k)
                                    for (int sem = 0; sem < 2; ++sem) {
                                      std::FILE* f = partial[k * 2 + static_cast<size_t>(sem)];
                                      std::fprintf(f, "%s\n",
                                                   result_line(configs[i], o[k], sem == 1).c_str());
                                      std::fflush(f);
                                    }
                                });
  for (std::FILE* f : partial) std::fclose(f);
  for (int k = 0; k < m.recordings; ++k)
    print_classes(configs, outcomes, static_cast<size_t>(k),
                  std::to_string(k + 1) + " recording" + (k ? "s" : ""));
  std::fflush(stdout);
  // The rates overall and by factor, by the vision matrix's own summary, for each measure.
  bool ok = true;
  for (int k = 1; k <= m.recordings; ++k)
    for (const char* measure : measures) {
      const std::string what = std::string(measure) == "syntactic"
                                   ? "with the true rules learned (theory_equal)"
                                   : "with rules right in every reachable state (games check)";
      std::printf("\n");
      std::fflush(stdout);
      ok = std::system(("bash '" + std::string(ONLOOKER_SOURCE_DIR) +
                        "/tests/vision_matrix/run_matrix.sh' --summary '" + work + "/" + measure +
                        std::to_string(k) + "' 'pipeline matrix, " + std::to_string(k) +
                        " recording" + (k > 1 ? "s" : "") + "' '" + what + "'")
                           .c_str()) == 0 &&
           ok;
    }
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = (std::filesystem::temp_directory_path() / "onlooker_bench_pipeline").string();
  std::string only;
  bool keep = false;
  int matrix = 0, jobs = 1;
  unsigned long long seed = 1;
  std::string matrix_games;
  double max_mpixels = ONLOOKER_MATRIX_MPIXELS;
  // ilp learn's run-wide limits: four searches' worth of ilp's default nodes (5000), the same
  // stopping point on every machine, and a time guard for a run whose nodes are slow.
  MatrixOptions mopts;
  mopts.learn_nodes = 20000;
  mopts.learn_time = 300;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc)
      out = argv[++i];
    else if (a == "--only" && i + 1 < argc)
      only = argv[++i];
    else if (a == "--keep")
      keep = true;
    else if (a == "--matrix" && i + 1 < argc)
      matrix = std::atoi(argv[++i]);
    else if (a == "--seed" && i + 1 < argc)
      seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--jobs" && i + 1 < argc)
      jobs = std::atoi(argv[++i]);
    else if (a == "--games" && i + 1 < argc)
      matrix_games = argv[++i];
    else if (a == "--max-mpixels" && i + 1 < argc)
      max_mpixels = std::atof(argv[++i]);
    else if (a == "--recordings" && i + 1 < argc)
      mopts.recordings = std::clamp(std::atoi(argv[++i]), 1, 2);
    else if (a == "--learn-nodes" && i + 1 < argc)
      mopts.learn_nodes = std::atoll(argv[++i]);
    else if (a == "--learn-time" && i + 1 < argc)
      mopts.learn_time = std::atof(argv[++i]);
    else {
      std::fprintf(
          stderr,
          "usage: bench_pipeline [--out DIR] [--only CASE] [--keep]\n"
          "       bench_pipeline --matrix N [--seed S] [--jobs J] [--games G,G...] [--max-mpixels "
          "M]\n"
          "                      [--recordings 1|2] [--learn-nodes N] [--learn-time S] [--out DIR] "
          "[--keep]\n"
          "cases: hanoi3 hanoi4 peg2 peg3 coloured-hanoi chess\n"
          "--matrix: N configurations of the vision matrix's seeded sample (default seed 1), each\n"
          "  rendered, extracted, learned and checked; --games keeps the first N of those games\n"
          "  (hanoi, coloured-hanoi, peg, chess); --max-mpixels caps a recording (frames x "
          "pixels,\n"
          "  default %g million, bench_vision_matrix's); --recordings 2 also records a second "
          "game\n"
          "  (another seed, random legal play as long as the first, a puzzle then solved) and "
          "learns\n"
          "  from both; --learn-nodes, --learn-time: ilp learn's --node-limit (default 20000) and\n"
          "  --time-limit (default 300 s; 0: none)\n",
          static_cast<double>(ONLOOKER_MATRIX_MPIXELS));
      return a == "-h" || a == "--help" ? 0 : 1;
    }
  }
  if (matrix > 0)
    return run_matrix(matrix, seed, jobs, matrix_games, max_mpixels, out, keep, mopts);
  const std::string games = ONLOOKER_GAMES_BIN, vision = ONLOOKER_VISION_BIN,
                    ilp = ONLOOKER_ILP_BIN;
  const std::string kb = std::string(ONLOOKER_SOURCE_DIR) + "/kb/games.pl";
  std::printf(
      "| case | frames | states | precision | recall | render s | extract s | learn s | check s | "
      "play s | slowest |\n"
      "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  for (const Case& c : kCases) {
    if (!only.empty() && only != c.name) continue;
    const std::string dir = out + "/" + c.name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string g = std::string(" ") + c.game + " ", o = std::string(" ") + c.options + " ";
    std::vector<std::pair<std::string, double>> st;
    st.push_back(
        {"render", timed(games + " render" + g + o + c.play + " --quiet --out " + dir + "/rec",
                         dir + "/render.log")});
    st.push_back({"extract", timed(vision + " extract " + dir + "/rec -o " + dir + "/obs",
                                   dir + "/extract.log")});
    st.push_back({"learn", timed(ilp + " learn " + kb + " " + dir + "/obs/clauses.json -q -o " +
                                     dir + "/theory.pl",
                                 dir + "/learn.log")});
    const std::string use =
        g + dir + "/theory.pl" + o + c.use + " --obs " + dir + "/obs --kb " + kb;
    st.push_back({"check", timed(games + " check" + use, dir + "/check.log")});
    st.push_back({"play", c.puzzle ? timed(games + " play" + use, dir + "/play.log") : 0.0});
    size_t slow = 0;
    for (size_t i = 0; i < st.size(); ++i)
      if (st[i].second > st[slow].second) slow = i;
    std::string frames = "?", states = "?";
    vision_summary(dir + "/extract.log", frames, states);
    const std::string precision = find_line(dir + "/check.log", "precision"),
                      recall = find_line(dir + "/check.log", "recall");
    std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", c.name,
                frames.c_str(), states.c_str(), precision.empty() ? "-" : precision.c_str(),
                recall.empty() ? "-" : recall.c_str(), cell(st[0].second).c_str(),
                cell(st[1].second).c_str(), cell(st[2].second).c_str(), cell(st[3].second).c_str(),
                c.puzzle ? cell(st[4].second).c_str() : "-", st[slow].first.c_str());
    std::fflush(stdout);
    if (!keep) std::filesystem::remove_all(dir + "/rec");  // the frames are the bulk
  }
  return 0;
}
