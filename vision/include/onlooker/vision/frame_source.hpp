// The input seam (in the spirit of PCL's FileGrabber): a recording is a FrameSource that
// knows how many frames it has, their names, how to read frame i into an organized Frame,
// its camera intrinsics and, where the recording has them, camera poses. Two sources: a
// folder of organized .pcd files, and a TUM RGB-D folder (rgb/ and depth/ PNGs listed with
// time stamps in rgb.txt and depth.txt), back-projected through the camera's intrinsics.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "onlooker/vision/frame.hpp"
#include "onlooker/vision/png.hpp"

namespace onlooker::vision {

/// A pinhole camera: pixel (u, v) of depth z sees ((u - cx) z / fx, (v - cy) z / fy, z).
struct Intrinsics {
  uint32_t width = 0, height = 0;  // the image size the numbers are for
  double fx = 0, fy = 0, cx = 0, cy = 0;
  double depth_scale = 5000;  // depth image value per metre (TUM: 5000)
  std::string origin;         // where they came from, for messages ("camera.json", "fr1")
};

/// A camera pose: world_from_camera as a translation and a unit quaternion (x, y, z, w), as
/// TUM's groundtruth.txt writes it.
struct Pose {
  std::array<double, 3> t{};
  std::array<double, 4> q{0, 0, 0, 1};
};

/// A recording: frames 0 .. size()-1 in time order. read() is const and may be called from
/// several threads at once.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  /// "pcd" or "tum".
  virtual std::string format() const = 0;
  virtual size_t size() const = 0;
  /// The frame's name in every message about it (frame_000012.pcd, rgb/1305031102.175304.png).
  virtual std::string name(size_t i) const = 0;
  /// Reads frame i into `frame`, reusing its buffers. Returns "" or the reason it cannot be
  /// used, starting with the name of the file at fault; `frame` is then no valid frame.
  virtual std::string read_into(size_t i, Frame& frame) const = 0;
  /// The camera, when the source knows it (a PCD file holds points, not pixels: none).
  virtual std::optional<Intrinsics> intrinsics() const = 0;
  /// The camera pose of frame i, when the recording has one.
  virtual std::optional<Pose> pose(size_t i) const = 0;
  /// Things noticed while opening that are not errors (ignored entries), one line each.
  const std::vector<std::string>& notes() const { return notes_; }
  /// The recording's folder, as it was given.
  const std::string& folder() const { return folder_; }

  /// read_into a new frame.
  FrameRead read(size_t i) const;

 protected:
  explicit FrameSource(std::string folder) : folder_(std::move(folder)) {}
  std::vector<std::string> notes_;

 private:
  std::string folder_;
};

/// How to open a recording (each a flag of `vision extract` and `vision inspect`).
struct SourceOptions {
  std::string format = "auto";  // auto | pcd | tum
  /// TUM: a camera file (see read_camera_file) or a preset name (camera_preset); empty:
  /// DIR/camera.json when it exists, else the preset "ros".
  std::string camera;
  double max_time_difference = 0.02;  // TUM: rgb and depth stamps this far apart do not pair
};

/// Opens `dir` as the format `options` name; "auto" is tum when rgb.txt and depth.txt are
/// there, pcd when *.pcd files are, and an error when both or neither. Throws
/// std::runtime_error naming the folder or file (and line) on bad input.
std::unique_ptr<FrameSource> open_source(const std::string& dir, const SourceOptions& options = {});

/// One frame: `path` a .pcd file (format auto or pcd), or frame `index` of the recording
/// folder `path`. Throws std::runtime_error when the folder cannot be opened or has no
/// frame `index`; a frame that cannot be read is returned as an error. `camera`, when given,
/// receives the source's intrinsics (none for a .pcd file).
FrameRead read_one_frame(const std::string& path, const SourceOptions& options, size_t index = 0,
                         std::optional<Intrinsics>* camera = nullptr);

/// A folder of organized .pcd frames in name order (list_frames).
std::unique_ptr<FrameSource> open_pcd_folder(const std::string& dir);

/// A TUM RGB-D folder: rgb.txt and depth.txt associated (associate_stamps), depth PNGs of
/// 16 bits (value / depth_scale = metres, 0 = no reading), colour PNGs of 8 bits and the
/// same size. groundtruth.txt, when present, gives poses (the nearest stamp within
/// max_time_difference).
std::unique_ptr<FrameSource> open_tum_folder(const std::string& dir,
                                             const SourceOptions& options = {});

/// One line of a TUM list (rgb.txt, depth.txt): a time stamp and a file (relative to the
/// folder), or the stamp and the numbers that follow it (groundtruth.txt).
struct StampedLine {
  double stamp = 0;
  std::string file;
  std::vector<double> values;
  int line = 0;  // 1-based, for messages
};

/// Reads a TUM list: '#' lines and blank lines are comments; every other line is
/// "stamp file" (`numbers` = 0) or "stamp v1 .. vN" (`numbers` = N). Throws
/// std::runtime_error "PATH:LINE: ..." on a malformed line or a repeated stamp, and "PATH:
/// ..." when it cannot be read or lists nothing. The result is in stamp order.
std::vector<StampedLine> read_stamped_list(const std::string& path, int numbers = 0);

/// Pairs stamps of `a` and `b` (each sorted) as TUM's associate tool does: of all pairs
/// less than `max_difference` apart, the closest first, each stamp used once. Returns index
/// pairs (into a, into b) in the order of `a`.
std::vector<std::pair<size_t, size_t>> associate_stamps(const std::vector<double>& a,
                                                        const std::vector<double>& b,
                                                        double max_difference);

/// The built-in cameras of TUM's datasets, at 640x480: "ros" (525, 525, 319.5, 239.5: the
/// one TUM advises for its registered depth images), "fr1", "fr2", "fr3" (the colour
/// cameras' calibrations of the Freiburg datasets). Throws std::runtime_error on any other
/// name.
Intrinsics camera_preset(const std::string& name);

/// Reads a camera file: JSON {"width", "height", "fx", "fy", "cx", "cy"} and optionally
/// "depth_scale" (default 5000), as `games render --format tum` writes camera.json. Throws
/// std::runtime_error naming the file.
Intrinsics read_camera_file(const std::string& path);

/// Back-projects a 16-bit depth image and an 8-bit RGB or RGBA image of the same size into
/// an organized frame (depth 0: NaN point, black). Returns "" or what does not match
/// (without a file name).
std::string back_project(const PngImage& depth, const PngImage& colour, const Intrinsics& camera,
                         Frame& frame);

}  // namespace onlooker::vision
