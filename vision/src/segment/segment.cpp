// Per-frame segmentation on the organized grid, as its stages in order (stages.hpp): crop,
// plane, work area, colour classes, components, fragment merging, surfaces, hand, textured
// objects, measurement. Also the in-plane frame and the union of two objects.
#include <algorithm>
#include <cmath>

#include "segment/stages.hpp"

namespace onlooker::vision {

void plane_axes(const Plane& plane, Vec3& u, Vec3& v) {
  const Vec3 n = plane.normal;
  u = {1 - n.x * n.x, -n.x * n.y, -n.x * n.z};
  double ul = std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
  if (ul < 1e-6) u = {-n.y * n.x, 1 - n.y * n.y, -n.y * n.z}, ul = std::sqrt(u.x * u.x + u.y * u.y + u.z * u.z);
  u = {u.x / ul, u.y / ul, u.z / ul};
  v = {n.y * u.z - n.z * u.y, n.z * u.x - n.x * u.z, n.x * u.y - n.y * u.x};
}

void merge_objects(Object& a, const Object& b, const Plane& plane) {
  const double wa = a.points, wb = b.points, w = std::max(1.0, wa + wb);
  auto mix = [&](double x, double y) { return (wa * x + wb * y) / w; };
  a.centroid = {mix(a.centroid.x, b.centroid.x), mix(a.centroid.y, b.centroid.y), mix(a.centroid.z, b.centroid.z)};
  a.bbox_min = {std::min(a.bbox_min.x, b.bbox_min.x), std::min(a.bbox_min.y, b.bbox_min.y),
                std::min(a.bbox_min.z, b.bbox_min.z)};
  a.bbox_max = {std::max(a.bbox_max.x, b.bbox_max.x), std::max(a.bbox_max.y, b.bbox_max.y),
                std::max(a.bbox_max.z, b.bbox_max.z)};
  for (int c = 0; c < 3; ++c) a.mean_rgb[c] = mix(a.mean_rgb[c], b.mean_rgb[c]);
  a.mean_hsv = rgb_to_hsv(a.mean_rgb[0], a.mean_rgb[1], a.mean_rgb[2]);
  a.bottom = std::min(a.bottom, b.bottom);
  a.top = std::max(a.top, b.top);
  a.middle = mix(a.middle, b.middle);  // the medians' mean: the points are not kept everywhere
  a.plane_box = {std::min(a.plane_box[0], b.plane_box[0]), std::max(a.plane_box[1], b.plane_box[1]),
                 std::min(a.plane_box[2], b.plane_box[2]), std::max(a.plane_box[3], b.plane_box[3])};
  a.plane_u = 0.5 * (a.plane_box[0] + a.plane_box[1]);
  a.plane_v = 0.5 * (a.plane_box[2] + a.plane_box[3]);
  a.extent = std::max(a.plane_box[1] - a.plane_box[0], a.plane_box[3] - a.plane_box[2]);
  Vec3 u, v;
  plane_axes(plane, u, v);
  const Vec3 n = plane.normal;
  a.foot = {a.plane_u * u.x + a.plane_v * v.x - plane.d * n.x, a.plane_u * u.y + a.plane_v * v.y - plane.d * n.y,
            a.plane_u * u.z + a.plane_v * v.z - plane.d * n.z};
  a.points += b.points;
  a.pixel_box = {std::min(a.pixel_box[0], b.pixel_box[0]), std::min(a.pixel_box[1], b.pixel_box[1]),
                 std::max(a.pixel_box[2], b.pixel_box[2]), std::max(a.pixel_box[3], b.pixel_box[3])};
  if (!a.xyz.empty() && !b.xyz.empty()) a.xyz.insert(a.xyz.end(), b.xyz.begin(), b.xyz.end());
  if (b.hand_gap >= 0 && (a.hand_gap < 0 || b.hand_gap < a.hand_gap)) a.hand_gap = b.hand_gap;
}

Segmentation segment_frame(const Frame& frame, const SegmentParams& params, const Plane* prior) {
  std::vector<uint8_t> mask;
  Segmentation base;
  base.valid_points = pass_through(frame, params, mask);
  base.plane = table_plane(frame, mask, params, prior, &base.plane_inliers);
  return segment_on_plane(frame, params, mask, std::move(base));
}

Segmentation segment_on_plane(const Frame& frame, const SegmentParams& params, const std::vector<uint8_t>& mask,
                              Segmentation base) {
  using namespace segment_stages;
  Segmentation out = std::move(base);
  FrameWork w(frame, params, mask, out.plane);
  find_work_area(w, work_area_params(params));
  out.footprint = w.footprint;
  classify_above(w, above_params(params));
  if (params.segment_by == SegmentBy::Geometry) {
    segment_geometry(w, geometry_params(params, frame));
    group_borders(w);
    find_hand(w, hand_params(params));
    measure_objects(w, measure_params(params), out);
    return out;
  }
  find_components(w);
  const FragmentParams fragments = fragment_params(params);
  merge_fragments(w, fragments);
  if (layer_surfaces(w, surface_params(params))) {
    find_components(w);
    merge_fragments(w, fragments);
  }
  group_borders(w);
  find_hand(w, hand_params(params));
  merge_textured(w, texture_params(params));
  measure_objects(w, measure_params(params), out);
  return out;
}

}  // namespace onlooker::vision
