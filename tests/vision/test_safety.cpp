// `vision extract`'s safety: the output folder never is, lies inside or contains the
// recording; --force replaces only an earlier output folder; degenerate frames (all NaN,
// coordinates at 1e30, no table, truncated, dangling links, folders named *.pcd) are skipped
// with a warning naming the frame and the cause and counted (errors with --strict); and the
// result is the same for any number of threads.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <unistd.h>

#include "onlooker/logic/clause_set.hpp"
#include "onlooker/vision/extract.hpp"
#include "onlooker/vision/output.hpp"
#include "synthetic_scene.hpp"

using namespace onlooker::vision;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("onlooker_safety_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// A table with a green disk at x (world metres), `lift` metres above the table (0: resting
// on it), depth noise of about `noise` metres.
Frame table_frame(const std::string& name, double x, double noise = 0, uint64_t seed = 1,
                  double lift = 0) {
  synthetic::Scene s;
  s.cylinders.push_back({x, 0.05, 0.03, lift, lift + 0.04, {30, 190, 40}});
  Frame f = synthetic::render(s, synthetic::Camera{}, name, 97);
  uint64_t state = seed * 0x9E3779B97F4A7C15ull + 1;
  for (size_t i = 2; i < f.xyz.size(); i += 3) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const double u = static_cast<double>(state >> 11) / static_cast<double>(1ull << 53) - 0.5;
    if (std::isfinite(f.xyz[i])) f.xyz[i] += static_cast<float>(2 * noise * u);
  }
  return f;
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(dir)) out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("output: never the recording, inside it or around it, even with --force") {
  const fs::path base = temp_dir("where");
  const fs::path rec = base / "rec";
  fs::create_directories(rec);
  REQUIRE(write_frame(table_frame("frame_000000.pcd", 0.0), (rec / "frame_000000.pcd").string()).empty());
  const auto before = listing(base);
  fs::create_directory_symlink(rec, base / "alias");
  const std::string r = rec.string();
  for (bool force : {false, true}) {
    INFO("force " << force);
    CHECK_THROWS_WITH_AS(check_output(r, force, r), doctest::Contains("is the recording"), std::runtime_error);
    CHECK_THROWS_WITH_AS(check_output(r + "/", force, r), doctest::Contains("is the recording"), std::runtime_error);
    CHECK_THROWS_WITH_AS(check_output((base / "alias").string(), force, r), doctest::Contains("is the recording"),
                         std::runtime_error);
    CHECK_THROWS_WITH_AS(check_output((base / "rec" / ".." / "rec").string(), force, r),
                         doctest::Contains("is the recording"), std::runtime_error);
    CHECK_THROWS_WITH_AS(check_output((rec / "obs").string(), force, r), doctest::Contains("lies inside the recording"),
                         std::runtime_error);
    CHECK_THROWS_WITH_AS(check_output(base.string(), force, r), doctest::Contains("contains the recording"),
                         std::runtime_error);
    // The message names both folders.
    try {
      check_output(base.string(), force, r);
      FAIL("accepted");
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()).find(base.string() + " ") != std::string::npos);
      CHECK(std::string(e.what()).find(r + " ") != std::string::npos);
    }
    const Extraction x;
    CHECK_THROWS_WITH_AS(write_output(x, r, force, r), doctest::Contains("is the recording"), std::runtime_error);
  }
  fs::remove(base / "alias");
  CHECK(listing(base) == before);  // the recording is untouched
  // A sibling whose name starts like the recording's is fine.
  CHECK_NOTHROW(check_output((base / "rec_obs").string(), false, r));
  fs::remove_all(base);
}

