// PCD output of rendered frames (PCL's binary_compressed format, XYZRGB, organized).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "onlooker/games/render.hpp"

namespace onlooker::games {

/// Reusable buffers for write_pcd (one per thread).
struct PcdScratch {
  std::vector<uint8_t> packed[4];
  std::vector<uint32_t> table;
};

/// Writes `f` to `path` as a binary_compressed PCD; returns the file size in bytes.
/// Throws std::runtime_error naming the path on any I/O failure.
size_t write_pcd(const std::string& path, const FrameBuffer& f, PcdScratch& scratch);

}  // namespace onlooker::games
