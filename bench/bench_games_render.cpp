// bench_games_render: how fast the recorder ray-casts and writes 640x480 frames with the
// hand, split into ray casting + sensor model, PCD compression + writing, and the whole
// `games render` path on all cores; plus the size of a sequence on disk per frame.
// Usage: bench_games_render [frames=120] [scratch-dir=/tmp] [noise=1]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "onlooker/games/game.hpp"
#include "onlooker/games/pcd.hpp"
#include "onlooker/games/play.hpp"
#include "onlooker/games/recorder.hpp"

using namespace onlooker::games;
using Clock = std::chrono::steady_clock;

static double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 120;
  const std::string dir = argc > 2 ? argv[2] : "/tmp";
  const double noise = argc > 3 ? std::atof(argv[3]) : 1.0;
  const auto game = make_game("hanoi", {});
  const auto moves = choose_moves(*game, {true, 0}, 1);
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
  double render_s = 0, write_s = 0;
  size_t bytes = 0;
  const std::string path = dir + "/bench_games_frame.pcd";
  for (size_t i : picks) {
    dyn.clear();
    t = Clock::now();
    dynamic_primitives(*game, tl.frames[i], dyn);
    renderer.render(dyn, sensor_for(noise), frame_seed(1, i), fb);
    render_s += since(t);
    t = Clock::now();
    bytes += write_pcd(path, fb, scratch);
    write_s += since(t);
  }
  std::filesystem::remove(path);
  const double n = static_cast<double>(picks.size());
  std::printf("one thread, %zu frames with the hand, noise %.1f:\n", picks.size(), noise);
  std::printf("  ray cast + sensor: %6.2f ms/frame (%6.1f frames/s)\n", render_s / n * 1e3, n / render_s);
  std::printf("  compress + write:  %6.2f ms/frame (%6.1f frames/s), %.0f kB/frame\n",
              write_s / n * 1e3, n / write_s, bytes / n / 1e3);

  o.out_dir = dir + "/bench_games_recording";
  o.force = true;
  std::filesystem::remove_all(o.out_dir);
  const RecordSummary s = record(*game, moves, o);
  std::printf("games render hanoi --disks 4 (all cores): %zu frames in %.2f s = %.1f frames/s, "
              "%.0f kB/frame, %.0f MB total\n",
              s.frames, s.seconds, s.frames / s.seconds, s.bytes / 1e3 / s.frames, s.bytes / 1e6);
  std::filesystem::remove_all(o.out_dir);
  return 0;
}
