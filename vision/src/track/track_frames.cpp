// 2. Tracking over the used frames (the Tracker of track.cpp, then stitching and untangling),
// and the support of every object of every frame (tracked objects and surfaces together).
#include "pipeline/sequence.hpp"

namespace onlooker::vision::pipeline {

void track_frames(Sequence& seq, const TrackParams& track, const SceneParams& scene) {
  TrackParams params = track;
  params.confirm_frames = scene.min_stable_frames;  // a one-frame glitch is no track
  params.noise_frames = scene.min_track_frames;     // glitches taken up one by one: noise
  Tracker tracker(params);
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
  auto rests = [&](int f, int i) { return static_cast<bool>(seq.support[f][i]); };
  seq.tracks = stitch_tracks(tracker.tracks(), observation, track);
  // Two objects at rest in consecutive frames, farther apart than the tracker lets a track
  // step without overlap and neither by the hand, are two objects (after stitching, which
  // would join the halves again).
  seq.tracks = split_jumps(
      std::move(seq.tracks), observation, rests,
      [&](int f, int i) { return seq.at(f).objects[i].hand_gap >= 0; }, track.gate);
  // A resting piece stays where it rested unless a hand carries it: the same spot as object
  // permanence's.
  seq.tracks = untangle_tracks(std::move(seq.tracks), observation, rests,
                               PermanenceParams{}.same_spot * scene.move_distance);
}

}  // namespace onlooker::vision::pipeline
