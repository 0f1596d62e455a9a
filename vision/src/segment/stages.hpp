// The stages of per-frame segmentation (segment_on_plane runs them in this order), each in
// its own source with its own parameters, derived from the user's SegmentParams:
//   work_area.cpp   3. the table's footprint on its plane (the work area)
//   colour.cpp      4. colour class and height of every point above the table
//   components.cpp  5. connected components per colour and layer on the organized grid
//   geometry.cpp   5g. with --segment geometry, in place of 5-6b: connected surfaces cut at
//                      concave creases, whatever their colours
//   merge.cpp       6. fragments of one colour that occlusion split, joined again;
//                      later, textured objects of several colours joined
//   surfaces.cpp   6b. board surfaces, and what stands on one in its colour put in a layer
//   hand.cpp        7. the hand and arm, and the borders between groups
//   measure.cpp     8. every object's attributes, the work area and surfaces applied
// Crop (crop.cpp) and plane (plane.cpp, table_plane.cpp) are steps 1 and 2 (segment.hpp).
// The stages share one FrameWork: the frame's per-pixel arrays and the groups found so far.
#pragma once

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "onlooker/vision/segment.hpp"
#include "segment/convexity.hpp"

namespace onlooker::vision::segment_stages {

/// Disjoint sets over 0..n-1, the root of a set its smallest member.
struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(size_t n = 0);
  int find(int x);
  void unite(int a, int b);
};

/// One connected component: its colour class and pixels (row-major order).
struct Component {
  int cls = 0;
  std::vector<int> pixels;
};

/// The largest gap between grid neighbours of one object, at a depth z: with a camera scale
/// 2.5 pixel widths (one grid step on a surface turned up to 66 degrees from the view, two
/// steps up to 37 degrees) plus 4 sigma of the depth noise (the difference of two noisy
/// depths, 2.8 sigma, with margin); never below --cluster-tolerance.
struct Tolerance {
  double pixel_widths = 2.5;   // pixels
  double noise_sigmas = 4;     // sigma(z) of the depth noise
  float min = 0, per_depth = 0, per_depth2 = 0;
  explicit Tolerance(const SegmentParams& params);
  float at(float z) const { return std::max(min, per_depth * z + per_depth2 * z * z); }
  /// The squared tolerance between two points (at the farther one's depth).
  float squared(const float* p, const float* q) const {
    const float t = at(std::max(p[2], q[2]));
    return t * t;
  }
};

/// Everything the stages of one frame share. Per-pixel arrays read only at the pixels of
/// `above` are scratch kept by the thread and never cleared: a 640x480 frame would otherwise
/// clear megabytes it never reads.
struct FrameWork {
  FrameWork(const Frame& frame, const SegmentParams& params, const std::vector<uint8_t>& mask, const Plane& plane);
  const Frame& frame;
  const SegmentParams& params;
  const std::vector<uint8_t>& mask;
  const Plane& plane;
  const float* xyz;
  size_t n;
  int W, H;
  Vec3 u, v;                       // the in-plane frame (plane_axes)
  double pu(const float* p) const { return u.x * p[0] + u.y * p[1] + u.z * p[2]; }
  double pv(const float* p) const { return v.x * p[0] + v.y * p[1] + v.z * p[2]; }
  Tolerance tol;
  int min_points = 40;             // a cluster's fewest points (SegmentParams::min_points, 40 if 0)

  // 3. the work area: u0,u1,v0,v1 (unbounded without one)
  std::array<double, 4> footprint{-1e9, 1e9, -1e9, 1e9};
  // 4. colour classes
  std::vector<int8_t> cls;         // colour class of a pixel above the table, -1 elsewhere
  float* heights = nullptr;        // height above the plane (read at `above` only)
  std::vector<int> above;          // the pixels above the table, row-major
  // 5. components (layer 1: stands on a surface of its colour, see surfaces.cpp)
  std::vector<uint8_t> layer;
  float* layer_base = nullptr;     // of a layer-1 pixel: the surface's level
  int* comp_index = nullptr;       // component of a pixel of `above`
  int* parent = nullptr;           // union-find scratch over pixels
  int* comp_of = nullptr;          // component of a union-find root
  std::vector<Component> comps;
  // 6. fragments merged into groups
  std::vector<int> big;            // components large enough to be an object's fragment
  std::vector<std::array<float, 6>> box;  // 3-D box of each big component
  UnionFind merge;
  // 7. groups: root, points and 3-D box; border lengths between groups; hand groups
  std::vector<int> root_of;
  std::vector<size_t> group_size;
  std::vector<std::array<float, 6>> group_box;
  std::unordered_map<uint64_t, int> border;  // key: root a << 32 | root b, a < b
  std::vector<char> hand_group;
};

