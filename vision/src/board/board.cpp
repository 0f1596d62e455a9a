// Board discovery: SVD of the in-plane piece positions (Eigen), dimensionality from the
// singular values, grid orientation for 2-D boards, exact 1-D k-means per axis and the
// choice of k (elbow of the error curve, or silhouette), and numbering of the places.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <optional>
#include <stdexcept>

#include <Eigen/Dense>

#include "onlooker/vision/board.hpp"

namespace onlooker::vision {

std::vector<double> kmeans_1d(const std::vector<double>& values, int k, std::vector<int>* labels,
                              double* sse) {
  const int n = static_cast<int>(values.size());
  if (n == 0 || k <= 0) {
    if (labels) labels->clear();
    if (sse) *sse = 0;
    return {};
  }
  k = std::min(k, n);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return values[a] < values[b]; });
  std::vector<double> x(n), s1(n + 1, 0), s2(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    x[i] = values[order[i]];
    s1[i + 1] = s1[i] + x[i];
    s2[i + 1] = s2[i] + x[i] * x[i];
  }
  // Squared error of sorted x[a..b] around its mean.
  auto cost = [&](int a, int b) {
    const double m = b - a + 1, s = s1[b + 1] - s1[a];
    return std::max(0.0, s2[b + 1] - s2[a] - s * s / m);
  };
  // D[j][i]: best error of x[0..i] in j+1 clusters; B[j][i]: start of the last cluster.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<std::vector<double>> D(k, std::vector<double>(n, inf));
  std::vector<std::vector<int>> B(k, std::vector<int>(n, 0));
  for (int i = 0; i < n; ++i) D[0][i] = cost(0, i);
  for (int j = 1; j < k; ++j)
    for (int i = j; i < n; ++i)
      for (int m = j; m <= i; ++m) {
        const double c = D[j - 1][m - 1] + cost(m, i);
        if (c < D[j][i]) D[j][i] = c, B[j][i] = m;
      }
  std::vector<double> centres(k);
  std::vector<int> sorted_label(n);
  int end = n - 1;
  for (int j = k - 1; j >= 0; --j) {
    const int start = j == 0 ? 0 : B[j][end];
    centres[j] = (s1[end + 1] - s1[start]) / (end - start + 1);
    for (int i = start; i <= end; ++i) sorted_label[i] = j;
    end = start - 1;
  }
  if (labels) {
    labels->assign(n, 0);
    for (int i = 0; i < n; ++i) (*labels)[order[i]] = sorted_label[i];
  }
  if (sse) *sse = D[k - 1][n - 1];
  return centres;
}

KChoice choose_k(const std::vector<double>& values, int k_max, const std::string& method,
                 double min_drop, double noise, double min_gap) {
  KChoice out;
  const int n = static_cast<int>(values.size());
  std::vector<double> distinct = values;
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  k_max = std::max(1, std::min<int>(k_max, static_cast<int>(distinct.size())));
  std::vector<std::vector<int>> labels(k_max + 1);
  std::vector<std::vector<double>> centres(k_max + 1);
  for (int k = 1; k <= k_max; ++k) {
    double e = 0;
    centres[k] = kmeans_1d(values, k, &labels[k], &e);
    out.sse.push_back(e);
  }
  // Mean silhouette of each clustering (1-D, O(n^2) per k).
  out.silhouette.assign(k_max, 0.0);
  for (int k = 2; k <= k_max && method == "silhouette"; ++k) {
    double total = 0;
    for (int i = 0; i < n; ++i) {
      std::vector<double> sum(k, 0);
      std::vector<int> count(k, 0);
      for (int j = 0; j < n; ++j) {
        if (j == i) continue;
        sum[labels[k][j]] += std::abs(values[i] - values[j]);
        ++count[labels[k][j]];
      }
      const int own = labels[k][i];
      if (count[own] == 0) continue;  // a singleton scores 0
      const double a = sum[own] / count[own];
      double b = std::numeric_limits<double>::infinity();
      for (int c = 0; c < k; ++c)
        if (c != own && count[c] > 0) b = std::min(b, sum[c] / count[c]);
      if (std::isfinite(b) && std::max(a, b) > 0) total += (b - a) / std::max(a, b);
    }
    out.silhouette[k - 1] = total / n;
  }
  if (method == "silhouette") {
    int best = 1;
    double best_s = 0.5;
    for (int k = 2; k <= k_max; ++k)
      if (out.silhouette[k - 1] > best_s) best_s = out.silhouette[k - 1], best = k;
    out.k = best;
    return out;
  }
  // Elbow: the k after the largest relative drop of the error, errors floored at noise.
  const double floor = n * noise * noise;
  int best = 1;
  double best_ratio = min_drop;
  for (int k = 2; k <= k_max; ++k) {
    const double ratio = (out.sse[k - 2] + floor) / (out.sse[k - 1] + floor);
    if (ratio >= best_ratio) best_ratio = ratio, best = k;
  }
  // A place holds pieces within a few noise widths of its centre; while a cluster is wider
  // than that, the elbow sat on a coarser bend of the curve: take the next k.
  auto widest = [&](int k) {
    double w = 0;
    for (int i = 0; i < n; ++i) w = std::max(w, std::abs(values[i] - centres[k][labels[k][i]]));
    return w;
  };
  while (best < k_max && widest(best) > 5 * noise) ++best;
  // A partly hidden piece's footprint is off its place by a few centimetres; two places
  // closer than a piece is wide cannot both hold one: such a split is one place.
  auto closest = [&](int k) {
    double g = std::numeric_limits<double>::infinity();
    for (int c = 1; c < k; ++c) g = std::min(g, centres[k][c] - centres[k][c - 1]);
    return g;
  };
  while (best > 1 && min_gap > 0 && closest(best) < min_gap) --best;
  out.k = best;
  return out;
}

