// Refusals (states/refusals.cpp) on hand-made sequences: an object that rests at two places
// as a piece does but is seen in too few frames is a piece the camera keeps losing only when
// it shows too few points for a piece to be measured from, whatever the segmentation's
// smallest cluster.
#include <doctest/doctest.h>

#include <string>

#include "pipeline/sequence.hpp"

using namespace onlooker::vision;
using namespace onlooker::vision::pipeline;

namespace {

// F frames; track 0 is seen in `seen` of them, in `points` points each, resting at u = 0 for
// the first half of those frames and at u = 0.1 m for the rest (two places, 10 cm apart).
Sequence lost_track(int F, int seen, int points) {
  Sequence seq;
  seq.results.resize(F);
  seq.support.resize(F);
  Track t;
  t.id = 0;
  t.colour_class = kWhite;
  t.obs.assign(F, -1);
  for (int f = 0; f < F; ++f) {
    seq.used.push_back(f);
    if (f >= seen) continue;
    Object o;
    o.colour_class = kWhite;
    o.points = points;
    o.plane_u = f < seen / 2 ? 0.0 : 0.1;
    o.top = 0.02;
    seq.results[f].objects.push_back(o);
    seq.support[f].push_back(true);
    t.obs[f] = 0;
    ++t.frames_seen;
  }
  seq.tracks.push_back(t);
  return seq;
}

// A camera that resolves more than the truth suite's: clusters from 40 points (scaled()).
Thresholds fine_camera() {
  Thresholds th;
  th.scale.focal = 800;
  th.scale.table_depth = 1.8;
  th.segment.min_points = 40;
  th.scene.stable_frames = 2;
  th.scene.min_piece_points = kMinPiecePoints;
  return th;
}

bool refused(const Sequence& seq, const Thresholds& th, std::string* why = nullptr) {
  try {
    refuse_lost("rec", seq, th);
  } catch (const Refused& e) {
    if (why) *why = e.what();
    return true;
  }
  return false;
}

}  // namespace

TEST_CASE("refused as lost: a piece-like object in too few points for a piece, not for a cluster") {
  const Thresholds th = fine_camera();
  // Seen in 25 of 110 frames, in 62 points: twice the cluster's 40 would refuse it, but 62
  // points are more than enough to measure a piece from (the matrix's seed 1, a Hanoi game
  // whose least visible disk had 92 pixels, was refused so): a fragment, not a lost piece.
  CHECK_FALSE(refused(lost_track(110, 25, 62), th));
  CHECK_FALSE(refused(lost_track(110, 25, 2 * kMinPiecePoints), th));
  // In 30 points (under twice the 20 a piece is measured from): the camera keeps losing it.
  std::string why;
  CHECK(refused(lost_track(110, 25, 30), th, &why));
  CHECK(why.find("rec: refused: a white object (track 0) moves like a piece") == 0);
  CHECK(why.find("in 30 points (median), fewer than twice the 20 a piece is measured from") != std::string::npos);
  // Seen in most frames, it is a piece (or not), never lost; --min-piece-points 0 accepts all.
  CHECK_FALSE(refused(lost_track(110, 100, 30), th));
  Thresholds accept = th;
  accept.scene.min_piece_points = 0;
  CHECK_FALSE(refused(lost_track(110, 25, 30), accept));
}
