// Garbage collection of the heap: mark and slide, in place.
//
// The heap is one region that never moves; a collection keeps the live cells in their
// order and slides them down to the bottom, so a choicepoint's saved heap top still
// separates older cells from newer ones (and `var < hb_` still decides trailing). The new
// address of a cell is the heap base plus its rank among the marked cells, read from the
// mark bitmap and a prefix count per 64-cell word; any address, marked or not, forwards
// this way, which is what choicepoint heap tops and empty clause frames need.
//
// Roots: the goals and clause variable frames of every continuation frame reachable from
// the current continuation (and of the goal pending before it) and from each choicepoint's,
// the choicepoints' own goals and saved arguments, the cells the API layer holds (the
// query's variables), and the values of the b_setval/2 slots, current and saved for
// backtracking. Binding trail entries are weak: a trailed cell nothing else reaches is
// garbage, its entry is dropped (undoing it on backtracking would change nothing anyone
// can see); assignment entries are kept.
//
// Marking is iterative (an explicit stack). The payload cell of a float or big integer
// box is raw data: it is marked in a second bitmap and copied without being read as a
// tagged cell. Collection only happens at a safe point of the solver loop (before a goal
// is called, when no C++ local holds a heap cell) and only in the API's top-level run,
// never in a nested one (consult directives), whose C++ callers hold heap cells.
#include <algorithm>
#include <bit>

#include "engine/machine.hpp"

