// vision's own PCD reader against PCL's (read_frame_pcl) on the same files: every DATA
// kind PCL writes, XYZRGBA with a uint32 colour, PCL's real table scene, hand-made files,
// and damaged ones (both readers must refuse them; ours names the cause).
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "../../vision/src/pcd_internal.hpp"
#include "onlooker/vision/frame.hpp"
#include "synthetic_scene.hpp"

using namespace onlooker::vision;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("onlooker_pcd_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// Bit-identical frames (NaN == NaN).
void same_frame(const Frame& a, const Frame& b) {
  CHECK(a.name == b.name);
  CHECK(a.width == b.width);
  CHECK(a.height == b.height);
  REQUIRE(a.xyz.size() == b.xyz.size());
  CHECK(std::memcmp(a.xyz.data(), b.xyz.data(), 4 * a.xyz.size()) == 0);
  CHECK(a.rgb == b.rgb);
}

void both_agree(const fs::path& file) {
  INFO(file.string());
  const FrameRead ours = read_frame(file.string());
  const FrameRead pcls = read_frame_pcl(file.string());
  REQUIRE_MESSAGE(ours.frame, ours.error);
  REQUIRE_MESSAGE(pcls.frame, pcls.error);
  same_frame(*ours.frame, *pcls.frame);
}

Frame scene_frame(const std::string& name, int nan_every) {
  synthetic::Scene s;
  s.cylinders.push_back({0.0, 0.05, 0.03, 0.0, 0.05, {30, 190, 40}});
  s.cylinders.push_back({0.1, 0.0, 0.02, 0.0, 0.03, {200, 20, 180}});
  return synthetic::render(s, synthetic::Camera{}, name, nan_every);
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}

}  // namespace

TEST_CASE("PCD reader: ours reads what PCL writes exactly as PCL reads it") {
  const fs::path dir = temp_dir("kinds");
  const Frame f = scene_frame("f.pcd", 7);
  for (const char* kind : {"binary_compressed", "binary", "ascii"}) {
    const fs::path file = dir / (std::string(kind) + ".pcd");
    REQUIRE(write_frame(f, file.string(), kind).empty());
    both_agree(file);
    // binary and binary_compressed keep every bit of the frame.
    if (std::string(kind) != "ascii") {
      const FrameRead r = read_frame(file.string());
      REQUIRE(r.frame);
      CHECK(std::memcmp(r.frame->xyz.data(), f.xyz.data(), 4 * f.xyz.size()) == 0);
      CHECK(r.frame->rgb == f.rgb);
    }
  }
  fs::remove_all(dir);
}

TEST_CASE("PCD reader: PCL's real XYZRGBA table scene (binary_compressed, uint32 rgba)") {
  both_agree(std::string(ONLOOKER_SOURCE_DIR) + "/tests/data/vision/table_scene_mug_stereo_textured.pcd");
}

TEST_CASE("PCD reader: hand-made files (field order, extra fields, rgba as U, float rgb text)") {
  const fs::path dir = temp_dir("hand");
  // Binary with the colour first, an extra field between, and a uint32 rgba.
  {
    std::string h = "# made by hand\nVERSION 0.7\nFIELDS rgba x intensity y z\nSIZE 4 4 2 4 4\nTYPE U F U F F\n"
                    "COUNT 1 1 1 1 1\nWIDTH 3\nHEIGHT 2\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 6\nDATA binary\n";
    std::string data;
    for (int i = 0; i < 6; ++i) {
      const uint32_t c = 0xff000000u | uint32_t(10 * i) << 16 | uint32_t(20 * i) << 8 | uint32_t(30 * i);
      const float x = 0.1f * i, y = -0.2f * i, z = 1.0f + i;
      const uint16_t in = 7;
      data.append(reinterpret_cast<const char*>(&c), 4);
      data.append(reinterpret_cast<const char*>(&x), 4);
      data.append(reinterpret_cast<const char*>(&in), 2);
      data.append(reinterpret_cast<const char*>(&y), 4);
      data.append(reinterpret_cast<const char*>(&z), 4);
    }
    std::ofstream(dir / "mixed.pcd", std::ios::binary) << h << data;
    both_agree(dir / "mixed.pcd");
    const FrameRead r = read_frame((dir / "mixed.pcd").string());
    REQUIRE(r.frame);
    CHECK(r.frame->width == 3);
    CHECK(r.frame->xyz[3 * 4 + 2] == 5.0f);
    CHECK(r.frame->rgb[3 * 4] == 40);
    CHECK(r.frame->rgb[3 * 4 + 2] == 120);
  }
  // Ascii with nan, and the colour as an integer (PCL's way: TYPE U).
  {
    std::ofstream(dir / "text.pcd") << "VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n"
                                       "WIDTH 2\nHEIGHT 2\nPOINTS 4\nDATA ascii\n"
                                       "0.5 0.25 1 16711680\nnan nan nan 0\n-0.5 1e-3 2.5 65280\n1 2 3 255\n";
    both_agree(dir / "text.pcd");
    const FrameRead r = read_frame((dir / "text.pcd").string());
    REQUIRE(r.frame);
    CHECK(r.frame->rgb[0] == 255);
    CHECK(std::isnan(r.frame->xyz[3]));
    CHECK(r.frame->rgb[3 * 2 + 1] == 255);
    CHECK(r.frame->xyz[3 * 2 + 1] == 1e-3f);
  }
  fs::remove_all(dir);
}

