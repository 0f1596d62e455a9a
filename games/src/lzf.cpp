// LZF compression (format: a control byte below 32 starts a run of ctrl+1 literal bytes;
// otherwise its top 3 bits are a match length - 2 (7 = one more length byte follows) and its
// low 5 bits with the next byte a backward offset - 1 of up to 8 KiB).
#include "lzf.hpp"

#include <algorithm>
#include <bit>
#include <cstring>

namespace onlooker::games::detail {
namespace {

constexpr int kHashLog = 14;
constexpr size_t kMaxOffset = 1 << 13;
constexpr size_t kMaxMatch = 7 + 255 + 2;

// Four bytes at p (in memory order: equal words are equal bytes).
inline uint32_t word_at(const uint8_t* p) {
  uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}
inline uint32_t hash_of(uint32_t v) {
  return (v * 2654435761u) >> (32 - kHashLog);
}

// Length of the common prefix of a and b, at most `limit`, compared 8 bytes at a time.
inline size_t common_prefix(const uint8_t* a, const uint8_t* b, size_t limit) {
  size_t len = 0;
  while (len + 8 <= limit) {
    uint64_t x, y;
    std::memcpy(&x, a + len, 8);
    std::memcpy(&y, b + len, 8);
    if (const uint64_t d = x ^ y) {
      if constexpr (std::endian::native == std::endian::little)
        return len + static_cast<size_t>(std::countr_zero(d)) / 8;
      else
        return len + static_cast<size_t>(std::countl_zero(d)) / 8;
    }
    len += 8;
  }
  while (len < limit && a[len] == b[len]) ++len;
  return len;
}

}  // namespace

size_t lzf_compress(const uint8_t* in, size_t n, std::vector<uint8_t>& out,
                    std::vector<uint32_t>& table) {
  // Grown, never shrunk: a vector's resize zero-fills what it adds, which for a 1.2 MB
  // plane cost as much as a tenth of its compression.
  const size_t bound = n + n / 32 + 16;
  if (out.size() < bound) out.resize(bound);
  table.assign(size_t(1) << kHashLog, 0);  // stores position + 1 (0 = empty)
  uint8_t* op = out.data();
  size_t lit = 0;  // start of pending literals
  auto flush = [&](size_t end) {
    while (lit < end) {
      const size_t run = std::min<size_t>(32, end - lit);
      *op++ = static_cast<uint8_t>(run - 1);
      std::memcpy(op, in + lit, run);
      op += run;
      lit += run;
    }
  };
  uint32_t* const tab = table.data();  // a local: stores through op may alias anything
  size_t ip = 0, misses = 0;
  // Matches start where four bytes (one float or colour of a PCD plane) recur: LZF allows
  // three, but on the recorder's planes three-byte matches are mostly the top bytes of
  // neighbouring floats, each worth one byte of output and one more token to decode. With
  // four, frames come out smaller and have about 40 % fewer tokens.
  while (ip + 4 <= n) {
    const uint32_t here = word_at(in + ip);
    const uint32_t h = hash_of(here);
    const size_t ref1 = tab[h];
    tab[h] = static_cast<uint32_t>(ip + 1);
    // One branch for "a match starts here": the slot is used, near enough and holds the
    // same four bytes. Tested one after another, the distance test alone (is the slot's
    // position one of the last 8 KiB?) went either way at random on noisy planes and was
    // mispredicted every other byte. An empty slot reads the first bytes of the input,
    // harmlessly (ip > 0 then).
    const size_t ref = ref1 - (ref1 != 0);
    const size_t dist = ip - ref;
    if ((ref1 != 0) & (dist <= kMaxOffset) & (word_at(in + ref) == here)) {
      // Matches may overlap their source (dist < len), as in every LZF coder: decoders
      // copy byte by byte then (ours below; PCL's too, tested). Comparing words of an
      // overlapping match is still a byte-wise comparison of the input.
      const size_t limit = std::min(kMaxMatch, n - ip);
      const size_t len = 4 + common_prefix(in + ref + 4, in + ip + 4, limit - 4);
      flush(ip);
      const size_t off = dist - 1;
      const size_t l = len - 2;
      if (l < 7) {
        *op++ = static_cast<uint8_t>((l << 5) | (off >> 8));
      } else {
        *op++ = static_cast<uint8_t>((7 << 5) | (off >> 8));
        *op++ = static_cast<uint8_t>(l - 7);
      }
      *op++ = static_cast<uint8_t>(off & 0xFF);
      // Remember the position inside the match too (cheap, helps repeated runs).
      if (ip + len + 3 <= n)
        tab[hash_of(word_at(in + ip + len - 1))] = static_cast<uint32_t>(ip + len);
      ip += len;
      lit = ip;
      misses = 0;
      continue;
    }
    // No match: step one byte, or more after many misses in a row (incompressible data).
    ++misses;
    ip += 1 + (misses >> 6);
  }
  flush(n);
  return static_cast<size_t>(op - out.data());
}

bool lzf_decompress(const uint8_t* in, size_t size, uint8_t* out, size_t n) {
  size_t ip = 0, op = 0;
  while (ip < size) {
    const unsigned ctrl = in[ip++];
    if (ctrl < 32) {
      const size_t run = ctrl + 1;
      if (ip + run > size || op + run > n) return false;
      std::memcpy(out + op, in + ip, run);
      ip += run;
      op += run;
      continue;
    }
    size_t len = ctrl >> 5;
    if (len == 7) {
      if (ip >= size) return false;
      len += in[ip++];
    }
    if (ip >= size) return false;
    const size_t off = ((ctrl & 0x1F) << 8 | in[ip++]) + 1;
    len += 2;
    if (off > op || op + len > n) return false;
    for (size_t k = 0; k < len; ++k, ++op) out[op] = out[op - off];
  }
  return op == n;
}

}  // namespace onlooker::games::detail
