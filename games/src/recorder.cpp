// Recording a play: option checks, the output folder protocol (render into DIR.tmp-XXXXXX,
// rename at the end), and rendering frames on several threads into PCD or TUM files. Frame i's bytes depend only
// on the options and i, so the thread count never changes the output.
#include "onlooker/games/recorder.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "onlooker/games/pcd.hpp"
#include "onlooker/games/play.hpp"
#include "onlooker/games/tum.hpp"
#include "onlooker/logic/files.hpp"
#include "onlooker/logic/workers.hpp"

namespace onlooker::games {
namespace fs = std::filesystem;

namespace {

void check(bool ok, const std::string& message) {
  if (!ok) throw GameError(message);
}

fs::path clean_path(const std::string& s) {
  fs::path p(s);
  while (p.has_filename() == false && p.has_parent_path() && p != p.root_path())
    p = p.parent_path();  // "out/" -> "out"
  return p;
}

std::atomic<bool> g_cancel{false};

}  // namespace

void cancel_recording() { g_cancel.store(true); }

void validate(const RecordOptions& o) {
  check(!o.out_dir.empty(), "--out DIR is required");
  check(o.width >= 32 && o.width <= 4096, "--width must be between 32 and 4096");
  check(o.height >= 24 && o.height <= 4096, "--height must be between 24 and 4096");
  check(o.fps >= 1 && o.fps <= 240, "--fps must be between 1 and 240");
  check(o.pace >= 0.05 && o.pace <= 20, "--pace must be between 0.05 and 20");
  check(o.noise >= 0 && o.noise <= 5, "--noise must be between 0 (exact) and 5");
  check(o.threads >= 0 && o.threads <= 64, "--threads must be between 0 (one per core) and 64");
  check(o.focal >= 100 && o.focal <= 2000, "--focal must be between 100 and 2000 (pixels at 640 wide)");
  check(o.cam_distance >= 0.5 && o.cam_distance <= 3, "--cam-distance must be between 0.5 and 3 m");
  check(o.cam_pitch >= 15 && o.cam_pitch <= 89, "--cam-pitch must be between 15 and 89 degrees");
  check(o.format == "pcd" || o.format == "tum", "--format must be pcd or tum");
  const fs::path out = clean_path(o.out_dir);
  std::error_code ec;
  const fs::path parent = out.has_parent_path() ? out.parent_path() : fs::path(".");
  check(fs::is_directory(parent, ec),
        "cannot write '" + o.out_dir + "': folder '" + parent.string() + "' does not exist");
  if (fs::exists(out, ec)) {
    check(fs::is_directory(out, ec), "'" + o.out_dir + "' exists and is not a folder");
    const bool empty = fs::is_empty(out, ec);
    check(empty || o.force,
          "'" + o.out_dir + "' exists and is not empty; use --force to replace it");
    check(empty || fs::exists(out / "truth.json", ec),
          "'" + o.out_dir + "' is not an earlier recording (no truth.json); "
          "--force only replaces recordings, so remove it yourself");
  }
  check(access(parent.c_str(), W_OK) == 0,
        "cannot write into folder '" + parent.string() + "': " + std::strerror(errno));
}

Camera camera_for(const RecordOptions& o) {
  return make_camera(o.width, o.height, o.focal, o.cam_distance, o.cam_pitch, Vec3{0, 0.02f, 0});
}

SensorOptions sensor_for(double level) {
  SensorOptions s;
  s.level = level;
  return s;
}

uint64_t frame_seed(uint64_t seed, size_t index) {
  SplitMix64 r(seed * 0x9E3779B97F4A7C15ull + index);
  return r.next();
}

std::string frame_name(size_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "frame_%06zu.pcd", index);
  return buf;
}

std::string frame_file(size_t index, const RecordOptions& o) {
  return o.format == "tum" ? "rgb/" + tum_stamp(index, o.fps) + ".png" : frame_name(index);
}

