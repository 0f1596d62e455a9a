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

namespace {

// RANSAC on the cloud's points; the plane oriented with the camera (origin) on its positive
// side, or nothing when fewer than `least` points are inliers.
std::optional<Plane> ransac(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, const SegmentParams& params,
                            double least, size_t* inliers) {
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
  if (found.indices.size() < least) return std::nullopt;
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

}  // namespace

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
  const double least = params.min_plane_fraction * cloud->size();
  std::optional<Plane> plane = ransac(cloud, params, least, inliers);
  // The floor under the table: a camera far from a table sees more floor round it than table.
  // Nothing higher than --max-height above the plane is an object, so a plane parallel to
  // it and higher than that, holding as large a share of the points, is what the game stands
  // on: the table (a camera looks at the game, not past it).
  for (int round = 0; plane && round < 4; ++round) {
    auto higher = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (const auto& q : *cloud)
      if (plane->height(q.x, q.y, q.z) > params.max_height) higher->push_back(q);
    size_t found = 0;
    const std::optional<Plane> table = ransac(higher, params, least, &found);
    if (!table) break;
    const Vec3 n = plane->normal, m = table->normal;
    if (n.x * m.x + n.y * m.y + n.z * m.z < std::cos(10 * M_PI / 180)) break;  // a wall, not a table
    plane = table;
    if (inliers) *inliers = found;
  }
  return plane;
}

}  // namespace onlooker::vision
