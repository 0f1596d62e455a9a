// Writes organized XYZRGB clouds as PCL binary_compressed PCD files. The only PCL use in
// the library: pcl::lzfCompress, so the frame goes straight from our planar buffers to the
// file without building a pcl::PointCloud (PCL's reader accepts the result; tested).
#include "onlooker/games/pcd.hpp"

#include <pcl/io/lzf.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace onlooker::games {

size_t write_pcd(const std::string& path, const FrameBuffer& f, PcdScratch& scratch) {
  const size_t n = static_cast<size_t>(f.width) * f.height;
  const size_t raw = n * 16;
  scratch.raw.resize(raw);
  // binary_compressed stores fields one after another (x..., y..., z..., rgb...).
  std::memcpy(scratch.raw.data(), f.x.data(), n * 4);
  std::memcpy(scratch.raw.data() + n * 4, f.y.data(), n * 4);
  std::memcpy(scratch.raw.data() + n * 8, f.z.data(), n * 4);
  std::memcpy(scratch.raw.data() + n * 12, f.rgb.data(), n * 4);
  scratch.packed.resize(raw + raw / 16 + 64 + 8);
  const unsigned packed = pcl::lzfCompress(scratch.raw.data(), static_cast<unsigned>(raw),
                                           scratch.packed.data() + 8,
                                           static_cast<unsigned>(scratch.packed.size() - 8));
  if (packed == 0) throw std::runtime_error(path + ": LZF compression failed");
  const uint32_t sizes[2] = {packed, static_cast<uint32_t>(raw)};
  std::memcpy(scratch.packed.data(), sizes, 8);

  char header[512];
  const int hl = std::snprintf(header, sizeof header,
                               "# .PCD v0.7 - Point Cloud Data file format\n"
                               "VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\n"
                               "COUNT 1 1 1 1\nWIDTH %d\nHEIGHT %d\nVIEWPOINT 0 0 0 1 0 0 0\n"
                               "POINTS %zu\nDATA binary_compressed\n",
                               f.width, f.height, n);
  std::FILE* out = std::fopen(path.c_str(), "wb");
  if (!out) throw std::runtime_error(path + ": cannot create: " + std::strerror(errno));
  const size_t body = packed + 8;
  const bool ok = std::fwrite(header, 1, hl, out) == static_cast<size_t>(hl) &&
                  std::fwrite(scratch.packed.data(), 1, body, out) == body;
  const int err = errno;
  if (std::fclose(out) != 0 || !ok)
    throw std::runtime_error(path + ": write failed: " + std::strerror(ok ? errno : err));
  return hl + body;
}

}  // namespace onlooker::games
