// The camera scale (scale.hpp): the focal length fitted to the points, the table's depth and
// the depth noise from the first usable frame, and the segmentation thresholds that follow.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "onlooker/vision/scale.hpp"
#include "onlooker/vision/segment.hpp"
#include "stats.hpp"

namespace onlooker::vision {

namespace {

// The depth noise's estimate (measure_scale).
constexpr double kMadToSigma = 1.4826;   // sigma of a normal distribution per median absolute deviation
constexpr double kWidestWindow = 0.1;    // metres: residuals farther from the plane are never noise
constexpr double kWindowSigmas = 4;      // the window widens to 4 sigma at the table's far end ...
constexpr int kWindowRounds = 8;         // ... in at most this many rounds
constexpr size_t kMinResiduals = 20;     // fewer points in the window: no estimate
constexpr size_t kFarEndTenths = 9;      // the far end: the 90th percentile of the depths

}  // namespace

std::optional<Intrinsics> fit_intrinsics(const Frame& frame) {
  // Two independent line fits, u on x/z and v on y/z, over every 2nd pixel of every 2nd
  // row (a quarter of the points is plenty for four numbers).
  double su = 0, sa = 0, saa = 0, sau = 0, sv = 0, sb = 0, sbb = 0, sbv = 0;
  double m = 0;
  for (uint32_t r = 0; r < frame.height; r += 2)
    for (uint32_t c = 0; c < frame.width; c += 2) {
      const float* p = &frame.xyz[3 * (static_cast<size_t>(r) * frame.width + c)];
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !(p[2] > 0)) continue;
      const double a = p[0] / p[2], b = p[1] / p[2];
      su += c, sa += a, saa += a * a, sau += a * c;
      sv += r, sb += b, sbb += b * b, sbv += b * r;
      ++m;
    }
  if (m < 100) return std::nullopt;
  const double da = m * saa - sa * sa, db = m * sbb - sb * sb;
  if (!(da > 0) || !(db > 0)) return std::nullopt;
  Intrinsics k;
  k.width = frame.width;
  k.height = frame.height;
  k.fx = (m * sau - sa * su) / da;
  k.cx = (su - k.fx * sa) / m;
  k.fy = (m * sbv - sb * sv) / db;
  k.cy = (sv - k.fy * sb) / m;
  k.origin = "fitted to the points of " + frame.name;
  if (!(k.fx > 1) || !(k.fy > 1)) return std::nullopt;
  return k;
}

std::string CameraScale::text() const {
  char line[512];
  std::snprintf(line, sizeof line,
                "camera scale: focal length %.0f px (%s); table at %.2f m (view %.0f degrees off its normal): "
                "a pixel is %.1f mm there; depth noise sigma(z) = %.2e z^2 (%s): %.1f mm at the table",
                focal, focal_origin.c_str(), table_depth, std::acos(std::min(1.0, incidence)) * 180 / M_PI,
                1000 * pixel(table_depth), noise_k, noise_origin.c_str(), 1000 * sigma(table_depth));
  return line;
}

CameraScale measure_scale(const Frame& frame, const SegmentParams& params, const std::optional<Intrinsics>& camera,
                          double depth_noise) {
  CameraScale s;
  const std::optional<Intrinsics> k = camera ? camera : fit_intrinsics(frame);
  if (k) {
    s.focal = 0.5 * (k->fx + k->fy);
    s.focal_origin = camera ? "the recording's camera, " + k->origin : k->origin;
  }
  std::vector<uint8_t> mask;
  pass_through(frame, params, mask);
  const Plane plane = table_plane(frame, mask, params, nullptr);
  // Heights and depths of the sampled points near the plane.
  struct Sample { float h, z; };
  std::vector<Sample> near;
  const int stride = std::max(1, params.plane_stride);
  const double reach = std::max(params.plane_distance, kWidestWindow);  // the widest window considered
  double cx = 0, cy = 0, cz = 0;
  for (uint32_t r = 0; r < frame.height; r += stride)
    for (uint32_t c = 0; c < frame.width; c += stride) {
      const size_t i = static_cast<size_t>(r) * frame.width + c;
      if (!mask[i]) continue;
      const float* p = &frame.xyz[3 * i];
      const double h = plane.height(p[0], p[1], p[2]);
      if (std::abs(h) < reach) near.push_back({static_cast<float>(h), p[2]});
      if (std::abs(h) < params.plane_distance) cx += p[0], cy += p[1], cz += p[2];
    }
  // k from the residuals: 1.4826 x median(|h| / z^2) (the median absolute deviation of a
  // normal distribution), over the points within the window; the window starts at the
  // RANSAC inlier distance and widens to 4 sigma at the far end of the table until it holds.
  double window = params.plane_distance, noise = 0, far = 0;
  std::vector<float> ratios, depths;
  for (int round = 0; round < kWindowRounds; ++round) {
    ratios.clear();
    depths.clear();
    for (const auto& q : near)
      if (std::abs(q.h) < window) ratios.push_back(std::abs(q.h) / (q.z * q.z)), depths.push_back(q.z);
    if (ratios.size() < kMinResiduals) break;
    noise = kMadToSigma * median(ratios);
    const size_t far_end = depths.size() * kFarEndTenths / 10;
    std::nth_element(depths.begin(), depths.begin() + far_end, depths.end());
    far = depths[far_end];
    const double wider = kWindowSigmas * noise * far * far;
    if (wider <= window || window >= reach) break;
    window = std::min(reach, wider);
  }
  if (!depths.empty()) s.table_depth = median(depths);
  const double len = std::sqrt(cx * cx + cy * cy + cz * cz);
  if (len > 0) s.incidence = std::abs(plane.normal.x * cx + plane.normal.y * cy + plane.normal.z * cz) / len;
  if (depth_noise > 0) {
    s.noise_k = depth_noise;
    s.noise_origin = "--depth-noise";
  } else {
    s.noise_k = noise;
    s.noise_origin = "from the table's plane-fit residuals in " + frame.name;
  }
  return s;
}

SegmentParams scaled(const SegmentParams& params, const CameraScale& scale, double min_piece_width) {
  SegmentParams p = params;
  p.fixture_max_width = min_piece_width;
  if (!(scale.focal > 0) || !(scale.table_depth > 0)) return p;
  p.focal_px = scale.focal;
  p.table_depth = scale.table_depth;
  p.noise_k = scale.noise_k;
  // RANSAC's inliers: within 3 sigma of the plane at 1.2 x the table's median depth (about
  // its far end), never less than --plane-distance.
  const double far = 1.2 * scale.table_depth;
  p.plane_distance = std::max(params.plane_distance, 3 * scale.sigma(far));
  // Clusters: the fixed 40 points were set, and the truth suite passes with them, for a
  // 320x240 camera (262.5 px) a metre from the table, where they cover 5.8 cm^2. A camera
  // that resolves less sees that area in fewer points, and the threshold follows it down to
  // kMinPiecePoints, so that a piece too small for the camera is still found and then refused
  // (extract), not silently lost. One that resolves more keeps 40 (tested at 640x480: smaller
  // fragments of a piece the fingers split are merged back, see the tracker).
  if (params.min_points <= 0) {
    const double area = 40 * (1.0 / 262.5) * (1.0 / 262.5);  // m^2 at 1 m
    const double pixel = scale.pixel(scale.table_depth);
    p.min_points = std::clamp(static_cast<int>(std::lround(area / (pixel * pixel))), kMinPiecePoints, 40);
  }
  return p;
}


}  // namespace onlooker::vision