/// Squared 3-D distance of two points (inline: the component and merging loops call it for
/// every pair of neighbours).
inline float dist2(const float* a, const float* b) {
  const float dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}
/// Two percentiles q_lo <= q_hi of `v` (the values at rank q (n-1), rounded); reorders `v`.
std::pair<double, double> percentiles(std::vector<float>& v, double q_lo, double q_hi);

// --- 3. work area (work_area.cpp)
struct WorkAreaParams {
  bool enabled = true;             // --no-auto-work-area: off
  double margin = 0.02;            // metres added round the table's footprint
  double lo = 0.005, hi = 0.995;   // percentiles of the inliers spanned (outliers trimmed)
  size_t min_inliers = 20;         // fewer sampled inliers: no work area
};
WorkAreaParams work_area_params(const SegmentParams& params);
void find_work_area(FrameWork& w, const WorkAreaParams& p);

// --- 4. colour classes (colour.cpp)
struct AboveParams {
  double min_height = 0.008;       // --min-height, metres
  double max_height = 0.6;         // --max-height, metres
  double noise_sigmas = 3;         // with a noise model, above from 3 sigma(z) (0.13% of the
                                   // table's points, one-sided), never below min_height
  double grow_sigmas = 1;          // ... and from 1 sigma(z) (never below min_height) where
                                   // joined on the grid, within the neighbour tolerance, to
                                   // such a point of its hue class: a piece's points the noise
                                   // took under 3 sigma (a 15 mm disk at 3 sigma = 18 mm)
};
AboveParams above_params(const SegmentParams& params);
void classify_above(FrameWork& w, const AboveParams& p);

// --- 5. components (components.cpp)
void find_components(FrameWork& w);

// --- 5g. geometry (geometry.cpp)
struct GeometryParams {
  double focal_px = 525;           // pixels: SegmentParams::focal_px, else fitted to the frame
  double noise_k = 1.425e-3;       // sigma(z) = k z^2: SegmentParams::noise_k, else a Kinect's
  double crease_radius = 0.02;     // metres: R, the neighbourhood a point's plane is fitted
                                   // to: half the narrowest face told apart (4 cm, a small box's
                                   // side), 10 pixel widths of a Kinect at 1 m
  double min_crease_angle = 40;    // degrees: concave edges bending at least this much part
                                   // objects (a box on a box bends 90, a lid's rim or a dent less)
  double noise_sigmas = 3;         // ... and the offset is at least 3 sigma(z) of depth noise
  int window_steps = 5;            // window samples per side of the centre (11 x 11 at most)
  int min_samples = 8;             // fewer neighbours within R: no plane, no crease
  double patch_size = 0.02;        // metres: patches lie in cells of this side (R: a face 2R
                                   // wide, the narrowest told apart, spans two)
  ConvexityParams convexity;       // how patches join (convexity.hpp)
  /// The least offset of the centroid of `inner` points within R/2 (at depth z) behind the
  /// plane of all within R that puts the centre in a crease.
  double crease_offset(double z, int inner) const;
};
GeometryParams geometry_params(const SegmentParams& params, const Frame& frame);
void segment_geometry(FrameWork& w, const GeometryParams& p);

// --- 6. merging (merge.cpp)
struct FragmentParams {
  int max_objects = 64;            // --max-objects
  double min_share = 0.25;         // a fragment has at least this share of a cluster's points
  int min_fragment = 5;            // ...and at least this many points
  int clusters_per_object = 4;     // more fragments than this many per --max-objects ...
  int extra_clusters = 64;         // ... plus this many: the frame is no game's
  double gap_tolerances = 1.5;     // fragments closer than this many tolerances touch
  size_t distance_samples = 150;   // their distance from about this many points of each
};
FragmentParams fragment_params(const SegmentParams& params);
/// Throws UnusableFrame (TooManyClusters) past 4 x --max-objects + 64 fragments.
void merge_fragments(FrameWork& w, const FragmentParams& p);
void group_borders(FrameWork& w);
struct TextureParams {
  double min_border = 0.3;         // --mixed-colour-border: shared border, share of the smaller group
  float min_height_overlap = 0.5f; // the height spans overlap by this share of the smaller one
  double span_lo = 0.1, span_hi = 0.9;  // the height span's percentiles
  int sample_every = 2;            // ...over every n-th point
  float min_span = 0.001f;         // metres: the smaller span at least (a flat group)
  double max_extent = 0.18;        // metres: never into something board-sized (1.5 x --surface-min-extent)
};
TextureParams texture_params(const SegmentParams& params);
void merge_textured(FrameWork& w, const TextureParams& p);

