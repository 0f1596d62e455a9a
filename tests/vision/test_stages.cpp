// Unit tests of the per-stage functions of vision/: colour classes, Hungarian assignment,
// voxel overlap, exact 1-D k-means and the choice of k, board discovery, and segmentation
// of synthetic organized frames (table plane, coloured cylinders and boxes, NaNs).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <utility>

#include "onlooker/vision/board.hpp"
#include "onlooker/vision/extract.hpp"
#include "onlooker/vision/segment.hpp"
#include "onlooker/vision/track.hpp"
#include "synthetic_scene.hpp"

using namespace onlooker::vision;

TEST_CASE("HSV conversion and colour classes") {
  SegmentParams p;
  auto name = [&](int r, int g, int b) {
    const auto hsv = rgb_to_hsv(r, g, b);
    return colour_names()[colour_class(hsv[0], hsv[1], hsv[2], p)];
  };
  CHECK(name(220, 30, 30) == "red");
  CHECK(name(230, 20, 60) == "red");  // hue wraps past 345
  CHECK(name(240, 140, 20) == "orange");
  CHECK(name(230, 220, 30) == "yellow");
  CHECK(name(30, 200, 40) == "green");
  CHECK(name(30, 60, 220) == "blue");
  CHECK(name(240, 240, 240) == "white");
  CHECK(name(128, 128, 128) == "grey");
  CHECK(name(10, 10, 12) == "black");
  const auto hsv = rgb_to_hsv(0, 255, 0);
  CHECK(hsv[0] == doctest::Approx(120));
  CHECK(hsv[1] == doctest::Approx(1));
  CHECK(hsv[2] == doctest::Approx(1));
}

TEST_CASE("Hungarian assignment is optimal, handles rectangles and forbidden cells") {
  // Optimum 1+2+2 = 5 on the anti-diagonal-ish choice; greedy would take the 1 first and lose.
  const std::vector<double> c = {4, 1, 3,
                                 2, 0, 5,
                                 3, 2, 2};
  auto a = hungarian(c, 3, 3);
  REQUIRE(a.size() == 3);
  double total = 0;
  for (int r = 0; r < 3; ++r) total += c[r * 3 + a[r]];
  CHECK(total == doctest::Approx(5));
  // Brute force over all 6 permutations agrees.
  std::vector<int> perm = {0, 1, 2};
  double best = 1e9;
  do {
    best = std::min(best, c[perm[0]] + c[3 + perm[1]] + c[6 + perm[2]]);
  } while (std::next_permutation(perm.begin(), perm.end()));
  CHECK(total == doctest::Approx(best));

  // 2 rows, 3 columns.
  auto b = hungarian({5, 1, 9, 1, 7, 9}, 2, 3);
  CHECK(b == std::vector<int>{1, 0});
  // 3 rows, 1 column: only the cheapest row gets it.
  auto d = hungarian({3, 1, 2}, 3, 1);
  CHECK(d == std::vector<int>{-1, 0, -1});
  // Forbidden cells are never chosen, even if that leaves a row unassigned.
  const double X = 1e9;
  auto e = hungarian({X, X, 1, X}, 2, 2, X);
  CHECK(e == std::vector<int>{-1, 0});
}

TEST_CASE("voxel keys, IoU and touching") {
  std::vector<float> a, b, far;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) {
      a.insert(a.end(), {0.005f + 0.01f * i, 0.005f + 0.01f * j, 0.505f});
      b.insert(b.end(), {0.055f + 0.01f * i, 0.005f + 0.01f * j, 0.505f});  // shifted 5 voxels
      far.insert(far.end(), {0.5f + 0.01f * i, 0.005f + 0.01f * j, 0.505f});
    }
  const auto ka = voxel_keys(a, 0.01), kb = voxel_keys(b, 0.01), kf = voxel_keys(far, 0.01);
  CHECK(ka.size() == 100);
  CHECK(voxel_iou(ka, ka) == doctest::Approx(1.0));
  CHECK(voxel_iou(ka, kb) == doctest::Approx(50.0 / 150.0));
  CHECK(voxel_iou(ka, kf) == 0.0);
  CHECK(voxels_touch(ka, kb));
  CHECK_FALSE(voxels_touch(ka, kf));
}

