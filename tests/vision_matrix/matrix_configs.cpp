// vision_matrix_configs: draws recorder configurations for the vision matrix from a seed,
// one per line as `name|game|game options|render options`, so that ctest and
// bench_vision_matrix run the same seeded sample. Every factor is drawn independently and
// uniformly from its range (the ranges of issue 13, each within what `games render` takes):
//   game and size   hanoi 3-8, coloured-hanoi 3-7 with 0-4 distractors, peg 2-4, chess 4-8
//                   with 1-4 knights and 1-4 bishops (at most the board side)
//   play            optimal for the puzzles (every piece moves: an object that never moves
//                   is not known to be a piece), 16-30 seeded random moves for chess
//   camera          distance 0.6-2.0 m (0.1 m steps), pitch 20-80 degrees (5 degree steps),
//                   focal length 400-900 px at 640 wide (50 px steps)
//   resolution      160x120, 320x240, 480x360 or 640x480
//   noise           0, 1, 2 or 3 (Kinect-like; 1 = Khoshelham and Elberink's sensor)
//   hand            on (2 of 3) or off
//   frame rate      15-30 fps;  pace 1-8 (speed-up over a human's)
//   seed            1-999 (random play, sensor noise)
// A draw whose recording would exceed MAX_MPIXELS million pixels (frames x width x height,
// estimated from the recorder's phase durations, docs/games.md) is drawn again, so a sample
// stays within a time budget: Hanoi with 7 or 8 disks (127 and 255 moves) then comes at small
// resolutions or fast paces only. 0 (the default) draws without a cap.
//   vision_matrix_configs SEED COUNT [MAX_MPIXELS]
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "onlooker/games/play.hpp"

namespace {

// games' SplitMix64: identical on every platform, so a seed names the same sample everywhere.
struct Rng {
  onlooker::games::SplitMix64 g;
  int in(int lo, int hi) { return lo + static_cast<int>(g.below(static_cast<uint64_t>(hi - lo + 1))); }
};

// Frames of a recording of `moves` moves: the recorder's phase durations at pace 1 (games'
// Pace: 1.74 s a move with the hand, 0.88 s without; 0.5 s idle at each end), each phase
// at least one frame and each rest at least two (build_timeline).
double estimated_frames(int moves, bool hand, int fps, int pace) {
  auto frames = [&](double seconds, int least) { return std::max<double>(least, std::round(seconds * fps / pace)); };
  const double with_hand = frames(0.25, 1) + frames(0.12, 1) + frames(0.07, 1) + frames(0.07, 1) +
                           frames(0.10, 1) + frames(0.25, 1);
  const double move = frames(0.17, 1) + frames(0.27, 1) + frames(0.17, 1) + frames(0.27, 2) + (hand ? with_hand : 0);
  return 2 * frames(0.5, 2) + moves * move;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::fprintf(stderr, "usage: vision_matrix_configs SEED COUNT [MAX_MPIXELS]\n");
    return 2;
  }
  char* end = nullptr;
  const unsigned long long seed = std::strtoull(argv[1], &end, 10);
  if (*end) return std::fprintf(stderr, "vision_matrix_configs: bad seed '%s'\n", argv[1]), 2;
  const long count = std::strtol(argv[2], &end, 10);
  if (*end || count < 1 || count > 100000)
    return std::fprintf(stderr, "vision_matrix_configs: bad count '%s'\n", argv[2]), 2;
  double max_mpixels = 0;
  if (argc == 4) {
    max_mpixels = std::strtod(argv[3], &end);
    if (*end || max_mpixels < 0) return std::fprintf(stderr, "vision_matrix_configs: bad cap '%s'\n", argv[3]), 2;
  }
  Rng rng{onlooker::games::SplitMix64(seed)};
  for (long i = 0; i < count;) {
    std::string game, gopts, moves;
    int move_count = 0;
    switch (rng.in(0, 3)) {
      case 0: {
        game = "hanoi";
        const int disks = rng.in(3, 8);
        gopts = "--disks " + std::to_string(disks);
        move_count = (1 << disks) - 1;
        break;
      }
      case 1: {
        game = "coloured-hanoi";
        const int disks = rng.in(3, 7);
        gopts = "--disks " + std::to_string(disks) + " --distractors " + std::to_string(rng.in(0, 4));
        move_count = 3 * disks;  // an upper bound of its optimal plays (each pole's pair shifts)
        break;
      }
      case 2: {
        game = "peg";
        const int pegs = rng.in(2, 4);
        gopts = "--pegs " + std::to_string(pegs);
        move_count = pegs * (pegs + 2);  // the optimal play of n+n pegs
        break;
      }
      default: {
        game = "chess";
        const int board = rng.in(4, 8);
        gopts = "--board " + std::to_string(board) + " --knights " + std::to_string(rng.in(1, 4)) +
                " --bishops " + std::to_string(rng.in(1, 4));
        move_count = rng.in(16, 30);
        moves = " --moves random:" + std::to_string(move_count);
        break;
      }
    }
    const int fps = rng.in(15, 30);
    const int pace = rng.in(1, 8);
    const bool hand = rng.in(0, 2) != 0;
    const int noise = rng.in(0, 3);
    static const int widths[] = {160, 320, 480, 640};
    const int width = widths[rng.in(0, 3)];
    const int distance_dm = rng.in(6, 20);
    const int pitch = 5 * rng.in(4, 16);
    const int focal = 50 * rng.in(8, 18);
    const int run_seed = rng.in(1, 999);
    const double mpixels = estimated_frames(move_count, hand, fps, pace) * width * (width * 3 / 4) / 1e6;
    if (max_mpixels > 0 && mpixels > max_mpixels) continue;  // over the budget: draw again
    char camera[96];
    std::snprintf(camera, sizeof camera, " --cam-distance %d.%d --cam-pitch %d --focal %d", distance_dm / 10,
                  distance_dm % 10, pitch, focal);
    const std::string ropts = "--width " + std::to_string(width) + " --height " + std::to_string(width * 3 / 4) +
                              " --fps " + std::to_string(fps) + " --pace " + std::to_string(pace) + " --noise " +
                              std::to_string(noise) + camera + " --seed " + std::to_string(run_seed) +
                              (hand ? "" : " --no-hand") + moves;
    std::printf("m%03ld.%s|%s|%s|%s\n", i, game.c_str(), game.c_str(), gopts.c_str(), ropts.c_str());
    ++i;
  }
  return 0;
}
