// Region-level convexity for geometric segmentation (geometry.cpp), in the spirit of Stein et
// al.'s locally convex connected patches (CVPR 2014): small smooth patches, a graph of the
// patches that touch, each edge convex or concave from the two patches' normals and
// centroids, and objects as the patches joined across convex edges only; then the inside of a
// cup or bowl (concave, so apart from its outside) joined to the rim it is seen through.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace onlooker::vision::segment_stages {

/// One patch: its points' centroid and fitted plane.
struct Patch {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // towards the camera
  int points = 0;
  double normal_error = 0;  // radians: standard error of the normal's direction
  bool planar = false;      // enough points spread in two directions for a normal
};

/// Two patches that touch: `border` grid neighbours joined across their boundary.
struct PatchEdge {
  int a = 0, b = 0;
  int border = 0;
};

struct ConvexityParams {
  double concave_tolerance = 20;   // degrees: a concave bend below this joins (sensor and
                                   // fitting noise on a flat face; --convex-tolerance)
  double error_sigmas = 3;         // ...and below this many standard errors of the two normals
  double sanity_angle = 45;        // degrees: a convex edge whose centroids lie within this
                                   // of the line where the two planes meet is no crossing
                                   // (patches side by side along an edge, not across it)
  double sanity_min_bend = 20;     // degrees: the check applies to bends of at least this
                                   // (below, the planes' line of intersection is ill-defined)
  int min_occlusion = 3;           // grid neighbours where one segment hides the other that
                                   // make it seen through the other's opening (as few as
                                   // make two groups touch, HandParams::min_border)
  double top_percentile = 0.98;    // a segment's top: this percentile of its heights (as
                                   // measurement's box, MeasureParams::box_hi)
};

enum class EdgeKind { Convex, Concave, Singular };

/// The edge between two planar patches: Convex (or a concave bend within the tolerance),
/// Concave, or Singular (convex, but the patches sit beside each other along the bend).
EdgeKind classify_edge(const Patch& a, const Patch& b, const ConvexityParams& p);

/// For every patch, the planar patch it shares the longest border with (itself when planar;
/// through other patches without a plane when it touches none; itself when it reaches none).
std::vector<int> planar_neighbour(const std::vector<Patch>& patches, const std::vector<PatchEdge>& edges);

/// The segment of every patch: planar patches joined across convex edges (the surface bends
/// away from the viewer between them, or concavely within the noise), the other patches
/// given to the segment they border most. Segments are numbered by their smallest patch.
std::vector<int> convex_segments(const std::vector<Patch>& patches, const std::vector<PatchEdge>& edges,
                                 const ConvexityParams& p);

/// Two segments whose pixels neighbour on the grid: `border` neighbours joined across (within
/// the depth-gap tolerance), `smooth` of them both off the creases, and `a_hidden` (`b_hidden`)
/// neighbours too far apart in depth to be joined where a's (b's) pixel is the farther one:
/// the other segment hides it there.
struct SegmentContact {
  int a = 0, b = 0;
  int border = 0, smooth = 0;
  int a_hidden = 0, b_hidden = 0;
};

/// One segment as seen from the table: the height of its top (a high percentile) and how
/// far the tops of two segments ending at one rim may differ (metres: the largest gap between
/// grid neighbours of one surface at the segment's depth, Tolerance).
struct SegmentTop {
  double top = 0;
  double noise = 0;
};

/// The inside of a cup or bowl is concave, so the convex rule keeps it apart from the
/// outside; it is seen through the rim's opening. Segment s joins segment o when: they touch,
/// or are linked by contacts mostly off the creases (round a rim; two objects in contact
/// meet in a crease); o hides s in at least `min_occlusion` places (the front rim before the inside)
/// and s hides o nowhere (seen through o, not standing before it); and s reaches up to o's
/// top, within the noise (an inside meets its rim; a box that another stands on or stands
/// before ends lower). Then a segment meeting a joined inside mostly off the creases, hiding
/// none of what it joined and not above its top, joins it too (the inside's other strips,
/// its floor). Repeated until nothing joins. Returns each segment's new segment (the
/// smallest of those joined).
std::vector<int> join_insides(const std::vector<SegmentTop>& tops, const std::vector<SegmentContact>& contacts,
                              const ConvexityParams& p);

}  // namespace onlooker::vision::segment_stages