TEST_CASE("exact 1-D k-means and the choice of k") {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0, 0.002);
  std::vector<double> v;
  for (double c : {-0.15, 0.0, 0.15})
    for (int i = 0; i < 20; ++i) v.push_back(c + noise(rng));
  double sse = 0;
  std::vector<int> labels;
  auto centres = kmeans_1d(v, 3, &labels, &sse);
  REQUIRE(centres.size() == 3);
  CHECK(centres[0] == doctest::Approx(-0.15).epsilon(0.02));
  CHECK(centres[1] == doctest::Approx(0.0).scale(1).epsilon(0.003));
  CHECK(centres[2] == doctest::Approx(0.15).epsilon(0.02));
  CHECK(labels[0] == 0);
  CHECK(labels[25] == 1);
  CHECK(sse < 60 * 0.003 * 0.003);
  CHECK(choose_k(v, 10, "elbow").k == 3);
  CHECK(choose_k(v, 10, "silhouette").k == 3);

  // Seven equally spaced holes with noisier positions (the case where the largest drop of
  // the error curve alone would say 2).
  std::vector<double> w;
  std::normal_distribution<double> noisy(0, 0.004);
  for (int h = 0; h < 7; ++h)
    for (int i = 0; i < 8; ++i) w.push_back(0.04 * h + noisy(rng));
  CHECK(choose_k(w, 12, "elbow").k == 7);
  CHECK(choose_k(w, 12, "silhouette").k == 7);

  // Three poles 14 cm apart, one footprint 2 cm off its pole (a disk seen in part): the
  // width rule splits that pole in two; places closer than a piece is wide cannot both hold
  // one, so with the pieces' gap the three poles come back.
  std::vector<double> poles;
  for (double c : {-0.14, 0.0, 0.14})
    for (int i = 0; i < 10; ++i) poles.push_back(c + noise(rng));
  poles.push_back(-0.16);
  CHECK(choose_k(poles, 10, "elbow").k == 4);
  CHECK(choose_k(poles, 10, "elbow", 4.0, 0.003, 0.03).k == 3);

  // One place only.
  std::vector<double> one(10, 0.3);
  CHECK(choose_k(one, 5, "elbow").k == 1);

  // k-means is exact: compare with brute force over all splits of 6 sorted values into 2.
  std::vector<double> s = {0.0, 0.1, 0.15, 0.5, 0.55, 0.9};
  double best = 1e9;
  for (int cut = 1; cut < 6; ++cut) {
    auto err = [&](int lo, int hi) {
      double m = 0;
      for (int i = lo; i < hi; ++i) m += s[i] / (hi - lo);
      double e = 0;
      for (int i = lo; i < hi; ++i) e += (s[i] - m) * (s[i] - m);
      return e;
    };
    best = std::min(best, err(0, cut) + err(cut, 6));
  }
  double got = 0;
  kmeans_1d(s, 2, nullptr, &got);
  CHECK(got == doctest::Approx(best));
}

TEST_CASE("board discovery: 1-D line of places and a 2-D grid") {
  const Vec3 normal{0, -0.7071, -0.7071};
  // In-plane directions for a camera looking down at 45 degrees: x = (1,0,0), y = (0,-0.7071,0.7071).
  std::vector<Vec3> line;
  for (int p = 0; p < 5; ++p)
    for (int i = 0; i < 4; ++i)
      line.push_back({-0.1 + 0.05 * p + 0.001 * i, 0.0005 * i * -0.7071, 1.0 + 0.0005 * i * 0.7071});
  Board b = discover_board(line, normal, {});
  CHECK(b.dimensions == 1);
  CHECK(b.x_centres.size() == 5);
  CHECK(b.x_axis.x > 0.99);
  CHECK(b.x_place(b.to_board(line.front()).x) == 1);
  CHECK(b.x_place(b.to_board(line.back()).x) == 5);

  // A 4x4 grid rotated by 30 degrees in the plane: the grid axes must be recovered.
  std::vector<Vec3> grid;
  const double t = 30 * M_PI / 180, s = 0.05;
  const Vec3 ex{1, 0, 0}, ey{0, -0.7071, 0.7071};
  for (int gx = 0; gx < 4; ++gx)
    for (int gy = 0; gy < 4; ++gy) {
      const double u = std::cos(t) * gx * s - std::sin(t) * gy * s, v = std::sin(t) * gx * s + std::cos(t) * gy * s;
      grid.push_back({u * ex.x + v * ey.x, u * ex.y + v * ey.y, 1.0 + u * ex.z + v * ey.z});
    }
  Board g = discover_board(grid, normal, {});
  CHECK(g.dimensions == 2);
  CHECK(g.x_centres.size() == 4);
  CHECK(g.y_centres.size() == 4);
  CHECK(std::abs(g.x_axis.x) == doctest::Approx(std::cos(t)).epsilon(0.02));
  CHECK_THROWS_AS(discover_board({}, normal, {}), std::runtime_error);
}

