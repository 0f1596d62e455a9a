// 7. The hand and arm, before any merging across colours (fingers gripping a disk border it
// closely): a large or floating group at the image border reaches in from outside the
// view, a large skin-coloured group is a hand wherever it is, and a skin-coloured group
// touching either (a palm beyond a sleeve, the fingers) is the hand too.
#include <algorithm>
#include <cmath>

#include "segment/stages.hpp"

namespace onlooker::vision::segment_stages {

HandParams hand_params(const SegmentParams& params) {
  HandParams p;
  p.enabled = params.remove_hand;
  p.border_margin = params.border_margin;
  p.min_points = params.hand_min_points;
  p.min_extent = params.hand_min_extent;
  p.raised_above = params.surface_max_height;
  return p;
}

void find_hand(FrameWork& w, const HandParams& p) {
  const auto& comps = w.comps;
  w.hand_group.assign(comps.size(), 0);
  if (!p.enabled) return;
  const int W = w.W, H = w.H;
  std::vector<std::array<int, 4>> pixel_box(comps.size(), {W, H, -1, -1});
  std::vector<std::array<double, 3>> rgb_sum(comps.size(), {0, 0, 0});
  std::vector<size_t> raised(comps.size(), 0);  // points higher than a board surface
  for (int k : w.big)
    for (int i : comps[k].pixels) {
      auto& pb = pixel_box[w.root_of[k]];
      const int r = i / W, c = i % W;
      pb = {std::min(pb[0], c), std::min(pb[1], r), std::max(pb[2], c), std::max(pb[3], r)};
      for (int ch = 0; ch < 3; ++ch) rgb_sum[w.root_of[k]][ch] += w.frame.rgb[3 * i + ch];
      raised[w.root_of[k]] += w.heights[i] > p.raised_above;
    }
  auto skin = [&](int g) {
    const double n = std::max<size_t>(1, w.group_size[g]);
    const auto hsv = rgb_to_hsv(rgb_sum[g][0] / n, rgb_sum[g][1] / n, rgb_sum[g][2] / n);
    return hsv[0] >= p.skin_hue_min && hsv[0] <= p.skin_hue_max && hsv[1] >= p.skin_sat_min &&
           hsv[1] <= p.skin_sat_max && hsv[2] >= p.skin_val_min;
  };
  // --hand-min-points is meant for a 640x480 Kinect (525 px) a metre away: another camera
  // sees the same arm in (focal / depth)^2 / 525^2 as many points; without a camera scale,
  // in proportion to the image's pixels.
  const SegmentParams& sp = w.params;
  const double reference = p.reference_focal / p.reference_depth;
  const double pixel_scale =
      sp.focal_px > 0 && sp.table_depth > 0
          ? (reference * reference) / ((sp.focal_px / sp.table_depth) * (sp.focal_px / sp.table_depth))
          : p.reference_pixels / std::max<double>(1, static_cast<double>(W) * H);
  const int m = p.border_margin;
  for (int k : w.big) {
    const int g = w.root_of[k];
    if (g != k) continue;
    const auto& pb = pixel_box[g];
    const bool at_border = pb[0] < m || pb[1] < m || pb[2] >= W - m || pb[3] >= H - m;
    const auto& b = w.group_box[g];
    const double diag = std::sqrt((b[3] - b[0]) * (b[3] - b[0]) + (b[4] - b[1]) * (b[4] - b[1]) +
                                  (b[5] - b[2]) * (b[5] - b[2]));
    const double size = static_cast<double>(w.group_size[g]), up = static_cast<double>(raised[g]);
    // At the border, also anything that floats: pieces stand on the table or board.
    const bool afloat = up >= p.afloat_share * size;
    const bool large = w.group_size[g] * pixel_scale >= p.min_points || diag >= p.min_extent;
    if (at_border && afloat) {
      w.hand_group[g] = 1;
      continue;
    }
    // Wooden squares or a wooden board are skin-coloured too, but flat; and a board that a
    // near camera sees cut by the image border is flat, where an arm rises to its shoulder.
    const bool flat = up < p.flat_share * size;
    w.hand_group[g] = large && !flat && (at_border || skin(g));
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (const auto& [key, count] : w.border) {
      if (count < p.min_border) continue;
      const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
      for (auto [x, y] : {std::pair{a, b}, std::pair{b, a}})
        if (w.hand_group[x] && !w.hand_group[y] && skin(y)) w.hand_group[y] = 1, changed = true;
    }
  }
}

}  // namespace onlooker::vision::segment_stages
