// Region-level convexity for geometric segmentation (geometry.cpp), in the spirit of Stein et
// al.'s locally convex connected patches (CVPR 2014): small smooth patches, a graph of the
// patches that touch, each edge convex or concave from the two patches' normals and
// centroids, and objects as the patches joined across convex edges only.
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

/// Two patches that touch: `border` grid neighbours across their boundary, `smooth` of them
/// both off the creases (patches that meet where no crease runs, not in a crease band).
struct PatchEdge {
  int a = 0, b = 0;
  int border = 0;
  int smooth = 0;
};

struct ConvexityParams {
  double concave_tolerance = 20;   // degrees: a concave bend below this joins (sensor and
                                   // fitting noise on a smooth surface; --convex-tolerance)
  double smooth_tolerance = 180;   // degrees: ...this where the patches meet off the creases
                                   // (any bend: the point-level crease test found no crease
                                   // there; 40, --crease-angle, splits a cup's inside off)
  double error_sigmas = 3;         // ...and below this many standard errors of the two normals
  double sanity_angle = 45;        // degrees: a convex edge whose centroids lie within this
                                   // of the line where the two planes meet is no crossing
                                   // (patches side by side along an edge, not across it)
  double sanity_min_bend = 20;     // degrees: the check applies to bends of at least this
                                   // (below, the planes' line of intersection is ill-defined)
};

enum class EdgeKind { Convex, Concave, Singular };

/// The edge between two planar patches: Convex (or a concave bend within the tolerance),
/// Concave, or Singular (convex, but the patches sit beside each other along the bend).
EdgeKind classify_edge(const Patch& a, const Patch& b, const ConvexityParams& p);

/// For every patch, the planar patch it shares the longest border with (itself when planar;
/// through other patches without a plane when it touches none; itself when it reaches none).
std::vector<int> planar_neighbour(const std::vector<Patch>& patches, const std::vector<PatchEdge>& edges);

/// The segment of every patch: planar patches joined across convex edges and patches that
/// meet mostly off the creases (a smooth surface, even a concave one: a cup's inside), the other patches
/// given to the segment they border most. Segments are numbered by their smallest patch.
std::vector<int> convex_segments(const std::vector<Patch>& patches, const std::vector<PatchEdge>& edges,
                                 const ConvexityParams& p);

}  // namespace onlooker::vision::segment_stages
