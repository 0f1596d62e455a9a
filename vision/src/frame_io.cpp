// Reading and writing organized PCD frames with PCL's reader and writer; the only place
// that sees pcl::PCLPointCloud2. `vision` reads with its own reader (pcd_reader.cpp);
// PCL's stays as read_frame_pcl, the reference the tests compare ours with. Field layout is
// decoded here so that XYZRGB and XYZRGBA files (packed float `rgb` or uint32 `rgba`) load
// alike.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <pcl/PCLPointCloud2.h>
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "onlooker/vision/frame.hpp"
#include "pcd_internal.hpp"

namespace onlooker::vision {
namespace fs = std::filesystem;

namespace {

const pcl::PCLPointField* find_field(const pcl::PCLPointCloud2& c, const char* name) {
  for (const auto& f : c.fields)
    if (f.name == name) return &f;
  return nullptr;
}

void quiet_pcl() {
  // PCL prints its own errors to the console; ours name the frame instead.
  static bool done = [] {
    pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
    return true;
  }();
  (void)done;
}

// PCL's reader trusts the header and can crash on a truncated binary file, so the sizes
// are checked here first. Returns an error message, empty when the file looks whole.
std::string check_pcd_sizes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open";
  std::string line, data;
  size_t point_size = 0, points = 0, width = 0, height = 1;
  bool have_points = false;
  std::vector<size_t> sizes, counts;
  for (int lines = 0; std::getline(in, line) && lines < 64; ++lines) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key == "SIZE") for (size_t v; ls >> v;) sizes.push_back(v);
    else if (key == "COUNT") for (size_t v; ls >> v;) counts.push_back(v);
    else if (key == "WIDTH") ls >> width;
    else if (key == "HEIGHT") ls >> height;
    else if (key == "POINTS") ls >> points, have_points = true;
    else if (key == "DATA") {
      ls >> data;
      break;
    }
  }
  if (data.empty()) return "not a PCD file (no DATA line in the header)";
  if (data == "ascii") return {};
  if (!have_points) points = width * height;
  for (size_t i = 0; i < sizes.size(); ++i) point_size += sizes[i] * (i < counts.size() ? counts[i] : 1);
  const auto header_end = static_cast<size_t>(in.tellg());
  in.seekg(0, std::ios::end);
  const auto file_size = static_cast<size_t>(in.tellg());
  if (data == "binary") {
    if (file_size < header_end + points * point_size)
      return "truncated: binary data holds " + std::to_string(file_size - header_end) + " bytes, the header says " +
             std::to_string(points * point_size);
    return {};
  }
  if (data == "binary_compressed") {
    uint32_t sz[2] = {0, 0};
    in.seekg(static_cast<std::streamoff>(header_end));
    if (!in.read(reinterpret_cast<char*>(sz), 8)) return "truncated: no compressed data";
    if (header_end + 8 + sz[0] > file_size)
      return "truncated: compressed data needs " + std::to_string(sz[0]) + " bytes, the file holds " +
             std::to_string(file_size - header_end - 8);
    if (sz[1] != points * point_size) return "corrupt: compressed data does not match the header";
    return {};
  }
  return "unknown DATA kind '" + data + "'";
}

}  // namespace