namespace onlooker::logic::engine {

namespace {
constexpr uint64_t kBit = 1;

// Set bits of a word. std::popcount is a library call on the x86-64 baseline (no POPCNT
// instruction assumed); forwarding counts bits for every pointer it moves, so the count
// is done inline (SWAR: pairs, nibbles, bytes, then one multiply sums the bytes).
inline uint64_t bit_count(uint64_t x) {
  x = x - ((x >> 1) & 0x5555555555555555ull);
  x = (x & 0x3333333333333333ull) + ((x >> 2) & 0x3333333333333333ull);
  x = (x + (x >> 4)) & 0x0F0F0F0F0F0F0F0Full;
  return (x * 0x0101010101010101ull) >> 56;
}
}  // namespace

void Machine::maybe_collect() {
  if (!gc_config.enabled || !gc_root_cells || runs_.size() != 1) {
    // Not now: look again after the same growth.
    gc_next_ = h_ + std::max<uint64_t>(gc_config.min_growth, 1);
    return;
  }
  collect();
}

void Machine::schedule_gc(size_t live, size_t scanned) {
  uint64_t growth = std::max<uint64_t>(gc_config.min_growth, 1);
  // Wait for as many new cells as are live (amortised marking: one cell per allocated
  // one), for three times as many when the heap was mostly live (a growing structure).
  if (gc_config.proportional)
    growth = std::max<uint64_t>(growth, (scanned - live) * 4 < scanned ? 3 * live : live);
  size_t room = static_cast<size_t>(heap_end_ > h_ ? heap_end_ - h_ : 0);
  // Near the cap: collect once more just below it, as long as the room a collection
  // leaves is worth it (an eighth of the live cells at least, so that the cost of marking
  // stays bounded per allocated cell); else let the limit come.
  size_t reserve = std::min<size_t>(std::max<uint64_t>(gc_config.min_growth / 4, 1), room / 2);
  if (growth + reserve > room) {
    if (gc_config.proportional && room < live / 8 + 2 * reserve) {
      gc_next_ = heap_reserve_end_;
      return;
    }
    growth = room - reserve;
  }
  gc_next_ = h_ + std::max<uint64_t>(growth, 1);
}

void Machine::note_peak() {
  uint64_t used = static_cast<uint64_t>(h_ - heap_base_);
  if (used > gc_stats.peak_heap_cells) gc_stats.peak_heap_cells = used;
}

void Machine::collect() {
  note_peak();
  Cell* const lo = heap_base_;
  Cell* const hi = h_;
  const size_t n = static_cast<size_t>(hi - lo);
  const size_t words = n / 64 + 2;  // an address equal to `hi` has a word too
  gc_bits_.assign(words, 0);
  gc_raw_.assign(words, 0);
  gc_stack_.clear();
  uint64_t* bits = gc_bits_.data();
  uint64_t* raw = gc_raw_.data();

  // By-value captures keep the bounds and bitmaps in registers in the marking loops.
  auto in_heap = [lo, hi](const Cell* p) { return p >= lo && p < hi; };
  auto mark_cell = [this, lo, bits](Cell* p) {
    size_t i = static_cast<size_t>(p - lo);
    uint64_t b = kBit << (i & 63);
    if (bits[i >> 6] & b) return;
    bits[i >> 6] |= b;
    gc_stack_.push_back(p);
  };
  auto mark_block = [lo, bits, &mark_cell](Cell* p) {
    size_t i = static_cast<size_t>(p - lo);
    uint64_t b = kBit << (i & 63);
    if (bits[i >> 6] & b) return;  // the header is only ever marked with its block
    bits[i >> 6] |= b;
    // The first argument pushed last, so traced first: a list's elements are marked as its
    // spine is walked and the mark stack does not grow with the list's length.
    uint32_t arity = arity_of(*p);
    for (uint32_t k = arity; k >= 1; --k) mark_cell(p + k);
  };
  auto mark_raw = [lo, bits, raw](Cell* p) {
    size_t i = static_cast<size_t>(p - lo);
    uint64_t b = kBit << (i & 63);
    bits[i >> 6] |= b;
    raw[i >> 6] |= b;
  };
  auto mark_value = [&](Cell c) {
    Cell* p = ptr_of(c);
    if (!in_heap(p)) return;
    switch (tag_of(c)) {
      case kRef: mark_cell(p); break;
      case kStr: mark_block(p); break;
      case kFlt: case kBig: mark_raw(p); break;
      default: break;
    }
  };
  // A clause's body goals share its variable frame, so the frames of one clause all
  // name the same env: each env is marked once, remembered by a bit at its first cell
  // (envs with variables are disjoint heap blocks). The bitmap is gc_rank_'s storage,
  // which the forwarding pass below overwrites.
  gc_rank_.assign(words, 0);
  uint64_t* env_seen = gc_rank_.data();
  auto mark_env = [&](Cell* env, const Clause* clause) {
    if (!env || !clause || !clause->nvars) return;
    if (in_heap(env)) {
      size_t i = static_cast<size_t>(env - lo);
      uint64_t b = kBit << (i & 63);
      if (env_seen[i >> 6] & b) return;
      env_seen[i >> 6] |= b;
    }
    for (uint32_t k = 0; k < clause->nvars; ++k)
      if (in_heap(env + k)) mark_cell(env + k);
  };

  // Traces from the cells marked so far. Called after each root, so that the mark stack
  // holds one root's term at a time, not every root's cells (a deep recursion's envs).
  auto trace = [&] {
    while (!gc_stack_.empty()) {
      Cell* p = gc_stack_.back();
      gc_stack_.pop_back();
      Cell c = *p;
      Cell* q = ptr_of(c);
      if (!in_heap(q)) continue;
      switch (tag_of(c)) {
        case kRef:
          if (q != p) mark_cell(q);
          break;
        case kStr: mark_block(q); break;
        case kFlt: case kBig: mark_raw(q); break;
        default: break;
      }
    }
  };

  // --- roots: continuation frames (each chain walked once), choicepoints, saved
  //     arguments, the API's cells.
  gc_frame_seen_.assign(frames_.size() / 64 + 1, 0);
  auto walk_frames = [&](uint32_t f) {
    while (f != 0 && f < frames_.size()) {
      uint64_t b = kBit << (f & 63);
      if (gc_frame_seen_[f >> 6] & b) return;
      gc_frame_seen_[f >> 6] |= b;
      const Frame& fr = frames_[f];
      if (fr.env) mark_env(fr.env, fr.clause);
      else mark_value(fr.goal);
      trace();
      f = fr.next;
    }
  };
  walk_frames(cont_);
  if (has_pending_) {
    if (pending_.env) mark_env(pending_.env, pending_.clause);
    else mark_value(pending_.goal);
  }
  for (const ChoicePoint& cp : cps_) {
    walk_frames(cp.cont);
    if (cp.env) mark_env(cp.env, cp.clause);
    else mark_value(cp.goal);
    mark_value(cp.goal2);
    if (cp.flag && in_heap(cp.flag)) mark_cell(cp.flag);
    trace();
  }
  for (Cell c : args_stack_) mark_value(c);
  for (Cell* p : *gc_root_cells)
    if (p && in_heap(p)) mark_cell(p);
  for (const auto& [key, slot] : b_slots) mark_value(*slot);
  for (const auto& [slot, old] : value_trail_) mark_value(old);

  trace();

  // --- forwarding: rank among marked cells
  gc_rank_.resize(words);
  uint64_t* rank = gc_rank_.data();
  uint64_t total = 0;
  for (size_t w = 0; w < words; ++w) {
    rank[w] = total;
    total += bit_count(bits[w]);
  }
  auto fwd = [&](Cell* p) -> Cell* {
    if (p < lo || p > hi) return p;
    size_t i = static_cast<size_t>(p - lo);
    uint64_t below = bits[i >> 6] & ((kBit << (i & 63)) - 1);
    return lo + rank[i >> 6] + bit_count(below);
  };
  auto fwd_value = [&](Cell c) -> Cell {
    switch (tag_of(c)) {
      case kRef: case kStr: case kFlt: case kBig: {
        Cell* p = ptr_of(c);
        if (!in_heap(p)) return c;
        return reinterpret_cast<Cell>(fwd(p)) | tag_of(c);
      }
      default: return c;
    }
  };
  auto is_marked = [&](const Cell* p) {
    size_t i = static_cast<size_t>(p - lo);
    return (bits[i >> 6] >> (i & 63)) & 1;
  };

  // --- update the roots (all frames: dead ones are never read again, but keep them
  //     pointing inside the heap)
  for (size_t f = 1; f < frames_.size(); ++f) {
    Frame& fr = frames_[f];
    if (fr.env) fr.env = fwd(fr.env);
    else fr.goal = fwd_value(fr.goal);
  }
  if (has_pending_) {
    if (pending_.env) pending_.env = fwd(pending_.env);
    else pending_.goal = fwd_value(pending_.goal);
  }
  // Trail: keep the entries of live cells (and of cells below the heap, none today).
  gc_trail_map_.resize(trail_.size() + 1);
  size_t kept = 0;
  for (size_t i = 0; i < trail_.size(); ++i) {
    gc_trail_map_[i] = static_cast<uint32_t>(kept);
    Cell* p = trail_[i];
    if (!(reinterpret_cast<uintptr_t>(p) & 1) && in_heap(p)) {
      if (!is_marked(p)) continue;
      p = fwd(p);
    }
    trail_[kept++] = p;
  }
  gc_trail_map_[trail_.size()] = static_cast<uint32_t>(kept);
  for (ChoicePoint& cp : cps_) {
    cp.h = fwd(cp.h);
    cp.trail_top = gc_trail_map_[std::min<size_t>(cp.trail_top, trail_.size())];
    if (cp.env) cp.env = fwd(cp.env);
    else cp.goal = fwd_value(cp.goal);
    cp.goal2 = fwd_value(cp.goal2);
    if (cp.flag) cp.flag = fwd(cp.flag);
  }
  trail_.resize(kept);
  for (Cell& c : args_stack_) c = fwd_value(c);
  for (Cell*& p : *gc_root_cells)
    if (p) p = fwd(p);
  for (auto& [key, slot] : b_slots) *slot = fwd_value(*slot);
  for (auto& [slot, old] : value_trail_) old = fwd_value(old);
  if (gc_heap_mark && *gc_heap_mark) *gc_heap_mark = fwd(*gc_heap_mark);

  // --- slide: marked cells in order to the bottom, their pointers forwarded
  size_t dst = 0;
  for (size_t w = 0; w < words; ++w) {
    uint64_t m = bits[w];
    while (m) {
      int b = std::countr_zero(m);
      m &= m - 1;
      size_t i = w * 64 + static_cast<size_t>(b);
      Cell c = lo[i];
      if (!((raw[w] >> b) & 1)) c = fwd_value(c);
      lo[dst++] = c;
    }
  }
  h_ = lo + dst;
  hb_ = cps_.empty() ? heap_base_ : cps_.back().h;

  gc_stats.collections++;
  gc_stats.reclaimed_cells += n - dst;
  schedule_gc(dst, n);
}

}  // namespace onlooker::logic::engine