TEST_CASE("board discovery: two rows under many columns are a 2-D board, one noisy row is not") {
  // Connect Four won in its first two rows: 7-9 columns, the second row a sixth to a third of
  // the positions. The second singular value is under a quarter of the first, yet the
  // positions across the rows stand in two places a pitch apart; one row with the same
  // number of positions and 3 mm of noise either way is still one row.
  const Vec3 normal{0, -0.7071, -0.7071};
  const Vec3 ex{1, 0, 0}, ey{0, -0.7071, 0.7071};
  auto at = [&](double u, double v) { return Vec3{u * ex.x + v * ey.x, u * ex.y + v * ey.y, 1.0 + u * ex.z + v * ey.z}; };
  for (unsigned seed = 1; seed <= 8; ++seed) {
    std::mt19937 rng(seed);
    const int columns = std::uniform_int_distribution<int>(7, 9)(rng);
    const double pitch = std::uniform_real_distribution<double>(0.04, 0.08)(rng);
    const double share = std::uniform_real_distribution<double>(0.15, 0.3)(rng);
    std::normal_distribution<double> noise(0.0, 0.002);
    CAPTURE(seed);
    CAPTURE(columns);
    CAPTURE(share);
    std::vector<Vec3> two_rows, one_row;
    for (int c = 0; c < columns; ++c)
      for (int i = 0; i < 4; ++i) {
        two_rows.push_back(at(c * pitch + noise(rng), noise(rng)));
        one_row.push_back(at(c * pitch + noise(rng), noise(rng)));
      }
    const int second = static_cast<int>(std::lround(share / (1 - share) * two_rows.size()));
    for (int i = 0; i < second; ++i) {
      const int c = std::uniform_int_distribution<int>(0, columns - 1)(rng);
      two_rows.push_back(at(c * pitch + noise(rng), pitch + noise(rng)));
      one_row.push_back(at(c * pitch + noise(rng), noise(rng)));
    }
    BoardParams params;
    params.min_place_gap = 0.5 * pitch;  // as extract sets it: pieces half a pitch wide
    const Board b = discover_board(two_rows, normal, params);
    CHECK(b.singular_values[1] < params.dimension_ratio * b.singular_values[0]);
    REQUIRE(b.dimensions == 2);
    CHECK(b.x_centres.size() == static_cast<size_t>(columns));
    CHECK(b.y_centres.size() == 2);
    const Board line = discover_board(one_row, normal, params);
    CHECK(line.dimensions == 1);
    CHECK(line.x_centres.size() == static_cast<size_t>(columns));
  }
}

