// 4. Object permanence: a piece that is not seen (the arm passes in front of it, it stands
// behind another piece, the hand closes round it) is where it was last seen resting until it
// is seen again; those frames see it through that observation. (If it was carried off
// unseen, those frames repeat the state before, which merges with it.) One last seen against
// the hand and next seen elsewhere was in the hand in between.
#include <algorithm>
#include <cmath>

#include "pipeline/sequence.hpp"

namespace onlooker::vision::pipeline {

Permanence object_permanence(const Sequence& seq, const std::vector<int>& pieces, const SceneParams& scene,
                             const PermanenceParams& p) {
  const int F = seq.frames();
  Permanence out;
  out.seen_at.resize(seq.tracks.size());
  const double spot = p.same_spot * scene.move_distance;
  for (int t : pieces) {
    auto& at = out.seen_at[t];
    at.assign(F, -1);
    int last = -1;  // last frame it was seen resting
    for (int f = 0; f < F; ++f) {
      const Object* o = seq.obj(t, f);
      if (!o) {
        at[f] = last;
        continue;
      }
      at[f] = f;
      const bool rest = seq.rests(t, f);
      if (!rest && last >= 0) {
        // Only its top is in view (the arm hides its foot): where its top has not moved, it
        // still rests as last seen whole.
        const Object* q = seq.obj(t, last);
        if (in_plane_distance(*o, *q) <= spot && std::abs(o->top - q->top) <= p.same_top * scene.on_tolerance) {
          at[f] = last;
          continue;
        }
      }
      last = rest ? f : -1;
    }
    // Unseen after a view against the hand's silhouette and seen next somewhere else: the
    // hand carried it in between, so those frames have no view of it (it rests nowhere). A
    // disk carried low over the board's disks (Connect Four at 640x480), seen for a frame in
    // 21 points with its foot within the on-tolerance of the disk below, rested there for
    // the four frames it was then hidden in the hand, and those made a state.
    for (int f = 1; f < F;) {
      if (seq.obj(t, f) || at[f] < 0 || !seq.obj(t, f - 1) || seq.obj(t, f - 1)->hand_gap < 0) {
        ++f;
        continue;
      }
      int end = f;
      while (end < F && !seq.obj(t, end)) ++end;
      if (end < F && in_plane_distance(*seq.obj(t, end), *seq.obj(t, f - 1)) > spot)
        std::fill(at.begin() + f, at.begin() + end, -1);
      f = end;
    }
    // A view at rest somewhere else for fewer frames than outvote a glitch (--min-stable-frames,
    // two), between views resting at one spot in the frame before and the frame after, is no
    // view of it: a piece at rest goes elsewhere only lifted, seen in the air or unseen in
    // between, and does not come back in the next frame. Its track took another object there
    // (its colour's board squares, merged with it: chess without a hand at 1.7 m, 200-600
    // points 8-12 cm off where a piece of 80 rested), and the frame before and the one after
    // were not still: a state of three frames was missed and two moves looked like one. Those
    // frames see it as the frame before does, once each stay has its view (below); the stays
    // either side keep theirs.
    const int glitch = std::max(1, scene.min_stable_frames - 1);
    auto rests_seen = [&](int f) { return at[f] == f && seq.rests(t, f); };
    std::vector<std::pair<int, int>> glitches;  // [first, end) frames
    for (int f = 1; f + 1 < F; ++f) {
      const int before = at[f - 1];
      if (!rests_seen(f) || before < 0 || !seq.rests(t, before)) continue;
      const Object& a = *seq.obj(t, before);
      if (in_plane_distance(*seq.obj(t, f), a) <= spot) continue;
      int end = f + 1;
      while (end < F && end - f < glitch && rests_seen(end) &&
             in_plane_distance(*seq.obj(t, end), a) > spot)
        ++end;
      if (end >= F || !rests_seen(end) || in_plane_distance(*seq.obj(t, end), a) > spot) continue;
      glitches.push_back({f, end});
      f = end - 1;
    }
    // Over each stay at one spot, its fullest view stands for every frame of the stay: a view
    // in part (the fingers letting go, the arm in front) would shift its footprint. A view
    // bordering the hand's silhouette is taken only where there is no other: what the hand
    // carries low over the piece, of its colour, joins it there (more points, a top as high as
    // the carried piece's).
    auto fuller = [&](int a, int b) {
      const Object *p = seq.obj(t, a), *q = seq.obj(t, b);
      const bool clear_a = p->hand_gap < 0, clear_b = q->hand_gap < 0;
      return clear_a != clear_b ? clear_a : p->points > q->points;
    };
    for (int f = 0; f < F;) {
      const int g0 = at[f];
      if (g0 < 0 || !seq.rests(t, g0)) {
        ++f;
        continue;
      }
      int end = f, best = g0;
      while (end < F && at[end] >= 0 && seq.rests(t, at[end]) &&
             in_plane_distance(*seq.obj(t, at[end]), *seq.obj(t, g0)) <= spot) {
        if (fuller(at[end], best)) best = at[end];
        ++end;
      }
      for (int g = f; g < end; ++g) at[g] = best;
      f = end;
    }
    for (const auto& [first, end] : glitches)
      std::fill(at.begin() + first, at.begin() + end, at[first - 1]);
  }
  return out;
}

}  // namespace onlooker::vision::pipeline