namespace {

Vec3 add(Vec3 a, Vec3 b, double s = 1) { return {a.x + s * b.x, a.y + s * b.y, a.z + s * b.z}; }
double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Vec3 unit(Vec3 a) {
  const double l = std::sqrt(dot(a, a));
  return l > 0 ? Vec3{a.x / l, a.y / l, a.z / l} : a;
}

// The entropy of the positions' histogram along an axis, with bins of `bin`. The bins'
// edges lie where they happen to: a row of places whose positions straddle an edge fills two
// bins and looks as spread as two rows (a 7x7 grid at a pitch of 12 bins, each row on an
// edge, scored worse than its diagonal). So the histogram is taken twice, the second with
// its edges half a bin on, and the sharper counts: a row narrower than half a bin straddles
// an edge in at most one of the two.
double axis_entropy(const std::vector<double>& v, double bin) {
  double best = std::numeric_limits<double>::infinity();
  for (double phase : {0.0, 0.5}) {
    std::map<long, int> h;
    for (double x : v) ++h[static_cast<long>(std::floor(x / bin + phase))];
    double e = 0;
    for (auto& [b, c] : h) {
      const double p = double(c) / v.size();
      e -= p * std::log(p);
    }
    best = std::min(best, e);
  }
  return best;
}

// Positions along one axis split into places where neighbours lie at least `gap` apart:
// the number of places and the squared spread within them, or no places (0) when one is
// as wide as that gap (the axis is not one of the grid's).
std::pair<int, double> gap_places(std::vector<double> v, double gap) {
  std::sort(v.begin(), v.end());
  int places = v.empty() ? 0 : 1;
  double sse = 0, sum = 0;
  size_t first = 0;
  bool tight = true;
  auto close = [&](size_t end) {
    const double mean = sum / static_cast<double>(end - first);
    for (size_t i = first; i < end; ++i) sse += (v[i] - mean) * (v[i] - mean);
    tight = tight && v[end - 1] - v[first] < gap;
  };
  for (size_t i = 0; i < v.size(); ++i) {
    if (i > 0 && v[i] - v[i - 1] >= gap) {
      close(i);
      ++places, first = i, sum = 0;
    }
    sum += v[i];
  }
  if (!v.empty()) close(v.size());
  return {tight ? places : 0, sse};
}

// Numbers of sorted centres on a lattice of `pitch` (1 at the first), or none when one lies
// more than kLatticeSlack of a pitch off it.
std::optional<std::vector<int>> on_lattice(const std::vector<double>& centres, double pitch) {
  std::vector<int> num(centres.size(), 1);
  for (size_t i = 1; i < centres.size(); ++i) {
    const double r = (centres[i] - centres[0]) / pitch;
    if (std::abs(r - std::round(r)) > kLatticeSlack) return std::nullopt;
    num[i] = 1 + static_cast<int>(std::lround(r));
  }
  return num;
}

// Place numbers: spacing-based when the gaps are near multiples of the smallest one (so a
// row never visited keeps its number), else consecutive. The smallest gap is a pitch off by
// the noise of two centres, and that error adds up along the rows: a chess board's closest
// rows 47 mm apart at its 50 mm pitch put its eighth row 7.47 of those from the first, off
// the lattice, and the row no piece stood on was lost (8 x 7 places for 8 x 8). So when the
// smallest gap does not number them, each gap is counted in pitches of the mean of the
// one-pitch gaps (a gap is a few pitches at most: its own noise stays small), and the
// pitch is the span over the pitches counted: the noise of the two end centres only.
std::vector<int> number_places(const std::vector<double>& centres) {
  std::vector<int> num(centres.size());
  std::iota(num.begin(), num.end(), 1);
  if (centres.size() < 3) return num;
  double gmin = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < centres.size(); ++i) gmin = std::min(gmin, centres[i] - centres[i - 1]);
  if (!(gmin > 0)) return num;
  if (auto spaced = on_lattice(centres, gmin)) return *spaced;
  double one = 0;
  int ones = 0;
  for (size_t i = 1; i < centres.size(); ++i)
    if (const double g = centres[i] - centres[i - 1]; g <= (1 + kLatticeSlack) * gmin)
      one += g, ++ones;
  one /= ones;
  long pitches = 0;
  for (size_t i = 1; i < centres.size(); ++i) {
    const double r = (centres[i] - centres[i - 1]) / one;
    if (std::abs(r - std::round(r)) > kLatticeSlack) return num;
    pitches += std::lround(r);
  }
  if (auto spaced =
          on_lattice(centres, (centres.back() - centres.front()) / static_cast<double>(pitches)))
    return *spaced;
  return num;
}

