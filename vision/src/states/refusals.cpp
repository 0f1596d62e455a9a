// Recordings the camera cannot resolve: refused (Refused, "DIR: refused: ...") rather than
// answered wrongly.
#include <cstdio>
#include <limits>

#include "pipeline/sequence.hpp"
#include "stats.hpp"

namespace onlooker::vision::pipeline {

// No piece seen, and one --min-piece-width wide would show fewer than --min-piece-points.
void refuse_unseen(const std::string& dir, const std::vector<int>& pieces, const Thresholds& th) {
  if (pieces.empty() && th.scene.min_piece_points > 0 && th.scale.focal > 0 &&
      th.scale.points_of(th.scene.min_piece_width) < th.scene.min_piece_points) {
    char line[400];
    std::snprintf(line, sizeof line,
                  "%s: refused: no piece seen, and a piece %.0f mm wide (--min-piece-width) would show only %.0f "
                  "points at the table, %.2f m away (a pixel is %.1f mm there; focal length %.0f px), fewer than "
                  "the %d a piece is measured from",
                  dir.c_str(), 1000 * th.scene.min_piece_width, th.scale.points_of(th.scene.min_piece_width),
                  th.scale.table_depth, 1000 * th.scale.pixel(th.scale.table_depth), th.scale.focal,
                  th.scene.min_piece_points);
    throw Refused(line);
  }
}

// A piece the camera keeps losing: a track that rests at two places more than
// --move-distance apart, as only a piece does, but is seen in too few frames to be one, in a
// median of fewer than twice --min-piece-points (so that the noise or a partial view takes
// it under the points a piece is measured from). The game it plays in is not seen whole;
// refused like a piece under --min-piece-points. The bound is the camera's (what a piece is
// measured from), not the segmentation's smallest cluster: that is 40 points for a camera
// that resolves more than the truth suite's (to merge fragments, camera_scale.cpp), and a
// track of 40-80 points there is a piece the camera resolves, or a fragment of the board
// that noise lifts above the table, never a piece too small for the camera (refused so, 6
// of the first 48 configurations of bench_vision_matrix's seed 1 whose least visible piece
// had 35-210 pixels).
void refuse_lost(const std::string& dir, const Sequence& seq, const Thresholds& th, const RefusalParams& p) {
  if (th.scene.min_piece_points > 0 && !th.scene.all_objects_are_pieces && th.scale.focal > 0)
    for (const auto& t : seq.tracks) {
      if (t.frames_seen < th.scene.min_track_frames || established(seq, t, th.scene)) continue;
      if (!rests_at_two_places(still_runs(seq, t.id, th.scene), th.scene)) continue;
      std::vector<double> pts;
      for (int f = 0; f < seq.frames(); ++f)
        if (const Object* o = seq.obj(t.id, f)) pts.push_back(o->points);
      const int m = static_cast<int>(median(pts));
      const int bound = p.lost_piece_factor * th.scene.min_piece_points;
      if (m >= bound) continue;
      char line[500];
      std::snprintf(line, sizeof line,
                    "%s: refused: a %s object (track %d) moves like a piece but is seen in only %d of %d frames, "
                    "in %d points (median), fewer than twice the %d a piece is measured from: a pixel is %.1f mm "
                    "wide at the table, "
                    "%.2f m away (focal length %.0f px); bring the camera closer, use a longer focal length or a "
                    "higher resolution, or accept it with --min-piece-points 0",
                    dir.c_str(), colour_names()[t.colour_class].c_str(), t.id, t.frames_seen, seq.frames(), m,
                    th.scene.min_piece_points, 1000 * th.scale.pixel(th.scale.table_depth), th.scale.table_depth,
                    th.scale.focal);
      throw Refused(line);
    }
}

// Too small for the camera: a piece seen in fewer than --min-piece-points points (its
// fullest view in each state, median over the states) is refused, not guessed at.
void refuse_small(const std::string& dir, const Sequence& seq, const std::vector<int>& pieces,
                  const Permanence& perm, const std::vector<int>& rep, const Thresholds& th) {
  if (th.scene.min_piece_points > 0) {
    int least = std::numeric_limits<int>::max(), least_track = -1;
    for (int t : pieces) {
      std::vector<double> pts;
      for (int f : rep) pts.push_back(perm.piece_at(seq, t, f)->points);
      const int m = static_cast<int>(median(pts));
      if (m < least) least = m, least_track = t;
    }
    if (least < th.scene.min_piece_points) {
      char line[400];
      std::snprintf(line, sizeof line,
                    "%s: refused: a %s piece (track %d) is seen in only %d points (median over %zu states), fewer "
                    "than the %d its footprint, height and colour are measured from",
                    dir.c_str(), colour_names()[seq.tracks[least_track].colour_class].c_str(), least_track, least,
                    rep.size(), th.scene.min_piece_points);
      std::string why = line;
      if (th.scale.focal > 0) {
        std::snprintf(line, sizeof line, ": a pixel is %.1f mm wide at the table, %.2f m away (focal length %.0f px)",
                      1000 * th.scale.pixel(th.scale.table_depth), th.scale.table_depth, th.scale.focal);
        why += line;
      }
      throw Refused(why + "; bring the camera closer, use a longer focal length or a higher resolution, or "
                          "accept it with --min-piece-points " + std::to_string(least));
    }
  }
}

}  // namespace onlooker::vision::pipeline
