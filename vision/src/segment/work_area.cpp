// 3. The work area: the table's footprint on its own plane, from the sampled inliers.
#include <cmath>

#include "segment/stages.hpp"

namespace onlooker::vision::segment_stages {

WorkAreaParams work_area_params(const SegmentParams& params) {
  WorkAreaParams p;
  p.enabled = params.auto_work_area;
  p.margin = params.work_area_margin;
  return p;
}

void find_work_area(FrameWork& w, const WorkAreaParams& p) {
  const int stride = std::max(1, w.params.plane_stride);
  std::vector<float> us, vs;
  for (uint32_t r = 0; r < w.frame.height; r += stride)
    for (uint32_t c = 0; c < w.frame.width; c += stride) {
      const size_t i = static_cast<size_t>(r) * w.frame.width + c;
      if (!w.mask[i]) continue;
      const float* q = &w.xyz[3 * i];
      if (std::abs(w.plane.height(q[0], q[1], q[2])) >= w.params.plane_distance) continue;
      us.push_back(static_cast<float>(w.pu(q)));
      vs.push_back(static_cast<float>(w.pv(q)));
    }
  if (p.enabled && us.size() > p.min_inliers) {
    const auto [u_lo, u_hi] = percentiles(us, p.lo, p.hi);
    const auto [v_lo, v_hi] = percentiles(vs, p.lo, p.hi);
    w.footprint = {u_lo - p.margin, u_hi + p.margin, v_lo - p.margin, v_hi + p.margin};
  }
}

}  // namespace onlooker::vision::segment_stages
