// The world scale of a recording: what one pixel and the sensor's depth noise amount to at
// the table, measured once on the recording's first usable frame, and the thresholds in
// points, millimetres and frames that follow from it. A threshold the user gave stays as
// given; the derived ones are never below the fixed defaults, which were set for a
// Kinect-like camera (640x480, 525 px focal length) a metre from the table.
#pragma once

#include <string>

#include "onlooker/vision/frame.hpp"
#include "onlooker/vision/frame_source.hpp"
#include "onlooker/vision/segment.hpp"

namespace onlooker::vision {

/// The depth noise of a Kinect-like structured-light sensor: sigma(z) = k z^2 with k =
/// 1.425e-3 per metre (Khoshelham and Elberink, "Accuracy and resolution of Kinect depth
/// data for indoor mapping applications", Sensors 12(2), 2012: the random error of a
/// Kinect's depth, fitted over 0.5-5 m).
inline constexpr double kKinectDepthNoise = 1.425e-3;

/// The fewest points from which a piece's footprint, height and colour are measured; a
/// piece seen in fewer is too small for the camera, and `vision extract` refuses the
/// recording rather than guess (issue 13: "a piece under 20 points").
inline constexpr int kMinPiecePoints = 20;

/// What the camera resolves at the table.
struct CameraScale {
  double focal = 0;           // pixels (mean of fx and fy); 0 = unknown
  std::string focal_origin;   // "the recording's camera (camera.json)", "fitted to the points"
  double table_depth = 0;     // median camera z of the table's points, metres
  double incidence = 1;       // |cos| of the angle between the view ray to the table and its normal
  double noise_k = 0;         // height noise sigma(z) = noise_k z^2 (metres, z in metres)
  std::string noise_origin;   // "estimated from the table's plane-fit residuals" or "--depth-noise"
  double sensor_k = 0;        // the sensor's depth noise sigma(z) = sensor_k z^2 along the view
                              // ray, measured without a plane (depth_noise_k); 0 = unknown
  double ray_k = 0;           // the same from the table plane's residuals (measure_scale)
  double plane_distance = 0;  // > 0: the plane's residuals exceeded the sensor's noise and it
                              // was refitted with this inlier distance, metres (scaled keeps it)
  /// The width of one pixel at depth z, metres (0 when the focal length is unknown).
  double pixel(double z) const { return focal > 0 ? z / focal : 0; }
  /// The same on the table (stretched along the view's slope).
  double table_pixel() const { return pixel(table_depth) / (incidence > 0.05 ? incidence : 0.05); }
  /// The height noise at depth z, metres.
  double sigma(double z) const { return noise_k * z * z; }
  /// Points a square of side `side` metres facing the camera shows at the table's distance.
  double points_of(double side) const {
    const double p = pixel(table_depth);
    return p > 0 ? (side / p) * (side / p) : 0;
  }
  /// One line saying what was measured, for --verbose and states.json-free diagnosis.
  std::string text() const;
};

/// Fits a pinhole camera to an organized frame's points: pixel (u, v) of point (x, y, z) is
/// u = fx x / z + cx, v = fy y / z + cy, so least squares over the valid points gives fx,
/// cx, fy, cy (exact for a rendered frame; within lens distortion for a real one). Nothing
/// when fewer than 100 points are valid or the fit is degenerate.
std::optional<Intrinsics> fit_intrinsics(const Frame& frame);

/// The sensor's depth noise k of sigma(z) = k z^2, measured without fitting a plane: on any
/// plane 1/z is affine in the pixel coordinates, so the second difference of 1/z along a
/// row, 1/z(c-s) - 2/z(c) + 1/z(c+s), is noise alone, and under sigma(z) = k z^2 the noise
/// of 1/z is k at every depth: the difference's sigma is sqrt(6) k when its three pixels err
/// independently. Robust (1.4826 x the median of its absolute value: edges and curved
/// surfaces are the minority of a table-top frame) and taken at the stride, 1 to 8 pixels,
/// where it is largest (a sensor correlates its noise over neighbouring pixels, which hides
/// it from short strides). 0 when fewer than 100 differences are valid.
double depth_noise_k(const Frame& frame);

/// Measures the scale on one frame: the focal length from `camera` (else fitted to the
/// points), the table plane (params' RANSAC), its median depth and incidence, and, when
/// `depth_noise` is 0, k of sigma(z) = k z^2 from the table's plane-fit residuals (robust:
/// 1.4826 x the median of |height| / z^2 over the points near the plane, the window widened
/// to 4 sigma until it holds). `depth_noise` > 0 is taken as k. Throws UnusableFrame when
/// the frame has no plane.
CameraScale measure_scale(const Frame& frame, const SegmentParams& params, const std::optional<Intrinsics>& camera,
                          double depth_noise);

/// The segmentation thresholds at this scale: every one the user left at 0 (min_points)
/// or not raised above its default follows the camera. See the .cpp for each rule.
SegmentParams scaled(const SegmentParams& params, const CameraScale& scale, double min_piece_width);

}  // namespace onlooker::vision