TEST_CASE("board discovery: a row no piece stood on, between rows that did, is a place") {
  // Seeded grids of 5-8 rows and columns at a pitch of 3-8 cm, one interior row never
  // visited: the board has all its rows, the missing one where the lattice puts it.
  const Vec3 normal{0, -0.7071, -0.7071};
  const Vec3 ex{1, 0, 0}, ey{0, -0.7071, 0.7071};
  for (unsigned seed = 1; seed <= 6; ++seed) {
    std::mt19937 rng(seed);
    const int rows = std::uniform_int_distribution<int>(5, 8)(rng);
    const int missing = std::uniform_int_distribution<int>(1, rows - 2)(rng);
    const double pitch = std::uniform_real_distribution<double>(0.03, 0.08)(rng);
    std::uniform_real_distribution<double> jitter(-0.001, 0.001);
    CAPTURE(seed);
    CAPTURE(rows);
    CAPTURE(missing);
    std::vector<Vec3> feet;
    for (int gx = 0; gx < rows; ++gx)
      for (int gy = 0; gy < rows; ++gy) {
        if (gy == missing) continue;
        const double u = gx * pitch + jitter(rng), v = gy * pitch + jitter(rng);
        feet.push_back({u * ex.x + v * ey.x, u * ex.y + v * ey.y, 1.0 + u * ex.z + v * ey.z});
      }
    BoardParams params;
    params.min_place_gap = 0.5 * pitch;  // as extract sets it: pieces half a pitch wide
    const Board b = discover_board(feet, normal, params);
    REQUIRE(b.dimensions == 2);
    CAPTURE(pitch);
    CHECK(b.x_centres.size() == static_cast<size_t>(rows));
    REQUIRE(b.y_centres.size() == static_cast<size_t>(rows));
    for (int k = 0; k < rows; ++k) CHECK(b.y_numbers[k] == k + 1);
    // The filled row lies a pitch from each neighbour (within the jitter).
    CHECK(b.y_centres[missing] - b.y_centres[missing - 1] == doctest::Approx(pitch).epsilon(0.1));
    CHECK(b.y_centres[missing + 1] - b.y_centres[missing] == doctest::Approx(pitch).epsilon(0.1));
  }
}

TEST_CASE("board discovery: a row left out is found though the rows' centres are off by noise") {
  // Chess at 1.2 m: each row's centre is off its place by the noise of the pieces' footprints
  // (up to 4% of the pitch here, 2 mm of 50), so the smallest gap between rows is short of a
  // pitch and the last rows lie half a smallest gap off its multiples; the row no piece stood
  // on was lost (8 x 7 places for 8 x 8). Seeded grids of 6-9 rows at a pitch of 3-8 cm, one
  // interior row never visited.
  const Vec3 normal{0, -0.7071, -0.7071};
  const Vec3 ex{1, 0, 0}, ey{0, -0.7071, 0.7071};
  int lost_before = 0;  // seeds whose smallest gap alone numbers the rows wrongly
  for (unsigned seed = 1; seed <= 30; ++seed) {
    std::mt19937 rng(seed);
    const int rows = std::uniform_int_distribution<int>(6, 9)(rng);
    const int missing = std::uniform_int_distribution<int>(1, rows - 2)(rng);
    const double pitch = std::uniform_real_distribution<double>(0.03, 0.08)(rng);
    std::uniform_real_distribution<double> off(-0.04 * pitch, 0.04 * pitch);
    std::vector<double> row_off(rows);
    for (double& o : row_off) o = off(rng);
    CAPTURE(seed);
    CAPTURE(rows);
    CAPTURE(missing);
    CAPTURE(pitch);
    std::vector<Vec3> feet;
    for (int gx = 0; gx < rows; ++gx)
      for (int gy = 0; gy < rows; ++gy) {
        if (gy == missing) continue;
        const double u = gx * pitch, v = gy * pitch + row_off[gy];
        feet.push_back({u * ex.x + v * ey.x, u * ex.y + v * ey.y, 1.0 + u * ex.z + v * ey.z});
      }
    double gmin = pitch, first = row_off[0], last = (rows - 1) * pitch + row_off[rows - 1];
    for (int gy = 1; gy < rows; ++gy)
      if (gy != missing && gy - 1 != missing)
        gmin = std::min(gmin, pitch + row_off[gy] - row_off[gy - 1]);
    const double r = (last - first) / gmin;
    lost_before += std::abs(r - std::round(r)) > kLatticeSlack || std::lround(r) != rows - 1;
    BoardParams params;
    params.min_place_gap = 0.5 * pitch;
    const Board b = discover_board(feet, normal, params);
    REQUIRE(b.dimensions == 2);
    CHECK(b.x_centres.size() == static_cast<size_t>(rows));
    REQUIRE(b.y_centres.size() == static_cast<size_t>(rows));
    for (int k = 0; k < rows; ++k) CHECK(b.y_numbers[k] == k + 1);
  }
  CHECK(lost_before > 0);  // the sample holds the case
}

