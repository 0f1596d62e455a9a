// `vision inspect`: one frame segmented and described as text, at the scale extract would use.
#include <cmath>
#include <cstdio>

#include "pipeline/sequence.hpp"

namespace onlooker::vision {

std::string inspect_frame(const std::string& path, const ExtractOptions& opt, size_t index) {
  const SegmentParams& segment = opt.segment;
  const SceneParams& scene = opt.scene;
  const double voxel = opt.track.voxel;
  std::optional<Intrinsics> source_camera;
  const FrameRead fr = read_one_frame(path, opt.source, index, &source_camera);
  if (!fr.frame) throw std::runtime_error(fr.error);
  // The thresholds extract would use, at this frame's scale: the same camera (--focal, the
  // source's, else fitted to the points), depth noise and world-scale choice as extract.
  std::string scale_line;
  SegmentParams params = segment;
  if (opt.scale.world_scale) {
    CameraScale scale;
    try {
      scale = measure_scale(*fr.frame, segment, pipeline::scale_camera(source_camera, opt.scale),
                            opt.scale.depth_noise);
      if (scale.focal > 0) scale_line = scale.text() + "\n";
    } catch (const UnusableFrame&) {
      // segment_frame below says why
    }
    params = scaled(segment, scale, scene.min_piece_width);
  } else {
    params.fixture_max_width = 0;
  }
  const Segmentation seg = segment_frame(*fr.frame, params);
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%s: %ux%u, %zu valid points\n", fr.frame->name.c_str(),
                fr.frame->width, fr.frame->height, seg.valid_points);
  out += line;
  out += scale_line;
  std::snprintf(line, sizeof line, "plane: n = (%.4f, %.4f, %.4f), d = %.4f m, %zu sampled inliers\n",
                seg.plane.normal.x, seg.plane.normal.y, seg.plane.normal.z, seg.plane.d, seg.plane_inliers);
  out += line;
  std::snprintf(line, sizeof line, "hand/arm clusters removed: %d\n", seg.hand_clusters);
  out += line;
  std::snprintf(line, sizeof line, "%-4s %-8s %-8s %7s %8s %8s %8s %7s %7s %7s  %s\n", "id", "kind", "colour",
                "points", "x", "y", "z", "bottom", "top", "extent", "rgb");
  out += line;
  std::vector<std::string> names;
  std::vector<std::vector<uint64_t>> keys;
  for (size_t i = 0; i < seg.objects.size(); ++i) {
    const Object& o = seg.objects[i];
    const bool piece = o.kind == Object::Kind::Piece;
    names.push_back(piece ? "o" + std::to_string(i + 1) : std::string());
    keys.push_back(voxel_keys(o.xyz, voxel));
    std::snprintf(line, sizeof line, "%-4s %-8s %-8s %7d %8.3f %8.3f %8.3f %7.3f %7.3f %7.3f  %d,%d,%d\n",
                  ("o" + std::to_string(i + 1)).c_str(), piece ? "object" : "surface", o.colour.c_str(),
                  o.points, o.centroid.x, o.centroid.y, o.centroid.z, o.bottom, o.top, o.extent,
                  int(std::lround(o.mean_rgb[0])), int(std::lround(o.mean_rgb[1])),
                  int(std::lround(o.mean_rgb[2])));
    out += line;
  }
  const SceneGraph g = scene_graph(seg.objects, names, keys, scene);
  out += "graph:";
  if (g.edges.empty()) out += " (no edges)";
  out += "\n";
  for (const auto& e : g.edges) out += "  " + e.a + (e.on ? " on " : " touches ") + e.b + "\n";
  return out;
}

}  // namespace onlooker::vision
