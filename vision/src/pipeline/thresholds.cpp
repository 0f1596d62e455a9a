// 0. The camera scale, on the first usable frame, and the thresholds that follow from it.
#include <algorithm>
#include <cmath>

#include "pipeline/sequence.hpp"

namespace onlooker::vision::pipeline {

double in_plane_distance(const Object& a, const Object& b) {
  return std::hypot(a.plane_u - b.plane_u, a.plane_v - b.plane_v);
}

std::string piece_name(int i) {
  if (i < 26) return std::string(1, static_cast<char>('a' + i));
  return "p" + std::to_string(i + 1);
}

std::optional<Intrinsics> scale_camera(std::optional<Intrinsics> source, const ScaleOptions& o) {
  if (o.focal > 0) {
    Intrinsics k;
    k.fx = k.fy = o.focal;
    k.origin = "--focal";
    return k;
  }
  return source;
}

Thresholds derive_thresholds(const FrameSource& source, size_t first, size_t n, const ExtractOptions& opt) {
  Thresholds th;
  th.segment = opt.segment;
  th.scene = opt.scene;
  th.board = opt.board;
  th.height_resolution_mm = opt.scene.attribute_resolution_mm;
  th.scene.seen_floor = opt.segment.min_height;
  if (!opt.scale.world_scale) {
    th.segment.fixture_max_width = 0;
    return th;
  }
  CameraScale& scale = th.scale;
  Frame frame;
  const std::optional<Intrinsics> camera = scale_camera(source.intrinsics(), opt.scale);
  for (size_t i = 0; i < n && !(scale.table_depth > 0); ++i) {
    if (!source.read_into(first + i, frame).empty()) continue;
    try {
      scale = measure_scale(frame, opt.segment, camera, opt.scale.depth_noise);
    } catch (const UnusableFrame&) {
      // no plane here: the next frame (the per-frame stage reports this one)
    }
  }
  th.segment = scaled(opt.segment, scale, opt.scene.min_piece_width);
  th.scene.seen_floor = th.segment.min_height;
  if (scale.focal > 0 && scale.table_depth > 0) {
    // The measurement noise of a piece at the table: its outline gains or loses a pixel at
    // either side (a table pixel: the pixel's width stretched along the view's slope), and
    // its heights carry the depth noise. Each threshold is at least its default.
    const double pixel = scale.table_pixel(), sigma = scale.sigma(scale.table_depth);
    // Still: its footprint centre moves by up to a pixel between frames, and its height
    // percentiles by 2 sigma.
    th.scene.still_distance = std::max(opt.scene.still_distance, pixel + 2 * sigma);
    // On: a bottom and a top, each off by up to a pixel and 1.5 sigma.
    th.scene.on_tolerance = std::max(opt.scene.on_tolerance, 2 * pixel + 3 * sigma);
    // One value: a size (from the footprint's side across the view and the height; medians
    // over the states) is off by half a pixel and a sigma; a height, the span from its bottom
    // percentile to its top one, each within half a pixel, by a whole pixel and a sigma.
    th.scene.attribute_resolution_mm =
        std::max(opt.scene.attribute_resolution_mm,
                 static_cast<int>(std::lround(1000 * (0.5 * scale.pixel(scale.table_depth) + sigma))));
    th.height_resolution_mm = std::max(
        opt.scene.attribute_resolution_mm,
        static_cast<int>(std::lround(1000 * (scale.pixel(scale.table_depth) + sigma))));
    // The noise of a footprint's position in the board's place clusters: its centre is the
    // mean of at least --min-piece-points points (fewer is refused), each off by sigma, and
    // its outline is off by up to half a pixel. The per-point sigma itself (2 m away: 6 mm,
    // a tenth of peg's 6 cm spacing) floored the clustering's error so high that neighbouring
    // places merged.
    const int least = std::max(1, th.scene.min_piece_points);
    th.board.noise = std::max(opt.board.noise, 0.5 * pixel + sigma / std::sqrt(static_cast<double>(least)));
  }
  return th;
}

}  // namespace onlooker::vision::pipeline
