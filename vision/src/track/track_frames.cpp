// 2. Tracking over the used frames (the Tracker of track.cpp, then stitching and untangling),
// and the support of every object of every frame (tracked objects and surfaces together).
#include "pipeline/sequence.hpp"

namespace onlooker::vision::pipeline {

void track_frames(Sequence& seq, const TrackParams& track, const SceneParams& scene) {
  Tracker tracker(track);
  for (size_t i : seq.used)
    tracker.step(seq.results[i].objects, seq.results[i].keys, seq.results[i].plane);
  const int F = seq.frames();
  seq.support.assign(F, {});
  for (int f = 0; f < F; ++f) {
    const FrameResult& r = seq.at(f);
    std::vector<Object> all = r.objects;
    all.insert(all.end(), r.surfaces.begin(), r.surfaces.end());
    seq.support[f] = supported(all, scene);
    seq.support[f].resize(r.objects.size());
  }
  auto observation = [&](int f, int i) -> const Object* {
    return &seq.results[seq.used[f]].objects[i];
  };
  seq.tracks = stitch_tracks(tracker.tracks(), observation, track);
  // A resting piece stays where it rested unless a hand carries it: the same spot as object
  // permanence's.
  seq.tracks = untangle_tracks(
      std::move(seq.tracks), observation,
      [&](int f, int i) { return static_cast<bool>(seq.support[f][i]); },
      PermanenceParams{}.same_spot * scene.move_distance);
}

}  // namespace onlooker::vision::pipeline
