// Piece attributes under sensor noise (issue 13): `vision extract` on recordings of the test's
// own ray caster with Kinect-like depth noise, sigma(z) = k z^2 along the view ray, from
// seeded random cameras 0.6-2 m from the table. Disks 8 mm apart in diameter must be measured
// in that order and told apart, disks of one diameter measured one size; a 15 mm disk
// threaded on a pole of its colour must be measured 15 mm tall, not the pole's height.
#include <doctest/doctest.h>

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "onlooker/vision/extract.hpp"
#include "synthetic_scene.hpp"

using namespace onlooker::vision;
namespace fs = std::filesystem;

namespace {

constexpr double kKinectNoise = 1.425e-3;  // a Kinect's sigma(z) = k z^2 (metres)
constexpr double kDiskHeight = 0.015;      // a Hanoi disk
// The disks whose sizes are compared: 20 mm tall. A 15 mm disk 0.66 m from the camera shows
// only its points above --min-height (8 mm), a span under a piece's least height, and is
// taken for a flat fixture in some frames (pipeline/frames.cpp), which is not what is tested.
constexpr double kSizeDiskHeight = 0.02;

// A recording's folder under the system's temporary one, removed again however the test
// ends (a failed REQUIRE too).
struct Recording {
  fs::path dir;
  explicit Recording(const std::string& name)
      : dir(fs::temp_directory_path() /
            ("onlooker_measure_" + name + "_" + std::to_string(::getpid()))) {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Recording() { fs::remove_all(dir); }
  Recording(const Recording&) = delete;
  Recording& operator=(const Recording&) = delete;
};

struct Disk {
  double radius, height;
  synthetic::Rgb colour;
  int place;
};

// A row of places along the table's x, `spacing` apart, centred, with an optional pole of
// `pole_colour` at each.
struct Row {
  int places = 5;
  double spacing = 0.1;
  double pole_height = 0;  // 0: no poles
  synthetic::Rgb pole_colour{};
  double x(int place) const { return (place - (places - 1) / 2.0) * spacing; }
};

// The camera `distance` metres from the row's centre, looking down at `pitch` degrees, 640x480
// with a Kinect's 525 px focal length.
synthetic::Camera camera(double distance, double pitch_deg) {
  synthetic::Camera cam;
  cam.width = 640, cam.height = 480, cam.f = 525;
  const double pitch = pitch_deg * M_PI / 180;
  cam.target = {0, 0, 0};
  cam.eye = {0, -distance * std::cos(pitch), distance * std::sin(pitch)};
  return cam;
}

// Depth noise of `level` Kinects: each point moves along its ray by a normal error of
// level k z^2.
void add_noise(Frame& f, double level, std::mt19937& rng) {
  std::normal_distribution<double> n01(0, 1);
  for (size_t i = 0; i < f.size(); ++i) {
    float* p = &f.xyz[3 * i];
    if (!std::isfinite(p[2])) continue;
    const double z = p[2], z2 = z + level * kKinectNoise * z * z * n01(rng);
    const double s = z2 / z;
    for (int a = 0; a < 3; ++a) p[a] = static_cast<float>(p[a] * s);
  }
}

// Renders the disks at their places, then every move (disk, to-place) in turn: the disk rises
// 8 cm above the poles (or the table), slides over and comes down (pieces that move by themselves,
// no hand), each state held for 8 frames. A disk lands on the table (or on its place's pole).
void render(const fs::path& dir, std::vector<Disk> disks,
            const std::vector<std::pair<int, int>>& moves, const Row& row,
            const synthetic::Camera& cam, double noise, std::mt19937& rng) {
  int frame = 0;
  auto shoot = [&](const std::vector<Disk>& ds, int moving, double mx, double mz) {
    synthetic::Scene s;
    s.table_x = 0.33, s.table_y0 = -0.18, s.table_y1 = 0.18;
    if (row.pole_height > 0)
      for (int p = 0; p < row.places; ++p)
        s.cylinders.push_back({row.x(p), 0, 0.005, 0, row.pole_height, row.pole_colour});
    for (int i = 0; i < static_cast<int>(ds.size()); ++i) {
      const double x = i == moving ? mx : row.x(ds[i].place), z = i == moving ? mz : 0;
      s.cylinders.push_back({x, 0, ds[i].radius, z, z + ds[i].height, ds[i].colour});
    }
    char name[64];
    std::snprintf(name, sizeof name, "frame_%06d.pcd", frame++);
    Frame f = synthetic::render(s, cam, name);
    add_noise(f, noise, rng);
    REQUIRE(write_frame(f, (dir / name).string()).empty());
  };
  for (int i = 0; i < 8; ++i) shoot(disks, -1, 0, 0);
  for (auto [k, to] : moves) {
    const double x0 = row.x(disks[k].place), x1 = row.x(to), lift = row.pole_height + 0.08;
    for (int i = 1; i <= 3; ++i) shoot(disks, k, x0, lift * i / 3);
    for (int i = 1; i <= 6; ++i) shoot(disks, k, x0 + (x1 - x0) * i / 6, lift);
    for (int i = 2; i >= 0; --i) shoot(disks, k, x1, lift * i / 3);
    disks[k].place = to;
    for (int i = 0; i < 8; ++i) shoot(disks, -1, 0, 0);
  }
}

Extraction extract_quiet(const fs::path& dir) {
  ExtractOptions opt;
  opt.threads = 1;
  return extract(dir.string(), opt);
}

// The piece of each disk: pieces are named in reading order of the first state, by place.
std::vector<const PieceInfo*> by_disk(const Extraction& x, const std::vector<Disk>& disks) {
  std::vector<int> order(disks.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return disks[a].place < disks[b].place; });
  std::vector<const PieceInfo*> out(disks.size(), nullptr);
  for (size_t k = 0; k < order.size() && k < x.pieces.size(); ++k) out[order[k]] = &x.pieces[k];
  return out;
}

}  // namespace

