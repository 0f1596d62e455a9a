// bench_pipeline: the whole pipeline at full size (640x480, human pace) on each game, as
// separate processes — games render, vision extract, ilp learn, games check, games play —
// with the wall time of every stage, so the slowest stage is visible. Figures, not a test.
//   bench_pipeline [--out DIR] [--only GAME] [--keep]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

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

// Runs a shell command with its output in `log`; returns seconds, or -1 when it failed.
double timed(const std::string& cmd, const std::string& log) {
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system((cmd + " > '" + log + "' 2>&1").c_str());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rc == 0 ? s : -1;
}

std::string cell(double s) {
  if (s < 0) return "failed";
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", s);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = (std::filesystem::temp_directory_path() / "onlooker_bench_pipeline").string();
  std::string only;
  bool keep = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out = argv[++i];
    else if (a == "--only" && i + 1 < argc) only = argv[++i];
    else if (a == "--keep") keep = true;
    else {
      std::fprintf(stderr,
                   "usage: bench_pipeline [--out DIR] [--only CASE] [--keep]\n"
                   "cases: hanoi3 hanoi4 peg2 peg3 coloured-hanoi chess\n");
      return a == "-h" || a == "--help" ? 0 : 1;
    }
  }
  const std::string games = ONLOOKER_GAMES_BIN, vision = ONLOOKER_VISION_BIN, ilp = ONLOOKER_ILP_BIN;
  const std::string kb = std::string(ONLOOKER_SOURCE_DIR) + "/kb/games.pl";
  std::printf("| case | frames | states | precision | recall | render s | extract s | learn s | check s | play s | slowest |\n"
              "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  for (const Case& c : kCases) {
    if (!only.empty() && only != c.name) continue;
    const std::string dir = out + "/" + c.name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    const std::string g = std::string(" ") + c.game + " ", o = std::string(" ") + c.options + " ";
    std::vector<std::pair<std::string, double>> st;
    st.push_back({"render", timed(games + " render" + g + o + c.play + " --quiet --out " + dir + "/rec", dir + "/render.log")});
    st.push_back({"extract", timed(vision + " extract " + dir + "/rec -o " + dir + "/obs", dir + "/extract.log")});
    st.push_back({"learn", timed(ilp + " learn " + kb + " " + dir + "/obs/clauses.json -q -o " + dir + "/theory.pl",
                                 dir + "/learn.log")});
    const std::string use = g + dir + "/theory.pl" + o + c.use + " --obs " + dir + "/obs --kb " + kb;
    st.push_back({"check", timed(games + " check" + use, dir + "/check.log")});
    st.push_back({"play", c.puzzle ? timed(games + " play" + use, dir + "/play.log") : 0.0});
    size_t slow = 0;
    for (size_t i = 0; i < st.size(); ++i)
      if (st[i].second > st[slow].second) slow = i;
    // "817 frames (0 skipped), 4 pieces, 16 states, ..." from vision's summary line.
    std::string frames = "?", states = "?";
    if (std::FILE* f = std::fopen((dir + "/extract.log").c_str(), "r")) {
      char buf[1024];
      while (std::fgets(buf, sizeof buf, f)) {
        int fr = 0, sk = 0, pc = 0, sts = 0;
        if (std::sscanf(buf, "%d frames (%d skipped), %d pieces, %d states", &fr, &sk, &pc, &sts) == 4)
          frames = std::to_string(fr), states = std::to_string(sts);
      }
      std::fclose(f);
    }
    const std::string precision = find_line(dir + "/check.log", "precision"), recall = find_line(dir + "/check.log", "recall");
    std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", c.name, frames.c_str(), states.c_str(),
                precision.empty() ? "-" : precision.c_str(), recall.empty() ? "-" : recall.c_str(),
                cell(st[0].second).c_str(), cell(st[1].second).c_str(), cell(st[2].second).c_str(),
                cell(st[3].second).c_str(), c.puzzle ? cell(st[4].second).c_str() : "-", st[slow].first.c_str());
    std::fflush(stdout);
    if (!keep) std::filesystem::remove_all(dir + "/rec");  // the frames are the bulk
  }
  return 0;
}
