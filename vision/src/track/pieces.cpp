// 3. Pieces: tracks seen in most frames (a duplicate or a passing fragment is not) that rest
// still for a while at two places more than --move-distance apart; and objects that never
// move but carry a moved piece or are shaped like one.
#include <algorithm>
#include <cmath>

#include "stats.hpp"
#include "pipeline/sequence.hpp"

namespace onlooker::vision::pipeline {

bool established(const Sequence& seq, const Track& t, const SceneParams& scene) {
  const int F = seq.frames();
  if (t.frames_seen < scene.min_track_frames || t.frames_seen < scene.min_visible_share * F) return false;
  // Pieces stand up from their support; holes, marks and squares of the board do not.
  std::vector<double> h;
  for (int f = 0; f < F; ++f)
    if (const Object* o = seq.obj(t.id, f)) h.push_back(standing_height(*o, scene));
  return median(h) >= scene.min_piece_height;
}

std::vector<const Object*> still_runs(const Sequence& seq, int t, const SceneParams& scene) {
  const int F = seq.frames();
  std::vector<const Object*> centres;  // one object per still, resting run
  int start = -1;
  for (int f = 0; f <= F; ++f) {
    const Object* o = f < F ? seq.obj(t, f) : nullptr;
    const bool rest = o && seq.rests(t, f) &&
                      (start < 0 ||
                       in_plane_distance(*o, *seq.obj(t, start)) <= scene.still_distance * scene.still_run_drift);
    if (rest && start < 0) start = f;
    if (!rest && start >= 0) {
      if (f - start >= scene.stable_frames) centres.push_back(seq.obj(t, (start + f - 1) / 2));
      start = (o && seq.rests(t, f)) ? f : -1;
    }
  }
  return centres;
}

bool rests_at_two_places(const std::vector<const Object*>& runs, const SceneParams& scene) {
  for (size_t i = 0; i < runs.size(); ++i)
    for (size_t j = i + 1; j < runs.size(); ++j)
      if (in_plane_distance(*runs[i], *runs[j]) > scene.move_distance) return true;
  return false;
}

Pieces select_pieces(const Sequence& seq, const SceneParams& scene, const PieceParams& p) {
  const int F = seq.frames();
  const auto& tracks = seq.tracks;
  Pieces out;
  std::vector<int>& piece_tracks = out.tracks;
  for (const auto& t : tracks) {
    if (!established(seq, t, scene)) continue;
    if (scene.all_objects_are_pieces || rests_at_two_places(still_runs(seq, t.id, scene), scene))
      piece_tracks.push_back(t.id);
  }
  for (const auto& t : tracks) {
    if (t.frames_seen < scene.min_track_frames) continue;
    TrackSummary s;
    s.track = t.id;
    s.colour_class = t.colour_class;
    s.frames_seen = t.frames_seen;
    const Object* first = nullptr;
    for (int f = 0; f < F; ++f)
      if (const Object* o = seq.obj(t.id, f); o && seq.rests(t.id, f)) {
        ++s.resting;
        if (!first) first = o;
        s.span = std::max(s.span, in_plane_distance(*first, *o));
      }
    s.piece = std::find(piece_tracks.begin(), piece_tracks.end(), t.id) != piece_tracks.end();
    out.summaries.push_back(s);
  }
  // Objects that never move are pieces too when a moved piece rests on them (the bottom disk
  // of a tower) or when they are shaped like a moved piece (within p.same_shape in width and
  // height, or within the camera's resolution of a size and a height: a pawn in the board's
  // far corner, seen more obliquely, measures 11 mm where the moved ones measure 13); fixtures
  // (poles, bases) are neither.
  if (!scene.all_objects_are_pieces && !piece_tracks.empty()) {
    auto dims = [&](int t) {
      std::vector<double> w, h;
      for (int f = 0; f < F; ++f)
        if (const Object* o = seq.obj(t, f); o && seq.rests(t, f)) {
          w.push_back(o->extent);
          h.push_back(standing_height(*o, scene));
        }
      if (w.empty()) return std::pair<double, double>{0, 0};
      return std::pair<double, double>{median(w), median(h)};
    };
    std::vector<std::pair<double, double>> moved_dims;
    for (int m : piece_tracks) moved_dims.push_back(dims(m));
    const std::vector<int> moved = piece_tracks;
    for (const auto& t : tracks) {
      if (!established(seq, t, scene)) continue;
      if (std::find(moved.begin(), moved.end(), t.id) != moved.end()) continue;
      bool piece = false;
      const auto d = dims(t.id);
      for (const auto& m : moved_dims)
        if (d.first > 0 &&
            std::abs(d.first - m.first) < std::max(p.same_shape * m.first, p.size_resolution) &&
            std::abs(d.second - m.second) < std::max(p.same_shape * m.second, p.height_resolution))
          piece = true;
      for (int f = 0; f < F && !piece; ++f) {
        const Object* base = seq.obj(t.id, f);
        if (!base) continue;
        for (int m : moved)
          if (const Object* o = seq.obj(m, f); o && rests_on(*o, *base, scene)) piece = true;
      }
      if (piece) piece_tracks.push_back(t.id);
    }
    std::sort(piece_tracks.begin(), piece_tracks.end());
  }
  return out;
}

}  // namespace onlooker::vision::pipeline
