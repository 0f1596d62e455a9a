// The recorder: renders a game's play into a folder of PCD frames (or a TUM RGB-D folder)
// plus truth.json, on several threads, atomically (a temporary folder renamed at the end),
// deterministically.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "onlooker/games/game.hpp"
#include "onlooker/games/render.hpp"
#include "onlooker/games/scene.hpp"

namespace onlooker::games {

/// Everything that shapes a recording besides the game and its moves.
struct RecordOptions {
  std::string out_dir;
  std::string format = "pcd";  // pcd: frame_NNNNNN.pcd; tum: a TUM RGB-D folder (tum.hpp)
  bool force = false;        // replace an existing earlier recording
  int width = 640, height = 480;
  double fps = 30;
  double pace = 1;           // speed-up over human pace (2 = twice as fast, fewer frames)
  uint64_t seed = 1;
  double noise = 1;          // sensor level; 0 = exact
  bool hand = true;
  int threads = 0;           // 0 = one per core; never changes the output
  double focal = 525;        // at 640 px width (scaled with --width)
  double cam_distance = 1.0; // metres from the board centre
  double cam_pitch = 50;     // degrees below the horizontal
  std::string moves_spec = "optimal";  // recorded in truth.json
};

/// What a recording produced.
struct RecordSummary {
  size_t frames = 0, states = 0, moves = 0;
  size_t bytes = 0;          // frame bytes written (PCD, or the PNGs)
  double seconds = 0;        // wall time
};

/// Throws GameError unless the recorder can show `g` (its game_table() row says renderable).
void check_renderable(const Game& g);

/// Checks the options (ranges, output folder); throws GameError with a user message.
void validate(const RecordOptions& o);

/// The camera the options describe, aimed at the board centre.
Camera camera_for(const RecordOptions& o);

/// The sensor settings of noise level `level`.
SensorOptions sensor_for(double level);

/// The seed of frame `index`'s sensor noise.
uint64_t frame_seed(uint64_t seed, size_t index);

/// The file name of frame `index` (frame_000000.pcd).
std::string frame_name(size_t index);

/// The file of frame `index` in a recording made with `o`: frame_name, or the colour image
/// of a TUM folder (rgb/0.033333.png).
std::string frame_file(size_t index, const RecordOptions& o);

/// truth.json text for a recording. `visible[f][p]`, when given, is the number of pixels of
/// frame f that see piece p and that the sensor returns a depth for (after its edge and dark
/// dropouts: what a reader of the frame can see of the piece).
std::string truth_json(const Game& g, const Timeline& tl, const Camera& cam,
                       const RecordOptions& o,
                       const std::vector<std::vector<uint32_t>>* visible = nullptr);

/// Asks a running record() to stop: it removes its temporary folder and throws GameError
/// ("interrupted"). Async-signal-safe (a lock-free atomic store), for SIGINT handlers.
void cancel_recording();

/// Renders `moves` of `g` into o.out_dir; throws GameError (bad options, illegal move, I/O),
/// leaving no partial output behind. `progress(done, total)` is called now and then.
RecordSummary record(const Game& g, const std::vector<Move>& moves, const RecordOptions& o,
                     const std::function<void(size_t, size_t)>& progress = {});

}  // namespace onlooker::games
