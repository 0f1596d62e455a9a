// The table plane by PCL's RANSAC (SACSegmentation, SACMODEL_PLANE) on a sub-sampled grid;
// the only source that includes PCL's segmentation headers.
#include <cmath>

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "onlooker/vision/segment.hpp"

namespace onlooker::vision {

std::optional<Plane> fit_plane(const Frame& frame, const std::vector<uint8_t>& mask,
                               const SegmentParams& params, size_t* inliers) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  const int stride = std::max(1, params.plane_stride);
  for (uint32_t r = 0; r < frame.height; r += stride)
    for (uint32_t c = 0; c < frame.width; c += stride) {
      const size_t i = static_cast<size_t>(r) * frame.width + c;
      if (!mask[i]) continue;
      cloud->push_back(pcl::PointXYZ(frame.xyz[3 * i], frame.xyz[3 * i + 1], frame.xyz[3 * i + 2]));
    }
  if (inliers) *inliers = 0;
  if (cloud->size() < 10) return std::nullopt;
  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(params.plane_distance);
  seg.setMaxIterations(params.plane_iterations);
  seg.setInputCloud(cloud);
  pcl::ModelCoefficients coefficients;
  pcl::PointIndices found;
  seg.segment(found, coefficients);
  // PCL reports failure as empty coefficients or no inliers.
  if (coefficients.values.size() != 4 || found.indices.empty()) return std::nullopt;
  if (found.indices.size() < params.min_plane_fraction * cloud->size()) return std::nullopt;
  double a = coefficients.values[0], b = coefficients.values[1], c = coefficients.values[2],
         d = coefficients.values[3];
  const double len = std::sqrt(a * a + b * b + c * c);
  if (!(len > 0)) return std::nullopt;
  a /= len, b /= len, c /= len, d /= len;
  if (d < 0) a = -a, b = -b, c = -c, d = -d;  // the camera (origin) is on the positive side
  if (inliers) *inliers = found.indices.size();
  Plane p;
  p.normal = {a, b, c};
  p.d = d;
  return p;
}

}  // namespace onlooker::vision
