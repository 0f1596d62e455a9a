// PNG reading and writing over libpng's classic interface. libpng reports errors by
// longjmp: every object that must outlive an error (the file, the row pointers, the
// message) is made before setjmp, and nothing with a destructor is made after it.
#include "onlooker/vision/png.hpp"

#include <png.h>

#include <algorithm>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>

namespace onlooker::vision {

namespace {

// Where libpng's error message goes (the error_ptr of the png struct).
struct ErrorSink {
  char message[256] = "";
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", message);
  png_longjmp(png, 1);
}

void on_warning(png_structp, png_const_charp) {}  // benign (a bad ancillary chunk): ignored

bool host_is_little_endian() {
  const uint16_t probe = 1;
  uint8_t first;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

}  // namespace

uint16_t PngImage::sample16(size_t i, int c) const {
  uint16_t v;
  std::memcpy(&v, pixels.data() + 2 * (i * channels + c), 2);
  return v;
}

std::string PngImage::describe() const {
  static const char* const kinds[] = {"?", "grey", "grey+alpha", "RGB", "RGBA"};
  return std::to_string(bit_depth) + "-bit " + kinds[channels >= 1 && channels <= 4 ? channels : 0];
}

std::string read_png(const std::string& path, PngImage& image) {
  std::FILE* in = std::fopen(path.c_str(), "rb");
  if (!in) return std::string("cannot open (") + std::strerror(errno) + ")";
  uint8_t signature[8];
  if (std::fread(signature, 1, 8, in) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    std::fclose(in);
    return "not a PNG file";
  }
  ErrorSink sink;
  std::vector<png_bytep> rows;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    std::fclose(in);
    return "out of memory";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::fclose(in);
    return std::string("corrupt PNG (") + sink.message + ")";
  }
  png_init_io(png, in);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  const int colour = png_get_color_type(png, info);
  const int depth = png_get_bit_depth(png, info);
  if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colour == PNG_COLOR_TYPE_GRAY && depth < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (depth == 16 && host_is_little_endian()) png_set_swap(png);  // PNG stores big-endian
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  image.width = png_get_image_width(png, info);
  image.height = png_get_image_height(png, info);
  image.channels = png_get_channels(png, info);
  image.bit_depth = png_get_bit_depth(png, info);
  const size_t row_bytes = png_get_rowbytes(png, info);
  image.pixels.resize(row_bytes * image.height);
  rows.resize(image.height);
  for (uint32_t r = 0; r < image.height; ++r) rows[r] = image.pixels.data() + r * row_bytes;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(in);
  return {};
}

namespace {

void append_bytes(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}
void flush_nothing(png_structp) {}

// Encodes `image` through libpng into a FILE (when `file` is set) or a byte string (through a
// write callback) at zlib `level` (-1: libpng's default). Returns "" or why not.
std::string encode(const PngImage& image, int level, std::FILE* file, std::string* bytes) {
  static const int types[] = {-1, PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA,
                              PNG_COLOR_TYPE_RGB, PNG_COLOR_TYPE_RGB_ALPHA};
  ErrorSink sink;
  const size_t row_bytes =
      static_cast<size_t>(image.width) * image.channels * (image.bit_depth / 8);
  std::vector<png_bytep> rows(image.height);
  for (uint32_t r = 0; r < image.height; ++r)
    rows[r] = const_cast<png_bytep>(image.pixels.data() + r * row_bytes);  // libpng only reads them
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    return "out of memory";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return std::string("cannot write PNG (") + sink.message + ")";
  }
  if (file) png_init_io(png, file);
  else png_set_write_fn(png, bytes, append_bytes, flush_nothing);
  if (level >= 0) png_set_compression_level(png, level);
  png_set_IHDR(png, info, image.width, image.height, image.bit_depth, types[image.channels],
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  if (image.bit_depth == 16 && host_is_little_endian()) png_set_swap(png);
  png_write_image(png, rows.data());
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return {};
}

std::string check_writable(const PngImage& image) {
  if (image.channels < 1 || image.channels > 4 || (image.bit_depth != 8 && image.bit_depth != 16))
    return "cannot write a " + image.describe() + " image";
  const size_t row_bytes =
      static_cast<size_t>(image.width) * image.channels * (image.bit_depth / 8);
  if (image.width == 0 || image.height == 0 || image.pixels.size() != row_bytes * image.height)
    return "image buffer does not match its size";
  return {};
}

}  // namespace

std::string write_png(const std::string& path, const PngImage& image, bool fast) {
  if (std::string why = check_writable(image); !why.empty()) return why;
  std::FILE* out = std::fopen(path.c_str(), "wb");
  if (!out) return std::string("cannot create (") + std::strerror(errno) + ")";
  const std::string why = encode(image, fast ? 1 : -1, out, nullptr);
  if (std::fclose(out) != 0 && why.empty()) return std::string("write failed (") + std::strerror(errno) + ")";
  return why;
}

std::string encode_png(const PngImage& image, std::string& bytes, int level) {
  bytes.clear();
  if (std::string why = check_writable(image); !why.empty()) return why;
  return encode(image, std::clamp(level, 0, 9), nullptr, &bytes);
}

}  // namespace onlooker::vision
