// 6b. Board surfaces: a board-sized group whose points mostly lie at one height is (part
// of) a surface; whatever of it rises more than --min-height above that level stands on it
// in the same colour (a knight on a dark square) and is put in a layer of its own (then the
// components are found again).
#include <algorithm>
#include <cmath>

#include "segment/stages.hpp"

namespace onlooker::vision::segment_stages {

SurfaceParams surface_params(const SegmentParams& params) {
  SurfaceParams p;
  p.min_extent = params.surface_min_extent;
  p.min_height = params.min_height;
  return p;
}

bool layer_surfaces(FrameWork& w, const SurfaceParams& p) {
  const auto& comps = w.comps;
  std::vector<std::vector<int>> members(comps.size());
  for (int k : w.big) members[w.merge.find(k)].push_back(k);
  bool layered = false;
  for (int g : w.big) {
    if (members[g].empty()) continue;
    size_t count = 0;
    std::vector<float> us, vs;
    for (int k : members[g]) {
      count += comps[k].pixels.size();
      for (size_t q = 0; q < comps[k].pixels.size(); q += p.sample_every) {
        us.push_back(static_cast<float>(w.pu(&w.xyz[3 * comps[k].pixels[q]])));
        vs.push_back(static_cast<float>(w.pv(&w.xyz[3 * comps[k].pixels[q]])));
      }
    }
    if (static_cast<int>(count) < w.min_points * p.min_clusters) continue;
    const auto [u_lo, u_hi] = percentiles(us, p.lo, p.hi);
    const auto [v_lo, v_hi] = percentiles(vs, p.lo, p.hi);
    const double extent = std::max(u_hi - u_lo, v_hi - v_lo);
    if (extent <= p.min_extent) continue;
    std::unordered_map<int, int> bins;  // height bins
    for (int k : members[g])
      for (int i : comps[k].pixels) ++bins[static_cast<int>(std::floor(w.heights[i] / p.bin))];
    int mode = 0, best = -1;
    for (const auto& [b, c] : bins)
      if (c > best || (c == best && b < mode)) mode = b, best = c;
    const float level = (mode + 1) * p.bin;  // upper edge of the most common bin
    size_t flat = 0, high = 0;
    for (int k : members[g])
      for (int i : comps[k].pixels) {
        flat += w.heights[i] <= level + p.flat_band;
        high += w.heights[i] > level + p.min_height;
      }
    if (static_cast<double>(flat) < p.min_flat_share * static_cast<double>(count) || high == 0) continue;
    for (int k : members[g])
      for (int i : comps[k].pixels)
        if (w.heights[i] > level + p.min_height) w.layer[i] = 1, layered = true, w.layer_base[i] = level;
  }
  return layered;
}

}  // namespace onlooker::vision::segment_stages
