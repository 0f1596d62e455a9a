// The LZF coder behind PCD output: round trips, worst cases, and PCL's decoder agreeing.
#include <doctest/doctest.h>

#include <pcl/io/lzf.h>

#include <cstring>
#include <vector>

#include "../../games/src/lzf.hpp"
#include "onlooker/games/play.hpp"

using namespace onlooker::games;

namespace {
void round_trip(const std::vector<uint8_t>& data) {
  std::vector<uint8_t> packed;
  std::vector<uint32_t> table;
  const size_t size = detail::lzf_compress(data.data(), data.size(), packed, table);
  CHECK(size == packed.size());
  CHECK(size <= data.size() + data.size() / 32 + 16);
  std::vector<uint8_t> ours(data.size()), pcls(data.size() + 1);
  CHECK(detail::lzf_decompress(packed.data(), packed.size(), ours.data(), ours.size()));
  CHECK(ours == data);
  if (data.empty()) return;
  const unsigned n = pcl::lzfDecompress(packed.data(), static_cast<unsigned>(packed.size()),
                                        pcls.data(), static_cast<unsigned>(pcls.size()));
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
  std::vector<uint8_t> packed;
  std::vector<uint32_t> table;
  CHECK(detail::lzf_compress(text.data(), text.size(), packed, table) < text.size() / 10);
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