namespace {

synthetic::Scene three_objects() {
  synthetic::Scene s;
  s.cylinders.push_back({-0.15, 0.05, 0.045, 0.0, 0.02, {210, 30, 30}});   // red disk
  s.cylinders.push_back({-0.15, 0.05, 0.03, 0.02, 0.04, {30, 60, 220}});   // blue disk on it
  s.cylinders.push_back({0.15, 0.05, 0.02, 0.0, 0.06, {30, 190, 40}});     // green peg
  s.boxes.push_back({{0.0, 0.15, 0.0}, {0.05, 0.2, 0.03}, {230, 210, 30}});  // yellow box
  return s;
}

}  // namespace

TEST_CASE("segmentation of a synthetic table top") {
  const synthetic::Camera cam;
  const Frame f = synthetic::render(three_objects(), cam, "scene.pcd", 97);
  SegmentParams p;
  const Segmentation seg = segment_frame(f, p);
  const auto n = synthetic::table_normal_in_camera(cam);
  CHECK(seg.plane.normal.x == doctest::Approx(n.x).scale(1).epsilon(0.01));
  CHECK(seg.plane.normal.y == doctest::Approx(n.y).epsilon(0.01));
  CHECK(seg.plane.normal.z == doctest::Approx(n.z).epsilon(0.01));
  std::vector<std::string> colours;
  for (const auto& o : seg.objects) colours.push_back(o.colour);
  std::sort(colours.begin(), colours.end());
  CHECK(colours == std::vector<std::string>{"blue", "green", "red", "yellow"});
  const Object* red = nullptr;
  const Object* blue = nullptr;
  const Object* green = nullptr;
  for (const auto& o : seg.objects) {
    if (o.colour == "red") red = &o;
    if (o.colour == "blue") blue = &o;
    if (o.colour == "green") green = &o;
  }
  REQUIRE(red);
  REQUIRE(blue);
  REQUIRE(green);
  CHECK(green->top == doctest::Approx(0.06).epsilon(0.1));
  CHECK(blue->bottom == doctest::Approx(0.02).epsilon(0.15));
  CHECK(red->top == doctest::Approx(0.02).epsilon(0.15));
  // The stacked disks separate by colour and the graph says blue is on red, red on the board.
  SceneParams sp;
  CHECK(rests_on(*blue, *red, sp));
  CHECK_FALSE(rests_on(*red, *blue, sp));
  std::vector<std::string> names;
  std::vector<std::vector<uint64_t>> keys;
  for (const auto& o : seg.objects) {
    names.push_back(o.colour);
    keys.push_back(voxel_keys(o.xyz, 0.01));
  }
  const SceneGraph g = scene_graph(seg.objects, names, keys, sp);
  auto has = [&](const std::string& a, const std::string& b, bool on) {
    for (const auto& e : g.edges)
      if (e.a == a && e.b == b && e.on == on) return true;
    return false;
  };
  CHECK(has("blue", "red", true));
  CHECK(has("red", "board", true));
  CHECK(has("green", "board", true));
  CHECK(has("blue", "red", false));  // contact
  CHECK_FALSE(has("green", "red", false));
}

TEST_CASE("the hand reaching in from the border is removed; no plane is an error") {
  const synthetic::Camera cam;
  synthetic::Scene s = three_objects();
  s.boxes.push_back({{0.15, 0.03, 0.065}, {1.5, 0.07, 0.1}, {225, 175, 140}});  // arm from the right
  const Frame f = synthetic::render(s, cam, "hand.pcd");
  const Segmentation seg = segment_frame(f, SegmentParams{});
  CHECK(seg.hand_clusters >= 1);
  CHECK(seg.objects.size() == 4);

  // Points scattered through a volume: RANSAC finds no plane holding enough of them.
  Frame nf = f;
  nf.name = "frame_000007.pcd";
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> uni(-0.5f, 0.5f);
  for (size_t i = 0; i < nf.size(); ++i) {
    nf.xyz[3 * i] = uni(rng), nf.xyz[3 * i + 1] = uni(rng), nf.xyz[3 * i + 2] = 1.5f + uni(rng);
  }
  try {
    segment_frame(nf, SegmentParams{});
    FAIL("expected an error");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find("frame_000007.pcd: no plane") != std::string::npos);
  }
  // All NaN.
  Frame empty = f;
  empty.name = "nan.pcd";
  std::fill(empty.xyz.begin(), empty.xyz.end(), std::numeric_limits<float>::quiet_NaN());
  CHECK_THROWS_WITH_AS(segment_frame(empty, SegmentParams{}), doctest::Contains("nan.pcd: no valid points"),
                       std::runtime_error);
}

