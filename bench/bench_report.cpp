// bench_report: the time and size of `vision report` (reading states.json, the state frames
// of the recording, drawing, encoding the pictures, writing the page) over an extraction
// and its recording, and the process's peak memory. Issue 16's bound for a 2,400-frame
// recording: under 5 s and under 20 MB. Figures, not a test.
// Usage: bench_report OBS_DIR RECORDING_DIR [--theory T] [--check C] [--runs N] [--out FILE]
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "onlooker/vision/report.hpp"

using namespace onlooker::vision;

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(
        stderr,
        "usage: bench_report OBS_DIR RECORDING_DIR [--theory T] [--check C] [--runs N] [--out "
        "FILE]\n"
        "  e.g. games render chess --board 5 --moves random:120 --width 320 --height 240 --pace 3 "
        "--seed 1 --out rec && vision extract rec -o obs && bench_report obs rec\n");
    return 2;
  }
  ReportOptions opt;
  opt.obs_dir = argv[1];
  opt.recording_dir = argv[2];
  int runs = 3;
  std::string out = (std::filesystem::temp_directory_path() / "bench_report.html").string();
  for (int i = 3; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--theory")
      opt.theory_path = argv[i + 1];
    else if (flag == "--check")
      opt.check_path = argv[i + 1];
    else if (flag == "--runs")
      runs = std::max(1, std::atoi(argv[i + 1]));
    else if (flag == "--out")
      out = argv[i + 1];
    else {
      std::fprintf(stderr, "bench_report: unknown flag %s\n", argv[i]);
      return 2;
    }
  }
  try {
    double best = 1e300, total = 0;
    ReportSummary sum;
    for (int r = 0; r < runs; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      sum = write_report(opt, out);
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      best = std::min(best, s), total += s;
    }
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    std::printf(
        "report of %zu states (%zu pictures, %zu rules): %.2f MB written in %.3f s (best of %d; "
        "mean "
        "%.3f s); peak memory %.1f MB\n",
        sum.states, sum.pictures, sum.rules, sum.bytes / 1e6, best, runs, total / runs,
        ru.ru_maxrss / 1024.0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_report: %s\n", e.what());
    return 1;
  }
  return 0;
}