TEST_CASE("PCD reader: damaged files are refused by both readers, ours naming the cause") {
  const fs::path dir = temp_dir("bad");
  REQUIRE(write_frame(scene_frame("good.pcd", 0), (dir / "good.pcd").string()).empty());
  const std::string good = bytes_of(dir / "good.pcd");
  const size_t data_at = good.find("DATA binary_compressed\n") + std::strlen("DATA binary_compressed\n");
  REQUIRE(data_at > 100);
  auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(dir / name, std::ios::binary) << bytes;
    return (dir / name).string();
  };
  struct Case {
    std::string name, bytes, cause;
  };
  std::string flipped = good;
  flipped[data_at + 8] = static_cast<char>(0xff);  // a back reference before the start
  std::string bigger = good;
  const uint32_t huge = 0x7fffffff;
  std::memcpy(&bigger[data_at], &huge, 4);
  const std::vector<Case> cases = {
      {"cut.pcd", good.substr(0, good.size() / 2), "truncated"},
      {"header_only.pcd", good.substr(0, data_at), "truncated"},
      {"flipped.pcd", flipped, "corrupt"},
      {"bigger.pcd", bigger, "truncated"},
      {"nodata.pcd", "VERSION 0.7\nFIELDS x y z rgb\n", "no DATA"},
      {"fields.pcd", "VERSION 0.7\nFIELDS x y z rgb\nSIZE 4 4 4\nTYPE F F F F\nWIDTH 1\nHEIGHT 1\nDATA ascii\n1 1 1 0\n",
       "bad header"},
      {"points.pcd", "FIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nWIDTH 2\nHEIGHT 2\nPOINTS 5\nDATA ascii\n", "bad header"},
      {"short_ascii.pcd", "FIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nWIDTH 2\nHEIGHT 2\nDATA ascii\n1 1 1 0\n",
       "truncated"},
      {"word.pcd", "FIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nWIDTH 1\nHEIGHT 2\nDATA ascii\n1 1 1 0\n1 x 1 0\n",
       "corrupt"},
      {"kind.pcd", "FIELDS x y z rgb\nSIZE 4 4 4 4\nTYPE F F F F\nWIDTH 1\nHEIGHT 2\nDATA zip\n", "unknown DATA"},
      {"doubles.pcd", "FIELDS x y z rgb\nSIZE 8 8 8 4\nTYPE F F F U\nWIDTH 1\nHEIGHT 2\nDATA ascii\n1 1 1 0\n1 1 1 0\n",
       "32-bit floats"},
  };
  for (const auto& c : cases) {
    INFO(c.name);
    const std::string path = write(c.name, c.bytes);
    const FrameRead ours = read_frame(path);
    CHECK_FALSE(ours.frame);
    CHECK(ours.error.rfind(c.name + ": ", 0) == 0);
    CHECK_MESSAGE(ours.error.find(c.cause) != std::string::npos, ours.error);
    CHECK_FALSE(read_frame_pcl(path).frame);
  }
  // Not files at all.
  fs::create_directories(dir / "folder.pcd");
  fs::create_symlink(dir / "missing.pcd", dir / "link.pcd");
  CHECK(read_frame((dir / "folder.pcd").string()).error == "folder.pcd: a folder, not a frame");
  CHECK(read_frame((dir / "link.pcd").string()).error.rfind("link.pcd: dangling symbolic link to ", 0) == 0);
  CHECK(read_frame((dir / "none.pcd").string()).error == "none.pcd: not a readable file");
  write("empty.pcd", "");
  CHECK(read_frame((dir / "empty.pcd").string()).error == "empty.pcd: empty file");
  fs::remove_all(dir);
}