// --- 6b. surfaces (surfaces.cpp)
struct SurfaceParams {
  double min_extent = 0.12;        // --surface-min-extent, metres
  double min_height = 0.008;       // --min-height: what rises this far above the level stands on it
  float bin = 0.002f;              // metres: height histogram bin
  float flat_band = 0.004f;        // metres above the level that still count as flat
  double min_flat_share = 0.5;     // a surface's points lie flat at least this share
  int min_clusters = 4;            // a surface holds at least this many clusters' worth of points
  int sample_every = 4;            // its footprint from every n-th point ...
  double lo = 0.02, hi = 0.98;     // ... between these percentiles
};
SurfaceParams surface_params(const SegmentParams& params);
/// Returns whether anything was put in layer 1 (then components and merging run again).
bool layer_surfaces(FrameWork& w, const SurfaceParams& p);

// --- 7. hand (hand.cpp)
struct HandParams {
  bool enabled = true;             // --keep-hand: off
  int border_margin = 3;           // pixels: --border-margin
  int min_points = 300;            // --hand-min-points (for a 525 px camera at 1 m)
  double min_extent = 0.15;        // --hand-min-extent, metres (box diagonal)
  double raised_above = 0.05;      // metres: higher than a board surface (--surface-max-height)
  double afloat_share = 0.9;       // at the border: at least this share raised floats
  double flat_share = 0.1;         // below this share raised: flat (a wooden board)
  int min_border = 3;              // grid neighbours across a border that make groups touch
  double skin_hue_min = 5, skin_hue_max = 45;  // degrees
  double skin_sat_min = 0.15, skin_sat_max = 0.6, skin_val_min = 0.35;
  double reference_focal = 525;    // pixels: the camera --hand-min-points is counted for...
  double reference_depth = 1;      // metres: ...at this distance
  double reference_pixels = 640.0 * 480.0;  // its image, without a camera scale
};
HandParams hand_params(const SegmentParams& params);
void find_hand(FrameWork& w, const HandParams& p);

// --- 8. measurement (measure.cpp)
struct MeasureParams {
  double box_lo = 0.02, box_hi = 0.98;  // percentiles of heights and footprint
  float foot_step = 0.01f;         // metres nearer the camera: the pixel below hides the foot
  int foot_rows = 3;               // rows below the lowest pixel looked at
  int foot_min_columns = 3;        // columns checked, at least
  double foot_hidden_share = 0.5;  // share of them hidden: the foot is hidden
  double fixture_max_width = 0;    // SegmentParams::fixture_max_width
  double fixture_min_slice = 0.002;  // metres: a height slice at least this thick ...
  double fixture_slice_sigmas = 2;   // ... and 2 sigma(z) of the depth noise (and a pixel)
  double min_height = 0.008;         // --min-height: the narrow part and the wide part at least
  size_t fixture_min_points = 8;     // objects of fewer points are left whole
  int fixture_min_slices = 3;        // ... and those spanning fewer slices
  int fixture_slice_points = 3;      // a slice counts with at least this many points
  double focal_px = 0, noise_k = 0;  // the camera scale (SegmentParams)
  double min_points_area = 0;        // SegmentParams::min_points_area
  double surface_min_extent = 0.12, surface_max_height = 0.05;
  int max_objects = 64;
  int side_min_border = 3;  // grid neighbours across a border that make groups touch
};
MeasureParams measure_params(const SegmentParams& params);
/// The objects of the groups found; the hand counted, objects outside the work area left out.
void measure_objects(FrameWork& w, const MeasureParams& p, Segmentation& out);

}  // namespace onlooker::vision::segment_stages