int nearest(const std::vector<double>& centres, const std::vector<int>& numbers, double v) {
  int best = 0;
  for (size_t i = 1; i < centres.size(); ++i)
    if (std::abs(centres[i] - v) < std::abs(centres[best] - v)) best = static_cast<int>(i);
  return centres.empty() ? 0 : numbers[best];
}

}  // namespace

// Spacing-based numbers with a gap (a row no piece ever stood on, between rows that are on
// the lattice) leave that row out of the centres. The row is there all the same: it lies on
// the lattice the others define, so its centre is put in where the least-squares line of
// centre against number (the pitch and the first row's offset, from every numbered row)
// puts it, and a foot near it is that row's, not its neighbour's. Board discovery fills its
// axes so, and a two-player grid's extension over the board's footprint (sides.cpp) relies on
// it for the rows between.
void fill_lattice(std::vector<double>& centres, std::vector<int>& numbers) {
  const size_t n = centres.size();
  if (n < 2 || numbers.back() - numbers.front() + 1 == static_cast<int>(n)) return;
  double sn = 0, sc = 0, snn = 0, snc = 0;
  for (size_t i = 0; i < n; ++i) {
    sn += numbers[i], sc += centres[i];
    snn += double(numbers[i]) * numbers[i], snc += numbers[i] * centres[i];
  }
  const double pitch = (n * snc - sn * sc) / (n * snn - sn * sn);
  const double offset = (sc - pitch * sn) / n;
  std::vector<double> c;
  std::vector<int> num;
  for (int k = numbers.front(), i = 0; k <= numbers.back(); ++k) {
    if (numbers[i] == k) {
      c.push_back(centres[i]), num.push_back(k), ++i;
    } else {
      c.push_back(offset + pitch * k), num.push_back(k);
    }
  }
  centres = std::move(c), numbers = std::move(num);
}

Vec3 Board::to_board(const Vec3& p) const {
  const Vec3 q = add(p, origin, -1);
  return {dot(q, x_axis), dot(q, y_axis), dot(q, z_axis)};
}
int Board::x_place(double bx) const { return nearest(x_centres, x_numbers, bx); }
int Board::y_place(double by) const { return dimensions == 2 ? nearest(y_centres, y_numbers, by) : 0; }

int TableSides::side(const Vec3& p) const { return dot(p, u_axis) < 0.5 * (board_box[0] + board_box[1]) ? 0 : 1; }

bool TableSides::on_board(const Vec3& p) const {
  const double u = dot(p, u_axis), v = dot(p, v_axis);
  return u >= board_box[0] && u <= board_box[1] && v >= board_box[2] && v <= board_box[3];
}

int TableSides::off_place(const Vec3& p) const {
  const int s = side(p);
  const double u = dot(p, u_axis), v = dot(p, v_axis);
  for (const auto& [su, sv] : supply_spots[s])
    if (std::hypot(u - su, v - sv) <= spot_radius) return s;
  return 2 + s;
}

std::pair<int, int> Board::place(const Vec3& foot) const {
  if (sides.two_player && !sides.on_board(foot)) return {-(sides.off_place(foot) + 1), 0};
  const Vec3 q = to_board(foot);
  return {x_place(q.x), y_place(q.y)};
}

