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
constexpr double kInlierSigmas = 3.29;   // two-sided 0.1 % of a normal distribution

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

double depth_noise_k(const Frame& frame) {
  constexpr int kMaxStride = 8;
  const auto inv = [&](size_t i) {
    const float z = frame.xyz[3 * i + 2];
    return std::isfinite(z) && z > 0 ? 1.0f / z : 0.0f;
  };
  double best = 0;
  std::vector<float> d;
  for (int s = 1; s <= kMaxStride; ++s) {
    d.clear();
    for (uint32_t r = 0; r < frame.height; r += 2)
      for (uint32_t c = s; c + s < frame.width; c += 2) {
        const size_t i = static_cast<size_t>(r) * frame.width + c;
        const float a = inv(i - s), b = inv(i), e = inv(i + s);
        if (a > 0 && b > 0 && e > 0) d.push_back(std::abs(a - 2 * b + e));
      }
    if (d.size() < 100) continue;
    best = std::max(best, kMadToSigma * median(d) / std::sqrt(6.0));
  }
  return best;
}

std::string CameraScale::text() const {
  char line[512];
  std::snprintf(
      line, sizeof line,
      "camera scale: focal length %.0f px (%s); table at %.2f m (view %.0f degrees off its "
      "normal): a pixel is %.1f mm there; depth noise sigma(z) = %.2e z^2 (%s): %.1f mm at the "
      "table; "
      "the sensor's, without a plane, %.2e z^2 along the view (the plane's residuals: %.2e)%s",
      focal, focal_origin.c_str(), table_depth, std::acos(std::min(1.0, incidence)) * 180 / M_PI,
      1000 * pixel(table_depth), noise_k, noise_origin.c_str(), 1000 * sigma(table_depth), sensor_k,
      ray_k, plane_distance > 0 ? "; plane refitted within 3.29 sigma of it" : "");
  return line;
}

namespace {

// The table's plane-fit residuals: k of the height noise sigma_h(z) = k z^2 (1.4826 x the
// median of |h| / z^2 over the points near the plane; the window starts at `window` and
// widens to 4 sigma at the table's far end until it holds), the same residuals as the
// sensor's noise along the view (ray_k: a depth error dz moves a point along its ray, by
// dz d / z along the plane's normal, d the camera's distance to the plane, so sigma_h =
// k z d for sigma(z) = k z^2), how many points, their median and far-end (90th percentile)
// depths and the sum of the inliers' coordinates. With the sensor's noise known (`sensor_k`
// > 0), the window never widens past 4 of its sigma at the far end: a wider one takes in a
// board's top beside the table and measures their step, not the noise.
struct ResidualFit {
  double noise = 0, ray_k = 0, table_depth = 0, far = 0;
  Vec3 sum{0, 0, 0};
  size_t count = 0;
};

ResidualFit plane_residuals(const Frame& frame, const std::vector<uint8_t>& mask,
                            const Plane& plane, const SegmentParams& params, double sensor_k = 0) {
  struct Sample {
    float h, z;
  };
  std::vector<Sample> near;
  const int stride = std::max(1, params.plane_stride);
  const double reach = std::max(params.plane_distance, kWidestWindow);  // the widest window considered
  ResidualFit fit;
  for (uint32_t r = 0; r < frame.height; r += stride)
    for (uint32_t c = 0; c < frame.width; c += stride) {
      const size_t i = static_cast<size_t>(r) * frame.width + c;
      if (!mask[i]) continue;
      const float* p = &frame.xyz[3 * i];
      const double h = plane.height(p[0], p[1], p[2]);
      if (std::abs(h) < reach) near.push_back({static_cast<float>(h), p[2]});
      if (std::abs(h) < params.plane_distance)
        fit.sum.x += p[0], fit.sum.y += p[1], fit.sum.z += p[2];
    }
  double window = params.plane_distance;
  std::vector<float> ratios, rays, depths;
  for (int round = 0; round < kWindowRounds; ++round) {
    ratios.clear();
    rays.clear();
    depths.clear();
    for (const auto& q : near)
      if (std::abs(q.h) < window) {
        ratios.push_back(std::abs(q.h) / (q.z * q.z));
        rays.push_back(static_cast<float>(std::abs(q.h) / (q.z * plane.d)));
        depths.push_back(q.z);
      }
    if (ratios.size() < kMinResiduals) break;
    fit.noise = kMadToSigma * median(ratios);
    fit.ray_k = kMadToSigma * median(rays);
    fit.count = ratios.size();
    const size_t far_end = depths.size() * kFarEndTenths / 10;
    std::nth_element(depths.begin(), depths.begin() + far_end, depths.end());
    fit.far = depths[far_end];
    double wider = kWindowSigmas * fit.noise * fit.far * fit.far;
    if (sensor_k > 0) wider = std::min(wider, kWindowSigmas * sensor_k * fit.far * plane.d);
    if (wider <= window || window >= reach) break;
    window = std::min(reach, wider);
  }
  if (!depths.empty()) fit.table_depth = median(depths);
  return fit;
}

}  // namespace

