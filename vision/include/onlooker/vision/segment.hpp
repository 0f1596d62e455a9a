// Table-top segmentation of one organized frame (thesis §2.3, Algorithm 1): pass-through
// crop, RANSAC table plane, HSV colour classes, Euclidean clustering per colour on the
// organized grid, hand/arm removal, and the attributes of every object found.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "onlooker/vision/frame.hpp"

namespace onlooker::vision {

/// What makes points one object: colour (the recorder's games: one colour class per piece,
/// textured objects joined by their borders) or geometry (real table-top scenes: one connected
/// surface above the table cut at concave creases, whatever its texture or shading).
enum class SegmentBy : uint8_t { Colour, Geometry };

/// The thresholds of the per-frame stages: the flags of `vision`, and (marked "no flag")
/// fixed choices a user has no reason to change. Each stage (vision/src/segment/stages.hpp)
/// takes its own parameter struct, derived from these, with its further constants named there.
struct SegmentParams {
  SegmentBy segment_by = SegmentBy::Colour;  // --segment colour|geometry
  double crease_angle = 40;        // --crease-angle (geometry): concave edges bending at least
                                   // this many degrees part two objects
  double convex_tolerance = 20;    // no flag (geometry): patches bending concavely by less than
                                   // this many degrees still join (surface noise, a smooth dent)
  double min_depth = 0.2;          // pass-through on camera z, metres
  double max_depth = 3.0;
  int max_lateral_depths = 10;     // no flag: farther off the optical axis than this many times
                                   // --max-depth no camera sees (coordinates such as 1e30 are
                                   // sensor garbage, not points)
  std::optional<std::array<double, 2>> crop_x, crop_y, crop_z;  // manual pass-through box
  bool auto_work_area = true;      // keep only objects standing over the table's footprint
  double work_area_margin = 0.02;  // metres added around the table's footprint
  int plane_stride = 4;            // RANSAC sees every n-th pixel in each direction
  double plane_distance = 0.012;   // RANSAC inlier distance, metres
  int plane_iterations = 200;
  double min_plane_fraction = 0.15;  // of the sampled points, else "no plane"
  double prior_extra_fraction = 0.1;  // no flag: the previous frame's plane is kept while it
                                   // holds this much more than min_plane_fraction (a margin
                                   // before RANSAC runs again when the view changes)
  double min_height = 0.008;       // object points lie at least this far above the plane
  double max_height = 0.6;         // ... and at most this far
  double min_saturation = 0.25;    // below: achromatic (white/grey/black)
  double min_value = 0.15;         // below: black, whatever the hue
  double white_min_value = 0.75;   // no flag: an achromatic colour brighter than this is white,
  double grey_min_value = 0.35;    // ... brighter than this grey, else black (HSV value, 0..1)
  double cluster_tolerance = 0.012;  // max 3-D gap between neighbouring points of a cluster
                                   // (at least: with a camera scale, see below, it grows with
                                   // the pixel's width and the depth noise)
  int min_points = 0;              // smaller clusters are noise; 0: from the camera scale
                                   // (scale.hpp: the points of 5.8 cm^2 at the table, 20-40),
                                   // 40 without one
  double min_points_area = 0;      // with min_points from the camera scale: the area (m^2) it
                                   // stands for; an object farther than the table shows it in
                                   // fewer points and needs only those (down to 20); 0: off
  int max_objects = 64;            // more objects than this: the frame is no game's (skipped)
  int border_margin = 3;           // clusters within this many pixels of the image border...
  int hand_min_points = 300;       // ...and at least this many points (counted for a 525 px
                                   // camera at 1 m: 11 cm^2; scaled by (focal / depth)^2, or
                                   // by the pixel count without a camera scale) or ...
  double hand_min_extent = 0.15;   // ...at least this long (box diagonal, metres) are the hand or arm
  bool remove_hand = true;
  double mixed_colour_border = 0.3;  // clusters of two colours whose shared border is this
                                   // share of the smaller one's pixels are one textured object (0: off)
  double surface_min_extent = 0.12;  // a cluster wider than this and ...
  double surface_max_height = 0.05;  // ...lower than this is part of the board (or its base)
  /// A part of an object narrower than this that rises above its wide part is a fixture it
  /// touches (the tip of a pole above a disk threaded on it, of the disk's colour class) and
  /// is cut off, so the piece's height is its own (extract sets it to --min-piece-width; 0: off).
  double fixture_max_width = 0;
  /// The camera scale (scale.hpp; 0 = unknown: the fixed thresholds above as given). With
  /// them the inlier heights and gaps follow each point's depth z: a point is above the table
  /// from max(min_height, 3 sigma(z)); grid neighbours join within max(cluster_tolerance,
  /// 2.5 z / focal + 4 sigma(z)); the hand's point count is counted for a 525 px camera at 1 m.
  double focal_px = 0;             // pixels
  double table_depth = 0;          // metres
  double noise_k = 0;              // sigma(z) = noise_k z^2, metres
};

/// The supporting plane n·p + d = 0, n unit length and oriented towards the camera.
struct Plane {
  Vec3 normal;
  double d = 0;
  double height(double x, double y, double z) const {
    return normal.x * x + normal.y * y + normal.z * z + d;
  }
};

/// How far from the hand's pixels (in the image) an object's `hand_gap` is measured: a grid
/// neighbour (1) and the band a depth sensor leaves invalid at an occluding edge, a pixel on
/// either side of the jump (the recorder's edge dropout; a Kinect's too, at least). An object
/// this close borders the hand's silhouette: the hand may hide part of it.
constexpr int kHandGapLooked = 3;

/// One segment: a piece, part of the board surface, or the hand.
struct Object {
  enum class Kind { Piece, Surface, Hand };
  Kind kind = Kind::Piece;
  int colour_class = 0;          // index into colour_names()
  std::string colour;            // name of the mean colour
  Vec3 centroid;                 // camera frame, metres
  Vec3 bbox_min, bbox_max;       // camera frame axis-aligned box
  std::array<double, 3> mean_rgb{};  // 0..255
  std::array<double, 3> mean_hsv{};  // hue in degrees, s and v in 0..1
  double bottom = 0;             // height above the plane of its lowest points (2nd percentile)
  double top = 0;                // height above the plane of its highest points (98th percentile)
  double middle = 0;             // ... and the median height of its points: what orders a stack
                                 // (the noise lifts a top percentile, mixed edge pixels lower a
                                 // bottom one, a pole's tip left on a disk drags a mean up)
  double plane_u = 0, plane_v = 0;  // centre of its footprint in an in-plane frame (metres)
  std::array<double, 4> plane_box{};  // footprint u0,u1,v0,v1 (2nd..98th percentiles)
  double extent = 0;             // largest in-plane extent, metres
  Vec3 foot;                     // centre of the footprint on the plane, camera frame
  int points = 0;
  std::array<int, 4> pixel_box{};  // col0,row0,col1,row1
  bool foot_hidden = false;      // the image just below its lowest pixels shows something
                                 // nearer the camera: its foot is hidden, its bottom unknown
  bool over_board = false;       // its footprint's centre lies over a board surface (set by
                                 // the pipeline's fixture step): it stands on the board
  double top_face_base = -1;     // a flat top afloat over a board (the pipeline's fixture
                                 // step): the board's top it stands on where a hand moves the
                                 // pieces; -1: none
  int hand_gap = -1;             // pixels (chessboard distance in the image) from its nearest
                                 // pixel to one of the hand's, when at most kHandGapLooked
                                 // (it borders the hand's silhouette); -1: farther, or no hand
  std::vector<float> xyz;        // its points (3 per point), for voxel overlap and figures
};

/// What segmentation found in one frame.
struct Segmentation {
  Plane plane;
  size_t valid_points = 0;       // finite points inside the depth range
  size_t plane_inliers = 0;      // of the sampled points
  std::vector<Object> objects;   // pieces and surfaces (hand removed unless keep_hand)
  int hand_clusters = 0;         // clusters removed as hand/arm
  double hand_u = 0;             // their footprint centre's in-plane u, weighted by points
  int hand_points = 0;           // ... and their points (0: no hand)
  double hand_u_min = 0, hand_u_max = 0;  // ... and the in-plane u their footprints span
  std::array<double, 4> footprint{};  // table footprint u0,u1,v0,v1 in the in-plane frame
};

/// The in-plane frame every Object's plane_u/plane_v/plane_box is measured in: u along the
/// camera's x projected on the plane, v = n x u.
void plane_axes(const Plane& plane, Vec3& u, Vec3& v);

/// Makes `a` the union of `a` and `b` (two fragments of one object, e.g. a disk that the
/// hand's fingers split): points, centroid, boxes, heights, footprint, colour by weight.
/// `b`'s point list is appended when both still have theirs.
void merge_objects(Object& a, const Object& b, const Plane& plane);

/// Why a frame cannot be used.
enum class FrameProblem : uint8_t {
  NoValidPoints,    // every point NaN, or outside the depth range and the crop
  NoPlane,          // no table plane
  TooManyClusters,  // more clusters above the table than a game has (4 x --max-objects + 64)
  TooManyObjects,   // more objects than --max-objects
};

/// A frame that cannot be used: `vision extract` skips it with this message (an error with
/// --strict); the message starts with the frame's name.
struct UnusableFrame : std::runtime_error {
  UnusableFrame(FrameProblem why, const std::string& message)
      : std::runtime_error(message), problem(why) {}
  FrameProblem problem;
};

/// Segments one frame: pass_through, table_plane, segment_on_plane. Throws UnusableFrame
/// naming the frame when no point is valid, no plane is found, or there are more clusters or
/// objects than a game has. `prior` is the previous frame's plane,
/// tried first (a static camera sees the same table); RANSAC runs when it no longer fits.
Segmentation segment_frame(const Frame& frame, const SegmentParams& params,
                           const Plane* prior = nullptr);

/// Step 1: the pass-through mask (finite points in the depth range and the manual box;
/// coordinates beyond 10 x --max-depth off the axis are garbage). Returns the number of
/// valid points; throws UnusableFrame when there is none.
size_t pass_through(const Frame& frame, const SegmentParams& params, std::vector<uint8_t>& mask);
/// Step 2: the table plane, `prior` kept while it still holds the table, else RANSAC.
/// Pure given its inputs (RANSAC's seed is fixed). Throws UnusableFrame when there is none.
Plane table_plane(const Frame& frame, const std::vector<uint8_t>& mask, const SegmentParams& params,
                  const Plane* prior, size_t* inliers = nullptr);
/// Steps 3 on: everything else, on the plane in `base` (its valid_points and plane_inliers
/// are passed through).
Segmentation segment_on_plane(const Frame& frame, const SegmentParams& params, const std::vector<uint8_t>& mask,
                              Segmentation base);

/// Finds the dominant plane with PCL's RANSAC on every `stride`-th pixel (those with finite
/// xyz inside the crop mask); when a parallel plane more than `max_height` above it holds
/// as large a share (the table over the floor round it), that one. Returns nothing when PCL
/// finds no plane or too few inliers.
std::optional<Plane> fit_plane(const Frame& frame, const std::vector<uint8_t>& mask,
                               const SegmentParams& params, size_t* inliers = nullptr);

/// The colour classes, in class-index order: chromatic hues first, then white, grey, black.
const std::vector<std::string>& colour_names();
/// The achromatic classes' indices in colour_names(); every class below kWhite is a hue.
inline constexpr int kWhite = 8, kGrey = 9, kBlack = 10;
/// Colour class of an HSV colour (hue in degrees, s and v in 0..1).
int colour_class(double hue, double sat, double val, const SegmentParams& params);
/// RGB (0..255) to HSV (hue in degrees, s and v in 0..1).
std::array<double, 3> rgb_to_hsv(double r, double g, double b);

}  // namespace onlooker::vision