Board discover_board(const std::vector<Vec3>& positions, const Vec3& normal, const BoardParams& params) {
  if (positions.empty()) throw std::runtime_error("no piece positions in any game state: nothing to build a board from");
  Board b;
  b.z_axis = unit(normal);
  Vec3 mean{0, 0, 0};
  for (const auto& p : positions) mean = add(mean, p, 1.0 / positions.size());
  b.origin = mean;
  // An in-plane basis to start from: camera x projected on the plane.
  Vec3 e1 = add({1, 0, 0}, b.z_axis, -b.z_axis.x);
  if (dot(e1, e1) < 1e-8) e1 = add({0, 1, 0}, b.z_axis, -b.z_axis.y);
  e1 = unit(e1);
  const Vec3 e2 = cross(b.z_axis, e1);
  const int n = static_cast<int>(positions.size());
  Eigen::MatrixXd m(n, 2);
  for (int i = 0; i < n; ++i) {
    const Vec3 q = add(positions[i], mean, -1);
    m(i, 0) = dot(q, e1);
    m(i, 1) = dot(q, e2);
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeThinV);
  const auto sv = svd.singularValues();
  b.singular_values = {sv(0), sv.size() > 1 ? sv(1) : 0.0};
  b.dimensions = (sv.size() > 1 && sv(1) > params.dimension_ratio * sv(0)) ? 2 : 1;
  // Across the long axis too the positions may stand in places: two rows under seven
  // columns (Connect Four won in its first two rows) have a second singular value of a
  // quarter of the first. The positions across, clustered as each axis's places are, tell
  // rows apart from one row's position noise.
  if (b.dimensions == 1 && sv.size() > 1) {
    std::vector<double> across(n);
    for (int i = 0; i < n; ++i) across[i] = m.row(i).dot(svd.matrixV().col(1));
    if (choose_k(across, params.k_max, params.k_method, params.elbow_min_drop, params.noise, params.min_place_gap).k > 1)
      b.dimensions = 2;
  }
  Eigen::Vector2d a1 = svd.matrixV().col(0);
  if (b.dimensions == 2) {
    // A square grid has no preferred singular direction: search the rotation whose two
    // axes make the sharpest histograms of the positions.
    double best = std::numeric_limits<double>::infinity(), best_t = 0;
    std::pair<int, double> fewest{std::numeric_limits<int>::max(), 0.0};
    for (int step = 0; step < 180; ++step) {
      const double t = step * M_PI / 360.0;
      std::vector<double> pa(n), pb(n);
      for (int i = 0; i < n; ++i) {
        pa[i] = std::cos(t) * m(i, 0) + std::sin(t) * m(i, 1);
        pb[i] = -std::sin(t) * m(i, 0) + std::cos(t) * m(i, 1);
      }
      if (params.fewest_places && params.min_place_gap > 0) {
        const auto [ka, ea] = gap_places(pa, params.min_place_gap);
        const auto [kb, eb] = gap_places(pb, params.min_place_gap);
        const std::pair<int, double> score{ka * kb, ea + eb};
        if (score.first == 0) continue;
        if (score.first < fewest.first || (score.first == fewest.first && score.second < fewest.second - 1e-12))
          fewest = score, best_t = t;
        continue;
      }
      const double e = axis_entropy(pa, 2 * params.noise) + axis_entropy(pb, 2 * params.noise);
      if (e < best - 1e-9) best = e, best_t = t;
    }
    // No rotation makes every place narrower than the gap between places: the histograms.
    if (params.fewest_places && fewest.first == std::numeric_limits<int>::max()) {
      BoardParams by_histograms = params;
      by_histograms.fewest_places = false;
      return discover_board(positions, normal, by_histograms);
    }
    a1 = {std::cos(best_t), std::sin(best_t)};
    // Of the two grid axes, x is the one closer to the camera's x direction.
    if (std::abs(a1(0)) < std::abs(a1(1))) a1 = {-a1(1), a1(0)};
  }
  Vec3 x = unit(add({e1.x * a1(0), e1.y * a1(0), e1.z * a1(0)}, e2, a1(1)));
  if (x.x < 0 || (std::abs(x.x) < 1e-9 && x.y < 0)) x = {-x.x, -x.y, -x.z};
  b.x_axis = x;
  b.y_axis = cross(b.z_axis, x);
  std::vector<double> xs(n), ys(n);
  for (int i = 0; i < n; ++i) {
    const Vec3 q = b.to_board(positions[i]);
    xs[i] = q.x, ys[i] = q.y;
  }
  b.x_choice = choose_k(xs, params.k_max, params.k_method, params.elbow_min_drop, params.noise, params.min_place_gap);
  b.x_centres = kmeans_1d(xs, b.x_choice.k);
  b.x_numbers = number_places(b.x_centres);
  fill_lattice(b.x_centres, b.x_numbers);
  if (b.dimensions == 2) {
    b.y_choice = choose_k(ys, params.k_max, params.k_method, params.elbow_min_drop, params.noise, params.min_place_gap);
    b.y_centres = kmeans_1d(ys, b.y_choice.k);
    b.y_numbers = number_places(b.y_centres);
    fill_lattice(b.y_centres, b.y_numbers);
  }
  return b;
}

}  // namespace onlooker::vision