FrameRead read_frame_pcl(const std::string& path) {
  quiet_pcl();
  FrameRead out;
  const std::string name = fs::path(path).filename().string();
  if (std::string bad = detail::frame_file_problem(path); !bad.empty()) {
    out.error = name + ": " + bad;
    return out;
  }
  if (std::string bad = check_pcd_sizes(path); !bad.empty()) {
    out.error = name + ": " + bad;
    return out;
  }
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  int rc = -1;
  try {
    rc = reader.read(path, blob);
  } catch (const std::exception& e) {
    out.error = name + ": cannot read PCD (" + e.what() + ")";
    return out;
  }
  if (rc < 0) {
    out.error = name + ": cannot read PCD (bad header, or data truncated or corrupt)";
    return out;
  }
  const auto* fx = find_field(blob, "x");
  const auto* fy = find_field(blob, "y");
  const auto* fz = find_field(blob, "z");
  const auto* fc = find_field(blob, "rgb");
  if (!fc) fc = find_field(blob, "rgba");
  if (!fx || !fy || !fz) {
    out.error = name + ": PCD has no x, y, z fields";
    return out;
  }
  for (const auto* f : {fx, fy, fz})
    if (f->datatype != pcl::PCLPointField::FLOAT32) {
      out.error = name + ": x, y, z must be 32-bit floats";
      return out;
    }
  if (!fc) {
    out.error = name + ": PCD has no rgb or rgba field (an XYZRGB cloud is needed)";
    return out;
  }
  if (blob.height <= 1) {
    out.error = name + ": cloud is unorganized (height " + std::to_string(blob.height) +
                "); an organized cloud (width x height image) is needed";
    return out;
  }
  const size_t n = static_cast<size_t>(blob.width) * blob.height;
  if (blob.data.size() < n * blob.point_step || blob.point_step < fc->offset + 4 ||
      blob.point_step < fz->offset + 4) {
    out.error = name + ": data shorter than the header says (truncated)";
    return out;
  }
  Frame f;
  f.name = name;
  f.width = blob.width;
  f.height = blob.height;
  f.xyz.resize(3 * n);
  f.rgb.resize(3 * n);
  const uint8_t* base = blob.data.data();
  const bool row_padded = blob.row_step != blob.width * blob.point_step;
  for (uint32_t r = 0; r < blob.height; ++r) {
    const uint8_t* row = base + (row_padded ? static_cast<size_t>(r) * blob.row_step
                                            : static_cast<size_t>(r) * blob.width * blob.point_step);
    for (uint32_t c = 0; c < blob.width; ++c) {
      const uint8_t* p = row + static_cast<size_t>(c) * blob.point_step;
      const size_t i = static_cast<size_t>(r) * blob.width + c;
      float v[3];
      std::memcpy(&v[0], p + fx->offset, 4);
      std::memcpy(&v[1], p + fy->offset, 4);
      std::memcpy(&v[2], p + fz->offset, 4);
      f.xyz[3 * i] = v[0];
      f.xyz[3 * i + 1] = v[1];
      f.xyz[3 * i + 2] = v[2];
      uint32_t packed;
      std::memcpy(&packed, p + fc->offset, 4);  // packed float or uint32: same bytes
      f.rgb[3 * i] = static_cast<uint8_t>((packed >> 16) & 0xff);
      f.rgb[3 * i + 1] = static_cast<uint8_t>((packed >> 8) & 0xff);
      f.rgb[3 * i + 2] = static_cast<uint8_t>(packed & 0xff);
    }
  }
  out.frame = std::move(f);
  return out;
}

std::string write_frame(const Frame& frame, const std::string& path, const std::string& data) {
  if (data != "ascii" && data != "binary" && data != "binary_compressed")
    return path + ": unknown PCD data kind '" + data + "'";
  quiet_pcl();
  pcl::PointCloud<pcl::PointXYZRGB> cloud;
  cloud.width = frame.width;
  cloud.height = frame.height;
  cloud.is_dense = false;
  cloud.resize(frame.size());
  cloud.width = frame.width;
  cloud.height = frame.height;
  for (size_t i = 0; i < frame.size(); ++i) {
    auto& p = cloud[i];
    p.x = frame.xyz[3 * i];
    p.y = frame.xyz[3 * i + 1];
    p.z = frame.xyz[3 * i + 2];
    p.r = frame.rgb[3 * i];
    p.g = frame.rgb[3 * i + 1];
    p.b = frame.rgb[3 * i + 2];
  }
  try {
    const int rc = data == "ascii"    ? pcl::io::savePCDFileASCII(path, cloud)
                   : data == "binary" ? pcl::io::savePCDFileBinary(path, cloud)
                                      : pcl::io::savePCDFileBinaryCompressed(path, cloud);
    if (rc != 0) return path + ": cannot write";
  } catch (const std::exception& e) {
    return path + ": cannot write (" + e.what() + ")";
  }
  return {};
}

}  // namespace onlooker::vision