TEST_CASE("the table, not the floor round it that a far camera sees more of") {
  synthetic::Camera cam;
  cam.eye = {0, -1.6, 1.4};
  synthetic::Scene s;
  s.table_x = 0.6, s.table_y0 = -0.4, s.table_y1 = 0.45;
  s.cylinders.push_back({0.0, 0.0, 0.03, 0.0, 0.05, {200, 30, 30}});
  s.boxes.push_back({{-6, -6, -0.76}, {6, 6, -0.75}, {110, 110, 115}});  // the floor, 0.75 m down
  const Frame f = synthetic::render(s, cam, "far.pcd");
  std::vector<uint8_t> mask;
  SegmentParams p;
  pass_through(f, p, mask);
  // The floor holds more of the points than the table, which holds more than the 15 % a
  // plane needs.
  const synthetic::V n = synthetic::table_normal_in_camera(cam);
  size_t table = 0, floor = 0, all = 0;
  const double table_d = cam.eye.z, floor_d = cam.eye.z + 0.75;  // camera height over each
  for (size_t i = 0; i < f.size(); ++i) {
    if (!mask[i]) continue;
    const float* q = &f.xyz[3 * i];
    const double h = n.x * q[0] + n.y * q[1] + n.z * q[2];
    ++all;
    table += std::abs(h + table_d) < 0.005;
    floor += std::abs(h + floor_d) < 0.005;
  }
  REQUIRE(floor > table);
  REQUIRE(table > 0.2 * all);
  const Segmentation seg = segment_frame(f, p);
  CHECK(seg.plane.d == doctest::Approx(table_d).epsilon(0.01));
  REQUIRE(seg.objects.size() == 1);
  CHECK(seg.objects[0].top == doctest::Approx(0.05).epsilon(0.1));
}

TEST_CASE("the pass-through keeps a point exactly where the depth range and the lateral bound do") {
  // Random coordinates with NaN, infinities, sensor garbage, -0 and values at the bounds, on
  // frames whose sizes are not all multiples of the four points done at a time.
  SegmentParams p;
  const double lateral = p.max_lateral_depths * p.max_depth;
  const float specials[] = {std::numeric_limits<float>::quiet_NaN(),
                            std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity(),
                            1e30f,
                            -0.0f,
                            0.0f,
                            static_cast<float>(p.min_depth),
                            static_cast<float>(p.max_depth),
                            std::nextafter(static_cast<float>(p.max_depth), 10.f),
                            static_cast<float>(lateral),
                            -static_cast<float>(lateral),
                            std::nextafter(static_cast<float>(lateral), 100.f)};
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> coord(-35.f, 35.f), depth(-0.5f, 3.5f);
  std::uniform_int_distribution<int> pick(0, 15);
  for (const auto& [width, height] :
       {std::pair{7u, 3u}, std::pair{8u, 4u}, std::pair{5u, 5u}, std::pair{64u, 2u}}) {
    Frame f;
    f.name = "random.pcd";
    f.width = width, f.height = height;
    f.xyz.resize(3 * f.size());
    f.rgb.assign(3 * f.size(), 128);
    for (size_t k = 0; k < f.xyz.size(); ++k) {
      const int s = pick(rng);
      f.xyz[k] = s < 12 ? specials[s] : (k % 3 == 2 ? depth(rng) : coord(rng));
    }
    f.xyz[2] = 1.0f, f.xyz[0] = f.xyz[1] = 0.0f;  // one valid point: no "no valid points"
    std::vector<uint8_t> mask;
    const size_t valid = pass_through(f, p, mask);
    REQUIRE(mask.size() == f.size());
    size_t expected = 0;
    for (size_t i = 0; i < f.size(); ++i) {
      const double x = f.xyz[3 * i], y = f.xyz[3 * i + 1], z = f.xyz[3 * i + 2];
      const bool keep =
          z >= p.min_depth && z <= p.max_depth && std::abs(x) <= lateral && std::abs(y) <= lateral;
      CHECK_MESSAGE(mask[i] == keep, "point " << i << " of " << width << "x" << height);
      expected += keep;
    }
    CHECK(valid == expected);
  }
}
