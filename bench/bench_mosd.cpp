// bench_mosd: table-top segmentation on the Object Segmentation Database (mOSD: Kinect
// frames of boxes, stacked boxes, occluded, cylindric, mixed objects and complex scenes,
// every object part labelled). Per category: labelled objects found as exactly one object,
// over-segmented, merged, missed, too small to score, and frames refused.
// Usage: bench_mosd DIR [--segment geometry|colour] [--share S] [--crease-angle DEG] [--convex-tolerance DEG] [--ppm DIR] [--max-objects N] [--verbose]
//   DIR holds learn/ and test/ (learnN.pcd, testN.pcd: PCD with a label field).
// Scoring (segment_score.hpp): each label >= 20 is one object part (mOSD's modified labels
// give disjoint parts of one object different labels, as a model-free segmenter must see
// them); its points are those above the table the segmenter sees (from --min-height and 3
// sigma(z)). "one": one segment holds >= 80% of its points and is >= 80% this part.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "onlooker/vision/scale.hpp"
#include "onlooker/vision/segment_score.hpp"

using namespace onlooker::vision;
namespace fs = std::filesystem;

namespace {

// mOSD's categories by frame number (its README).
std::string category(const std::string& set, int k) {
  if (set == "learn") return k <= 16 ? "boxes" : k <= 24 ? "stacked" : k <= 32 ? "occluded" : "cylindric";
  return k <= 15 ? "boxes" : k <= 23 ? "stacked" : k <= 30 ? "occluded" : k <= 42 ? "cylindric" : k <= 54 ? "mixed" : "complex";
}

struct Row {
  int frames = 0, refused = 0, objects = 0;
  int found[kFoundKinds] = {};
  double seconds = 0;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_mosd DIR [--segment geometry|colour] [--share S] [--crease-angle DEG] [--convex-tolerance DEG] [--ppm DIR] [--max-objects N] [--verbose]\n");
    return 2;
  }
  const std::string dir = argv[1];
  SegmentParams base;
  base.segment_by = SegmentBy::Geometry;
  base.remove_hand = false;  // no hands in mOSD (and a brown box is skin-coloured)
  ScoreRule rule;
  double crease_angle = 0;
  bool verbose = false;
  std::string ppm_dir;  // --ppm DIR: each frame's segments as DIR/<set><k>.ppm
  for (int i = 2; i < argc; i += 2) {
    if (std::string(argv[i]) == "--verbose") {
      verbose = true;
      --i;
      continue;
    }
    if (i + 1 >= argc) break;
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--ppm") ppm_dir = value;
    else if (flag == "--max-objects") base.max_objects = std::atoi(value.c_str());
    else if (flag == "--segment") base.segment_by = value == "colour" ? SegmentBy::Colour : SegmentBy::Geometry;
    else if (flag == "--share") rule.share = std::atof(value.c_str());
    else if (flag == "--crease-angle") crease_angle = std::atof(value.c_str());
    else if (flag == "--convex-tolerance") base.convex_tolerance = std::atof(value.c_str());
    else {
      std::fprintf(stderr, "bench_mosd: unknown flag %s\n", flag.c_str());
      return 2;
    }
  }
  if (crease_angle > 0) base.crease_angle = crease_angle;
  std::map<std::string, Row> rows;
  const std::vector<std::string> order = {"boxes", "stacked", "occluded", "cylindric", "mixed", "complex"};
  Frame frame;
  std::vector<uint32_t> labels;
  for (const std::string set : {"learn", "test"}) {
    const fs::path folder = fs::path(dir) / set;
    if (!fs::is_directory(folder)) continue;
    std::map<int, fs::path> files;
    for (const auto& e : fs::directory_iterator(folder)) {
      const std::string name = e.path().filename().string();
      if (e.path().extension() != ".pcd" || name.rfind(set, 0) != 0) continue;
      files[std::atoi(name.c_str() + set.size())] = e.path();
    }
    for (const auto& [k, path] : files) {
      Row& row = rows[category(set, k)];
      ++row.frames;
      if (std::string bad = read_labelled_frame(path.string(), frame, labels); !bad.empty()) {
        std::fprintf(stderr, "%s\n", bad.c_str());
        ++row.refused;
        continue;
      }
      const auto t0 = std::chrono::steady_clock::now();
      try {
        const CameraScale scale = measure_scale(frame, base, std::nullopt, 0);
        SegmentParams p = scaled(base, scale, 0);
        const Segmentation seg = segment_frame(frame, p);
        row.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        rule.min_points = p.min_points > 0 ? p.min_points : 40;
        const auto scores =
            score_segments(labels, segment_of_pixels(frame, seg), above_plane(frame, seg.plane, p), 20, rule);
        if (!ppm_dir.empty()) {
          // The segments as an image: each its own colour, the rest dark.
          const auto seg_of = segment_of_pixels(frame, seg);
          std::FILE* out = std::fopen((fs::path(ppm_dir) / (set + std::to_string(k) + ".ppm")).string().c_str(), "wb");
          if (out) {
            std::fprintf(out, "P6\n%u %u\n255\n", frame.width, frame.height);
            for (size_t i = 0; i < seg_of.size(); ++i) {
              const uint32_t h = seg_of[i] < 0 ? 0 : (static_cast<uint32_t>(seg_of[i]) + 1) * 2654435761u;
              const unsigned char rgb[3] = {static_cast<unsigned char>(seg_of[i] < 0 ? frame.rgb[3 * i] / 4 : 64 + (h >> 24) % 192),
                                            static_cast<unsigned char>(seg_of[i] < 0 ? frame.rgb[3 * i + 1] / 4 : 64 + (h >> 16) % 192),
                                            static_cast<unsigned char>(seg_of[i] < 0 ? frame.rgb[3 * i + 2] / 4 : 64 + (h >> 8) % 192)};
              std::fwrite(rgb, 1, 3, out);
            }
            std::fclose(out);
          }
        }
        if (verbose) {
          // What the segment of each object not found as one holds besides it.
          const auto seg_of = segment_of_pixels(frame, seg);
          const auto above = above_plane(frame, seg.plane, p);
          for (const auto& s : scores) {
            if (s.found == Found::One || s.found == Found::Small) continue;
            std::map<int, int> in;  // segment: points of s
            for (size_t i = 0; i < labels.size(); ++i)
              if (above[i] && labels[i] == s.label) ++in[seg_of[i]];
            int main = -1;
            for (const auto& [k, c] : in)
              if (k >= 0 && (main < 0 || c > in[main])) main = k;
            std::map<uint32_t, int> mix;  // labels in the main segment
            for (size_t i = 0; i < labels.size(); ++i)
              if (above[i] && main >= 0 && seg_of[i] == main) ++mix[labels[i]];
            std::printf("%s%d label %u %s: %d points, main segment %d", set.c_str(), k, s.label,
                        found_name(s.found), s.points, main >= 0 ? in[main] : 0);
            for (const auto& [l, c] : mix) std::printf(" [%u]=%d", l, c);
            std::printf("\n");
          }
        }
        for (const auto& s : scores) {
          ++row.found[static_cast<int>(s.found)];
          row.objects += s.found != Found::Small;
        }
      } catch (const UnusableFrame& e) {
        std::fprintf(stderr, "%s/%s\n", set.c_str(), e.what());
        ++row.refused;
      }
    }
  }
  std::printf("%-10s %6s %7s %7s %5s %5s %6s %6s %5s %7s %9s\n", "category", "frames", "refused", "objects", "one",
              "over", "merged", "missed", "small", "one %", "ms/frame");
  Row total;
  auto print = [](const char* name, const Row& r) {
    std::printf("%-10s %6d %7d %7d %5d %5d %6d %6d %5d %6.1f%% %9.1f\n", name, r.frames, r.refused, r.objects,
                r.found[0], r.found[1], r.found[2], r.found[3], r.found[4],
                r.objects ? 100.0 * r.found[0] / r.objects : 0.0,
                r.frames > r.refused ? 1000 * r.seconds / (r.frames - r.refused) : 0.0);
  };
  for (const auto& name : order) {
    const auto it = rows.find(name);
    if (it == rows.end()) continue;
    const Row& r = it->second;
    print(name.c_str(), r);
    total.frames += r.frames, total.refused += r.refused, total.objects += r.objects, total.seconds += r.seconds;
    for (int f = 0; f < kFoundKinds; ++f) total.found[f] += r.found[f];
  }
  print("total", total);
  return 0;
}
