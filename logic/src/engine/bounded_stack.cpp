// BoundedStack storage: malloc'd small blocks, mapped pages (grown with mremap) for large
// ones, and the growth rule against the machine's memory cap (bounded_stack.hpp).
#include "engine/bounded_stack.hpp"

#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>

#include "engine/machine.hpp"

namespace onlooker::logic::engine {

namespace {
constexpr size_t kMapBytes = size_t(1) << 20;  // blocks from this size on are mapped pages
constexpr size_t kMinBytes = 256;

size_t page_size() {
  static const size_t page = static_cast<size_t>(sysconf(_SC_PAGESIZE));
  return page;
}
size_t round_up(size_t n, size_t to) {
  return (n + to - 1) / to * to;
}
size_t round_down(size_t n, size_t to) {
  return n / to * to;
}

// The size a block of `n` bytes really takes: mapped blocks are whole pages.
size_t block_size(size_t n) {
  return n >= kMapBytes ? round_up(n, page_size()) : n;
}

// Moves `blk` to a block of exactly `bytes` (a block_size), keeping its first `used` bytes.
void reallocate(StackBlock& blk, size_t used, size_t bytes) {
  void* p = nullptr;
  bool was_mapped = blk.bytes >= kMapBytes, mapped = bytes >= kMapBytes;
  if (was_mapped && mapped) {
    p = mremap(blk.data, blk.bytes, bytes, MREMAP_MAYMOVE);  // moves pages, copies nothing
    if (p == MAP_FAILED) throw std::bad_alloc();
  } else if (mapped) {
    p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE,
             -1, 0);
    if (p == MAP_FAILED) throw std::bad_alloc();
    if (used) std::memcpy(p, blk.data, used);
    std::free(blk.data);
  } else if (was_mapped) {
    p = std::malloc(bytes);
    if (!p) throw std::bad_alloc();
    if (used) std::memcpy(p, blk.data, used);
    munmap(blk.data, blk.bytes);
  } else {
    p = std::realloc(blk.data, bytes);
    if (!p) throw std::bad_alloc();
  }
  if (blk.budget) blk.budget->reserved = blk.budget->reserved - blk.bytes + bytes;
  blk.data = p;
  blk.bytes = bytes;
}
}  // namespace

void stack_grow(StackBlock& blk, size_t used, size_t need, size_t /*elem*/) {
  size_t want = block_size(std::max({need, blk.bytes * 2, kMinBytes}));
  if (blk.budget && blk.budget->m) {
    Machine& m = *blk.budget->m;
    size_t room = m.stack_room();
    if (want - blk.bytes > room) {
      if (block_size(need) - blk.bytes > room) {
        // Not even what is needed fits: give back what the stacks hold beyond their sizes
        // (this one's included), then look again.
        m.trim_stacks(true);
        room = m.stack_room();
        if (block_size(need) > blk.bytes + room) m.stack_refused();
      }
      // Grow to what the cap leaves (in whole pages and elements once mapped).
      size_t fit = blk.bytes + room;
      want = std::max(block_size(need), fit >= kMapBytes ? round_down(fit, page_size()) : fit);
    }
  }
  reallocate(blk, used, want);
  if (blk.budget && blk.budget->m) blk.budget->m->stacks_changed();
}

void stack_shrink(StackBlock& blk, size_t used, size_t elem, bool all) {
  if (!all) {
    if (used >= blk.bytes / 4) return;
    used *= 2;  // (a size to keep, not bytes to copy: shrinking in place copies nothing)
  }
  // Only mapped blocks shrink, and in place (they stay mapped: at least kMapBytes), so that
  // a reference into a stack stays valid while another one grows.
  size_t keep = block_size(std::max(round_up(used, elem), kMapBytes));
  if (blk.bytes < kMapBytes || keep >= blk.bytes) return;
  if (mremap(blk.data, blk.bytes, keep, 0) == MAP_FAILED) return;  // shrinking never moves
  if (blk.budget) blk.budget->reserved = blk.budget->reserved - blk.bytes + keep;
  blk.bytes = keep;
  if (blk.budget && blk.budget->m) blk.budget->m->stacks_changed();
}

void stack_release(StackBlock& blk) {
  if (!blk.data) return;
  if (blk.bytes >= kMapBytes)
    munmap(blk.data, blk.bytes);
  else
    std::free(blk.data);
  if (blk.budget) {
    blk.budget->reserved -= blk.bytes;
    if (blk.budget->m) blk.budget->m->stacks_changed();  // (none while the machine is destroyed)
  }
  blk.data = nullptr;
  blk.bytes = 0;
}

}  // namespace onlooker::logic::engine