TEST_CASE("LZF decoder: literal runs, overlapping and long matches, malformed input") {
  using onlooker::vision::detail::lzf_decode;
  // "abc" literal, then a match of 7 bytes at offset 3 (overlapping: abcabca), then a long
  // match (7 + 3 + 2 = 12 bytes) at offset 1 of the last byte.
  const uint8_t in[] = {0x02, 'a', 'b', 'c', (5 << 5) | 0, 2, (7 << 5) | 0, 3, 0};
  std::vector<uint8_t> out(3 + 7 + 12);
  REQUIRE(lzf_decode(in, sizeof in, out.data(), out.size()));
  CHECK(std::string(out.begin(), out.end()) == "abcabcabca" + std::string(12, 'a'));
  CHECK_FALSE(lzf_decode(in, sizeof in, out.data(), out.size() - 1));      // output too small
  CHECK_FALSE(lzf_decode(in, sizeof in - 1, out.data(), out.size()));      // cut inside a match
  const uint8_t before_start[] = {0x00, 'a', (1 << 5) | 0, 5};
  CHECK_FALSE(lzf_decode(before_start, sizeof before_start, out.data(), 4));
  const uint8_t short_run[] = {0x05, 'a', 'b'};
  CHECK_FALSE(lzf_decode(short_run, sizeof short_run, out.data(), 6));
  CHECK(lzf_decode(nullptr, 0, out.data(), 0));
}

TEST_CASE("LZF decoder: long streams (the unchecked fast loop) agree with a byte-by-byte decoder") {
  using onlooker::vision::detail::lzf_decode;
  // A stream of literal runs and references of every kind of offset and length.
  std::vector<uint8_t> in;
  uint64_t state = 3;
  auto next = [&] { return state = state * 6364136223846793005ull + 1442695040888963407ull, state >> 33; };
  size_t produced = 0;
  for (int t = 0; t < 4000; ++t) {
    if (produced < 32 || next() % 3 == 0) {
      const size_t run = 1 + next() % 32;
      in.push_back(static_cast<uint8_t>(run - 1));
      for (size_t k = 0; k < run; ++k) in.push_back(static_cast<uint8_t>(next()));
      produced += run;
    } else {
      static const size_t offsets[] = {1, 2, 3, 4, 7, 8, 9, 15, 16, 17, 31, 100, 4000};
      const size_t off = std::min(produced, offsets[next() % 13]);
      const size_t len = 3 + next() % (next() % 4 == 0 ? 262 : 12);
      const size_t l = len - 2;
      in.push_back(static_cast<uint8_t>((std::min<size_t>(l, 7) << 5) | ((off - 1) >> 8)));
      if (l >= 7) in.push_back(static_cast<uint8_t>(l - 7));
      in.push_back(static_cast<uint8_t>((off - 1) & 0xff));
      produced += len;
    }
  }
  // The reference: every byte on its own.
  std::vector<uint8_t> expected;
  for (size_t ip = 0; ip < in.size();) {
    const unsigned ctrl = in[ip++];
    if (ctrl < 32) {
      for (unsigned k = 0; k <= ctrl; ++k) expected.push_back(in[ip++]);
      continue;
    }
    size_t len = ctrl >> 5;
    if (len == 7) len += in[ip++];
    const size_t off = ((ctrl & 0x1f) << 8 | in[ip++]) + 1;
    for (size_t k = 0; k < len + 2; ++k) expected.push_back(expected[expected.size() - off]);
  }
  REQUIRE(expected.size() == produced);
  std::vector<uint8_t> out(produced);
  REQUIRE(lzf_decode(in.data(), in.size(), out.data(), out.size()));
  CHECK(out == expected);
  // Damage deep inside: a reference before the start is refused in the fast loop too.
  std::vector<uint8_t> bad = {0x00, 'x', (1 << 5) | 0x1f, 0xff};
  bad.insert(bad.end(), in.begin(), in.end());
  CHECK_FALSE(lzf_decode(bad.data(), bad.size(), out.data(), out.size()));
  CHECK_FALSE(lzf_decode(in.data(), in.size() - 100, out.data(), out.size()));  // cut short
}