void check_renderable(const Game& g) {
  const GameSpec* spec = find_game(g.name());
  if (spec && !spec->renderable)
    throw GameError(g.name() + " is not renderable yet (games solve " + g.name() +
                    " --moves random:N prints a play)");
}

RecordSummary record(const Game& g, const std::vector<Move>& moves, const RecordOptions& o,
                     const std::function<void(size_t, size_t)>& progress) {
  check_renderable(g);
  validate(o);
  const auto t0 = std::chrono::steady_clock::now();
  const Timeline tl = build_timeline(g, moves, o.fps, o.pace, o.hand);
  const Camera cam = camera_for(o);
  const SensorOptions sensor = sensor_for(o.noise);

  const fs::path out = clean_path(o.out_dir);
  std::string tmpl = out.string() + ".tmp-XXXXXX";
  if (!mkdtemp(tmpl.data()))
    throw GameError("cannot create a folder next to '" + o.out_dir + "': " + std::strerror(errno));
  const fs::path tmp(tmpl);
  {
    // mkdtemp makes the folder private (0700); give it the permissions mkdir would.
    const mode_t mask = umask(0);
    umask(mask);
    std::error_code ec;
    fs::permissions(tmp, static_cast<fs::perms>(0777 & ~mask), ec);
  }
  RecordSummary sum;
  try {
    const Renderer renderer(cam, static_primitives(g));
    const bool tum = o.format == "tum";
    if (tum) make_tum_folders(tmp.string());
    const size_t n = tl.frames.size();
    logic::WorkerPool pool(
        logic::workers_for(o.threads > 0 ? static_cast<unsigned>(o.threads) : 0, n));
    std::atomic<size_t> bytes{0};
    std::vector<std::vector<uint32_t>> visible(n, std::vector<uint32_t>(g.pieces().size(), 0));
    // Reused by each worker: one allocation per worker, not per frame.
    struct Scratch {
      FrameBuffer fb;
      PcdScratch pcd;
      TumScratch tum;
      std::vector<Primitive> dyn;
    };
    std::vector<Scratch> scratch(pool.size());
    pool.run_indices(
        n,
        [&](size_t i, unsigned w) {
          if (g_cancel.load()) throw GameError("interrupted; nothing was written");
          Scratch& s = scratch[w];
          s.dyn.clear();
          dynamic_primitives(g, tl.frames[i], s.dyn);
          renderer.render(s.dyn, sensor, frame_seed(o.seed, i), s.fb);
          // A piece's pixels that the sensor returns a depth for: an edge or dark pixel it
          // drops (NaN) shows nothing of the piece to what reads the frame.
          for (size_t k = 0; k < s.fb.owner.size(); ++k)
            if (s.fb.owner[k] >= 0 && std::isfinite(s.fb.z[k])) ++visible[i][s.fb.owner[k]];
          bytes += tum ? write_tum_frame(tmp.string(), i, o.fps, s.fb, s.tum)
                       : write_pcd((tmp / frame_name(i)).string(), s.fb, s.pcd);
        },
        progress);
    if (g_cancel.load()) throw GameError("interrupted; nothing was written");
    if (tum) write_tum_index(tmp.string(), n, o.fps, cam);
    std::string why;
    const std::string truth_path = (tmp / "truth.json").string();
    if (!logic::write_file_atomically(truth_path, truth_json(g, tl, cam, o, &visible), &why))
      throw std::runtime_error(truth_path + ": " + why);
    if (!logic::replace_folder(tmp.string(), out.string(), &why))
      throw std::runtime_error(o.out_dir + ": " + why);
    sum.frames = n;
    sum.bytes = bytes;
  } catch (const GameError&) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw;
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove_all(tmp, ec);
    throw GameError(std::string("recording failed: ") + e.what());
  }
  sum.states = tl.states.size();
  sum.moves = moves.size();
  sum.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

}  // namespace onlooker::games
