// 2. The table plane: the previous frame's while it still holds the table, else RANSAC
// (plane.cpp, the only source with PCL's segmentation headers).
#include <cmath>
#include <string>

#include "onlooker/vision/segment.hpp"

namespace onlooker::vision {

Plane table_plane(const Frame& frame, const std::vector<uint8_t>& mask, const SegmentParams& params,
                  const Plane* prior, size_t* inliers) {
  const float* xyz = frame.xyz.data();
  // Keep the previous plane while it still explains the table.
  const int stride = std::max(1, params.plane_stride);
  auto sample_fit = [&](const Plane& p) {
    size_t total = 0, in = 0;
    for (uint32_t r = 0; r < frame.height; r += stride)
      for (uint32_t c = 0; c < frame.width; c += stride) {
        const size_t i = static_cast<size_t>(r) * frame.width + c;
        if (!mask[i]) continue;
        ++total;
        if (std::abs(p.height(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2])) < params.plane_distance)
          ++in;
      }
    return std::pair<size_t, size_t>{in, total};
  };
  size_t found = 0;
  std::optional<Plane> plane;
  if (prior) {
    auto [in, total] = sample_fit(*prior);
    if (total > 0 && in >= (params.min_plane_fraction + params.prior_extra_fraction) * total) {
      plane = *prior;
      found = in;
    }
  }
  if (!plane) plane = fit_plane(frame, mask, params, &found);
  if (!plane)
    throw UnusableFrame(FrameProblem::NoPlane,
                        frame.name + ": no plane found (RANSAC found no plane holding " +
                            std::to_string(static_cast<int>(params.min_plane_fraction * 100)) +
                            "% of the points; is the table in view? see --plane-distance)");
  if (inliers) *inliers = found;
  return *plane;
}

}  // namespace onlooker::vision
