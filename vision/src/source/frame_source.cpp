// Choosing a recording's source: --format pcd or tum, or auto (by what the folder holds).
#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "onlooker/vision/frame_source.hpp"

namespace onlooker::vision {
namespace fs = std::filesystem;

FrameRead FrameSource::read(size_t i) const {
  FrameRead out;
  Frame f;
  out.error = read_into(i, f);
  if (out.error.empty()) out.frame = std::move(f);
  return out;
}

namespace {

bool has_pcd_entry(const std::string& dir) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (ext == ".pcd") return true;
  }
  return false;
}

}  // namespace

std::unique_ptr<FrameSource> open_source(const std::string& dir, const SourceOptions& o) {
  if (o.format == "pcd") return open_pcd_folder(dir);
  if (o.format == "tum") return open_tum_folder(dir, o);
  if (o.format != "auto")
    throw std::runtime_error("unknown --format '" + o.format + "' (auto, pcd or tum)");
  std::error_code ec;
  if (!fs::exists(dir, ec)) throw std::runtime_error(dir + ": no such folder");
  if (!fs::is_directory(dir, ec)) throw std::runtime_error(dir + ": not a folder");
  const bool rgb = fs::exists(fs::path(dir) / "rgb.txt", ec),
             depth = fs::exists(fs::path(dir) / "depth.txt", ec);
  const bool pcd = has_pcd_entry(dir);
  if (pcd && (rgb || depth))
    throw std::runtime_error(dir + ": holds both .pcd frames and " +
                             (rgb ? "rgb.txt" : "depth.txt") +
                             " of a TUM RGB-D folder; say which with --format pcd or --format tum");
  if (pcd) return open_pcd_folder(dir);
  if (rgb && depth) return open_tum_folder(dir, o);
  if (rgb || depth)
    throw std::runtime_error(dir + ": has " +
                             (rgb ? "rgb.txt but no depth.txt" : "depth.txt but no rgb.txt") +
                             " (a TUM RGB-D folder needs both) and no .pcd frames");
  throw std::runtime_error(
      dir +
      ": no .pcd frames in this folder, and no rgb.txt and depth.txt of a TUM RGB-D "
      "folder (--format auto)");
}

FrameRead read_one_frame(const std::string& path, const SourceOptions& o, size_t index,
                         std::optional<Intrinsics>* camera) {
  if (camera) camera->reset();
  std::error_code ec;
  if (!fs::is_directory(path, ec)) {
    if (o.format == "tum")
      throw std::runtime_error(
          path + ": not a folder (a TUM RGB-D recording is a folder; pick a frame with --frame)");
    return read_frame(path);
  }
  const auto source = open_source(path, o);
  if (index >= source->size())
    throw std::runtime_error(path + ": no frame " + std::to_string(index) + " (the recording has " +
                             std::to_string(source->size()) + ", numbered from 0)");
  if (camera) *camera = source->intrinsics();
  return source->read(index);
}

}  // namespace onlooker::vision
