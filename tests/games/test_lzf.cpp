// The LZF coder behind PCD output: round trips, worst cases, and PCL's decoder agreeing.
#include <doctest/doctest.h>

#include <pcl/io/lzf.h>

#include <cstring>
#include <limits>
#include <vector>

#include "../../games/src/lzf.hpp"
#include "onlooker/games/play.hpp"

using namespace onlooker::games;

namespace {
// Buffers reused from call to call, as the PCD writer reuses them: what an earlier, longer
// input left in the output or the hash table must not leak into the next stream.
std::vector<uint8_t> packed;
std::vector<uint32_t> table;

void round_trip(const std::vector<uint8_t>& data) {
  const size_t size = detail::lzf_compress(data.data(), data.size(), packed, table);
  CHECK(size <= packed.size());
  CHECK(size <= data.size() + data.size() / 32 + 16);
  std::vector<uint8_t> ours(data.size()), pcls(data.size() + 1);
  CHECK(detail::lzf_decompress(packed.data(), size, ours.data(), ours.size()));
  CHECK(ours == data);
  if (data.empty()) return;
  const unsigned n = pcl::lzfDecompress(packed.data(), static_cast<unsigned>(size), pcls.data(),
                                        static_cast<unsigned>(pcls.size()));
  CHECK(n == data.size());
  CHECK(std::memcmp(pcls.data(), data.data(), data.size()) == 0);
}
}  // namespace

TEST_CASE("lzf: round trips through our decoder and PCL's") {
  round_trip({});
  round_trip({1});
  round_trip({1, 2});
  round_trip(std::vector<uint8_t>(100000, 7));  // long runs: maximal matches
  std::vector<uint8_t> text;
  for (int i = 0; i < 20000; ++i) text.push_back(static_cast<uint8_t>("towers of hanoi "[i % 16]));
  round_trip(text);
  SplitMix64 rng(1);
  std::vector<uint8_t> noise(300001);
  for (auto& b : noise) b = static_cast<uint8_t>(rng.next());
  round_trip(noise);  // incompressible: literal runs only
  std::vector<uint8_t> mixed;
  for (int i = 0; i < 50000; ++i) {
    const float f = (i % 640) * 0.002f + (rng.below(10) == 0 ? 0.001f : 0.0f);
    const auto* p = reinterpret_cast<const uint8_t*>(&f);
    mixed.insert(mixed.end(), p, p + 4);
  }
  round_trip(mixed);
  CHECK(detail::lzf_compress(text.data(), text.size(), packed, table) < text.size() / 10);
}

// Planes like the recorder's, on seeded random layouts: float planes with NaN runs, values
// repeated in blocks and random low bits; colours repeated in pairs; and short tails of every
// length, where the last three bytes are coded apart from the rest.
TEST_CASE("lzf: round trips of random structured planes") {
  SplitMix64 rng(2026);
  for (int trial = 0; trial < 40; ++trial) {
    const size_t count = 1 + rng.below(trial < 20 ? 40 : 60000);
    std::vector<float> plane(count);
    std::vector<uint32_t> colours(count);
    const size_t block = 1 + rng.below(8);
    for (size_t i = 0; i < count; ++i) {
      const size_t b = i / block;
      if (rng.below(6) == 0 && i > 0) {
        plane[i] = std::numeric_limits<float>::quiet_NaN();
      } else {
        const float base = 0.4f + static_cast<float>(b % 97) * 0.013f;
        plane[i] = base + static_cast<float>(rng.below(rng.below(2) ? 4 : 1 << 20)) * 1e-7f;
      }
      colours[i] = i % 2 && rng.below(3)
                       ? colours[i - 1]
                       : 0xFF000000u | static_cast<uint32_t>(rng.next() & 0xFFFFFF);
    }
    const auto* p = reinterpret_cast<const uint8_t*>(plane.data());
    round_trip(std::vector<uint8_t>(p, p + count * 4));
    const auto* c = reinterpret_cast<const uint8_t*>(colours.data());
    round_trip(std::vector<uint8_t>(c, c + count * 4));
    // Every length near the end of a stream: the last match or literal run and the final
    // three bytes.
    const size_t cut = rng.below(count * 4 + 1);
    round_trip(std::vector<uint8_t>(p, p + cut));
  }
}

TEST_CASE("lzf: malformed input is rejected, not overrun") {
  std::vector<uint8_t> out(16);
  const uint8_t back_too_far[] = {0x20, 0x05};  // a match before any output
  CHECK_FALSE(detail::lzf_decompress(back_too_far, 2, out.data(), out.size()));
  const uint8_t short_literal[] = {0x05, 'a', 'b'};  // promises 6 literals, has 2
  CHECK_FALSE(detail::lzf_decompress(short_literal, 3, out.data(), out.size()));
  const uint8_t too_long[] = {0x1F, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
                              0,    0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
  CHECK_FALSE(detail::lzf_decompress(too_long, sizeof too_long, out.data(), out.size()));
}