TEST_CASE("output: --force replaces only a folder vision extract wrote") {
  const fs::path base = temp_dir("force");
  const fs::path out = base / "obs";
  fs::create_directories(out);
  std::ofstream(out / "notes.txt") << "mine\n";
  CHECK_THROWS_WITH_AS(check_output(out.string(), false), doctest::Contains("use --force"), std::runtime_error);
  CHECK_THROWS_WITH_AS(check_output(out.string(), true), doctest::Contains("not written by vision extract"),
                       std::runtime_error);
  const Extraction x;
  CHECK_THROWS_AS(write_output(x, out.string(), true), std::runtime_error);
  CHECK(fs::exists(out / "notes.txt"));
  // An empty folder, then an earlier output folder (it holds the marker), are fine.
  fs::remove(out / "notes.txt");
  write_output(x, out.string(), false);
  CHECK(fs::is_regular_file(out / kOutputMarker));
  CHECK(fs::is_regular_file(out / "states.json"));
  CHECK_THROWS_WITH_AS(write_output(x, out.string(), false), doctest::Contains("use --force"), std::runtime_error);
  std::ofstream(out / "old.txt") << "from before\n";
  write_output(x, out.string(), true);
  CHECK(fs::is_regular_file(out / "states.json"));
  CHECK_FALSE(fs::exists(out / "old.txt"));  // replaced whole
  // Nothing left beside it (no temporary or old folder).
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(base)) names.push_back(e.path().filename().string());
  CHECK(names == std::vector<std::string>{"obs"});
  fs::remove_all(base);
}

TEST_CASE("degenerate frames are skipped with a warning naming frame and cause, counted; --strict stops") {
  const fs::path rec = temp_dir("degenerate");
  for (int i = 0; i < 4; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.pcd", i * 10);
    REQUIRE(write_frame(table_frame(name, 0.0), (rec / name).string()).empty());
  }
  Frame nan = table_frame("frame_000001.pcd", 0.0);
  std::fill(nan.xyz.begin(), nan.xyz.end(), std::numeric_limits<float>::quiet_NaN());
  REQUIRE(write_frame(nan, (rec / "frame_000001.pcd").string()).empty());
  Frame huge = table_frame("frame_000002.pcd", 0.0);
  for (size_t i = 0; i < huge.size(); ++i) huge.xyz[3 * i] = huge.xyz[3 * i + 1] = 1e30f;
  REQUIRE(write_frame(huge, (rec / "frame_000002.pcd").string()).empty());
  Frame far = table_frame("frame_000003.pcd", 0.0);
  std::fill(far.xyz.begin(), far.xyz.end(), 1e30f);
  REQUIRE(write_frame(far, (rec / "frame_000003.pcd").string()).empty());
  Frame scatter = table_frame("frame_000004.pcd", 0.0);  // points everywhere: no table
  uint64_t state = 7;
  for (auto& v : scatter.xyz) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    v = 0.5f + 1.5f * static_cast<float>(state >> 40) / static_cast<float>(1 << 24);
  }
  REQUIRE(write_frame(scatter, (rec / "frame_000004.pcd").string()).empty());
  {
    std::ifstream in(rec / "frame_000000.pcd", std::ios::binary);
    const std::string all((std::istreambuf_iterator<char>(in)), {});
    std::ofstream(rec / "frame_000005.pcd", std::ios::binary) << all.substr(0, all.size() / 3);
  }
  fs::create_symlink(rec / "gone.pcd", rec / "frame_000006.pcd");
  fs::create_directories(rec / "frame_000007.pcd");
  fs::create_symlink(rec / "gone.txt", rec / "notes.txt");  // not a frame's name: only noted

  ExtractOptions opt;
  std::vector<std::string> warnings;
  opt.warn = [&](const std::string& w) { warnings.push_back(w); };
  const Extraction x = extract(rec.string(), opt);
  CHECK(x.frame_names.size() == 4);
  REQUIRE(x.skipped.size() == 7);
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"frame_000001.pcd", "no valid points"},  {"frame_000002.pcd", "no valid points"},
      {"frame_000003.pcd", "no valid points"},  {"frame_000004.pcd", "no plane found"},
      {"frame_000005.pcd", "truncated"},        {"frame_000006.pcd", "dangling symbolic link"},
      {"frame_000007.pcd", "a folder, not a frame"}};
  for (size_t i = 0; i < expected.size(); ++i) {
    INFO(x.skipped[i]);
    CHECK(x.skipped[i].rfind(expected[i].first + ": ", 0) == 0);
    CHECK(x.skipped[i].find(expected[i].second) != std::string::npos);
  }
  REQUIRE(warnings.size() == 9);
  CHECK(warnings[0].rfind("notes.txt: dangling symbolic link", 0) == 0);
  for (size_t i = 0; i < expected.size(); ++i) CHECK(warnings[i + 1] == x.skipped[i]);
  // Each kept with its kind and frame, in the order printed (the disk never moves: no game).
  const std::vector<std::string> kinds = {
      "source",           "no_valid_points",  "no_valid_points",
      "no_valid_points",  "no_table_plane",   "unreadable_frame",
      "unreadable_frame", "unreadable_frame", "no_game"};
  REQUIRE(x.warnings.size() == kinds.size());
  for (size_t i = 0; i < kinds.size(); ++i) {
    INFO(x.warnings[i].message);
    CHECK(x.warnings[i].kind == kinds[i]);
    CHECK(x.warnings[i].message == warnings[i]);
    const bool frame = i >= 1 && i <= expected.size();
    CHECK(x.warnings[i].skipped == frame);
    CHECK(x.warnings[i].frame == (frame ? static_cast<int>(i) : -1));  // frame_00000i is frame i
    if (frame) CHECK(x.warnings[i].file == expected[i - 1].first);
  }
  CHECK(x.warnings[1].message.find("all 76800 are NaN") != std::string::npos);
  CHECK(x.warnings[2].message.find(" finite, none at a depth of") != std::string::npos);
  // states.json counts them.
  CHECK(states_json(x).find("frame_000004.pcd: no plane found") != std::string::npos);

  opt.strict = true;
  CHECK_THROWS_WITH_AS(extract(rec.string(), opt), doctest::Contains("frame_000001.pcd: no valid points"),
                       std::runtime_error);
  // Only unusable frames: an error naming the folder and the first cause.
  const fs::path bad = temp_dir("allbad");
  REQUIRE(write_frame(nan, (bad / "frame_000001.pcd").string()).empty());
  CHECK_THROWS_WITH_AS(extract(bad.string(), ExtractOptions{}), doctest::Contains("none of the 1 frames could be used"),
                       std::runtime_error);
  fs::remove_all(rec);
  fs::remove_all(bad);
}

