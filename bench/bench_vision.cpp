// bench_vision: frames per second of `vision extract` over a recording (end to end:
// reading, segmentation on N threads, tracking, states, board, clauses; output writing
// excluded), plus the per-frame cost of reading (vision's reader and PCL's) and of
// segmenting alone, single-threaded.
// Usage: bench_vision RECORDING_DIR [--threads N] [--frames N] [--pcl 1] (--pcl 1: also time
// PCL's reader on the sample frames, for comparison). Last line: the process's CPU time and
// peak memory (getrusage), the sample included.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "onlooker/vision/extract.hpp"

using namespace onlooker::vision;
using clock_type = std::chrono::steady_clock;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_vision RECORDING_DIR [--threads N] [--frames N] [--pcl 1]\n"
                         "  e.g. games render hanoi --disks 3 --out /tmp/h3 && bench_vision /tmp/h3\n");
    return 2;
  }
  const std::string dir = argv[1];
  int threads = 2, frames = -1, pcl = 0;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--threads") threads = std::atoi(argv[i + 1]);
    else if (flag == "--frames") frames = std::atoi(argv[i + 1]);
    else if (flag == "--pcl") pcl = std::atoi(argv[i + 1]);
    else {
      std::fprintf(stderr, "bench_vision: unknown flag %s\n", argv[i]);
      return 2;
    }
  }
  try {
    const auto files = list_frames(dir);
    // Per-frame stages on the first frames, one thread.
    const size_t sample = std::min<size_t>(files.size(), 30);
    double read_s = 0, pcl_s = 0, seg_s = 0;
    size_t objects = 0;
    SegmentParams params;
    std::optional<Plane> prior;
    for (size_t i = 0; i < sample; ++i) {
      const auto tp = clock_type::now();
      if (pcl) (void)read_frame_pcl(files[i]);  // the reference reader, for comparison
      const auto t0 = clock_type::now();
      FrameRead r = read_frame(files[i]);
      const auto t1 = clock_type::now();
      pcl_s += std::chrono::duration<double>(t0 - tp).count();
      if (!r.frame) continue;
      const Segmentation s = segment_frame(*r.frame, params, prior ? &*prior : nullptr);
      prior = s.plane;
      const auto t2 = clock_type::now();
      read_s += std::chrono::duration<double>(t1 - t0).count();
      seg_s += std::chrono::duration<double>(t2 - t1).count();
      objects += s.objects.size();
    }
    std::printf("per frame, 1 thread, first %zu frames: read %.2f ms, segment %.2f ms (%.1f objects)\n", sample,
                1000 * read_s / sample, 1000 * seg_s / sample, double(objects) / sample);
    if (pcl) std::printf("  PCL's reader on the same frames: %.2f ms\n", 1000 * pcl_s / sample);
    ExtractOptions opt;
    opt.threads = threads;
    if (frames > 0) opt.last_frame = frames;
    const auto t0 = clock_type::now();
    const Extraction x = extract(dir, opt);
    const double total = std::chrono::duration<double>(clock_type::now() - t0).count();
    std::printf("extract, %d threads: %zu frames (%dx%d) in %.2f s = %.1f frames/s end to end "
                "(segmentation stage %.2f s); %zu pieces, %zu states, %zu moves\n",
                threads, x.frame_names.size(), x.width, x.height, total, x.frame_names.size() / total,
                x.seconds_segment, x.pieces.size(), x.states.size(), x.moves.size());
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    const double cpu = ru.ru_utime.tv_sec + ru.ru_stime.tv_sec +
                       1e-6 * (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
    std::printf("process: %.2f s CPU (user + system), %.1f ms per frame read; peak RSS %.0f MB\n", cpu,
                1000 * cpu / double(x.frame_names.size() + sample), ru.ru_maxrss / 1024.0);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_vision: %s\n", e.what());
    return 1;
  }
  return 0;
}