CameraScale measure_scale(const Frame& frame, const SegmentParams& params,
                          const std::optional<Intrinsics>& camera, double depth_noise) {
  CameraScale s;
  const std::optional<Intrinsics> k = camera ? camera : fit_intrinsics(frame);
  if (k) {
    s.focal = 0.5 * (k->fx + k->fy);
    s.focal_origin = camera ? "the recording's camera, " + k->origin : k->origin;
  }
  std::vector<uint8_t> mask;
  pass_through(frame, params, mask);
  Plane plane = table_plane(frame, mask, params, nullptr);
  ResidualFit fit = plane_residuals(frame, mask, plane, params);
  // A plane tilted across a raised board and the table (a board that fills a near camera's
  // view, the table below it within the inlier distance of a tilted plane) leaves residuals
  // above the sensor's noise, which is measured without a plane (depth_noise_k): where the
  // fit's own error, in quadrature, exceeds the sensor's noise (residuals over sqrt(2) times
  // the sensor's; plane fits that hold measure 0.9-1.2 times it, tilted ones 4-15). Then the
  // plane is fitted again with inliers within 3.29 sigma (two-sided 0.1 %) of the sensor's
  // height noise at the table's far end, and every frame keeps that inlier distance
  // (scaled). Without a measurable sensor noise (under the depth's resolution) it stays.
  s.sensor_k = depth_noise_k(frame);
  s.ray_k = fit.ray_k;
  if (s.sensor_k > 0 && fit.ray_k > std::sqrt(2.0) * s.sensor_k) {
    SegmentParams tight = params;
    tight.plane_distance = kInlierSigmas * s.sensor_k * fit.far * plane.d;
    try {
      const Plane refit = table_plane(frame, mask, tight, nullptr);
      const ResidualFit again = plane_residuals(frame, mask, refit, tight, s.sensor_k);
      if (again.count >= kMinResiduals && again.ray_k < fit.ray_k) {
        plane = refit;
        fit = again;
        s.plane_distance = tight.plane_distance;
      }
    } catch (const UnusableFrame&) {
      // no plane holds enough points within the sensor's noise: the first stays
    }
  }
  s.table_depth = fit.table_depth;
  const double len =
      std::sqrt(fit.sum.x * fit.sum.x + fit.sum.y * fit.sum.y + fit.sum.z * fit.sum.z);
  if (len > 0)
    s.incidence = std::abs(plane.normal.x * fit.sum.x + plane.normal.y * fit.sum.y +
                           plane.normal.z * fit.sum.z) /
                  len;
  if (depth_noise > 0) {
    s.noise_k = depth_noise;
    s.noise_origin = "--depth-noise";
  } else if (s.plane_distance > 0 && s.table_depth > 0) {
    // The first plane's residuals were a tilt's, not noise: the sensor's noise along the
    // normal (sigma_h = k z d) at the table's median depth, as k of sigma_h = k z^2.
    s.noise_k = s.sensor_k * plane.d / s.table_depth;
    s.noise_origin = "the sensor's, along the refitted plane's normal, in " + frame.name;
  } else {
    s.noise_k = fit.noise;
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
  // A plane refitted within the sensor's noise (measure_scale) keeps that inlier distance.
  const double least = scale.plane_distance > 0 ? scale.plane_distance : params.plane_distance;
  p.plane_distance = std::max(least, 3 * scale.sigma(far));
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
    // An object at the table's far end (a low camera's back row: 1.0 m where the table's
    // median is 0.7 m) shows that area in half the points; measure_objects asks it for the
    // points of the area at its own depth, never more than min_points.
    p.min_points_area = area;
  }
  return p;
}


}  // namespace onlooker::vision
