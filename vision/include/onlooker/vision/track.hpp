// Multi-object tracking (thesis §2.4, Algorithm 2): voxel-overlap affinity between an
// object's cells in consecutive frames (OctoMap keys), Hungarian assignment, and a
// constant-velocity Kalman model that keeps identities while a piece is hidden or lifted.
#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "onlooker/vision/segment.hpp"

namespace onlooker::vision {

/// Minimum-cost assignment of rows to columns (Kuhn-Munkres, O(n^3)) on a rectangular
/// matrix given row-major. Entries >= `forbidden` are never chosen. Returns, per row, the
/// assigned column or -1.
std::vector<int> hungarian(const std::vector<double>& cost, int rows, int cols,
                           double forbidden = std::numeric_limits<double>::infinity());

/// The occupied voxels of a point set at `resolution` metres, as sorted packed OctoMap keys.
std::vector<uint64_t> voxel_keys(const std::vector<float>& xyz, double resolution);
/// |A ∩ B| / |A ∪ B| of two sorted key sets.
double voxel_iou(const std::vector<uint64_t>& a, const std::vector<uint64_t>& b);
/// True when some voxel of `a` is one of the 26 neighbours of (or equal to) a voxel of `b`.
bool voxels_touch(const std::vector<uint64_t>& a, const std::vector<uint64_t>& b);

struct TrackParams {
  double voxel = 0.01;            // voxel edge for the overlap affinity, metres
  double min_overlap = 0.02;      // IoU below this is no overlap
  double gate = 0.08;             // centroid distance allowed without overlap, metres
  double reacquire_gate = 0.6;    // distance allowed when re-finding a hidden track
  double process_noise = 0.05;    // Kalman acceleration noise, m/s^2 scale per frame
  double measurement_noise = 0.005;  // metres
  double fragment_gap = 0.03;     // a same-coloured leftover this close to a track's object...
  double fragment_growth = 1.35;  // ...is a fragment of it when the union is at most this much
                                  // wider than the track's usual extent
  int confirm_frames = 1;         // a new track seen in fewer frames in a row than this, then
                                  // missed, is closed (a one-frame glitch: the tip of an empty
                                  // pole, a blob of table noise) and never takes an object again;
                                  // 1: none is. The pipeline sets SceneParams::min_stable_frames.
  int noise_frames = 0;           // a track never seen in this many frames in a row is noise
                                  // (glitches taken up one after another): hidden, its last
                                  // voxels take no object larger than its size gate by overlap;
                                  // 0: none is. The pipeline sets SceneParams::min_track_frames.
  // No flags (fixed choices):
  double hidden_damping = 0.7;    // a hidden track's velocity is multiplied by this each frame
                                  // (a hidden piece slows down rather than flies away)
  double contained = 0.3;         // a leftover with this share of its voxels in a track's last
                                  // ones is inside it (a fragment at no distance)
  size_t recent_views = 15;       // a track's usual size: the largest median extent of this
                                  // many frames where it overlapped its last voxels
  double initial_velocity_variance = 1e-4;  // (m/frame)^2: a new track is about still
};

/// One tracked object: its observation (index into that frame's objects) in each frame.
struct Track {
  int id = 0;
  int colour_class = 0;
  std::vector<int> obs;            // per frame: object index, or -1 when not seen
  int frames_seen = 0;
};

/// Stitches broken tracks: a track that starts after another of its colour was last seen,
/// near where that one was last seen (within `params.reacquire_gate`) and of its size (median
/// extents within `params.fragment_growth` of each other), continues it — the pieces of a
/// game do not come and go, so an identity lost while a piece was hidden (and first seen
/// again merged with something) is taken back; two tracks seen in one frame never join.
/// `observation(f, i)` is object i of frame f. Returns the tracks with ids renumbered 0..n-1.
std::vector<Track> stitch_tracks(std::vector<Track> tracks,
                                 const std::function<const Object*(int frame, int index)>& observation,
                                 const TrackParams& params);

/// Gives back identities two tracks of one colour exchanged while both were unseen (the arm
/// hides a resting piece while another of its colour is put down near it, and the tracker,
/// matching by distance, gives the newcomer the hidden one's track). A piece at rest stays
/// where it is unless a hand carries it: across each unseen stretch of a track (last seen in
/// frame a, seen again in frame b), it "stays" when it rests in both frames within
/// `same_spot` metres (in the table plane) of one place. Where the unseen stretches of two
/// tracks of one colour overlap in time and joining each one's head to the other's tail
/// makes more of the two stretches stay, the tails are exchanged; repeated until none would
/// be (each exchange adds a stay, so it ends). `rests(f, i)`: object i of frame f rests on
/// something. Candidates are taken in frame order, then track order: the result does not
/// depend on anything else.
std::vector<Track> untangle_tracks(
    std::vector<Track> tracks,
    const std::function<const Object*(int frame, int index)>& observation,
    const std::function<bool(int frame, int index)>& rests, double same_spot);

/// Cuts a track where it jumps between two objects at rest: in two consecutive frames where
/// it is seen resting (`rests(f, i)`) and neither of its objects borders the hand's silhouette
/// (`near_hand(f, i)`), its footprint centres lie more than `max_step` metres apart in the table
/// plane and the footprints (`plane_box`) do not overlap (an object merged with a square of
/// the board in one frame and not in the next keeps its ground) and the step is not followed:
/// a step is followed when it is within `max_step`, or within `max_step` of the step before it
/// and that one was followed (constant velocity from rest: a piece that moves by itself, seen
/// "resting" in the air over a piece or a pole's tip within the on-tolerance, is one piece;
/// table noise, a new blob every frame farther than `max_step` from the last, starts no
/// followed step). A piece at rest moves only when it
/// is lifted (then it rests in neither frame) or carried by a hand (which it borders as it is
/// picked up and put down); table noise of a piece's colour, a new blob every frame, is chained by
/// the tracker's second chance into one "track" that rests everywhere. The frames from the jump on
/// become a new track (cut again where it jumps). Returns the tracks with ids renumbered 0..n-1,
/// the cut-off ones after all the others, in the order they were cut (track order, then frame
/// order).
std::vector<Track> split_jumps(
    std::vector<Track> tracks,
    const std::function<const Object*(int frame, int index)>& observation,
    const std::function<bool(int frame, int index)>& rests,
    const std::function<bool(int frame, int index)>& near_hand, double max_step);

/// Tracks objects across frames in order; feed frames with `step`.
class Tracker {
 public:
  explicit Tracker(TrackParams params) : params_(params) {}
  /// Associates this frame's objects (with their voxel keys, same order) to the tracks.
  /// A leftover object of a track's colour that lies against the track's object, or inside
  /// its voxels of the last frame, and keeps its size is a fragment of it (a disk split by
  /// the fingers): it is merged into that object and erased from `objects` and `keys`.
  void step(std::vector<Object>& objects, std::vector<std::vector<uint64_t>>& keys, const Plane& plane);
  const std::vector<Track>& tracks() const { return tracks_; }
  int frames() const { return frames_; }

 private:
  struct State {
    double x[3] = {0, 0, 0}, v[3] = {0, 0, 0};
    Vec3 seen;                   // its centroid when last seen
    double P[3][2][2] = {};      // per-axis covariance of (position, velocity)
    std::vector<uint64_t> keys;  // voxels when last seen
    int missed = 0;
    bool closed = false;         // a glitch (TrackParams::confirm_frames): takes nothing more
    int run = 0;                 // frames seen in a row up to the last one seen
    int longest_run = 0;         // the most frames it was seen in a row
    double extent = 0;           // its usual in-plane extent (see step)
    double height = 0;           // its usual height, top to bottom (as extent)
    struct View {
      double extent, height;
    };
    std::vector<View> recent;    // the last (up to) recent_views whole views, oldest first
  };
  void predict(State& s) const;
  void correct(State& s, const Vec3& z) const;
  TrackParams params_;
  std::vector<Track> tracks_;
  std::vector<State> states_;
  int frames_ = 0;
};

}  // namespace onlooker::vision
