// Writes organized XYZRGB clouds as PCL binary_compressed PCD files (PCL's reader accepts
// them; tested). binary_compressed = header, then uint32 compressed size, uint32 raw size,
// then the LZF-compressed fields one after another (all x, all y, all z, all rgb). Each
// plane is compressed on its own straight from the frame buffer: concatenated LZF streams
// decode to the concatenated planes, so no copy of the frame is needed.
#include "onlooker/games/pcd.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "lzf.hpp"

namespace onlooker::games {

size_t write_pcd(const std::string& path, const FrameBuffer& f, PcdScratch& scratch) {
  const size_t n = static_cast<size_t>(f.width) * f.height;
  const uint8_t* planes[4] = {reinterpret_cast<const uint8_t*>(f.x.data()),
                              reinterpret_cast<const uint8_t*>(f.y.data()),
                              reinterpret_cast<const uint8_t*>(f.z.data()),
                              reinterpret_cast<const uint8_t*>(f.rgb.data())};
  size_t packed = 0, size[4];
  for (int p = 0; p < 4; ++p) {
    size[p] = detail::lzf_compress(planes[p], n * 4, scratch.packed[p], scratch.table);
    packed += size[p];
  }
  if (packed > 0xFFFFFFFFull || n * 16 > 0xFFFFFFFFull)
    throw std::runtime_error(path + ": frame too large for a PCD file");
  const uint32_t sizes[2] = {static_cast<uint32_t>(packed), static_cast<uint32_t>(n * 16)};

  char header[512];
  const int hl = std::snprintf(header, sizeof header,
                               "# .PCD v0.7 - Point Cloud Data file format\n"
                               "VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\n"
                               "COUNT 1 1 1 1\nWIDTH %d\nHEIGHT %d\nVIEWPOINT 0 0 0 1 0 0 0\n"
                               "POINTS %zu\nDATA binary_compressed\n",
                               f.width, f.height, n);
  std::FILE* out = std::fopen(path.c_str(), "wb");
  if (!out) throw std::runtime_error(path + ": cannot create: " + std::strerror(errno));
  bool ok = std::fwrite(header, 1, hl, out) == static_cast<size_t>(hl) &&
            std::fwrite(sizes, 1, 8, out) == 8;
  for (int p = 0; p < 4 && ok; ++p)
    ok = std::fwrite(scratch.packed[p].data(), 1, size[p], out) == size[p];
  const int err = errno;
  if (std::fclose(out) != 0 || !ok)
    throw std::runtime_error(path + ": write failed: " + std::strerror(ok ? errno : err));
  return hl + 8 + packed;
}

}  // namespace onlooker::games
