// PNG images in and out (libpng), PCL-free: 8- or 16-bit grey, grey+alpha, RGB or RGBA
// pixels in one byte buffer. The TUM RGB-D source reads its colour and depth images with it;
// anything that writes pictures (a report, a test fixture) writes them with it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace onlooker::vision {

/// A decoded image: width*height pixels, row-major, `channels` samples per pixel.
struct PngImage {
  uint32_t width = 0, height = 0;
  int channels = 0;             // 1 grey, 2 grey+alpha, 3 RGB, 4 RGBA
  int bit_depth = 0;            // 8 or 16
  std::vector<uint8_t> pixels;  // 16-bit samples in host byte order (2 bytes each)

  /// Sample c of pixel i of a 16-bit image.
  uint16_t sample16(size_t i, int c = 0) const;
  /// Sample c of pixel i of an 8-bit image.
  uint8_t sample8(size_t i, int c = 0) const { return pixels[i * channels + c]; }
  /// "16-bit grey", "8-bit RGB", ... for messages.
  std::string describe() const;
};

/// Reads `path` into `image`, reusing its buffer. Palette images come out as 8-bit RGB and
/// grey below 8 bits as 8-bit grey; 8 and 16 bits otherwise stay as stored (no gamma
/// transform, so depth values are read exactly). Returns "" or why the file cannot be read
/// (without the file name).
std::string read_png(const std::string& path, PngImage& image);

/// Writes `image` to `path` (`fast`: light compression, for files read back by programs).
/// Returns "" or why it could not be written (without the file name).
std::string write_png(const std::string& path, const PngImage& image, bool fast = true);

/// Encodes `image` as PNG bytes into `bytes` at zlib compression `level` (0-9). Returns "" or
/// why it could not be encoded.
std::string encode_png(const PngImage& image, std::string& bytes, int level = 6);

}  // namespace onlooker::vision