TEST_CASE(
    "measure: disks 8 mm apart in diameter are ordered and told apart, equal ones equal, under "
    "depth noise") {
  const synthetic::Rgb colours[] = {{210, 30, 30}, {30, 160, 50}, {30, 60, 220}, {220, 200, 30}};
  for (unsigned seed = 1; seed <= 4; ++seed) {
    std::mt19937 rng(seed);
    const double distance = std::uniform_real_distribution<double>(0.6, 2.0)(rng);
    const double noise = std::uniform_real_distribution<double>(1.0, 2.0)(rng);
    const double d0 = std::uniform_real_distribution<double>(0.040, 0.055)(rng);
    // Diameters d0, d0 + 8 mm, d0 + 16 mm and a second d0 + 8 mm, at shuffled places.
    const double diameters[] = {d0, d0 + 0.008, d0 + 0.016, d0 + 0.008};
    std::vector<int> places = {0, 1, 2, 3};
    std::shuffle(places.begin(), places.end(), rng);
    std::vector<Disk> disks;
    for (int i = 0; i < 4; ++i)
      disks.push_back({diameters[i] / 2, kSizeDiskHeight, colours[i], places[i]});
    CAPTURE(seed);
    CAPTURE(distance);
    CAPTURE(noise);
    CAPTURE(d0);
    const Recording rec("sizes");
    // Every disk moves once, to the free place: each is seen at two places.
    std::vector<std::pair<int, int>> moves;
    std::vector<int> at = places;
    int free_place = 4;
    for (int k : {0, 1, 2, 3}) {
      moves.push_back({k, free_place});
      std::swap(free_place, at[k]);
    }
    render(rec.dir, disks, moves, Row{}, camera(distance, 50), noise, rng);
    const Extraction x = extract_quiet(rec.dir);
    REQUIRE(x.pieces.size() == 4);
    const auto p = by_disk(x, disks);
    for (int i = 0; i < 4; ++i)
      MESSAGE("disk ", 1000 * diameters[i], " mm: size ", p[i]->size_mm, " mm");
    CHECK(p[0]->size_mm < p[1]->size_mm);
    CHECK(p[1]->size_mm < p[2]->size_mm);
    CHECK(p[1]->size_mm == p[3]->size_mm);
  }
}

TEST_CASE(
    "measure: a 15 mm disk threaded on a pole of its colour is 15 mm tall under depth noise") {
  for (unsigned seed = 1; seed <= 3; ++seed) {
    std::mt19937 rng(100 + seed);
    const double distance = std::uniform_real_distribution<double>(0.6, 2.0)(rng);
    const double noise = std::uniform_real_distribution<double>(1.0, 2.0)(rng);
    CAPTURE(seed);
    CAPTURE(distance);
    CAPTURE(noise);
    Row row;
    row.places = 3;
    row.spacing = 0.125;
    row.pole_height = 0.06;
    row.pole_colour = {230, 120, 20};  // orange, like the disk: one colour class
    std::vector<Disk> disks = {{0.03, kDiskHeight, {230, 120, 20}, 0},
                               {0.022, kDiskHeight, {30, 60, 220}, 2}};
    const Recording rec("pole");
    render(rec.dir, disks, {{0, 1}, {1, 0}, {0, 2}}, row, camera(distance, 50), noise, rng);
    const Extraction x = extract_quiet(rec.dir);
    REQUIRE(x.pieces.size() == 2);
    const auto p = by_disk(x, disks);
    // The stated bound: a height is the span of two height percentiles, each within half a
    // pixel and 1.5 sigma of the depth model at the table (pipeline/thresholds.cpp), and
    // never tighter than 3 mm.
    const double z = distance, bound = std::max(0.003, z / 525 + 3 * noise * kKinectNoise * z * z);
    for (int i = 0; i < 2; ++i) {
      MESSAGE("disk ", i, ": height ", p[i]->height_mm, " mm, bound ", 1000 * bound, " mm");
      CHECK(std::abs(p[i]->height_mm - 1000 * kDiskHeight) <= 1000 * bound);
    }
    CHECK(p[0]->height_mm == p[1]->height_mm);
  }
}
