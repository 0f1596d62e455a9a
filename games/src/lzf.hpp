// Internal: an LZF-format compressor (the format PCL's binary_compressed PCD files use),
// tuned for point-cloud planes: on incompressible stretches it skips ahead faster, so noisy
// float planes cost little time. Output is plain LZF that any LZF decoder reads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace onlooker::games::detail {

/// Compresses in[0, n) into the first bytes of out; returns their number. out is grown to
/// the worst case (n + n / 32 + 16) if it is smaller, never shrunk, so a buffer reused for
/// planes of one size is allocated and cleared once.
size_t lzf_compress(const uint8_t* in, size_t n, std::vector<uint8_t>& out,
                    std::vector<uint32_t>& table);

/// Decompresses LZF data; returns false on malformed input or if it does not give exactly
/// `n` bytes. (For tests and tools.)
bool lzf_decompress(const uint8_t* in, size_t size, uint8_t* out, size_t n);

}  // namespace onlooker::games::detail
