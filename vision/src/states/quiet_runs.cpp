// 5. Quiet frames (every piece resting, and still since the frame before where it was seen
// there), runs of at least --stable-frames of them, and the game states: consecutive runs
// with one configuration (the hand came and went, nothing moved) are one state.
#include "pipeline/sequence.hpp"

namespace onlooker::vision::pipeline {

std::vector<char> quiet_frames(const Sequence& seq, const std::vector<int>& pieces, const Permanence& perm,
                               const SceneParams& scene) {
  const int F = seq.frames();
  std::vector<char> quiet(F, 0);
  for (int f = 0; f < F; ++f) {
    bool ok = !pieces.empty();
    for (int t : pieces) {
      const Object* o = perm.piece_at(seq, t, f);
      if (!o || !perm.rests_at(seq, t, f)) {
        ok = false;
        break;
      }
      // Still since the frame before. A piece not seen there at all (lost for a frame as it
      // landed, and no rest before to stand for it) showed no motion either: the frame is
      // quiet when it rests now, and the next frame must find it still (a state still needs
      // --stable-frames quiet frames in a row). Before, such a frame was never quiet, and a
      // landing lost for a frame cut a rest of three frames (8x pace without a hand) to one
      // quiet frame: the state was missed and two moves looked like one.
      if (f > 0) {
        const Object* p = perm.piece_at(seq, t, f - 1);
        if (p && in_plane_distance(*o, *p) > scene.still_distance) {
          ok = false;
          break;
        }
      }
    }
    quiet[f] = ok;
  }
  return quiet;
}

StateRuns state_runs(const Sequence& seq, const std::vector<int>& pieces, const Permanence& perm,
                     const std::vector<char>& quiet, const SceneParams& scene) {
  const int F = seq.frames();
  StateRuns out;
  for (int f = 0; f < F;) {
    if (!quiet[f]) {
      ++f;
      continue;
    }
    int g = f;
    while (g + 1 < F && quiet[g + 1]) ++g;
    if (g - f + 1 >= scene.stable_frames) out.runs.push_back({f, g});
    f = g + 1;
  }
  auto same_configuration = [&](int f, int g) {
    for (int t : pieces)
      if (in_plane_distance(*perm.piece_at(seq, t, f), *perm.piece_at(seq, t, g)) > scene.move_distance) return false;
    return true;
  };
  int last_quiet = -1;  // middle of the latest still run: every piece is seen there
  for (const Run& r : out.runs) {
    const int middle = (r.first + r.last) / 2;
    if (!out.states.empty() && same_configuration(last_quiet, middle)) {
      out.states.back().last = r.last;
    } else {
      out.states.push_back(r);
    }
    last_quiet = middle;
  }
  // Representative frame of a state: the middle of its first still run.
  for (const Run& r : out.states) {
    int best = r.first;
    for (const Run& q : out.runs)
      if (q.first >= r.first && q.last <= r.last) {
        best = (q.first + q.last) / 2;
        break;
      }
    out.rep.push_back(best);
  }
  return out;
}

}  // namespace onlooker::vision::pipeline
