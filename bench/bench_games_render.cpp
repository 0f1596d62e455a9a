// bench_games_render: how fast the recorder ray-casts and writes 640x480 frames with the
// hand, split into ray casting + sensor model, PCD compression + writing, and the whole
// `games render` path on all cores; plus the size of a sequence on disk per frame.
// Usage: bench_games_render [frames=120] [scratch-dir=/tmp] [noise=1] [game=hanoi] [whole=1]
// (whole=0 skips the whole-recording run, for profiling the per-frame part)
// (a two-player game plays one seeded random game, as `games render GAME --play random`)
// Per-frame costs are thread CPU time (CLOCK_THREAD_CPUTIME_ID), which stays meaningful on a
// machine shared with other work; the whole-recording figure is wall time.
#include <time.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "onlooker/games/game.hpp"
#include "onlooker/games/pcd.hpp"
#include "onlooker/games/play.hpp"
#include "onlooker/games/recorder.hpp"
#include "onlooker/games/two_player.hpp"

using namespace onlooker::games;
using Clock = std::chrono::steady_clock;

static double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}
static double cpu_now() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + ts.tv_nsec * 1e-9;
}

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 120;
  const std::string dir = argc > 2 ? argv[2] : "/tmp";
  const double noise = argc > 3 ? std::atof(argv[3]) : 1.0;
  const std::string name = argc > 4 ? argv[4] : "hanoi";
  const bool whole = argc > 5 ? std::atoi(argv[5]) != 0 : true;
  const auto game = make_game(name, {});
  const auto moves = game->players() > 1 ? play_moves(*game, parse_play_spec("random"), 1)
                                         : choose_moves(*game, {true, 0}, 1);
  RecordOptions o;
  o.noise = noise;
  const Timeline tl = build_timeline(*game, moves, o.fps, o.pace, true);
  const Camera cam = camera_for(o);

  auto t = Clock::now();
  const Renderer renderer(cam, static_primitives(*game));
  std::printf("static scene cast once: %.1f ms\n", since(t) * 1e3);

  // Frames taken from the busiest part of the play (hand in view) first.
  std::vector<size_t> picks;
  for (size_t i = 0; i < tl.frames.size() && picks.size() < static_cast<size_t>(frames); ++i)
    if (tl.frames[i].hand.visible) picks.push_back(i);
  FrameBuffer fb;
  PcdScratch scratch;
  std::vector<Primitive> dyn;
  double render_s = 0, write_s = 0, c;
  size_t bytes = 0;
  const std::string path = dir + "/bench_games_frame.pcd";
  for (size_t i : picks) {
    dyn.clear();
    c = cpu_now();
    dynamic_primitives(*game, tl.frames[i], dyn);
    renderer.render(dyn, sensor_for(noise), frame_seed(1, i), fb);
    render_s += cpu_now() - c;
    c = cpu_now();
    bytes += write_pcd(path, fb, scratch);
    write_s += cpu_now() - c;
  }
  std::filesystem::remove(path);
  const double n = static_cast<double>(picks.size());
  std::printf("one thread, %zu %dx%d frames with the hand, noise %.1f (CPU time):\n", picks.size(),
              cam.width, cam.height, noise);
  std::printf("  ray cast + sensor: %6.2f ms/frame\n", render_s / n * 1e3);
  std::printf("  compress + write:  %6.2f ms/frame, %.0f kB/frame\n", write_s / n * 1e3,
              bytes / n / 1e3);
  const double per = (render_s + write_s) / n;
  std::printf("  total %.2f ms/frame = %.1f frames/s per core, %.1f frames/s on 2 free cores\n",
              per * 1e3, 1 / per, 2 / per);

  if (!whole) return 0;
  o.out_dir = dir + "/bench_games_recording";
  o.force = true;
  std::filesystem::remove_all(o.out_dir);
  const RecordSummary s = record(*game, moves, o);
  std::printf(
      "games render %s (defaults, all cores): %zu frames in %.2f s = %.1f frames/s, "
      "%.0f kB/frame, %.0f MB total\n",
      name.c_str(), s.frames, s.seconds, s.frames / s.seconds, s.bytes / 1e3 / s.frames,
      s.bytes / 1e6);
  std::filesystem::remove_all(o.out_dir);
  return 0;
}
