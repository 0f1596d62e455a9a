// `vision extract` on a recording with degenerate frames, through the real CLI: a frame that
// is all NaN, one at 1e30 and one cluttered with more clusters above the table than a game
// has are skipped, each with a warning naming the frame and the cause that states.json
// keeps; the run goes on, finds the game and exits 0, the same for one and two threads;
// with --strict it exits non-zero and writes nothing. `vision report` lists the warnings by
// kind and marks the skipped frames on the timeline. (A separate binary: it runs `vision`.)
#include <doctest/doctest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "../synthetic_scene.hpp"
#include "onlooker/obs/states.hpp"
#include "onlooker/vision/frame.hpp"

namespace fs = std::filesystem;
using onlooker::vision::Frame;

namespace {

fs::path temp_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() /
               ("onlooker_degenerate_cli_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

std::string quoted(const fs::path& p) {
  return "'" + p.string() + "'";
}

// Runs the vision CLI with `args`; its exit status, stderr in `err`.
int run_vision(const std::string& args, const fs::path& err_file, std::string& err) {
  const std::string cmd =
      std::string("'") + ONLOOKER_VISION + "' " + args + " 2> " + quoted(err_file);
  const int status = std::system(cmd.c_str());
  std::ifstream in(err_file);
  std::stringstream ss;
  ss << in.rdbuf();
  err = ss.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The table with a green disk at world x, `lift` metres above the table (0: resting on it).
Frame disk_frame(const std::string& name, double x, double lift = 0) {
  synthetic::Scene s;
  s.cylinders.push_back({x, 0.05, 0.03, lift, lift + 0.04, {30, 190, 40}});
  return synthetic::render(s, synthetic::Camera{}, name, 97);
}

// The table under a grid of small pieces in two colours, 2.5 cm apart: far more clusters
// above it than any game has.
Frame clutter_frame(const std::string& name) {
  synthetic::Scene s;
  int k = 0;
  for (double y = -0.25; y <= 0.3; y += 0.025)
    for (double x = -0.4; x <= 0.4; x += 0.025, ++k)
      s.cylinders.push_back({x, y, 0.008, 0.0, 0.02,
                             k % 2 ? synthetic::Rgb{210, 30, 30} : synthetic::Rgb{30, 60, 220}});
  return synthetic::render(s, synthetic::Camera{}, name);
}

}  // namespace

TEST_CASE(
    "vision extract: degenerate frames are skipped with a warning in states.json; --strict fails, "
    "writes nothing") {
  const fs::path base = temp_dir("run"), rec = base / "rec";
  fs::create_directories(rec);
  // A disk moves between two places three times, 9 frames at each, the first of them (but
  // the recording's first) with the disk lifted halfway: nothing at rest crosses 0.2 m in one
  // frame.
  int frame = 0;
  for (double x : {-0.1, 0.1, -0.1, 0.1})
    for (int i = 0; i < 9; ++i, ++frame) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06d.pcd", frame);
      Frame f = frame > 0 && i == 0 ? disk_frame(name, 0.0, 0.06) : disk_frame(name, x);
      if (frame == 4)
        std::fill(f.xyz.begin(), f.xyz.end(), std::numeric_limits<float>::quiet_NaN());
      if (frame == 22) std::fill(f.xyz.begin(), f.xyz.end(), 1e30f);
      if (frame == 13) f = clutter_frame(name);
      REQUIRE(onlooker::vision::write_frame(f, (rec / name).string()).empty());
    }
  const fs::path err_file = base / "stderr.txt";
  std::string err;

  // Without --strict: exit 0, the game found, every skipped frame named with its cause.
  std::string states_of[2];
  for (int threads = 1; threads <= 2; ++threads) {
    const fs::path obs = base / ("obs" + std::to_string(threads));
    const int rc = run_vision(
        "extract " + quoted(rec) + " -o " + quoted(obs) + " -q -j " + std::to_string(threads),
        err_file, err);
    INFO(err);
    REQUIRE(rc == 0);
    CHECK(err.find("frame_000013.pcd: ") != std::string::npos);
    CHECK(err.find("clusters above the table") != std::string::npos);
    const auto s = onlooker::obs::read_states((obs / "states.json").string());
    CHECK(s.states.size() == 4);
    CHECK(s.moves.size() == 3);
    CHECK(s.frames.count == 33);
    CHECK(s.frames.range_first == 0);
    CHECK(s.frames.range_end == 36);
    REQUIRE(s.frames.skipped.size() == 3);
    struct Expected {
      const char* kind;
      int64_t frame;
      const char* cause;
    };
    for (const Expected& e : {Expected{"no_valid_points", 4, "are NaN"},
                              Expected{"too_many_clusters", 13, "clusters above the table"},
                              Expected{"no_valid_points", 22, "finite, none at a depth of"}}) {
      const onlooker::obs::States::Warning* w = nullptr;
      for (const auto& c : s.warnings)
        if (c.frame == e.frame) w = &c;
      REQUIRE_MESSAGE(w, "no warning about frame " << e.frame);
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06d.pcd", static_cast<int>(e.frame));
      CHECK(w->kind == e.kind);
      CHECK(w->file == name);
      CHECK(w->skipped);
      CHECK(w->message.rfind(std::string(name) + ": ", 0) == 0);
      CHECK(w->message.find(e.cause) != std::string::npos);
    }
    // The disk ends where it stood two states before: no goal/1 examples, and a warning.
    REQUIRE(s.warnings.size() == 4);  // nothing else went wrong
    CHECK(s.warnings.back().kind == "final_state_seen_before");
    CHECK(s.warnings.back().file == "frame_000032.pcd");  // the final state: frames 28-35 at rest
    CHECK_FALSE(s.warnings.back().skipped);
    CHECK(read_all(obs / "clauses.pl").find("goal(") == std::string::npos);
    CHECK(read_all(obs / "clauses.pl").find("\nstart(s1).\n") != std::string::npos);
    states_of[threads - 1] = read_all(obs / "states.json");
  }
  CHECK(states_of[0] == states_of[1]);

  // The report lists them by kind, each frame linked to its mark on the timeline.
  const fs::path page = base / "report.html";
  REQUIRE(run_vision("report " + quoted(base / "obs1") + " -o " + quoted(page) + " -q", err_file,
                     err) == 0);
  const std::string html = read_all(page);
  CHECK(html.find("data-kind=\"too_many_clusters\"") != std::string::npos);
  CHECK(html.find("data-kind=\"no_valid_points\"") != std::string::npos);
  for (const char* f : {"4", "13", "22"}) {
    INFO("frame " << f);
    CHECK(html.find("<a href=\"#frame-" + std::string(f) + "\">frame " + f + "</a>") !=
          std::string::npos);
    CHECK(html.find("<rect id=\"frame-" + std::string(f) + "\"") != std::string::npos);
    CHECK(html.find("id=\"warning-frame-" + std::string(f) + "\"") != std::string::npos);
  }

  // --strict: the first unusable frame is an error; no output folder, nothing left beside it.
  const fs::path strict = base / "strict";
  const int rc = run_vision("extract " + quoted(rec) + " -o " + quoted(strict) + " -q --strict",
                            err_file, err);
  INFO(err);
  CHECK(rc != 0);
  CHECK(err.find("frame_000004.pcd: no valid points") != std::string::npos);
  CHECK_FALSE(fs::exists(strict));
  for (const auto& e : fs::directory_iterator(base))
    CHECK(e.path().filename().string().find("strict") == std::string::npos);
  // A cluttered frame alone is an error with --strict too.
  const fs::path clutter_only = base / "rec2";
  fs::create_directories(clutter_only);
  for (int i = 0; i < 3; ++i) {
    const std::string name = "frame_00000" + std::to_string(i) + ".pcd";
    REQUIRE(onlooker::vision::write_frame(i == 1 ? clutter_frame(name) : disk_frame(name, 0.0),
                                          (clutter_only / name).string())
                .empty());
  }
  CHECK(run_vision("extract " + quoted(clutter_only) + " -o " + quoted(strict) + " -q --strict",
                   err_file, err) != 0);
  CHECK(err.find("frame_000001.pcd: ") != std::string::npos);
  CHECK(err.find("clusters above the table") != std::string::npos);
  CHECK_FALSE(fs::exists(strict));
  fs::remove_all(base);
}

TEST_CASE("vision inspect --segment: the choices in --help, a wrong one named, any letter case") {
  const fs::path base = temp_dir("segment");
  const fs::path err_file = base / "stderr.txt", frame = base / "frame_000000.pcd";
  REQUIRE(onlooker::vision::write_frame(disk_frame(frame.filename().string(), 0.0), frame.string()).empty());
  std::string err;
  CHECK(run_vision("inspect --help > " + quoted(base / "help.txt"), err_file, err) == 0);
  CHECK(read_all(base / "help.txt").find("--segment TEXT:{colour,geometry}") != std::string::npos);

  const int rc = run_vision("inspect " + quoted(frame) + " --segment shape", err_file, err);
  CHECK(rc != 0);
  CHECK(err.find("shape not in {colour,geometry}") != std::string::npos);

  for (const char* by : {"geometry", "Geometry", "COLOUR"}) {
    INFO(by);
    CHECK(run_vision("inspect " + quoted(frame) + " --segment " + by + " > " + quoted(base / "out.txt"),
                     err_file, err) == 0);
    CHECK(read_all(base / "out.txt").find("object") != std::string::npos);
  }
  fs::remove_all(base);
}