TEST_CASE("determinism: the same states and clauses for 1, 2 and 3 threads") {
  // A disk moves between two places on a noisy table (lifted halfway in the first frame of
  // each move: nothing at rest crosses 0.2 m in one frame): each frame's RANSAC plane
  // differs a little, so a plane prior kept per thread (each thread's first frame fitting
  // its own) shows in the output; this test fails with one.
  const fs::path rec = temp_dir("threads");
  int frame = 0;
  for (double x : {-0.1, 0.1, -0.1, 0.1})
    for (int i = 0; i < 9; ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%06d.pcd", frame);
      const bool in_flight = frame > 0 && i == 0;
      // Every seventh frame the table is seen slightly tilted.
      Frame f = in_flight ? table_frame(name, 0.0, 0.004, static_cast<uint64_t>(frame), 0.06)
                          : table_frame(name, x, 0.004, static_cast<uint64_t>(frame));
      if (frame % 7 == 3)
        for (size_t p = 0; p < f.size(); ++p) f.xyz[3 * p + 2] += 0.02f * f.xyz[3 * p + 1];
      REQUIRE(write_frame(f, (rec / name).string()).empty());
      ++frame;
    }
  std::string states[3], clauses[3];
  for (int t = 1; t <= 3; ++t) {
    ExtractOptions opt;
    opt.threads = t;
    const Extraction x = extract(rec.string(), opt);
    CHECK(x.moves.size() == 3);
    states[t - 1] = states_json(x);
    clauses[t - 1] = onlooker::logic::clause_set_to_json(x.clauses);
  }
  CHECK(states[0] == states[1]);
  CHECK(states[0] == states[2]);
  CHECK(clauses[0] == clauses[1]);
  CHECK(clauses[0] == clauses[2]);
  fs::remove_all(rec);
}
